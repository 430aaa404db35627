"""Customer speech clusters held together by a product's name, regrouped by what the rest of their words ask.

A product's name can be most of an utterance's words: "how much is the boat
cruise to antarctica", "how many nights is the boat cruise to antarctica" and
"where is the boat cruise to antarctica again" share "the boat cruise to
antarctica" and so fall into one speech cluster, though they ask three
things and the agent answers each differently.  One act cannot be all three.

Read without the topics' words, such a cluster's members are like other
clusters' ("how many nights is it").  A cluster whose members mostly say a
topic's word, and that is answered in more than one way under one topic (the
replies other than each topic's most frequent more than 1 - :data:`ONE_ANSWER`
of its answered turns), gives each member to the cluster naming no topic it is
most like without the topics' words, where that one is within the speech
clustering's own assignment distance and the reply the member had is one of
that cluster's usual ones (:data:`USUAL` of its replies: "can i get the sony
alpha in purple" is no "can i get this in black"); members like none stay.  Clusters held
together by a name and answered one way ("tell me about the boat cruise to
antarctica") stay as they are: their name is what they say; and the topic's
word still moves the topic state of a moved member ("how much is the boat
cruise to antarctica", now with "how much is it").  A cluster that gained
or lost members is told again from those it holds: its typical utterance and
its examples ("so where is the boat cruise to antarctica", once the typical
utterance of a mixed cluster, is no phrasing of the "tell me about"s its
cluster became).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import replace

import numpy as np

from cuecard.runtime.text import stem_word, tokens
from cuecard.runtime.vectorizer import UtteranceVectorizer

from .speech_clustering import unit_centroids
from .state import CompileState, SpeechActions
from .typical_utterances import HeardPairs, typical_and_examples

ONE_ANSWER = 2 / 3
USUAL = 0.1  # a member moves only to a cluster this share of whose replies are the reply it had


def regrouped(state: CompileState, replies: dict, topics: dict) -> SpeechActions:
    """The customer's clusters with the members of mixed ones moved (``replies``: utterance index -> the act that
    answered it; ``topics``: utterance index -> the topic the reply was chosen under)."""
    found = state.actions["customer"]
    masked = frozenset(stem_word(w) for t in state.draft.topics for w in t.words)
    if not masked or not len(found.ids):
        return found
    texts = [u.text for u in state.utterances["customer"]]
    plain = [_without(t, masked) for t in texts]
    vectors = UtteranceVectorizer(keyword_weight=state.params.keyword_weight).fit_transform(plain)
    labels = found.labels
    n = len(found.ids)
    naming = _naming(labels, texts, plain, n)
    centroids = unit_centroids(vectors, labels, n)
    least = 1.0 - state.params.speech.max_assign_distance
    answered = _answers(labels, replies, n)
    moved = labels.copy()
    for k in range(n):
        if naming[k] < 0.5 or not _mixed(labels, k, replies, topics):
            continue
        members = np.flatnonzero(labels == k)
        similarity = np.asarray((vectors[members] @ centroids.T).todense())
        similarity[:, naming >= 0.5] = -1.0  # to a cluster that names no topic: what is left is its question
        for row, member in enumerate(members):
            reply = replies.get(int(member))
            # where its own reply is one of the usual ones: "can i get the sony in purple" is no "... in black"
            usual = [c for c in np.argsort(-similarity[row]) if similarity[row, c] >= least]
            usual = [c for c in usual if reply is not None and answered[c].get(reply, 0.0) >= USUAL]
            if usual:
                moved[member] = usual[0]
    if np.array_equal(moved, labels):
        return found
    return _retold(state, found, moved, texts)


def _retold(state: CompileState, found: SpeechActions, moved: np.ndarray, texts: list[str]) -> SpeechActions:
    """``found`` with the members ``moved``: a cluster that gained or lost members gets its typical utterance
    and examples again from those it holds now (one that lost all keeps its old ones and size 0)."""
    says, examples = list(found.says), list(found.examples)
    vectors = state.vectors["customer"].matrix
    rng = np.random.default_rng(state.params.speech.seed)
    heard = HeardPairs(texts)
    changed = np.unique(np.concatenate([found.labels[moved != found.labels], moved[moved != found.labels]]))
    for k in changed[changed >= 0]:
        members = np.flatnonzero(moved == k)
        if len(members):
            says[k], examples[k] = typical_and_examples(texts, vectors, members, state.params, rng, heard)
    sizes = np.bincount(moved[moved >= 0], minlength=len(found.ids))
    return replace(found, labels=moved, says=tuple(says), examples=tuple(examples), sizes=tuple(int(n) for n in sizes))


def _answers(labels: np.ndarray, replies: dict, n: int) -> list[dict]:
    """Per cluster, each act's share of the replies to it."""
    counts: list[Counter] = [Counter() for _ in range(n)]
    for i, reply in replies.items():
        if labels[i] >= 0:
            counts[labels[i]][reply] += 1
    return [{a: c / max(sum(said.values()), 1) for a, c in said.items()} for said in counts]


def _naming(labels: np.ndarray, texts, plain, n: int) -> np.ndarray:
    """Per cluster, the share of its members that say a topic's word."""
    rows = np.flatnonzero(labels >= 0)
    says = np.array([plain[i] != " ".join(tokens(texts[i])) for i in rows], dtype=float)
    counts = np.bincount(labels[rows], minlength=n).astype(float)
    return np.bincount(labels[rows], weights=says, minlength=n) / np.maximum(counts, 1.0)


def _without(text: str, masked: frozenset) -> str:
    """``text`` without its topic words: what is left of "how much is the boat cruise to antarctica"."""
    return " ".join(w for w in tokens(text) if stem_word(w) not in masked)


def _mixed(labels: np.ndarray, k: int, replies: dict, topics: dict) -> bool:
    """Is the cluster answered in more than one way under one topic: do the replies that are not each topic's
    most frequent make up more than 1 - :data:`ONE_ANSWER` of its answered turns?  (Answered by topic, "how much
    is it", is answered one way under each.)"""
    said: dict = {}
    for i in np.flatnonzero(labels == k):
        reply = replies.get(int(i))
        if reply is not None:
            said.setdefault(topics.get(int(i)), Counter())[reply] += 1
    total = sum(sum(c.values()) for c in said.values())
    usual = sum(c.most_common(1)[0][1] for c in said.values())
    return total > 0 and usual < ONE_ANSWER * total
