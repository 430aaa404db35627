"""Stage 3: one role's utterances clustered into speech actions (thesis section 4.3.6).

Clusters are numbered from the largest down; each gets its typical utterance
(the medoid), a readable id (its slug, unique across both roles and ``wait``)
and up to ``max_examples`` examples that cover it (:mod:`..typical_utterances`).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..speech_clustering import UNCLUSTERED, cluster_speech
from ..state import WAIT, CompileState, SpeechActions
from ..typical_utterances import HeardPairs, typical_and_examples, unique_ids


def speech_actions(state: CompileState, role: str) -> CompileState:
    params = state.params
    texts = [u.text for u in state.utterances[role]]
    vectors = state.vectors[role].matrix
    clusters = cluster_speech(vectors, params.speech, state.workers)
    labels = clusters.labels
    order = sorted(range(clusters.n_clusters), key=lambda k: (-int((labels == k).sum()), k))
    relabel = np.full(clusters.n_clusters + 1, UNCLUSTERED, dtype=np.int64)
    relabel[np.array(order, dtype=np.int64)] = np.arange(len(order))
    labels = np.where(labels >= 0, relabel[np.maximum(labels, 0)], UNCLUSTERED)
    says, examples, sizes = [], [], []
    rng = np.random.default_rng(params.speech.seed)
    heard = HeardPairs(texts)
    for k in range(len(order)):
        members = np.flatnonzero(labels == k)
        typical, shown = typical_and_examples(texts, vectors, members, params, rng, heard)
        says.append(typical)
        examples.append(shown)
        sizes.append(len(members))
    taken = {WAIT} | {aid for other in state.actions.values() for aid in other.ids}
    ids = unique_ids(says, taken)
    found = SpeechActions(labels, tuple(ids), tuple(says), tuple(examples), tuple(sizes), clusters.share_clustered)
    return replace(state, actions={**state.actions, role: found})
