"""Utterance to speech-action matching by nearest centroid on cosine similarity.

Section 4.4.1 of the thesis: a nearest-centroid classifier with the cosine
metric matched utterances to customer speech actions with 91% accuracy.  The
centroids are refit from the rule set's example utterances every time it is
loaded, so a hand-added example takes effect on the next load.

>>> from cuecard.runtime.vectorizer import UtteranceVectorizer
>>> texts = {"greet": ["hello", "hi there"], "price": ["how much is it", "what does it cost"]}
>>> v = UtteranceVectorizer().fit([t for ts in texts.values() for t in ts])
>>> m = NearestCentroidMatcher().fit(v, texts)
>>> m.match(*v.vector("how much does it cost"))[0][0]
'price'
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from .errors import ParameterError
from .representation import centroid_prune, vectorizer_for


def fit_matcher(actions, settings):
    """The vectorizer and matcher some actions give, exactly as the runtime fits them.

    ``actions`` are a rule set's customer actions (at load), or any actions
    (the evaluation matches recorded agent turns); ``settings`` are the rule
    set's :class:`~cuecard.runtime.model.MatcherSettings`.  Returns
    (vectorizer, matcher, utterance vectors, the owning action of each vector):
    the interpreter also fits its topic estimator on the vectors; lint, the
    compiler's example check and the evaluation use the matcher alone.

    An act of several phrasings ("hi", "hello", "good morning") gets a
    centroid per phrasing, fit on the utterances nearest that phrasing, and an
    utterance is as like the act as it is like its nearest phrasing: one
    centroid for all would sit between the phrasings, like none of them.
    """
    owners = [a.id for a in actions for _ in a.utterances]
    vectorizer = vectorizer_for(settings)
    vectors = vectorizer.fit_transform([t for a in actions for t in a.utterances])
    matcher = NearestCentroidMatcher(prune=centroid_prune(settings))
    matcher.fit_vectors(vectors, owners, [a.id for a in actions], parts=_phrasing_parts(actions, vectors))
    return vectorizer, matcher, vectors, owners


def _phrasing_parts(actions, vectors) -> np.ndarray | None:
    """Per utterance row: the index of its action's phrasing it is most like (None: no action has two)."""
    if all(len(a.phrasings) < 2 for a in actions):
        return None
    parts = np.zeros(vectors.shape[0], dtype=np.int64)
    start = 0
    for action in actions:
        n, k = len(action.utterances), len(action.phrasings)
        if k > 1 and n:
            rows = vectors[start : start + n]
            # the phrasings come first among an action's utterances (Action.utterances), each its own part
            similarity = (rows @ rows[:k].T).toarray()
            parts[start : start + n] = np.argmax(similarity, axis=1)
            parts[start : start + k] = np.arange(k)
        start += n
    return parts


class NearestCentroidMatcher:
    """Cosine nearest-centroid classifier over unit utterance vectors.

    ``prune`` drops, from a centroid, a *common* feature (one in more than
    ``COMMON`` of all centroids) weighing less than that fraction of the
    centroid's heaviest feature, then renormalises.  Without it every query
    touches every centroid that shares a 'the' or a 'can you' with it, and a
    turn's cost grows with the number of actions; rare features cost nothing
    to keep and may be the only trace of an unusual phrasing, so they stay.
    """

    COMMON = 0.05

    def __init__(self, prune: float = 0.0):
        self.prune = prune

    def fit(self, vectorizer, examples_by_action: dict[str, list[str]]) -> NearestCentroidMatcher:
        """``examples_by_action`` maps an action id to its example utterances."""
        owners = [a for a, texts in examples_by_action.items() for _ in texts]
        texts = [t for ts in examples_by_action.values() for t in ts]
        return self.fit_vectors(vectorizer.transform(texts), owners, tuple(examples_by_action))

    def fit_vectors(self, vectors: sparse.csr_matrix, owners, action_ids=None, parts=None) -> NearestCentroidMatcher:
        """Fit from utterance vectors (rows) and the action each belongs to.

        ``parts`` (optional, per row): which of its action's centroids the row is fit into; an action's
        similarity is that of its most similar centroid.  Without it, one centroid per action.
        """
        if not 0.0 <= self.prune < 1.0:
            raise ParameterError(f"prune must be in [0, 1), not {self.prune!r}")
        self.action_ids_ = tuple(action_ids) if action_ids is not None else tuple(dict.fromkeys(owners))
        row_of = {a: i for i, a in enumerate(self.action_ids_)}
        groups = np.array([row_of[a] for a in owners], dtype=np.int64)
        if parts is not None:
            # a centroid per (action, part) seen, in action order: an action's centroids are neighbours
            seen = list(zip(groups.tolist(), np.asarray(parts, dtype=np.int64).tolist()))
            pairs = sorted({(a, 0) for a in range(len(self.action_ids_))} | set(seen))
            index = {pair: i for i, pair in enumerate(pairs)}
            groups = np.array([index[pair] for pair in seen], dtype=np.int64)
            self.row_actions_ = np.array([a for a, _ in pairs], dtype=np.int64)
        else:
            self.row_actions_ = None
        n_rows = len(self.action_ids_) if self.row_actions_ is None else len(self.row_actions_)
        counts = np.bincount(groups, minlength=n_rows).astype(float)
        counts[counts == 0] = 1.0
        shape = (n_rows, vectors.shape[0])
        member = sparse.csr_matrix((1.0 / counts[groups], (groups, np.arange(len(owners)))), shape=shape)
        centroids = sparse.csr_matrix(member @ vectors)
        centroids = _unit_rows(self._pruned(centroids) if self.prune > 0 else centroids)
        self.centroids_ = centroids
        self._set_index()
        return self

    def _set_index(self) -> None:
        self._postings = PostingLists(self.centroids_)
        # where each action's centroids begin, for the maximum over them (None: one centroid per action)
        if self.row_actions_ is None:
            self._starts = None
        else:
            self._starts = np.flatnonzero(np.r_[True, self.row_actions_[1:] != self.row_actions_[:-1]])

    def fitted_state(self) -> tuple[dict, dict]:
        """(parameters and action ids, arrays): what :meth:`from_fitted_state` rebuilds it from."""
        c = self.centroids_
        arrays = {"data": c.data, "indices": c.indices, "indptr": c.indptr, "shape": np.array(c.shape, dtype=np.int64)}
        if self.row_actions_ is not None:
            arrays["row_actions"] = self.row_actions_
        return {"prune": self.prune, "action_ids": list(self.action_ids_)}, arrays

    @classmethod
    def from_fitted_state(cls, plain: dict, arrays: dict) -> NearestCentroidMatcher:
        """The fitted matcher :meth:`fitted_state` described (its centroids already pruned and unit length)."""
        out = cls(prune=float(plain["prune"]))
        out.action_ids_ = tuple(plain["action_ids"])
        rows, columns = (int(n) for n in arrays["shape"])
        out.row_actions_ = np.asarray(arrays["row_actions"], dtype=np.int64) if "row_actions" in arrays else None
        if rows != (len(out.action_ids_) if out.row_actions_ is None else len(out.row_actions_)):
            raise ValueError("centroids and action ids differ in number")
        out.centroids_ = sparse.csr_matrix((arrays["data"], arrays["indices"], arrays["indptr"]), shape=(rows, columns))
        out._set_index()
        return out

    def _pruned(self, centroids: sparse.csr_matrix) -> sparse.csr_matrix:
        coo = centroids.tocoo()
        df = np.bincount(coo.col, minlength=centroids.shape[1])
        row_max = np.asarray(centroids.max(axis=1).todense()).ravel()
        drop = (df[coo.col] > self.COMMON * centroids.shape[0]) & (coo.data < self.prune * row_max[coo.row])
        keep = ~drop
        return sparse.csr_matrix((coo.data[keep], (coo.row[keep], coo.col[keep])), shape=centroids.shape)

    def similarities(self, indices: np.ndarray, weights: np.ndarray) -> np.ndarray:
        """Cosine similarity of one unit vector to every action (to its most similar centroid)."""
        sims = self._postings.dot(indices, weights)
        if self._starts is None:
            return sims
        return np.maximum.reduceat(sims, self._starts) if len(sims) else np.zeros(len(self.action_ids_))

    def match(self, indices, weights, k: int = 4) -> list[tuple[str, float]]:
        """The ``k`` most similar actions, best first, as (action id, similarity)."""
        sims = self.similarities(indices, weights)
        n = len(sims)
        if not n:
            return []
        k = min(k, n)
        if n > k:
            # which of several actions tied at the k-th similarity argpartition keeps differs between numpy builds
            # (its SIMD partitions): the tied ones earliest in the file are kept, so a turn is the same everywhere
            kth = sims[np.argpartition(-sims, k - 1)[k - 1]]
            above = np.flatnonzero(sims > kth)
            top = np.concatenate([above, np.flatnonzero(sims == kth)[: k - len(above)]])
        else:
            top = np.arange(n)
        # ties break by the order of actions in the file, so a turn is deterministic
        top = top[np.lexsort((top, -sims[top]))]
        ids = self.action_ids_
        return [(ids[i], s) for i, s in zip(top.tolist(), sims[top].tolist())]


def _unit_rows(matrix: sparse.csr_matrix) -> sparse.csr_matrix:
    norms = np.sqrt(np.asarray(matrix.multiply(matrix).sum(axis=1)).ravel())
    norms[norms == 0] = 1.0
    return sparse.csr_matrix(sparse.diags(1.0 / norms) @ matrix)


class PostingLists:
    """An inverted index over the rows of a sparse matrix: feature -> (rows, values).

    ``dot(indices, weights)`` is the matrix times one sparse query vector, and
    costs only the postings of the query's own features -- no per-call scipy
    machinery, which dominated a turn when we used column slicing.
    """

    def __init__(self, matrix: sparse.csr_matrix):
        by_feature = sparse.csc_matrix(matrix)
        by_feature.sort_indices()
        self.n_rows = matrix.shape[0]
        self.indptr = by_feature.indptr
        self.rows = by_feature.indices
        self.values = by_feature.data

    def dot(self, indices: np.ndarray, weights: np.ndarray) -> np.ndarray:
        if not len(indices) or not self.n_rows:
            return np.zeros(self.n_rows)
        starts = self.indptr[indices]
        lengths = self.indptr[indices + 1] - starts
        ends = np.cumsum(lengths)
        total = int(ends[-1])
        if not total:
            return np.zeros(self.n_rows)
        # positions of every posting of every query feature, without a Python loop
        positions = np.arange(total) + np.repeat(starts - ends + lengths, lengths)
        scaled = self.values[positions] * np.repeat(weights, lengths)
        return np.bincount(self.rows[positions], weights=scaled, minlength=self.n_rows)
