"""The vectorizer weighs many utterances at once exactly as it weighs one."""

import json
from collections import Counter

import numpy as np
import pytest
from helpers import ROOT

from cuecard.runtime.bulk_analysis import analyse_all, dense_numbering, distinct_counts
from cuecard.runtime.vectorizer import MASK, UtteranceVectorizer


def _corpus_texts():
    texts = []
    with open(f"{ROOT}/examples/camera_shop/corpus.jsonl", encoding="utf-8") as fh:
        for line in fh:
            texts.extend(t["text"] for t in json.loads(line)["turns"] if t.get("text"))
    odd = ["", "   ", "the the the the", "okay okay okay", "nikon nikon", "a b c d e f g h i j k l m n o p q r s"]
    return texts + odd + texts[:50]  # said again: weighed once, placed twice


@pytest.mark.parametrize(
    "settings",
    [
        {},
        {"keyword_weight": 0.0},
        {"keyword_weight": 2.0, "sublinear_tf": False},
        {"ngram_range": (2, 4), "min_df": 2},
        {"masked": frozenset({"nikon", "canon"})},
    ],
)
def test_many_at_once_is_one_by_one_to_the_last_bit(settings):
    """A compile on many workers weighs utterance by utterance, the runtime all at once: the bytes must agree."""
    texts = _corpus_texts()
    vectorizer = UtteranceVectorizer(**settings)
    together = vectorizer.fit_transform(texts)
    alone = vectorizer.matrix(vectorizer.vector(t) for t in texts)
    probes = texts[::-3] + ["words no example holds", ""]
    later, later_alone = vectorizer.transform(probes), vectorizer.matrix(vectorizer.vector(t) for t in probes)
    for a, b in ((together, alone), (later, later_alone)):
        assert a.shape == b.shape and a.indices.dtype == b.indices.dtype
        assert np.array_equal(a.indptr, b.indptr) and np.array_equal(a.indices, b.indices)
        assert a.data.tobytes() == b.data.tobytes()
    norms = np.sqrt(together.multiply(together).sum(axis=1)).A1
    assert np.allclose(norms[norms > 0], 1.0) and (norms == 0).sum() >= 2  # the empty utterances


@pytest.mark.parametrize(
    "ngram_range, masked",
    [((1, 3), frozenset()), ((1, 1), frozenset()), ((2, 4), frozenset({"nikon", "the"})), ((3, 5), frozenset({"how"}))],
)
def test_all_at_once_analysis_lists_what_analyze_lists(ngram_range, masked):
    """Every utterance's features, as numbers, are the multiset of strings ``analyze`` gives it."""
    texts = _corpus_texts() + ["Don't I'd pay 1,200?", "nikon the nikon the", "NIKON, the Nikon!"]
    vectorizer = UtteranceVectorizer(ngram_range=ngram_range, masked=masked)
    found = analyse_all(texts, ngram_range, masked, MASK)
    assert found.n_rows == len(texts) and len(set(found.names)) == len(found.names)
    listed = [Counter() for _ in texts]
    for row, feature in zip(found.row.tolist(), found.feature.tolist()):
        listed[row][found.names[feature]] += 1
    assert listed == [Counter(vectorizer.analyze(t)) for t in texts]
    said = Counter(texts)
    expected = Counter()
    for text, times in said.items():
        expected.update({gram: times for gram in set(vectorizer.analyze(text))})
    assert vectorizer.document_frequencies(said) == expected


def test_transform_needs_a_fit():
    with pytest.raises(RuntimeError, match="not fitted"):
        UtteranceVectorizer().transform(["hello"])


@pytest.mark.parametrize("n", [0, 1, 2, 50, 5000])
@pytest.mark.parametrize("high", [1, 7, 10**12])
def test_keys_are_counted_and_numbered_as_np_unique_does(n, high):
    rng = np.random.default_rng(n + high)
    keys = rng.integers(0, high, n)
    keys[: n // 2].sort()  # part in runs, as the analysis's keys come
    for ours, theirs in [
        (distinct_counts(keys), np.unique(keys, return_counts=True)),
        (dense_numbering(keys), np.unique(keys, return_inverse=True)),
    ]:
        for mine, reference in zip(ours, theirs):
            assert mine.dtype == reference.dtype and np.array_equal(mine, reference.reshape(-1))


def test_the_keyword_features_are_the_names_marked_k():
    texts = ["k k9 kite is a kayak", "the k is not a kite", "ka ke ki ko ku", "j l jj ll kk", "é è ü kö"]
    vectorizer = UtteranceVectorizer().fit(texts)
    names = list(vectorizer.vocabulary_)
    assert any(name.startswith("k:") for name in names) and any(
        name.startswith("k") and name[1:2] != ":" for name in names
    )
    assert vectorizer.is_keyword_.tolist() == [name.startswith("k:") for name in names]
