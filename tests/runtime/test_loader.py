import glob
import os

import pytest
from helpers import TRAVEL, expected_findings, fixture

from cuecard.runtime.errors import RuleSetError
from cuecard.runtime.loader import check_file, load, loads

BROKEN = sorted(glob.glob(fixture("broken", "*.yaml")))


@pytest.mark.parametrize("path", BROKEN, ids=os.path.basename)
def test_broken_file_errors_at_exact_positions(path):
    found = [(d.span.line, d.span.column, d.code) for d in check_file(path).diagnostics]
    assert found == expected_findings(path)
    assert expected_findings(path), "a broken fixture must say what it expects"


def test_all_errors_reported_not_just_the_first():
    with pytest.raises(RuleSetError) as info:
        load(fixture("broken", "rule_lines.yaml"))
    assert len(info.value.diagnostics) == 6


@pytest.mark.parametrize(
    "name, fragment",
    [
        ("rule_lines.yaml", "undefined customer action 'helo'; did you mean 'hello'?"),
        ("rule_lines.yaml", "undefined topic 'lndon'; did you mean 'london'?"),
        ("rule_lines.yaml", "'say' needs an agent action, but 'hello' is a customer action"),
        ("schema_many.yaml", "unknown field 'sayz' in action 'bye'; did you mean 'says'?"),
        ("schema_many.yaml", "action 'hi_there' field 'role' must be one of customer, agent, not 'agnt'"),
        ("duplicates.yaml", "duplicate key 'hello' (first defined at line 6)"),
        ("version.yaml", "unsupported format version 7"),
        ("unsafe_tag.yaml", "unsupported YAML tag"),
        ("alias.yaml", "anchors and aliases are not supported"),
        ("topic_words.yaml", "word 'cities' is the same stem as 'city', already a word of topic 'london'"),
        ("topic_words.yaml", "'boat trip' is not one lowercase word"),
    ],
)
def test_messages_name_the_field(name, fragment):
    messages = [d.message for d in check_file(fixture("broken", name)).diagnostics]
    assert any(fragment in m for m in messages), messages


def test_rendered_error_shows_line_and_caret():
    with pytest.raises(RuleSetError) as info:
        load(fixture("broken", "rule_lines.yaml"))
    text = str(info.value)
    first = text.splitlines()[:3]
    assert first[0].endswith("rule_lines.yaml:15:17: CC104 undefined customer action 'helo'; did you mean 'hello'?")
    assert first[1].strip() == "- IF customer helo THEN say hi_there"
    assert first[2].index("^") == first[1].index("helo")


def test_size_limit(tmp_path):
    path = tmp_path / "big.yaml"
    path.write_text("cuecard: 1\n" + "#" * 2000 + "\n")
    result = check_file(path, max_bytes=1000)
    assert result.ruleset is None
    assert "over the limit" in result.diagnostics[0].message


def test_not_utf8(tmp_path):
    path = tmp_path / "latin1.yaml"
    path.write_bytes(b"cuecard: 1\nname: caf\xe9\n")
    (diag,) = check_file(path).diagnostics
    assert (diag.span.line, diag.span.column, diag.code) == (2, 10, "CC101")


def test_missing_file(tmp_path):
    (diag,) = check_file(tmp_path / "nope.yaml").diagnostics
    assert "cannot read file" in diag.message


def test_travel_agent_loads():
    rs = load(TRAVEL)
    assert rs.name == "travel-agent"
    assert {t.id for t in rs.topics} == {"opening", "desert", "london", "antarctica", "closing"}
    assert rs.action("how_much_is_it").role == "customer"


def test_yes_and_no_stay_ids():
    rs = loads(
        "cuecard: 1\nname: n\nactions:\n  no: {role: customer, says: 'no'}\n  yes: "
        "{role: agent, says: 'yes'}\nrules:\n  - IF customer no THEN say yes\n"
    )
    assert [a.id for a in rs.actions] == ["no", "yes"]
