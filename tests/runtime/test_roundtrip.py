import glob
import os

import pytest
from helpers import ROOT, fixture

from cuecard.runtime.lint import expand_paths
from cuecard.runtime.loader import load, loads
from cuecard.runtime.writer import dump, format_source

# the rule sets `cuecard lint rules` reads: no conversation tests, no plugin manifests
SHIPPED = sorted(expand_paths([os.path.join(ROOT, "rules")]))
CANONICAL = sorted(glob.glob(fixture("canonical", "*.yaml")))


@pytest.mark.parametrize("path", SHIPPED + [fixture("lint", "good.yaml")], ids=os.path.basename)
def test_load_write_load_is_identity(path):
    ruleset = load(path)
    text = dump(ruleset)
    again = loads(text)
    assert again == ruleset
    assert dump(again) == text  # and the writer is deterministic


@pytest.mark.parametrize("path", CANONICAL, ids=os.path.basename)
def test_canonical_files_are_written_back_byte_for_byte(path):
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    assert dump(load(path)) == text


def test_canonical_fixtures_exist():
    assert CANONICAL


def test_format_source_keeps_comments_and_layout():
    with open(os.path.join(ROOT, "rules", "travel_agent.yaml"), encoding="utf-8") as fh:
        original = fh.read()
    messy = original.replace(
        "  - IF customer hello THEN say hi_how_can_i_help",
        "  - IF   customer hello   THEN say   hi_how_can_i_help   # the greeting",
    ).replace(
        "  - IF customer okay THEN say anything_else",
        '  - "IF customer okay  THEN say anything_else"',
    )
    fixed = format_source(messy)
    assert "  - IF customer hello THEN say hi_how_can_i_help   # the greeting" in fixed
    assert '  - "IF customer okay THEN say anything_else"' in fixed
    # everything else, comments included, is untouched
    assert (
        fixed.replace("   # the greeting", "").replace(
            '"IF customer okay THEN say anything_else"', "IF customer okay THEN say anything_else"
        )
        == original
    )
    assert format_source(fixed) == fixed


def test_format_source_refuses_broken_files():
    from cuecard.runtime.errors import RuleSetError

    with open(fixture("broken", "rule_lines.yaml"), encoding="utf-8") as fh:
        text = fh.read()
    with pytest.raises(RuleSetError):
        format_source(text)
