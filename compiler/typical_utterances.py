"""Typical utterances, readable ids and representative examples of speech clusters.

The typical utterance of a cluster is its medoid under length-normalised
Levenshtein distance (thesis 4.3.6): complete utterances with few recognition
errors share the most with the others, so medoids read well.  Ids are slugs
of the medoid.  A compiled file keeps a bounded set of examples per action:
the distinct wordings its members say most, none that reads as a recognition
error (:class:`HeardPairs`), or, with ``examples="covering"``, those that
cover the cluster (farthest-point sampling from the medoid).
"""

from __future__ import annotations

from collections import Counter

import numpy as np
from rapidfuzz import process
from rapidfuzz.distance import Levenshtein

from cuecard.runtime.rule_text import RESERVED
from cuecard.runtime.text import CONTRACTIONS, FUNCTION_WORDS, id_words, tokens

HEARD_AGAIN = 2  # a wording said this often in its cluster is an example whatever its words (HeardPairs)
MEDOID_SAMPLE = 400  # members looked at for the medoid of a big cluster


def medoid(texts: list[str], rng: np.random.Generator | None = None) -> int:
    """Index of the member with the smallest total normalised edit distance to the others."""
    if len(texts) == 1:
        return 0
    pool = np.arange(len(texts))
    if len(texts) > MEDOID_SAMPLE:
        pool = np.sort((rng or np.random.default_rng(0)).choice(len(texts), MEDOID_SAMPLE, replace=False))
    chosen = [texts[i] for i in pool]
    d = process.cdist(chosen, chosen, scorer=Levenshtein.normalized_distance, dtype=np.float32, workers=1)
    return int(pool[int(np.argmin(d.sum(axis=1)))])


def slug(text: str, max_words: int = 8, max_length: int = 48) -> str:
    """A readable id for an utterance: its first words, whole, without a dangling function word at the end.

    >>> slug("Thank you for coming, have a great day!")
    'thank_you_for_coming_have_a_great_day'
    >>> slug("it goes to central london in")
    'it_goes_to_central_london'
    """
    words = id_words(text)[:max_words] or ["action"]
    while len(words) > 1 and len("_".join(words)) > max_length:
        words = words[:-1]
    while len(words) > 1 and (words[-1] in FUNCTION_WORDS or words[-1] in CONTRACTIONS or len(words[-1]) == 1):
        words = words[:-1]  # "it goes to central london in" says less than "it goes to central london"
    out = "_".join(words)[:max_length]
    return out if out not in RESERVED else out + "_"


def unique_ids(texts: list[str], taken: set[str]) -> list[str]:
    """Slugs of ``texts``, made unique against ``taken`` (updated) with _2, _3 ..."""
    out = []
    for text in texts:
        base = slug(text)
        candidate, k = base, 2
        while candidate in taken:
            candidate, k = f"{base}_{k}", k + 1
        taken.add(candidate)
        out.append(candidate)
    return out


class HeardPairs:
    """The pairs of neighbouring words a role's utterances say, and how often: a recognition error puts words
    side by side that nobody else said ("can you tell me more about the antarctica oh price"), where a wording
    said once by one customer is made of pairs others said too ("what about the antarctic cruise")."""

    def __init__(self, texts):
        self.counts: Counter = Counter()
        for text in texts:
            self.counts.update(_pairs(text or ""))

    def heard_elsewhere(self, text: str) -> bool:
        """Does every pair of neighbouring words of ``text`` (its word, for one word) occur in another utterance?"""
        pairs = _pairs(text)
        return bool(pairs) and all(self.counts[pair] >= 2 for pair in pairs)


def _pairs(text: str) -> list[tuple[str, ...]]:
    words = tokens(text)
    return [(w,) for w in words] if len(words) == 1 else list(zip(words, words[1:]))


def examples_of(
    texts, vectors, members: np.ndarray, typical: int, k: int, how: str, heard: HeardPairs | None = None
) -> list[int]:
    """The members shown as an action's examples, no two with one text: the ``"typical"`` ones
    (:func:`most_typical`) or those ``"covering"`` the cluster (:func:`representative`), as
    ``CompileParams.examples`` says."""
    if how == "typical":
        return most_typical(texts, vectors, members, typical, k, heard)
    return representative(vectors, members, typical, k)


def most_typical(
    texts, vectors, members: np.ndarray, typical: int, k: int, heard: HeardPairs | None = None, floor: float = 0.5
) -> list[int]:
    """Up to ``k`` members of distinct ``texts``, the wordings said most often first, then those most like the
    typical utterance (row ``typical``) by cosine similarity; a wording said once only where each pair of its
    neighbouring words was said elsewhere too (``heard``; without it, none said once).

    Distinct, because in a big corpus the members most like the typical
    utterance are copies of its own words (at 50,000 simulated interactions
    a cluster showed one example however varied its members); the most
    said first, and one said once only as :class:`HeardPairs` allows,
    because a recognition error is seldom made twice alike, so a wording
    heard again is one people say.  Members less similar than
    ``floor`` are left out, whatever the cluster's size: speech clusters
    gather recognition nonsense at their edges, and the examples are what a
    person reads and what the runtime's centroids are fit on.  Measured on
    the simulated travel agent (seed 1): the similarity of a customer
    utterance to its cluster's typical utterance was 0.5 or more for 97% of
    the correctly recognised ones and 3.7% of the nonsense (for agent
    utterances, 100% and none); around the centroid instead, clusters made
    mostly of nonsense sharing one word ("back", "budget") kept it.
    """
    similarity = np.asarray((vectors[members] @ vectors[typical].T).todense()).ravel()
    said = Counter(texts[m] for m in members)
    first: dict[str, int] = {}
    for i in np.lexsort((np.arange(len(members)), -similarity)):
        if similarity[i] >= floor:
            first.setdefault(texts[members[i]], int(i))
    order = sorted(first.values(), key=lambda i: (-said[texts[members[i]]], -similarity[i], i))
    order = [
        i
        for i in order
        if said[texts[members[i]]] >= HEARD_AGAIN
        or int(members[i]) == typical
        or (heard is not None and heard.heard_elsewhere(texts[members[i]]))
    ]
    return [int(members[i]) for i in order[:k]]


def representative(vectors, members: np.ndarray, start: int, k: int) -> list[int]:
    """Up to ``k`` members that cover the cluster: farthest-point sampling from ``start``."""
    if len(members) <= k:
        return list(members)
    sub = vectors[members]
    chosen = [int(np.flatnonzero(members == start)[0]) if start in members else 0]
    best = 1.0 - (sub @ sub[chosen[0]].T).toarray().ravel()
    while len(chosen) < k:
        nxt = int(np.argmax(best))
        if best[nxt] <= 0:
            break
        chosen.append(nxt)
        best = np.minimum(best, 1.0 - (sub @ sub[nxt].T).toarray().ravel())
    return [int(members[i]) for i in chosen]


def typical_and_examples(
    texts, vectors, members: np.ndarray, params, rng, heard: HeardPairs | None = None
) -> tuple[str, tuple[str, ...]]:
    """A cluster's typical utterance (its medoid) and the examples shown for it."""
    centre = int(members[medoid([texts[i] for i in members], rng)])
    picked = examples_of(texts, vectors, members, centre, params.max_examples, params.examples, heard)
    return texts[centre], tuple(dict.fromkeys(texts[i] for i in picked))
