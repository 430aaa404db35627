"""Stage 2: every utterance as a unit vector of stem n-grams and keywords, one vocabulary per role.

The vectorizer is the runtime's own (:class:`~cuecard.runtime.vectorizer.UtteranceVectorizer`),
with the keyword weight the rule set will match with.
"""

from __future__ import annotations

from dataclasses import replace

from cuecard.runtime.vectorizer import UtteranceVectorizer

from ..state import CompileState, RoleVectors


def vectors(state: CompileState) -> CompileState:
    out = {}
    for role, items in state.utterances.items():
        vectorizer = UtteranceVectorizer(keyword_weight=state.params.keyword_weight)
        out[role] = RoleVectors(vectorizer, vectorizer.fit_transform([u.text for u in items]))
    return replace(state, vectors=out)
