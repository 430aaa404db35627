"""Exceptions and diagnostics of cuecard.

The tree::

    CuecardError
    ├── FileError                 a file cuecard reads is malformed (carries diagnostics)
    │   ├── RuleSetError          a rule-set file
    │   ├── ConversationTestError a conversation-test file
    │   └── ScenarioError         a simulator scenario file
    ├── RuleSyntaxError           one rule line does not parse (the loader reports it as CC103)
    ├── CorpusError               a corpus record is malformed (file, line, field)
    ├── ParameterError            a parameter is out of its range (also a ValueError)
    ├── CompileError              a compile cannot go on (no interactions, an output that does not load)
    ├── EvaluationError           an evaluation cannot run (a corpus without gold)
    ├── RuntimeStateError         the interpreter was used wrongly (e.g. unknown location)
    ├── PluginError               a scoring plugin is missing, unknown or fails its checksum
    └── EmbeddingsUnavailable     the embedding representation was asked for, its extra is not installed

Every error about a file carries :class:`Diagnostic` objects: the path, the
1-based line and column, a lint code and a message, and can render the offending
line with a caret under the column.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Span:
    """Where a node of a file starts: 1-based line and column."""

    path: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.path}:{self.line}:{self.column}"


@dataclass(frozen=True)
class Diagnostic:
    """One finding about a file, in the shape ``path:line:col: CODE message``."""

    span: Span
    code: str
    message: str
    severity: str = "error"  # "error" | "warning"

    def __str__(self) -> str:
        return f"{self.span}: {self.code} {self.message}"

    def render(self, source: str | None) -> str:
        """The one-line form, then the offending source line with a caret."""
        head = str(self)
        if source is None:
            return head
        lines = source.splitlines()
        if not 1 <= self.span.line <= len(lines):
            return head
        text = lines[self.span.line - 1].expandtabs(1)
        caret = " " * (max(self.span.column, 1) - 1) + "^"
        return f"{head}\n    {text}\n    {caret}"

    def as_dict(self) -> dict:
        return {
            "path": self.span.path,
            "line": self.span.line,
            "column": self.span.column,
            "code": self.code,
            "severity": self.severity,
            "message": self.message,
        }


class CuecardError(Exception):
    """Root of every error cuecard raises on purpose."""


class FileError(CuecardError):
    """A file cuecard reads is malformed. ``diagnostics`` lists every problem found."""

    def __init__(self, diagnostics: list[Diagnostic], source: str | None = None):
        self.diagnostics = tuple(diagnostics)
        self.source = source
        super().__init__(self.render())

    def render(self) -> str:
        return "\n".join(d.render(self.source) for d in self.diagnostics)


class RuleSetError(FileError):
    """A rule-set file is malformed."""


class ConversationTestError(FileError):
    """A conversation-test file is malformed."""


class ScenarioError(FileError):
    """A scenario file is malformed."""


@dataclass(frozen=True)
class LineProblem:
    """Where and why one line of text does not parse: a 1-based column within the line."""

    column: int
    message: str


class RuleSyntaxError(CuecardError):
    """A rule line that does not parse; ``error`` says where (column within the line) and why."""

    def __init__(self, error: LineProblem):
        self.error = error
        super().__init__(f"column {error.column}: {error.message}")


class CorpusError(CuecardError):
    """A corpus file has a malformed record: names the file, line and field."""

    def __init__(self, path: str, line: int, field: str | None, message: str):
        self.path, self.line, self.field = path, line, field
        where = f" field {field!r}:" if field else ""
        super().__init__(f"{path}:{line}:{where} {message}")


class ParameterError(CuecardError, ValueError):
    """A parameter is out of its range.  Also a ``ValueError``, as scikit-learn's ``InvalidParameterError``."""


class CompileError(CuecardError):
    """A compile cannot go on: the corpus has no interactions, or the output file cannot be merged with."""


class EvaluationError(CuecardError):
    """An evaluation cannot run on the corpus it was given (for instance: no gold labels)."""


class RuntimeStateError(CuecardError):
    """The interpreter was asked to do something the rule set cannot support."""


class PluginError(CuecardError):
    """A scoring plugin is unknown, missing, or fails its checksum."""


class EmbeddingsUnavailable(CuecardError):
    """The sentence-embedding representation was asked for but ``cuecard[embeddings]`` is not installed."""
