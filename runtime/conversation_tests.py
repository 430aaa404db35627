"""Conversation tests: dialogues with what the agent is expected to do after each turn.

A test file (``RULES.tests.yaml`` beside the rule set by default)::

    cuecard-tests: 1
    dialogues:
      - name: ambiguous price under london
        turns:
          - {customer: tell me about london, expect: london_overview, topic: london}
          - {customer: how much is it, expect: london_price}
          - {silence: true, at: door, expect: welcome_come_in}

``expect`` is an agent action id (``null``: the agent must not reply), or
what the reply must say whatever action says it, compared by words:
``{says: fourteen nights, not: [five nights, ten days]}`` (the form probes
use, so that one test file serves every rule set of a domain; see
:mod:`cuecard.simulation.probes`).  A turn without ``expect`` is not checked.
``topic`` (optional) is the topic the state must be in after the turn
(``none`` for no topic).  Every dialogue starts a fresh session.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

from .errors import ConversationTestError, CuecardError, Diagnostic, Span
from .explain import explain
from .interpreter import Interpreter, Session, Trace, Turn
from .loader import suggest
from .text import normalised
from .yamlsource import MAX_BYTES, decode, read_yaml

TURN_FIELDS = {"customer", "silence", "at", "expect", "topic"}


@dataclass(frozen=True)
class ExpectedTurn:
    turn: Turn
    expect: str | None  # the agent action expected (None: no reply), when check_action
    topic: str | None  # None: not checked
    check_topic: bool
    span: Span
    check_action: bool = True
    says: str | None = None  # the reply must say this (compared by words) ...
    says_not: tuple[str, ...] = ()  # ... and none of these

    def met_by(self, action: str | None, said, topic: str | None) -> bool:
        """Does a reply (its action, what it said) and the topic after it meet this turn's expectations?

        ``said``: what the reply said, or every phrasing of its act.  The words are the act's, whichever phrasing
        the rotation gave this time: one of its phrasings must say ``says``, and none may say a ``not``.
        """
        if self.check_action and action != self.expect:
            return False
        if self.check_topic and topic != self.topic:
            return False
        if self.says is not None:
            phrasings = [f" {normalised(p)} " for p in ((said or "",) if isinstance(said, str | None) else said)]
            if not any(f" {normalised(self.says)} " in words for words in phrasings):
                return False
            if any(f" {normalised(n)} " in words for n in self.says_not for words in phrasings):
                return False
        return True


@dataclass(frozen=True)
class Dialogue:
    name: str
    turns: tuple[ExpectedTurn, ...]
    span: Span


@dataclass(frozen=True)
class TestFailure:
    dialogue: Dialogue
    turn_number: int
    expected_turn: ExpectedTurn
    got_action: str | None
    got_topic: str | None
    trace: Trace
    explanation: str = ""  # the trace of the turn that went wrong, as `:why` shows it
    got_phrasings: tuple[str, ...] = ()  # every phrasing of the act the reply said

    def summary(self) -> str:
        exp = self.expected_turn
        parts = []
        if exp.check_action and exp.expect != self.got_action:
            parts.append(f"expected {exp.expect or 'no reply'}, got {self.got_action or 'no reply'}")
        if exp.says is not None and not exp.met_by(self.got_action, self.got_phrasings, self.got_topic):
            unless = f" and not {' or '.join(repr(n) for n in exp.says_not)}" if exp.says_not else ""
            said = " / ".join(repr(p) for p in self.got_phrasings) or repr(self.trace.says)
            got = f"{self.got_action}: {said}" if self.got_action else "no reply"
            parts.append(f"expected a reply saying {exp.says!r}{unless}, got {got}")
        if exp.check_topic and exp.topic != self.got_topic:
            parts.append(f"expected topic {exp.topic or 'none'}, got {self.got_topic or 'none'}")
        return f"{exp.span}: dialogue {self.dialogue.name!r} turn {self.turn_number}: " + "; ".join(parts)


@dataclass(frozen=True)
class TestReport:
    dialogues: int
    turns: int
    failures: tuple[TestFailure, ...]
    names: tuple[str, ...] = ()  # of the dialogues run, in order

    @property
    def ok(self) -> bool:
        return not self.failures

    def format(self, *, quiet: bool = False) -> str:
        """One line per dialogue (not with ``quiet``), each failure with its trace, then the count."""
        failed = {f.dialogue.name for f in self.failures}
        lines = [] if quiet else [f"{'FAIL' if name in failed else 'ok  '} {name}" for name in self.names]
        for failure in self.failures:
            lines.append(f"\nFAIL {failure.summary()}")
            lines.append(failure.explanation)
        lines.append(f"\n{self.dialogues - len(failed)} passed, {len(failed)} failed ({self.turns} turns run)")
        return "\n".join(lines)


def default_tests_path(rules_path: str) -> str:
    stem, _ = os.path.splitext(rules_path)
    return stem + ".tests.yaml"


def load_tests(path: str) -> list[Dialogue]:
    """The dialogues of a conversation-test file."""
    return load_tests_with_source(path)[0]


def load_tests_with_source(path: str) -> tuple[list[Dialogue], str]:
    """The dialogues and the file's text; raise :class:`ConversationTestError` listing every problem."""
    try:
        with open(path, "rb") as fh:
            raw = fh.read(MAX_BYTES + 1)
    except OSError as exc:
        raise ConversationTestError(
            [Diagnostic(Span(path, 1, 1), "CC101", f"cannot read file: {exc.strerror or exc}")]
        ) from None
    text, diags = decode(path, raw)
    if text is None:
        raise ConversationTestError(diags)
    return load_tests_text(text, path), text


def load_tests_text(text: str, path: str = "<string>") -> list[Dialogue]:
    """The dialogues of a conversation-test file's text (``path`` names it in errors)."""
    doc = read_yaml(path, text)
    errors = list(doc.diagnostics)
    dialogues = []
    data = doc.data
    if not errors and not (isinstance(data, dict) and isinstance(data.get("dialogues"), list)):
        errors.append(Diagnostic(doc.span(()), "CC102", "a test file is a mapping with a 'dialogues' list"))
    if not errors:
        if data.get("cuecard-tests", 1) != 1:
            errors.append(
                Diagnostic(
                    doc.span(("cuecard-tests",)),
                    "CC106",
                    f"unsupported test format version {data.get('cuecard-tests')!r}",
                )
            )
        for i, entry in enumerate(data["dialogues"]):
            dialogue = _dialogue(doc, i, entry, errors)
            if dialogue is not None:
                dialogues.append(dialogue)
    if errors:
        raise ConversationTestError(errors, text)
    return dialogues


def _dialogue(doc, i, entry, errors) -> Dialogue | None:
    path = ("dialogues", i)
    if not isinstance(entry, dict) or not isinstance(entry.get("turns"), list):
        errors.append(Diagnostic(doc.span(path), "CC102", f"dialogue #{i + 1} needs a 'turns' list"))
        return None
    name = str(entry.get("name", f"dialogue {i + 1}"))
    turns = []
    for j, t in enumerate(entry["turns"]):
        tpath = path + ("turns", j)
        span = doc.span(tpath)
        if not isinstance(t, dict):
            errors.append(Diagnostic(span, "CC102", f"turn {j + 1} of {name!r} must be a mapping"))
            continue
        unknown = set(t) - TURN_FIELDS
        for key in sorted(unknown):
            errors.append(
                Diagnostic(
                    doc.span(tpath + (key,), key=True),
                    "CC102",
                    f"unknown field {key!r} in a test turn (known: {', '.join(sorted(TURN_FIELDS))})",
                )
            )
        silent = t.get("silence") is True
        text = t.get("customer")
        if silent == (text is not None) or (text is not None and not isinstance(text, str)):
            errors.append(
                Diagnostic(span, "CC102", f"turn {j + 1} of {name!r} needs either 'customer: TEXT' or 'silence: true'")
            )
            continue
        expect = t.get("expect")
        says, says_not = None, ()
        if isinstance(expect, dict):
            says, says_not = expect.get("says"), expect.get("not", [])
            if (
                set(expect) - {"says", "not"}
                or not isinstance(says, str)
                or not isinstance(says_not, list)
                or not all(isinstance(n, str) for n in says_not)
            ):
                errors.append(
                    Diagnostic(
                        doc.span(tpath + ("expect",)),
                        "CC102",
                        f"turn {j + 1} of {name!r}: 'expect' is an agent action id, null (no reply) or "
                        "{says: TEXT, not: [TEXT, ...]}",
                    )
                )
                continue
        elif expect is not None and not isinstance(expect, str):
            errors.append(
                Diagnostic(doc.span(tpath + ("expect",)), "CC102", f"turn {j + 1} of {name!r}: 'expect' must be an id")
            )
            continue
        topic = t.get("topic")
        turns.append(
            ExpectedTurn(
                turn=Turn(None if silent else text, t.get("at")),
                expect=expect if isinstance(expect, str) else None,
                topic=None if topic in (None, "none") else str(topic),
                check_topic="topic" in t,
                span=span,
                check_action="expect" in t and not isinstance(expect, dict),
                says=says,
                says_not=tuple(says_not),
            )
        )
    return Dialogue(name, tuple(turns), doc.span(path))


def run_tests(interpreter: Interpreter, dialogues) -> TestReport:
    """Run every dialogue through a fresh session; collect the turns that went wrong."""
    failures = []
    n_turns = 0
    for dialogue in dialogues:
        session = Session(interpreter)
        for k, expected in enumerate(dialogue.turns, start=1):
            n_turns += 1
            decision = session.turn(expected.turn)
            topic = session.state.topic
            phrasings = interpreter.ruleset.action(decision.action).phrasings if decision.action else ()
            if not expected.met_by(decision.action, phrasings, topic):
                failures.append(
                    TestFailure(
                        dialogue,
                        k,
                        expected,
                        decision.action,
                        topic,
                        decision.trace,
                        explain(interpreter, decision.trace),
                        phrasings,
                    )
                )
                break  # later turns depend on this one; report the first divergence
    return TestReport(len(dialogues), n_turns, tuple(failures), tuple(d.name for d in dialogues))


def run_test_file(rules_path: str, tests_path: str | None = None, *, cache: bool = True) -> TestReport:
    """Load a rule set and its tests (default: ``RULES.tests.yaml``), check the tests' names, run them.

    ``cache``: take the loaded rule set from the load cache (see :meth:`Interpreter.from_file`).
    """
    tests_path = tests_path or default_tests_path(rules_path)
    if not os.path.exists(tests_path):
        raise CuecardError(f"no test file {tests_path!r}; give one as the second argument")
    interpreter = Interpreter.from_file(rules_path, cache=cache)
    dialogues, source = load_tests_with_source(tests_path)
    check_against(dialogues, interpreter.ruleset, source)
    return run_tests(interpreter, dialogues)


def check_against(dialogues, ruleset, source: str | None = None) -> None:
    """Raise :class:`ConversationTestError` if a test names an unknown action, topic or location."""
    agents = {a.id for a in ruleset.actions_of("agent")}
    topics = {t.id for t in ruleset.topics}
    errors = []
    for dialogue in dialogues:
        for expected in dialogue.turns:
            if expected.check_action and expected.expect is not None and expected.expect not in agents:
                errors.append(
                    Diagnostic(
                        expected.span,
                        "CC104",
                        f"expected agent action {expected.expect!r} is not in the rule "
                        f"set{suggest(str(expected.expect), agents)}",
                    )
                )
            if expected.check_topic and expected.topic is not None and expected.topic not in topics:
                errors.append(
                    Diagnostic(
                        expected.span,
                        "CC104",
                        f"expected topic {expected.topic!r} is not in the rule set{suggest(expected.topic, topics)}",
                    )
                )
            loc = expected.turn.location
            if loc is not None and loc not in ruleset.locations:
                errors.append(
                    Diagnostic(
                        expected.span,
                        "CC104",
                        f"location {loc!r} is not in the rule set{suggest(str(loc), ruleset.locations)}",
                    )
                )
    if errors:
        raise ConversationTestError(errors, source)
