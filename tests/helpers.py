"""Helpers shared by the tests: fixture paths, expected findings, the real CLI."""

import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIXTURES = os.path.join(ROOT, "tests", "fixtures")
TRAVEL = os.path.join(ROOT, "rules", "travel_agent.yaml")
_EXPECT = re.compile(r"^# expect: (\d+):(\d+) (CC\d+)$", re.MULTILINE)


def fixture(*parts) -> str:
    return os.path.join(FIXTURES, *parts)


def expected_findings(path) -> list[tuple[int, int, str]]:
    """The ``# expect: LINE:COL CODE`` header of a fixture file."""
    with open(path, encoding="utf-8") as fh:
        return [(int(a), int(b), c) for a, b, c in _EXPECT.findall(fh.read())]


def cuecard(*args, stdin: str | None = None, cwd=None, timeout=120) -> subprocess.CompletedProcess:
    """Run the real CLI in a subprocess."""
    return subprocess.run(
        [sys.executable, "-m", "cuecard", *args],
        input=stdin,
        capture_output=True,
        text=True,
        cwd=cwd or ROOT,
        timeout=timeout,
    )
