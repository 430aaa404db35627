"""Stage 7: an agent speech action said in two topics, in earnest, becomes one action per topic.

Speech clusters group utterances by their words, and a long phrase two
products' answers share can outweigh the words that tell them apart: "that is
three thousand dollars which is good value on a student budget" and "that is
eight thousand dollars which is good value on a student budget" (the desert's
and the cruise's prices, said to a budget-minded customer) fall into one
cluster.  One action cannot say both; its typical utterance names one price,
and the rules answer the other package's customers with it.

The replay, as the runtime would run it, says under which topic each
utterance was said.  A cluster is split when a second topic accounts for at
least a third of its utterances (and ``min_cluster_size`` of them): more than
the state's own errors explain (the replay's topic state was right on about
85% of the travel agent's customer turns).  Each part gets its own typical
utterance, examples and id, and joins its topic; utterances said under a
third topic go to the part they are most like.  A part must say its topic's
own words (see :func:`_saying_their_topic`).  Measured on the simulated
travel agent (seeds 0 and 4): the clusters mixing two packages' answers by
gold were all answers with such memory phrases.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from dataclasses import replace

import numpy as np

from cuecard.runtime.fitting import fit_ruleset
from cuecard.runtime.interpreter import Interpreter
from cuecard.runtime.model import RuleSet, Topic
from cuecard.runtime.text import content_stems

from ..replay import EstimatorTracker, replay
from ..speech_clustering import UNCLUSTERED
from ..state import WAIT, CompileState, SpeechActions, speech_id
from ..typical_utterances import HeardPairs, examples_of, medoid, unique_ids
from .sequences import sequences


def topic_actions(state: CompileState) -> CompileState:
    params = state.params
    if not params.topic_actions:
        return state
    found = state.actions["agent"]
    topic_at = topics_of_replies(state)
    under: dict[int, Counter] = defaultdict(Counter)
    for index, label in enumerate(found.labels):
        if label != UNCLUSTERED and index in topic_at:
            under[int(label)][topic_at[index]] += 1
    parts = {}
    for label, topics in under.items():
        total = sum(topics.values())
        least = max(params.speech.min_cluster_size, total / 3)
        earnest = [t for t, n in topics.most_common() if t is not None and n >= least]
        if len(earnest) >= 2:
            parts[label] = earnest
    parts = _saying_their_topic(state, found, parts, topic_at)
    if not parts:
        return state
    split, topic_of_part = _split(state, found, parts, topic_at)
    relabelled = sequences(replace(state, actions={**state.actions, "agent": split}))
    return replace(relabelled, draft=_redrafted(state, relabelled, topic_of_part))


def _saying_their_topic(state: CompileState, found: SpeechActions, parts: dict[int, list], topic_at: dict) -> dict:
    """Of each candidate split, the parts whose utterances say words of their own; the splits left with two.

    "That is three thousand dollars which is ..." under the desert and "that
    is eight thousand dollars which is ..." under the cruise each say words
    the other part does not ("three", "eight"); "is there anything else you
    would like to know", said after every package's answers, is the same
    words under each: one action in every topic, not split.  A part's own
    words are stems said ``min_trigger_count`` times or more in the cluster,
    nearly only (``theta5_customer``) in that part; the part says them when
    at least ``theta5`` of its utterances hold one.
    """
    params = state.params
    texts = [u.text for u in state.utterances["agent"]]
    kept = {}
    for label, topics in parts.items():
        members = np.flatnonzero(found.labels == label)
        said = {t: [set(content_stems(texts[m])) for m in members if topic_at.get(int(m)) == t] for t in topics}
        where: dict[str, Counter] = defaultdict(Counter)
        for t, stems_list in said.items():
            for stems in stems_list:
                for stem in stems:
                    where[stem][t] += 1
        own = {
            stem: max(seen, key=seen.get)
            for stem, seen in where.items()
            if max(seen.values()) >= params.min_trigger_count
            and max(seen.values()) >= params.theta5_customer * sum(seen.values())
        }
        saying = [
            t
            for t, stems_list in said.items()
            if sum(any(own.get(stem) == t for stem in stems) for stems in stems_list) >= params.theta5 * len(stems_list)
        ]
        if len(saying) >= 2:
            kept[label] = saying
    return kept


def _split(state: CompileState, found: SpeechActions, parts: dict[int, list], topic_at: dict[int, str]):
    """The agent's speech actions with each split cluster in its parts; and each new action's topic."""
    params = state.params
    vectors = state.vectors["agent"].matrix
    texts = [u.text for u in state.utterances["agent"]]
    labels = found.labels.copy()
    says, examples, sizes, topic_of = list(found.says), list(found.examples), list(found.sizes), {}
    ids: list = list(found.ids)
    rng = np.random.default_rng(params.speech.seed)
    heard = HeardPairs(texts)
    taken = {WAIT} | set(found.ids) | set(state.actions["customer"].ids)
    for label, topics in sorted(parts.items()):
        members = np.flatnonzero(found.labels == label)
        by_topic = {t: [m for m in members if topic_at.get(int(m)) == t] for t in topics}
        centres = {t: int(by_topic[t][medoid([texts[m] for m in by_topic[t]], rng)]) for t in topics}
        for m in members:
            if topic_at.get(int(m)) not in by_topic:  # said under a third topic: to the part it is most like
                best = max(topics, key=lambda t: float((vectors[m] @ vectors[centres[t]].T).toarray()[0, 0]))
                by_topic[best].append(m)
        taken.discard(found.ids[label])
        new_ids = unique_ids([texts[centres[t]] for t in topics], taken)
        for k, (t, new_id) in enumerate(zip(topics, new_ids)):
            chosen = np.array(sorted(by_topic[t]), dtype=np.int64)
            index = label if k == 0 else len(ids)
            if k > 0:
                ids.append(None), says.append(None), examples.append(None), sizes.append(None)
            labels[chosen] = index
            ids[index], says[index], sizes[index] = new_id, texts[centres[t]], len(chosen)
            picked = examples_of(texts, vectors, chosen, centres[t], params.max_examples, params.examples, heard)
            examples[index] = tuple(dict.fromkeys(texts[i] for i in picked))
            topic_of[new_id] = t
    split = SpeechActions(labels, tuple(ids), tuple(says), tuple(examples), tuple(sizes), found.share_clustered)
    return split, topic_of


def topics_of_replies(state: CompileState) -> dict[int, str]:
    """Agent utterance index -> the topic the replay said it under."""
    row = {(u.interaction, u.turn): i for i, u in enumerate(state.utterances["agent"])}
    out = {}
    for (interaction, exchange), topic in topics_of_exchanges(state).items():
        index = row.get((interaction, 2 * exchange + 1))
        if index is not None:
            out[index] = topic
    return out


def topics_of_exchanges(state: CompileState) -> dict[tuple[int, int], str | None]:
    """(interaction's position in the corpus, exchange) -> the topic the replay chose the agent's reply under."""
    position = {seq.interaction: i for i, seq in enumerate(state.sequences)}
    interpreter = Interpreter(state.draft, scorers=[], fitted=fit_ruleset(state.draft, like=state.fitted))
    tracker = EstimatorTracker(interpreter)
    out = {}
    for part in state.workers.map(_topics_said, state.sequences, "replaying the corpus", tracker=tracker):
        for interaction, turn, topic in part:
            out[(position[interaction], turn)] = topic
    return out


def _topics_said(sequences, tracker: EstimatorTracker) -> list[tuple[str, int, str | None]]:
    """(interaction id, exchange, topic) of each reply in a replay of ``sequences``."""
    return [(seq.interaction, exchange.turn, topic) for seq, exchange, topic in replay(sequences, tracker)]


def _redrafted(before: CompileState, after: CompileState, topic_of_part: dict) -> RuleSet:
    """The draft with the split clusters' actions replaced by their parts, each a member and trigger of its topic."""
    known = set(after.catalogue)
    parts_by_topic: dict[str, list] = defaultdict(list)
    for action_id in after.catalogue:
        topic = topic_of_part.get(speech_id(action_id))
        if topic is not None:
            parts_by_topic[topic].append(action_id)
    # a part may keep the split cluster's id (its typical utterance gave the same slug): it belongs to its own topic
    # alone then, where it keeps its place, and is no longer in the topic the whole cluster was in
    topics = []
    for t in before.draft.topics:
        kept = lambda a, t=t: a in known and topic_of_part.get(speech_id(a), t.id) == t.id  # noqa: E731
        members = tuple(dict.fromkeys((*(a for a in t.actions if kept(a)), *parts_by_topic.get(t.id, ()))))
        triggers = tuple(dict.fromkeys((*(a for a in t.triggers if kept(a)), *parts_by_topic.get(t.id, ()))))
        topics.append(Topic(t.id, members, triggers, t.description, t.words))
    return replace(before.draft, actions=tuple(after.catalogue.values()), topics=tuple(topics))
