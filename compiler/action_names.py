"""Names for acts, from the words most of their utterances share.

An act's id is what a person reads in every rule, so it must say what the
act holds: ``fourteen_nights`` for "that is fourteen nights", "it lasts
fourteen nights" and "fourteen nights"; not the first words of one utterance
(``how_much_is_the_boat_cruise_to_antarctica`` for a cluster that also asks
how many nights and where).  The name is built from one of the act's
phrasings: its content words that, all together, at least half of the act's
utterances say (lint's CC403 bar, :func:`cuecard.runtime.names.name_support`),
taken greedily by how many utterances say each, then written in the
phrasing's order with the little words between them ("tell_me_about_london").
Where two acts would get one name, the later (smaller) one adds the word of its
own that tells it apart, said by most of its utterances and fewest of the
other's ("three_thousand_dollars_budget"); failing that, a number.

>>> greetings = ["hello welcome how can i help", "hi how can i help", "good morning what can i do for you"]
>>> name_act(greetings, greetings * 2 + ["hi there how can i help you today"])
'how_can_i_help'
>>> name_act(["that is fourteen nights"], ["that is fourteen nights", "fourteen nights", "it lasts fourteen nights"])
'fourteen_nights'
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import numpy as np

from cuecard.runtime.names import SUPPORTED, said_stems
from cuecard.runtime.text import CONTRACTIONS, FUNCTION_WORDS, id_words, stem_word

from .typical_utterances import slug

MAX_WORDS = 6  # content words in a name
MAX_LENGTH = 48
ALTERNATIVES = 3  # phrasings' words a name of alternatives joins
CORE = 0.6  # the words of a name are said together by at least this share of those saying its first word


@dataclass(frozen=True)
class ActWords:
    """What a name is chosen from: the act's phrasings (the typical one first) and its utterances' stems."""

    phrasings: tuple[str, ...]
    stems: tuple[frozenset, ...]  # per utterance of the act (or a sample of them)
    spelled: tuple[tuple[str, str], ...] = ()  # (stem, the word as its utterances spell it), content words only

    @classmethod
    def of(cls, phrasings, utterances) -> ActWords:
        utterances = list(utterances)
        spelled: dict[str, str] = {}
        for text in (*phrasings, *utterances):
            for word in id_words(text):
                if _content(word):
                    spelled.setdefault(stem_word(word), word)
        return cls(tuple(phrasings), tuple(frozenset(said_stems(u)) for u in utterances), tuple(spelled.items()))

    def share(self, stems: set) -> float:
        """The share of the act's utterances that say all of ``stems``."""
        if not self.stems:
            return 0.0
        return sum(stems <= said for said in self.stems) / len(self.stems)


def name_act(phrasings, utterances) -> str:
    """The name of one act (see the module docstring); uniqueness is :func:`act_names`'."""
    return _base_name(ActWords.of(phrasings, utterances))[0]


def act_names(acts: list[ActWords], taken: set[str]) -> list[str]:
    """A unique name per act (``taken`` grows); acts earlier in the list keep the plain name when two share it."""
    out: list[str] = []
    holders: dict[str, ActWords] = {}
    for act in acts:
        name, chosen = _base_name(act)
        if name in taken:
            name = _told_apart(act, chosen, holders.get(name), taken) or _numbered(name, taken)
        taken.add(name)
        holders[name] = act
        out.append(name)
    return out


def _content(word: str) -> bool:
    return word not in FUNCTION_WORDS and word not in CONTRACTIONS and len(word) > 1


def _base_name(act: ActWords) -> tuple[str, list[str]]:
    """(name, the stems it says) from the phrasing whose words the act's utterances share most; where no words
    are said by half of them ("okay i see", "sure no problem", "i understand"), its phrasings' own words joined by
    ``_or_`` until half of its utterances say one of them (:func:`_either`)."""
    best: tuple[int, float, list, list] | None = None
    for phrasing in act.phrasings:
        words = id_words(phrasing)
        chosen = _shared(act, words, SUPPORTED)
        if chosen and (best is None or (len(chosen), act.share(set(chosen))) > best[:2]):
            best = (len(chosen), act.share(set(chosen)), chosen, words)
    if best is None:
        return _either(act)
    _, _, chosen, words = best
    return _spelled(words, chosen), chosen


def _either(act: ActWords) -> tuple[str, list[str]]:
    """A name of alternatives, ``okay_i_see_or_sure_no_problem``: each phrasing's words that its like say, taken
    while they add most utterances, until half say one of them (at most :data:`ALTERNATIVES`)."""
    cores = []
    for phrasing in act.phrasings:
        words = id_words(phrasing)
        chosen = _shared(act, words, 0.0)
        if chosen:
            cores.append((frozenset(chosen), _spelled(words, chosen)))
    picked: list = []
    covered: set = set()
    while cores and len(picked) < ALTERNATIVES and len(covered) < SUPPORTED * len(act.stems):
        gains = [_newly_said(act, core, covered) for core, _ in cores]
        best = cores[int(np.argmax(gains))]
        if not max(gains):
            break
        picked.append(best)
        covered |= {k for k, said in enumerate(act.stems) if best[0] <= said}
        cores.remove(best)
    if not picked:
        return slug(act.phrasings[0] if act.phrasings else "action"), []
    name = "_or_".join(spelled for _, spelled in picked)
    return (name if len(name) <= 2 * MAX_LENGTH else picked[0][1]), sorted(picked[0][0])


def _newly_said(act: ActWords, core: frozenset, covered: set) -> int:
    return sum(1 for k, said in enumerate(act.stems) if k not in covered and core <= said)


def _shared(act: ActWords, words: list[str], least: float) -> list[str]:
    """The stems of ``words``' content words that, together, many of the act's utterances say.

    Taken by how many utterances say each while all of them together are said by ``least`` of the act's
    utterances and by :data:`CORE` of as many as say the first: a name says what nearly every utterance says,
    not a long phrase that half of them do.
    """
    stems = list(dict.fromkeys(stem_word(w) for w in words if _content(w)))
    by_share = sorted(stems, key=lambda s: -act.share({s}))
    chosen: list[str] = []
    bar = least
    for stem in by_share:
        if len(chosen) == MAX_WORDS:
            break
        together = act.share({*chosen, stem})
        if together >= bar and together > 0:
            chosen.append(stem)
            bar = max(bar, CORE * together) if len(chosen) == 1 else bar
    return chosen


def _spelled(words: list[str], chosen: list[str]) -> str:
    """The chosen words in the phrasing's order, with the little words between two of them that nothing else
    separates ("tell me about", not "dollars so it ... budget"); each stem spelled once."""
    keep = set(chosen)
    stems = [stem_word(w) for w in words]
    picked, seen = [], set()
    for i, (word, stem) in enumerate(zip(words, stems)):
        if _content(word) and stem in keep and stem not in seen:
            picked.append(i)
            seen.add(stem)
    out = [words[picked[0]]]
    for i, j in zip(picked, picked[1:]):
        between = range(i + 1, j)
        if all(not _content(words[k]) for k in between):
            out.extend(words[k] for k in between)
        out.append(words[j])
    return slug(" ".join(out), max_words=len(out), max_length=MAX_LENGTH)


def _told_apart(act: ActWords, chosen: list[str], holder: ActWords | None, taken: set[str]) -> str | None:
    """The name plus the act's own word that tells it from the act holding the name, if one keeps it supported."""
    counts: Counter = Counter()
    surface = dict(act.spelled)
    for stem in surface:
        if stem in chosen:
            continue
        own = act.share({*chosen, stem})
        if own >= SUPPORTED:
            counts[stem] = own - (holder.share({stem}) if holder is not None else 0.0)
    base = _spelled_base(act, chosen)
    for stem, _ in sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])):
        name = slug(f"{base} {surface[stem]}", max_words=MAX_WORDS + 2, max_length=MAX_LENGTH + 12)
        if name not in taken:
            return name
    return None


def _spelled_base(act: ActWords, chosen: list[str]) -> str:
    for phrasing in act.phrasings:
        words = id_words(phrasing)
        if chosen and set(chosen) <= {stem_word(w) for w in words}:
            return _spelled(words, chosen).replace("_", " ")
    return (act.phrasings[0] if act.phrasings else "action") if not chosen else " ".join(chosen)


def _numbered(name: str, taken: set[str]) -> str:
    k = 2
    while f"{name}_{k}" in taken:
        k += 1
    return f"{name}_{k}"
