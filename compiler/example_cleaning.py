"""Keep only examples the file can stand behind: no repeats (of another example or of a phrasing), none the
matcher gives to another action.

The checks are the linter's own (CC401, CC402:
:mod:`cuecard.runtime.example_checks`), so a compiled file is lint-clean on
them by construction.  Dropping an example moves its action's centroid, which
can misplace another example: the matcher check repeats until nothing
changes (at most ``rounds`` times).
"""

from __future__ import annotations

from dataclasses import replace

from cuecard.runtime.example_checks import misplaced_examples, repeated_examples
from cuecard.runtime.text import normalised


def _without(action, dropped: set):
    return replace(action, examples=tuple(t for i, t in enumerate(action.examples) if (action.id, i) not in dropped))


def _saying_a_phrasing(actions) -> set:
    """The examples whose words are one of their own action's phrasings' ("Thank you goodbye." beside "Thank you,
    goodbye."): the file shows them already."""
    out = set()
    for action in actions:
        said = {normalised(p) for p in action.phrasings}
        out |= {(action.id, i) for i, t in enumerate(action.examples) if normalised(t) in said}
    return out


def clean_examples(actions, settings, rounds: int = 10) -> list:
    """``actions`` with the examples that have no words, repeat another or a phrasing of their own action, or
    match another action dropped."""
    wordless = {(a.id, i) for a in actions for i, t in enumerate(a.examples) if not normalised(t)}
    repeats = {(r.action, r.index) for r in repeated_examples(actions)} | _saying_a_phrasing(actions)
    cleaned = [_without(a, wordless | repeats) for a in actions]
    customers = [a for a in cleaned if a.role == "customer"]
    for _ in range(rounds):
        if not customers:
            break
        misplaced = {(m.action, m.index) for m in misplaced_examples(customers, settings)}
        if not misplaced:
            break
        customers = [_without(a, misplaced) for a in customers]
    by_id = {a.id: a for a in customers}
    return [by_id.get(a.id, a) for a in cleaned]
