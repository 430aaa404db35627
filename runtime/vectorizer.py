"""Utterance vectors: uni-, bi- and tri-grams of word stems plus a keyword block.

The thesis (section 4.3.5) vectorised utterances as n-grams of word stems plus
keywords from a cloud API.  cuecard runs offline, so the keyword block is the
tf-idf weighted *content-word* stems of the utterance, a separate
l2-normalised block scaled by ``keyword_weight``.  Function words stay in the
n-gram block on purpose: in dialogue they carry the act ("how much", "can I"),
and removing stop words halved clustering quality when we measured it on
dialogue.  Words and stems come from :mod:`.text`.

The compiler fits the same class on a corpus; the runtime refits it on a rule
set's examples at load.

>>> v = UtteranceVectorizer().fit(["how much is it", "how long is the trip"])
>>> v.analyze("How much is it?")[:4]
['how', 'much', 'is', 'it']
>>> round(float(v.transform(["how much is it"]).multiply(v.transform(["how much is it"])).sum()), 6)
1.0
"""

from __future__ import annotations

import math
from bisect import bisect_left
from collections import Counter

import numpy as np
from scipy import sparse

from .bulk_analysis import FeatureOccurrences, analyse_all, distinct_counts
from .errors import ParameterError
from .text import FUNCTION_STEMS, word_stems

MASK = "<topic>"  # what a masked stem becomes


class UtteranceVectorizer:
    """Fit a vocabulary of stem n-grams and keywords; map utterances to unit vectors.

    Parameters are stored as given; ``fit`` validates them (the scikit-learn
    contract).  Fitted attributes end in ``_``.
    """

    def __init__(
        self,
        ngram_range=(1, 3),
        keyword_weight: float = 0.5,
        min_df: int = 1,
        sublinear_tf: bool = True,
        masked=frozenset(),
    ):
        self.ngram_range = ngram_range
        self.keyword_weight = keyword_weight
        self.min_df = min_df
        self.sublinear_tf = sublinear_tf
        self.masked = masked  # stems that all read as one placeholder (delexicalised: "tell me about <topic>")

    # -- analysis ---------------------------------------------------------------

    def analyze(self, text: str) -> list[str]:
        """The features of one utterance: stem n-grams, then ``k:``-prefixed keywords."""
        stems = word_stems(text)
        if self.masked:
            stems = [MASK if s in self.masked else s for s in stems]
        low, high = self.ngram_range
        grams = []
        for n in range(low, high + 1):
            if n == 1:
                grams.extend(stems)
            else:  # zip of shifted copies: no slice per gram (a load analyses tens of thousands of utterances)
                grams.extend(map(" ".join, zip(*(stems[i:] for i in range(n)))))
        grams.extend("k:" + s for s in stems if s not in FUNCTION_STEMS and s != MASK)
        return grams

    # -- fitting ------------------------------------------------------------------

    def _validate(self) -> None:
        low, high = self.ngram_range
        if not (isinstance(low, int) and isinstance(high, int) and 1 <= low <= high <= 5):
            raise ParameterError(
                f"ngram_range must be (low, high) with 1 <= low <= high <= 5, not {self.ngram_range!r}"
            )
        if not 0 <= float(self.keyword_weight) <= 10:
            raise ParameterError(f"keyword_weight must be between 0 and 10, not {self.keyword_weight!r}")
        if not (isinstance(self.min_df, int) and self.min_df >= 1):
            raise ParameterError(f"min_df must be a positive integer, not {self.min_df!r}")

    def fit(self, utterances) -> UtteranceVectorizer:
        """Learn the vocabulary and inverse document frequencies."""
        said = Counter(utterances)
        self.fit_frequencies(self.document_frequencies(said), sum(said.values()))
        return self

    def fit_transform(self, utterances) -> sparse.csr_matrix:
        """``fit`` then ``transform``, analysing and weighting each distinct utterance once."""
        utterances = list(utterances)
        said = Counter(utterances)  # a corpus says the same things again and again
        occurrences = self._analyse_all(said)
        self.fit_frequencies(_document_frequencies(occurrences, list(said.values())), len(utterances))
        return self._rows_in_order(self._weigh_all(occurrences), list(said), utterances)

    def document_frequencies(self, said) -> Counter:
        """In how many utterances each feature occurs; ``said``: utterance -> how often it was said.

        Counts of parts of a corpus add up to the corpus's: a compile on many workers sums them, then
        :meth:`fit_frequencies`.
        """
        return _document_frequencies(self._analyse_all(said), list(said.values()))

    def _analyse_all(self, texts) -> FeatureOccurrences:
        """:meth:`analyze` of each of ``texts``, in arrays."""
        self._validate()
        return analyse_all(list(texts), self.ngram_range, self.masked, MASK)

    def fit_frequencies(self, df, n: int) -> UtteranceVectorizer:
        """Learn the vocabulary and inverse document frequencies from feature -> document count, of ``n``."""
        self._validate()
        vocab = sorted(g for g, c in df.items() if c >= self.min_df)
        self.vocabulary_ = {g: i for i, g in enumerate(vocab)}
        counts = [df[g] for g in vocab]
        # a few hundred distinct counts among tens of thousands of features: each logarithm taken once
        idf_of = {c: math.log((1 + n) / (1 + c)) + 1.0 for c in set(counts)}
        self.idf_ = np.array([idf_of[c] for c in counts], dtype=np.float64)
        # sorted, the keywords ("k:" and a stem) are one run: from the first name at or after "k:" to the first at
        # or after "k;" (";" follows ":")
        self.is_keyword_ = np.zeros(len(vocab), dtype=bool)
        self.is_keyword_[bisect_left(vocab, "k:") : bisect_left(vocab, "k;")] = True
        self.n_documents_ = n
        self._idf = self.idf_.tolist()
        self._keyword = self.is_keyword_.tolist()
        return self

    def fitted_state(self) -> tuple[dict, dict]:
        """(parameters and vocabulary as plain data, arrays): what :meth:`from_fitted_state` rebuilds it from."""
        plain = {
            "ngram_range": list(self.ngram_range),
            "keyword_weight": float(self.keyword_weight),
            "min_df": self.min_df,
            "sublinear_tf": self.sublinear_tf,
            "masked": sorted(self.masked),
            "vocabulary": list(self.vocabulary_),  # in index order: a dict keeps insertion order
            "n_documents": self.n_documents_,
        }
        return plain, {"idf": self.idf_, "is_keyword": self.is_keyword_}

    @classmethod
    def from_fitted_state(cls, plain: dict, arrays: dict) -> UtteranceVectorizer:
        """The fitted vectorizer :meth:`fitted_state` described."""
        low, high = plain["ngram_range"]
        out = cls(
            (low, high), plain["keyword_weight"], plain["min_df"], plain["sublinear_tf"], frozenset(plain["masked"])
        )
        out._validate()
        vocab = plain["vocabulary"]
        idf, keyword = np.asarray(arrays["idf"], dtype=np.float64), np.asarray(arrays["is_keyword"], dtype=bool)
        if idf.shape != (len(vocab),) or keyword.shape != (len(vocab),):
            raise ValueError("vocabulary and weights differ in length")
        out.vocabulary_ = {g: i for i, g in enumerate(vocab)}
        out.idf_, out.is_keyword_, out.n_documents_ = idf, keyword, int(plain["n_documents"])
        out._idf, out._keyword = idf.tolist(), keyword.tolist()
        return out

    @property
    def n_features(self) -> int:
        return len(self.vocabulary_)

    # -- transforming --------------------------------------------------------------

    def vector(self, text: str) -> tuple[np.ndarray, np.ndarray]:
        """One utterance as sorted feature indices and their weights (unit length)."""
        if not hasattr(self, "vocabulary_"):
            raise RuntimeError("UtteranceVectorizer is not fitted; call fit() first")
        return self._weights(self.analyze(text))

    def _weights(self, grams) -> tuple[np.ndarray, np.ndarray]:
        # Plain Python on a few dozen features: numpy's per-call overhead would cost more.
        vocab = self.vocabulary_
        counts: dict[int, int] = {}
        for gram in grams:
            index = vocab.get(gram)
            if index is not None:
                counts[index] = counts.get(index, 0) + 1
        if not counts:
            return np.empty(0, dtype=np.int64), np.empty(0, dtype=np.float64)
        indices = sorted(counts)
        idf, keyword = self._idf, self._keyword
        log = math.log
        if self.sublinear_tf:
            weights = [(1.0 + log(counts[i])) * idf[i] for i in indices]
        else:
            weights = [counts[i] * idf[i] for i in indices]
        gram_mass = sum(w * w for i, w in zip(indices, weights) if not keyword[i])
        key_mass = sum(w * w for i, w in zip(indices, weights) if keyword[i])
        alpha = float(self.keyword_weight)
        scale_gram = 1.0 / math.sqrt(gram_mass) if gram_mass > 0 else 0.0
        scale_key = alpha / math.sqrt(key_mass) if key_mass > 0 else 0.0
        weights = [w * (scale_key if keyword[i] else scale_gram) for i, w in zip(indices, weights)]
        total = math.sqrt(sum(w * w for w in weights))
        if total > 0:
            weights = [w / total for w in weights]
        return np.array(indices, dtype=np.int64), np.array(weights, dtype=np.float64)

    def transform(self, utterances) -> sparse.csr_matrix:
        """Utterances as rows of a sparse matrix of unit vectors (each distinct one weighted once)."""
        if not hasattr(self, "vocabulary_"):
            raise RuntimeError("UtteranceVectorizer is not fitted; call fit() first")
        utterances = list(utterances)
        texts = list(dict.fromkeys(utterances))
        return self._rows_in_order(self._weigh_all(self._analyse_all(texts)), texts, utterances)

    @staticmethod
    def _rows_in_order(distinct: sparse.csr_matrix, texts: list, utterances: list) -> sparse.csr_matrix:
        """One row per utterance, from the rows of the distinct ``texts``."""
        if distinct.shape[0] == len(utterances):  # nothing said twice: the rows are already in the utterances' order
            return distinct
        row_of = {text: i for i, text in enumerate(texts)}
        return distinct[np.array([row_of[text] for text in utterances], dtype=np.int64)]

    def _weigh_all(self, occurrences: FeatureOccurrences) -> sparse.csr_matrix:
        """:meth:`_weights` of every utterance's features as the rows of one matrix, in array operations, exactly.

        Loading a large rule set weighs tens of thousands of utterances, and one Python loop per utterance was
        most of the time of a load.  Every step is the IEEE operation :meth:`_weights` does, in the same order:
        the logarithms come from ``math.log`` itself, and each sum of squares is accumulated left to right
        (numpy's ``sum`` adds pairwise, which differs in the last bits), so a compile on many workers, which weighs
        utterance by utterance, gives the same bytes.
        """
        vocab = self.vocabulary_
        index = np.array([vocab.get(name, -1) for name in occurrences.names], dtype=np.int64)
        found = index[occurrences.feature]
        known = found >= 0  # a feature the vocabulary does not hold weighs nothing
        n_rows, width = occurrences.n_rows, max(len(vocab), 1)
        # each (utterance, feature) once, with its count, sorted by utterance then feature (as sorted(counts))
        cells, counts = distinct_counts(occurrences.row[known] * width + found[known])
        row, feature = cells // width, cells % width
        indptr = np.zeros(n_rows + 1, dtype=np.int64)
        np.cumsum(np.bincount(row, minlength=n_rows), out=indptr[1:])
        idf = self.idf_[feature]
        if self.sublinear_tf:
            tf = np.array([0.0] + [1.0 + math.log(c) for c in range(1, int(counts.max(initial=0)) + 1)])[counts]
        else:
            tf = counts.astype(np.float64)
        weights = tf * idf
        keyword = self.is_keyword_[feature]
        squares = weights * weights
        gram_mass = _sums_in_order(np.where(keyword, 0.0, squares), indptr)
        key_mass = _sums_in_order(np.where(keyword, squares, 0.0), indptr)
        alpha = float(self.keyword_weight)
        with np.errstate(divide="ignore", invalid="ignore"):  # rows without a block: the np.where drops them
            scale_gram = np.where(gram_mass > 0, 1.0 / np.sqrt(gram_mass), 0.0)
            scale_key = np.where(key_mass > 0, alpha / np.sqrt(key_mass), 0.0)
        weights = weights * np.where(keyword, scale_key[row], scale_gram[row])
        total = np.sqrt(_sums_in_order(weights * weights, indptr))
        positive = total[row] > 0
        weights[positive] = weights[positive] / total[row][positive]
        return sparse.csr_matrix((weights, feature, indptr), shape=(n_rows, self.n_features))

    def matrix(self, vectors) -> sparse.csr_matrix:
        """Rows of (indices, weights), as :meth:`vector` gives them, as one sparse matrix."""
        indptr = [0]
        indices, data = [], []
        for idx, w in vectors:
            indices.append(idx)
            data.append(w)
            indptr.append(indptr[-1] + len(idx))
        n_rows = len(indptr) - 1
        cat_i = np.concatenate(indices) if indices else np.empty(0, dtype=np.int64)
        cat_w = np.concatenate(data) if data else np.empty(0)
        return sparse.csr_matrix((cat_w, cat_i, np.array(indptr)), shape=(n_rows, self.n_features))


def _sums_in_order(values: np.ndarray, indptr: np.ndarray) -> np.ndarray:
    """The sum of each row's values (``values[indptr[r]:indptr[r + 1]]``), added left to right as ``sum`` does."""
    lengths = np.diff(indptr)
    order = np.argsort(-lengths, kind="stable")  # longest first: the rows still adding up are a prefix
    starts, remaining = indptr[:-1][order], lengths[order]
    totals = np.zeros(len(lengths))
    for j in range(int(remaining.max(initial=0))):
        k = int(np.searchsorted(-remaining, -j, side="left"))  # rows longer than j
        totals[:k] += values[starts[:k] + j]
    out = np.empty_like(totals)
    out[order] = totals
    return out


def _document_frequencies(occurrences: FeatureOccurrences, times: list) -> Counter:
    """Feature -> in how many utterances it occurs, utterance ``r`` counting ``times[r]`` times."""
    width = max(len(occurrences.names), 1)
    cells, _ = distinct_counts(occurrences.row * width + occurrences.feature)  # each (utterance, feature) once
    times = np.asarray(times, dtype=np.int64)
    df = np.zeros(len(occurrences.names), dtype=np.int64)
    np.add.at(df, cells % width, times[cells // width])
    return Counter(dict(zip(occurrences.names, df.tolist())))
