import glob
import os

import pytest
from helpers import ROOT, expected_findings, fixture

from cuecard.runtime.lint import lint_file, lint_paths, select_codes
from cuecard.runtime.lint_codes import CODES

LINT_FIXTURES = sorted(glob.glob(fixture("lint", "CC*.yaml")))


@pytest.mark.parametrize("path", LINT_FIXTURES, ids=os.path.basename)
def test_code_fires_on_its_fixture(path):
    code = os.path.basename(path)[:-5]
    found = [(d.span.line, d.span.column, d.code) for d in lint_file(path)]
    assert found == expected_findings(path)
    assert code in {c for _, _, c in found}


def test_every_code_beyond_the_loader_has_a_fixture():
    covered = {os.path.basename(p)[:-5] for p in LINT_FIXTURES}
    broken_codes = {c for p in glob.glob(fixture("broken", "*.yaml")) for _, _, c in expected_findings(p)}
    assert set(CODES) <= covered | broken_codes


@pytest.mark.parametrize(
    "path", [fixture("lint", "good.yaml"), os.path.join(ROOT, "rules", "travel_agent.yaml")], ids=os.path.basename
)
def test_silent_on_good_files(path):
    assert lint_file(path) == []


def test_loader_errors_are_lint_findings():
    findings = lint_file(fixture("broken", "rule_lines.yaml"))
    assert {d.code for d in findings} == {"CC103", "CC104"}
    assert all(d.severity == "error" for d in findings)


def test_noqa_suppresses_a_finding(tmp_path):
    text = open(fixture("lint", "CC202.yaml"), encoding="utf-8").read()
    marked = text.replace(
        "  - IF customer hello THEN say hi_there\n  - IF customer hello THEN say hi_there",
        "  - IF customer hello THEN say hi_there\n  - IF customer hello THEN say hi_there  # cuecard: noqa: CC202",
    )
    assert marked != text
    path = tmp_path / "x.yaml"
    path.write_text(marked)
    assert lint_file(path) == []
    path.write_text(marked.replace("noqa: CC202", "noqa: CC201"))
    assert [d.code for d in lint_file(path)] == ["CC202"]


def test_select_and_ignore_by_prefix():
    findings = lint_file(fixture("lint", "CC204.yaml"))
    assert [d.code for d in select_codes(findings, ["CC3"])] == ["CC304", "CC303"]
    assert [d.code for d in select_codes(findings, None, ["CC3"])] == ["CC204"]


def test_min_support_is_a_parameter():
    path = fixture("lint", "good.yaml")  # its compiled rule has support 3
    assert [d.code for d in lint_file(path, min_support=4)] == ["CC501"]


def test_folders_skip_test_files():
    findings = lint_paths([os.path.join(ROOT, "rules")])
    assert findings == []


def test_every_code_is_documented():
    for code in CODES.values():
        text = code.explain()
        assert "What it does" in text and "Why it matters" in text and "Example" in text
        assert code.severity in ("error", "warning")


def test_a_topic_entered_by_its_words_is_entered(tmp_path):
    text = open(fixture("lint", "CC303.yaml"), encoding="utf-8").read()
    path = tmp_path / "words.yaml"
    path.write_text(
        text.replace("rome: {description: never entered}", "rome: {description: entered by its words, words: [rome]}"),
        encoding="utf-8",
    )
    assert "words: [rome]" in path.read_text(encoding="utf-8")
    assert "CC303" not in {d.code for d in lint_file(str(path))}
