"""Stage 2: every utterance as a unit vector of stem n-grams and keywords, one vocabulary per role.

The vectorizer is the runtime's own (:class:`~cuecard.runtime.vectorizer.UtteranceVectorizer`),
with the keyword weight the rule set will match with.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import replace

from cuecard.runtime.vectorizer import UtteranceVectorizer

from ..state import CompileState, RoleVectors


def vectors(state: CompileState) -> CompileState:
    out = {}
    for role, items in state.utterances.items():
        vectorizer = UtteranceVectorizer(keyword_weight=state.params.keyword_weight)
        texts = [u.text for u in items]
        if state.workers.partitioned:
            matrix = _fit_transform_on(state.workers, vectorizer, texts)
        else:
            matrix = vectorizer.fit_transform(texts)
        out[role] = RoleVectors(vectorizer, matrix)
    return replace(state, vectors=out)


def _fit_transform_on(workers, vectorizer: UtteranceVectorizer, texts: list[str]):
    """``vectorizer.fit_transform(texts)``, the distinct utterances analysed and weighted on the workers."""
    said = Counter(texts)
    distinct = list(said.items())
    df: Counter = Counter()
    for part in workers.map(_frequencies_of, distinct, "counting n-grams", vectorizer=vectorizer):
        df.update(part)  # sums of counts: the same whatever the parts
    vectorizer.fit_frequencies(df, len(texts))
    rows = [row for part in workers.map(_vectors_of, distinct, "vectorising", vectorizer=vectorizer) for row in part]
    weights = {text: row for (text, _), row in zip(distinct, rows)}
    return vectorizer.matrix(weights[text] for text in texts)


def _frequencies_of(part, vectorizer: UtteranceVectorizer) -> Counter:
    return vectorizer.document_frequencies(dict(part))


def _vectors_of(part, vectorizer: UtteranceVectorizer) -> list:
    return [vectorizer.vector(text) for text, _ in part]
