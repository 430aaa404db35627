import doctest
import importlib

import pytest

MODULES = [
    f"cuecard.runtime.{m}"
    for m in ("loader", "rule_parser", "rule_text", "text", "vectorizer", "matcher", "interpreter", "lint")
    + ("word_meanings",)
]
MODULES += [f"cuecard.corpus.{m}" for m in ("readers", "turn_taking", "stats")]
MODULES += [
    f"cuecard.compiler.{m}"
    for m in ("params", "topic_words", "replay", "reply_model", "typical_utterances", "topic_names")
]
MODULES += ["cuecard.compiler.stages.triggers"]
MODULES += ["cuecard.simulation.probes"]


@pytest.mark.parametrize("name", MODULES)
def test_doctests(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module)
    assert result.attempted > 0 and result.failed == 0
