import doctest
import importlib

import pytest

MODULES = [f"cuecard.runtime.{m}" for m in ("loader", "rule_parser", "vectorizer", "matcher", "interpreter", "lint")]
MODULES += [f"cuecard.compiler.{m}" for m in ("readers", "turns", "topic_words")]


@pytest.mark.parametrize("name", MODULES)
def test_doctests(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module)
    assert result.attempted > 0 and result.failed == 0
