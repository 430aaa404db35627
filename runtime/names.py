"""What an action's name says, and whether its utterances say it too.

An action id is a name a person reads: ``fourteen_nights`` should hold
utterances that say fourteen nights.  The compiler makes names from the
words most of an act's utterances share (:mod:`cuecard.compiler.action_names`);
lint (CC403) checks any name, hand-written or compiled, the same way:

>>> from cuecard.runtime.model import Action
>>> price = Action("how_much_is_it", "customer", "how much is it", ("how much does it cost", "what is the price"))
>>> name_words(price.id)
['how', 'much']
>>> round(name_support(price), 2)
0.67
>>> name_words("thanks_for_stopping_2-at-door")
['thank', 'stop']
"""

from __future__ import annotations

import re

from .agent_placing import AT
from .text import content_stems, id_words, stem_words, tokens

_NUMBERED = re.compile(r"_\d+$")  # "hi_2": the second action whose words were "hi"
SUPPORTED = 0.5  # a name is supported when at least this share of the action's utterances say all its words


def name_words(action_id: str) -> list[str]:
    """The content stems an action id says, once each, in order (its location, a ``_2`` suffix and single letters,
    the rest of a contraction spelled in an id, "let_s", left out)."""
    return list(dict.fromkeys(s for alternative in name_alternatives(action_id) for s in alternative))


def name_alternatives(action_id: str) -> list[list[str]]:
    """The name's alternatives, each its content stems: ``okay_i_see_or_sure_no_problem`` says either."""
    name = _NUMBERED.sub("", action_id.split(AT, 1)[0]).replace("-", "_")
    out = []
    for alternative in f"_{name}_".split("_or_"):
        words = [w for w in alternative.split("_") if len(w) > 1]
        stems = list(dict.fromkeys(content_stems(" ".join(words))))
        if stems:
            out.append(stems)
    return out


def shared_share(utterances) -> float:
    """The share of utterances that say their most shared content word: under half, no name is said by half of
    them (recognition noise clustered together), and none can be faulted for it."""
    if not utterances:
        return 0.0
    counts: dict[str, int] = {}
    for text in utterances:
        for stem in set(content_stems(text)):
            counts[stem] = counts.get(stem, 0) + 1
    return max(counts.values(), default=0) / len(utterances)


def misnamed(ruleset) -> list[tuple[object, float]]:
    """(action, its name's support) for the actions whose names are said by under half of their utterances, while
    some word of theirs is said by half: what lint's CC403 reports."""
    out = []
    for action, share in support_of_names(ruleset):
        if share is not None and share < SUPPORTED:
            said = action.utterances if AT not in action.id else _located_utterances(ruleset, action.id)
            if shared_share(said) >= SUPPORTED:
                out.append((action, share))
    return out


def _located_utterances(ruleset, action_id: str) -> tuple:
    key = action_id.split(AT, 1)[0]
    return tuple(dict.fromkeys(t for a in ruleset.actions if a.id.split(AT, 1)[0] == key for t in a.utterances))


def said_stems(text: str) -> set[str]:
    """The stems of an utterance's words as an id may spell them: "i'll" as "i" and "ll", or as "ill"."""
    glued = [w.replace("'", "") for w in tokens(text) if "'" in w]
    return set(stem_words(id_words(text) + glued))


def support_of_names(ruleset) -> list[tuple[object, float | None]]:
    """(action, :func:`name_support`) for every action of a rule set.  An agent act said at several locations
    (``x-at-door``, ``x-at-desk``) is one act whose examples the file lists once: its name is judged on the
    utterances of all of them."""
    together: dict[str, tuple] = {}
    for action in ruleset.actions:
        key = action.id.split(AT, 1)[0]
        together[key] = tuple(dict.fromkeys((*together.get(key, ()), *action.utterances)))
    return [(a, name_support(a, together[a.id.split(AT, 1)[0]])) for a in ruleset.actions]


def name_support(action, utterances=None) -> float | None:
    """The share of the action's utterances (what it says, its examples) that hold every content word of its name
    (of one of its alternatives, for a name ``a_or_b``).

    None when there is nothing to judge: no utterance, or a name of function words only ("okay").
    """
    alternatives = [set(a) for a in name_alternatives(action.id)]
    utterances = action.utterances if utterances is None else utterances
    if not alternatives or not utterances:
        return None
    return sum(any(a <= said_stems(text) for a in alternatives) for text in utterances) / len(utterances)
