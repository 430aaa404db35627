"""Topic ids a person can read: the topic's own words, where it has them, else the agent's telling words.

:func:`name_by_agent_words` names a topic cluster when it is found: the
content word most over-represented in its agent utterances.
:func:`names_from_words` renames it once the topic's words are known
(:mod:`.topic_words`): the customer names the product ("tell me about the
sahara"); the agent's over-represented words are often a detail of one
answer ("survival" for the desert trip's guide).
"""

from __future__ import annotations

import re
from collections import Counter

import numpy as np

from cuecard.runtime.text import FUNCTION_WORDS, id_words

from .state import AT

_ID = re.compile(r"[a-z][a-z0-9_]*")  # a word that can be a topic id as it is


def _words(action) -> list[str]:
    # letters only, a contraction by its parts ("let's" -> "let"); short words say little
    return [
        w
        for text in (action.says, *action.examples)
        for w in id_words(text)
        if w.isalpha() and w not in FUNCTION_WORDS and len(w) > 2
    ]


def name_by_agent_words(members, catalogue, taken: set) -> str:
    """The content word most over-represented in the topic's agent actions (``taken`` is updated)."""
    # the agent's words name a topic best: a customer's ambiguous questions ("what is the price?") join
    # package topics by mistake, the agent's answers carry the package's own words
    speaking = [a for a in members if a.role == "agent"] or members
    inside = Counter(w for a in speaking for w in _words(a))
    overall = Counter(w for a in catalogue.values() if AT not in a.id for w in _words(a))
    total_in, total_all = sum(inside.values()) or 1, sum(overall.values()) or 1
    scored = sorted(inside, key=lambda w: (-(inside[w] / total_in) / (overall[w] / total_all) * np.log1p(inside[w]), w))
    for word in scored:
        if word not in taken and _ID.fullmatch(word):
            taken.add(word)
            return word
    name = f"topic_{len(taken) + 1}"
    taken.add(name)
    return name


def names_from_words(topic_ids, words: dict, fixed: dict | None = None, texts=()) -> dict[str, str]:
    """Topic id -> its new name: its most frequent word (of three letters or more, if it has one) that can be an id
    and is free, else the id it had.

    ``fixed`` names some topics already (the opening and closing, see :func:`phases`).  A word of a letter or two
    names nothing a person would recognise: with the customer's ``texts``, it is written with the word that most
    often follows it, where one does in most of its turns ("e" of "e-bike": ``e_bike``).

    >>> names_from_words(["t1"], {"t1": ("e",)}, texts=["is the e-bike electric", "tell me about the e bike"])
    {'t1': 'e_bike'}
    """
    fixed = fixed or {}
    taken = set(fixed.values())
    names = dict(fixed)
    short = {w for listed in words.values() for w in listed if len(w) < 3}
    compounds = _compounds(short, texts) if short else {}
    for tid in topic_ids:
        if tid in fixed:
            continue
        written = [compounds.get(w, w) for w in words.get(tid, ())]
        candidates = sorted(written, key=lambda w: len(w) < 3)  # a longer word first
        name = next((w for w in candidates if _ID.fullmatch(w) and w not in taken and w not in topic_ids), tid)
        taken.add(name)
        names[tid] = name
    return names


def _compounds(short: set, texts) -> dict[str, str]:
    """Short word -> it joined to the word that follows it in most of the texts that say it."""
    following: dict[str, Counter] = {w: Counter() for w in short}
    said: Counter = Counter()
    for text in texts:
        words = id_words(text)
        for k, word in enumerate(words):
            if word in following:
                said[word] += 1
                if k + 1 < len(words):
                    following[word][words[k + 1]] += 1
    out = {}
    for word, after in following.items():
        if after:
            nxt, n = after.most_common(1)[0]
            if 2 * n > said[word] and nxt.isalpha() and len(nxt) >= 3:
                out[word] = f"{word}_{nxt}"
    return out


def phases(topics, sequences) -> dict[str, str]:
    """Topic id -> "opening" or "closing" for the topics said mostly at one end of the interactions.

    A topic whose members' occurrences fall, in more than half of them, in the
    first third of their interaction is the opening (greetings, what the
    customer is after, an overview); in the last third, the closing.  Measured
    on the simulated travel agent (seeds 0 and 3): 88-90% of the opening's
    occurrences in the first third, 92-94% of the closing's in the last, 22-29%
    of each package's at either end.
    """
    member = {a: tid for tid, members in topics for a in members}
    early: Counter = Counter()
    late: Counter = Counter()
    seen: Counter = Counter()
    for seq in sequences:
        last = max(len(seq.exchanges) - 1, 1)
        for k, ex in enumerate(seq.exchanges):
            for action in (ex.customer, ex.agent):
                tid = member.get(action)
                if tid is not None:
                    seen[tid] += 1
                    early[tid] += k / last < 1 / 3
                    late[tid] += k / last > 2 / 3
    out: dict[str, str] = {}
    for tid in seen:
        phase = "opening" if early[tid] > seen[tid] / 2 else "closing" if late[tid] > seen[tid] / 2 else None
        if phase is not None:
            taken = set(out.values())
            name, k = phase, 2
            while name in taken:
                name, k = f"{phase}_{k}", k + 1
            out[tid] = name
    return out
