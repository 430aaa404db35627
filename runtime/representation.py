"""How a rule set's utterances become vectors: stem n-grams (the default) or a sentence embedding.

A rule set says which in ``matcher.representation`` (absent: n-grams).  Either
is a *vectorizer* with one interface -- ``fit_transform`` and ``transform``
(texts -> unit rows of a sparse matrix), ``vector`` (one text -> feature
indices and weights), ``fitted_state`` / ``from_fitted_state`` (the load
cache) -- so the matcher and the topic estimator refit on the file's
examples under either, unchanged: an embedding is a vector whose every
dimension is a feature.

>>> vectorizer_for(MatcherSettings()).__class__.__name__
'UtteranceVectorizer'
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from .embeddings import MODEL_NAME, SentenceEmbedder, model_checksum
from .errors import EmbeddingsUnavailable
from .model import MatcherSettings
from .vectorizer import UtteranceVectorizer

EMBEDDING = "embedding"
COMBINED_SHARE = 0.5  # the embedding's share when a compile combines it with the n-grams (one measured point)
_shared: SentenceEmbedder | None = None
_checksum: str | None = None


def shared_embedder() -> SentenceEmbedder:
    """One embedder per process: the model loads once, and a text heard by one fit is not encoded again by the next
    (the compiler refits its drafts many times over the same examples)."""
    global _shared
    if _shared is None:
        _shared = SentenceEmbedder()
    return _shared


def installed_checksum() -> str:
    global _checksum
    if _checksum is None:
        _checksum = model_checksum()
    return _checksum


def embedding_representation() -> tuple[str, str]:
    """What a rule set matched by the installed model declares: (model name, its weights' SHA-256)."""
    return (MODEL_NAME, installed_checksum())


def vectorizer_for(settings: MatcherSettings):
    """A fresh vectorizer for a rule set's matcher settings; the declared model must be the one installed."""
    if settings.representation is None:
        return UtteranceVectorizer(keyword_weight=settings.keyword_weight)
    name, sha256 = settings.representation
    if name != MODEL_NAME:
        raise EmbeddingsUnavailable(f"unknown representation {name!r}; cuecard knows {MODEL_NAME}")
    if sha256 != installed_checksum():
        raise EmbeddingsUnavailable(
            f"the rule set was made with {name} weights {sha256[:12]}..., the installed ones are "
            f"{installed_checksum()[:12]}...: install the model it names, or re-compile"
        )
    return EmbeddingVectorizer(
        shared_embedder(), share=settings.embedding_share, keyword_weight=settings.keyword_weight
    )


def centroid_prune(settings: MatcherSettings) -> float:
    """The matcher's ``prune`` under these settings: an embedding's dimensions are signed and in every centroid,
    so none is pruned."""
    return settings.prune if settings.representation is None else 0.0


def restore_vectorizer(plain: dict, arrays: dict):
    """The fitted vectorizer a ``fitted_state`` described, of either kind."""
    if plain.get("kind") == EMBEDDING:
        return EmbeddingVectorizer.from_fitted_state(plain, arrays)
    return UtteranceVectorizer.from_fitted_state(plain, arrays)


class EmbeddingVectorizer:
    """Texts as unit sentence embeddings, each dimension a feature (float64 rows, as the n-gram vectorizer's).

    With ``share`` under 1 a row is the n-gram vector scaled by sqrt(1 - share) beside the embedding scaled by
    sqrt(share): still unit length, and the cosine of two rows is ``(1 - share)`` times their n-grams' plus
    ``share`` times their embeddings' (meaning, and the product names' exact words).
    """

    def __init__(self, embedder: SentenceEmbedder | None = None, share: float = 1.0, keyword_weight: float = 0.5):
        if not 0 < share <= 1:
            raise ValueError(f"the embedding's share must be in (0, 1], not {share!r}")
        self.embedder = embedder or shared_embedder()
        self.share = float(share)
        self.ngrams = UtteranceVectorizer(keyword_weight=keyword_weight) if share < 1 else None

    @property
    def n_features(self) -> int:
        return self.n_features_

    def _offset(self) -> int:
        return self.ngrams.n_features if self.ngrams is not None else 0

    def fit_transform(self, utterances) -> sparse.csr_matrix:
        utterances = list(utterances)
        if self.ngrams is not None:
            self.ngrams.fit(utterances)
        rows = self.transform(utterances)
        self.n_features_ = rows.shape[1]
        return rows

    def transform(self, utterances) -> sparse.csr_matrix:
        utterances = list(utterances)
        meaning = sparse.csr_matrix(self.embedder.encode(utterances).astype(np.float64))
        if self.ngrams is None:
            return meaning
        words = self.ngrams.transform(utterances)
        return sparse.hstack([words * np.sqrt(1 - self.share), meaning * np.sqrt(self.share)], format="csr")

    def vector(self, text: str) -> tuple[np.ndarray, np.ndarray]:
        row = self.embedder.encode([text])[0].astype(np.float64)
        indices = np.arange(len(row), dtype=np.int64) + self._offset()
        if self.ngrams is None:
            return indices, row
        words, weights = self.ngrams.vector(text)
        return np.concatenate([words, indices]), np.concatenate(
            [weights * np.sqrt(1 - self.share), row * np.sqrt(self.share)]
        )

    def fitted_state(self) -> tuple[dict, dict]:
        plain = {
            "kind": EMBEDDING,
            "model": MODEL_NAME,
            "sha256": installed_checksum(),
            "share": self.share,
            "n_features": self.n_features_,
        }
        arrays: dict = {}
        if self.ngrams is not None:
            plain["ngrams"], words = self.ngrams.fitted_state()
            arrays = {f"ngrams.{k}": v for k, v in words.items()}
        return plain, arrays

    @classmethod
    def from_fitted_state(cls, plain: dict, arrays: dict) -> EmbeddingVectorizer:
        if plain.get("model") != MODEL_NAME or plain.get("sha256") != installed_checksum():
            # fit under other weights than those installed now: the cache entry is stale
            raise ValueError(f"a cached vectorizer of another model: {plain.get('model')!r}")
        out = cls(share=float(plain["share"]))
        if "ngrams" in plain:
            words = {k[len("ngrams.") :]: v for k, v in arrays.items() if k.startswith("ngrams.")}
            out.ngrams = UtteranceVectorizer.from_fitted_state(plain["ngrams"], words)
        out.n_features_ = int(plain["n_features"])
        return out
