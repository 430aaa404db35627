"""The clustering's distances, computed in blocks to bound memory, are exactly the whole-matrix ones."""

import numpy as np
from scipy import sparse
from scipy.spatial.distance import squareform

from cuecard.compiler.speech_clustering import condensed_cosine_distances, cosine_distances
from cuecard.runtime.vectorizer import UtteranceVectorizer


def _whole(vectors):
    similarity = (vectors @ vectors.T).toarray().astype(np.float32)
    distances = np.clip(np.float32(1.0) - similarity, 0.0, 2.0)
    np.fill_diagonal(distances, 0.0)
    return distances


def _utterances(n, seed=0):
    rng = np.random.default_rng(seed)
    words = "how much is it the sony canon light heavy red black does come in can i get tell me about".split()
    return [" ".join(rng.choice(words, rng.integers(1, 9))) for _ in range(n)]


def test_block_distances_are_bit_for_bit_the_whole_matrix():
    vectors = UtteranceVectorizer().fit_transform(_utterances(700))
    whole = _whole(vectors)
    for block in (1, 64, 699, 700, 4096):
        assert cosine_distances(vectors, block=block).tobytes() == whole.tobytes()


def test_condensed_distances_are_squareform_in_float64():
    vectors = UtteranceVectorizer().fit_transform(_utterances(300, seed=1))
    expected = squareform(_whole(vectors), checks=False).astype(np.float64)
    for block in (1, 7, 300, 2048):
        out = condensed_cosine_distances(vectors, block=block)
        assert out.dtype == np.float64 and out.tobytes() == expected.tobytes()


def test_two_and_one_utterances():
    two = sparse.csr_matrix(np.array([[1.0, 0.0], [0.6, 0.8]]))
    assert condensed_cosine_distances(two).tolist() == [np.float32(1.0) - np.float32(0.6)]
    assert condensed_cosine_distances(two[:1]).shape == (0,)
