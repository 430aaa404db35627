"""``cuecard lint`` as one library call: lint paths, keep the selected codes, format the findings.

>>> report = lint_report(["rules/travel_agent.yaml"])   # doctest: +SKIP
>>> report.failed(strict=False), report.format("concise")   # doctest: +SKIP
(False, '')
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass

from .errors import CuecardError, Diagnostic
from .lint import DEFAULT_MIN_SUPPORT, lint_paths, select_codes
from .lint_codes import CODES

STYLES = ("concise", "full", "json")


@dataclass(frozen=True)
class LintReport:
    """The findings a lint kept, sorted by file and position."""

    findings: tuple[Diagnostic, ...]

    @property
    def errors(self) -> int:
        return sum(d.severity == "error" for d in self.findings)

    def failed(self, *, strict: bool = False) -> bool:
        """An error was found (with ``strict``: any finding)."""
        return bool(self.errors or (strict and self.findings))

    def format(self, style: str = "concise") -> str:
        """``concise``: ``path:line:col: CODE message`` per finding; ``full``: with the line and a caret; ``json``."""
        if style == "json":
            return json.dumps([d.as_dict() for d in self.findings], indent=2)
        if style == "full":
            sources: dict[str, str | None] = {}
            for d in self.findings:
                if d.span.path not in sources:
                    sources[d.span.path] = _read_text(d.span.path)
            return "\n".join(d.render(sources[d.span.path]) for d in self.findings)
        if style == "concise":
            return "\n".join(str(d) for d in self.findings)
        raise CuecardError(f"unknown lint output format {style!r}; known: {', '.join(STYLES)}")

    def summary(self) -> str:
        """One line counting what was found ('' when nothing was)."""
        if not self.findings:
            return ""
        warnings = len(self.findings) - self.errors
        return f"Found {len(self.findings)} problem(s): {self.errors} error(s), {warnings} warning(s)."


def lint_report(paths, *, select=None, ignore=None, min_support: int = DEFAULT_MIN_SUPPORT) -> LintReport:
    """Lint files and folders, keeping the codes that start with a ``select`` prefix and no ``ignore`` prefix."""
    if not paths:
        raise CuecardError("lint needs at least one rule-set file or folder")
    for path in paths:
        if not os.path.exists(path):
            raise CuecardError(f"no such file or folder: {path}")
    return LintReport(tuple(select_codes(lint_paths(paths, min_support=min_support), select, ignore)))


def explain_code(code: str) -> str:
    """The documentation of one lint code (any case): what it finds, why it matters, an example."""
    entry = CODES.get(code.upper())
    if entry is None:
        raise CuecardError(f"unknown lint code {code!r}; known codes: {', '.join(CODES)}")
    return entry.explain()


def _read_text(path: str) -> str | None:
    try:
        with open(path, encoding="utf-8", errors="replace") as fh:
            return fh.read()
    except OSError:
        return None
