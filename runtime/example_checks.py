"""Does a rule set's file contradict itself about its example utterances?

Two checks, shared by the linter (CC401, CC402) and by the compiler, which
drops the examples they find before it writes a file:

- :func:`repeated_examples`: an utterance (compared by its words, see
  :func:`~cuecard.runtime.text.normalised`) listed a second time, under the
  same action or another;
- :func:`misplaced_examples`: a customer action's example that the matcher,
  fit exactly as the runtime fits it, gives to another action.
"""

from __future__ import annotations

from dataclasses import dataclass

from .matcher import fit_matcher
from .text import normalised


@dataclass(frozen=True)
class RepeatedExample:
    """``action``'s example number ``index`` was listed before, first under ``first_action``."""

    action: str
    index: int
    text: str
    first_action: str


@dataclass(frozen=True)
class MisplacedExample:
    """``action``'s example number ``index`` matches ``matched`` (with ``similarity``) instead."""

    action: str
    index: int
    text: str
    matched: str
    similarity: float


def repeated_examples(actions) -> list[RepeatedExample]:
    """Every example whose words were already listed (examples without words are never repeats)."""
    first: dict[str, str] = {}
    out = []
    for action in actions:
        for index, text in enumerate(action.examples):
            norm = normalised(text)
            if not norm:
                continue
            if norm in first:
                out.append(RepeatedExample(action.id, index, text, first[norm]))
            else:
                first[norm] = action.id
    return out


def misplaced_examples(customer_actions, settings) -> list[MisplacedExample]:
    """Every example of ``customer_actions`` the matcher gives to another of them.

    Raises :class:`~cuecard.runtime.errors.ParameterError` when ``settings``
    cannot fit a matcher.
    """
    vectorizer, matcher, _, _ = fit_matcher(customer_actions, settings)
    out = []
    for action in customer_actions:
        for index, text in enumerate(action.examples):
            ranked = matcher.match(*vectorizer.vector(text), k=1)
            if ranked and ranked[0][0] != action.id:
                out.append(MisplacedExample(action.id, index, text, *ranked[0]))
    return out
