"""Stage 5: topic clusters from how actions co-occur (thesis section 4.5.2, Table 4.4).

The actions of the catalogue, in sequence, go to
:func:`~cuecard.compiler.topic_clustering.cluster_topics`; each topic found
lists its members by support and is named by its agent's telling words
(:func:`~cuecard.compiler.topic_names.name_by_agent_words`).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..state import CompileState, TopicsFound
from ..topic_clustering import cluster_topics
from ..topic_names import name_by_agent_words


def topics(state: CompileState) -> CompileState:
    catalogue = state.catalogue
    ids = list(catalogue)
    index = {aid: i for i, aid in enumerate(ids)}
    sequences = [
        [index[token] for ex in seq.exchanges for token in (ex.customer, ex.agent) if token in index]
        for seq in state.sequences
    ]
    is_agent = [catalogue[a].role == "agent" for a in ids]
    result = cluster_topics(sequences, len(ids), len(state.turns), state.params.topics, is_agent)
    support = np.asarray(result.support.sum(axis=1)).ravel()
    found, taken = [], set()
    for members in result.topics:
        ranked = sorted(members, key=lambda m: -support[m])
        name = name_by_agent_words([catalogue[ids[m]] for m in ranked], catalogue, taken)
        found.append((name, tuple(ids[m] for m in ranked)))
    return replace(state, topics=TopicsFound(tuple(found), result))
