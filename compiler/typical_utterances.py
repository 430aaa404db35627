"""Typical utterances, readable ids and representative examples of speech clusters.

The typical utterance of a cluster is its medoid under length-normalised
Levenshtein distance (thesis 4.3.6): complete utterances with few recognition
errors share the most with the others, so medoids read well.  Ids are slugs
of the medoid.  A compiled file keeps a bounded set of examples per action,
chosen to cover the cluster (farthest-point sampling from the medoid), not
the first N.
"""

from __future__ import annotations

import numpy as np
from rapidfuzz import process
from rapidfuzz.distance import Levenshtein

from cuecard.runtime.rule_text import RESERVED
from cuecard.runtime.text import id_words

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


def slug(text: str, max_words: int = 6, max_length: int = 48) -> str:
    words = id_words(text)[:max_words] or ["action"]
    out = "_".join(words)[:max_length].rstrip("_")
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
