"""The features of many utterances at once: what :meth:`UtteranceVectorizer.analyze` gives each, in arrays.

Loading a 10,000-rule set analyses some 40,000 distinct example utterances,
and making every n-gram of each as a string, then looking each string up,
was a third of the load.  Here every utterance's words are stemmed once per
distinct word, each n-gram is a number (its prefix's number and its last
stem's), numbered densely (:func:`dense_numbering`), and a feature's string is made
once, not once per utterance that says it.  The result is the same multiset
of (utterance, feature) pairs ``analyze`` gives, which a test checks: stems
hold no space, so a stem sequence and its joined string name each other.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import chain

import numpy as np

from .text import FUNCTION_STEMS, stem_words, tokens


@dataclass(frozen=True)
class FeatureOccurrences:
    """Every feature occurrence in some utterances: ``names[feature[k]]`` occurs in utterance ``row[k]``.

    A feature occurs as often as ``analyze`` lists it; ``names`` holds each distinct feature once (in no
    particular order) and only features that occur.
    """

    n_rows: int
    names: list
    row: np.ndarray
    feature: np.ndarray


def analyse_all(texts, ngram_range: tuple[int, int], masked, mask: str) -> FeatureOccurrences:
    """The stem n-grams (``ngram_range``) and ``k:`` keywords of each of ``texts``, stems in ``masked`` as ``mask``."""
    words = [tokens(text) for text in texts]
    n_rows = len(words)
    lengths = np.fromiter(map(len, words), dtype=np.int64, count=n_rows)
    said = list(chain.from_iterable(words))
    distinct_words = list(dict.fromkeys(said))
    word_index = {w: i for i, w in enumerate(distinct_words)}
    stem_of_word = [mask if s in masked else s for s in stem_words(distinct_words)]
    stems = list(dict.fromkeys(stem_of_word))
    stem_index = {s: i for i, s in enumerate(stems)}
    word_stem = np.array([stem_index[s] for s in stem_of_word], dtype=np.int64)
    stem = word_stem[np.fromiter(map(word_index.__getitem__, said), dtype=np.int64, count=len(said))]

    row_of = np.repeat(np.arange(n_rows, dtype=np.int64), lengths)
    starts = np.zeros(n_rows, dtype=np.int64)
    np.cumsum(lengths[:-1], out=starts[1:])
    # how many stems are left in its utterance from each position on (itself included)
    left = lengths[row_of] - (np.arange(len(said), dtype=np.int64) - starts[row_of])
    n_stems = max(len(stems), 1)

    names: list = []
    rows, features = [], []
    low, high = ngram_range
    at = np.arange(len(said), dtype=np.int64)
    gram, gram_names = stem, stems  # the 1-gram at each position: its stem's number
    for n in range(1, high + 1):
        if n > 1:  # an n-gram: its (n-1)-gram prefix and one more stem, where n stems are left
            by_position = np.full(len(said), -1, dtype=np.int64)
            by_position[at] = gram
            at = np.flatnonzero(left >= n)
            keys, gram = dense_numbering(by_position[at] * n_stems + stem[at + n - 1])
            prefix, last = (keys // n_stems).tolist(), (keys % n_stems).tolist()
            gram_names = [gram_names[p] + " " + stems[s] for p, s in zip(prefix, last)]
        if n >= low:
            rows.append(row_of[at])
            features.append(gram + len(names))
            names.extend(gram_names)
    is_keyword = np.array([s not in FUNCTION_STEMS and s != mask for s in stems], dtype=bool)
    at = np.flatnonzero(is_keyword[stem])
    rows.append(row_of[at])
    features.append((np.cumsum(is_keyword) - 1)[stem[at]] + len(names))
    names.extend("k:" + s for s, keyword in zip(stems, is_keyword.tolist()) if keyword)
    # every name occurs: the stems are those of words said, the n-grams those found
    return FeatureOccurrences(n_rows, names, np.concatenate(rows), np.concatenate(features))


# np.unique sorts by quicksort; the keys here come in long runs already in order (one n-gram length's, utterance
# by utterance), which a stable sort (timsort) merges in a fraction of quicksort's time.  Ties cannot tell the two
# sorts apart in what these return.


def distinct_counts(keys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``np.unique(keys, return_counts=True)``: the distinct keys, ascending, and how often each occurs."""
    ordered = np.sort(keys, kind="stable")
    starts = np.flatnonzero(_first_of_each(ordered))
    return ordered[starts], np.diff(np.append(starts, len(ordered)))


def dense_numbering(keys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``np.unique(keys, return_inverse=True)`` of a 1-d array: the distinct keys, ascending, and each key's index."""
    order = np.argsort(keys, kind="stable")
    ordered = keys[order]
    first = _first_of_each(ordered)
    number = np.empty(len(ordered), dtype=np.intp)
    number[order] = np.cumsum(first) - 1
    return ordered[first], number


def _first_of_each(ordered: np.ndarray) -> np.ndarray:
    """True where a sorted array's value differs from the one before it (and at the start)."""
    first = np.ones(len(ordered), dtype=bool)
    np.not_equal(ordered[1:], ordered[:-1], out=first[1:])
    return first
