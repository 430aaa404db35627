"""Stage 6: what moves the topic state, by P_trans (thesis equation 4.5.3); the draft rule set.

- An action whose P_trans names a topic at theta5 triggers it -- a customer
  action only at ``theta5_customer``: a customer action is a way of saying
  something, and its cluster often holds every product's version of it
  ("tell me about london / the sahara"); the product's own words move the
  state instead (``topic_words``).
- An agent action of a topic triggers it unless its P_trans names another
  topic: when the agent says what is only said in one topic, the
  conversation is about that topic.  Measured on the simulated travel agent,
  P_trans alone left package answers that often end a run (before "anything
  else?" or the next package) without a trigger: topic-state accuracy 50% ->
  53% (seed 0), 43% -> 46% (seed 1).
- The customer's content words get the same test (:mod:`..topic_words`), and
  a topic with words is named by its most frequent one (:mod:`..topic_names`).
- ``complete_topics``: an action outside every topic cluster whose P_trans
  names a topic joins it.  With the agent's pairs the clusters hold no
  customer action, and leave out agent actions too rare to pass the Fit.
  Measured (seed 0): all actions right 61% -> 76%, clustered actions in the
  right topic 94% -> 90%.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import replace

from cuecard.runtime.model import MatcherSettings, RuleSet, Topic, trigger_map

from ..p_trans import most_likely_topic, p_trans
from ..state import CompileState
from ..topic_names import names_from_words
from ..topic_words import topic_words


def triggers(state: CompileState) -> CompileState:
    params, catalogue = state.params, state.catalogue
    found = state.topics.topics
    topic_of = {aid: tid for tid, members in found for aid in members}
    triggering: dict[str, list] = defaultdict(list)
    belongs: dict[str, list] = defaultdict(list)
    for aid, seen in p_trans(state.sequences, topic_of).items():
        likely = most_likely_topic(seen, params.min_trigger_count)
        if likely is None:
            continue
        topic, probability = likely
        threshold = params.theta5_customer if catalogue[aid].role == "customer" else params.theta5
        if probability >= threshold:
            triggering[topic].append(aid)
        if probability >= params.theta5 and aid not in topic_of:
            belongs[topic].append(aid)
    named = {a for listed in triggering.values() for a in listed}
    for tid, members in found:
        triggering[tid].extend(a for a in members if a not in named and catalogue[a].role == "agent")
    words = {}
    if params.topic_words:
        role_of = {aid: action.role for aid, action in catalogue.items()}
        moves_to = trigger_map(
            [Topic(tid, triggers=tuple(listed)) for tid, listed in triggering.items()], role_of, "agent"
        )
        customer_turns = [(ex.text, ex.agent) for seq in state.sequences for ex in seq.exchanges]
        words = topic_words(customer_turns, moves_to, theta5=params.theta5, min_count=params.min_trigger_count)
    names = names_from_words([tid for tid, _ in found], words)
    if params.complete_topics:
        found = [(tid, tuple(members) + tuple(belongs.get(tid, ()))) for tid, members in found]
    order = {aid: i for i, aid in enumerate(catalogue)}
    topics = tuple(
        Topic(
            names[tid],
            tuple(members),
            tuple(sorted(triggering.get(tid, ()), key=order.__getitem__)),
            words=words.get(tid, ()),
        )
        for tid, members in found
    )
    # the runtime matches with the vectors the compiler clustered with
    draft = RuleSet(
        name=state.name,
        actions=tuple(catalogue.values()),
        topics=topics,
        matcher=MatcherSettings(keyword_weight=params.keyword_weight),
    )
    return replace(state, draft=draft)
