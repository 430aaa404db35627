"""Stage 6: what moves the topic state, by P_trans (thesis equation 4.5.3); the draft rule set.

- An action whose P_trans names a topic at theta5 triggers it -- a customer
  action only at ``theta5_customer``: a customer action is a way of saying
  something, and its cluster often holds every product's version of it
  ("tell me about london / the sahara"); the product's own words move the
  state instead (``topic_words``).  For a product's topic (not the opening
  or the closing), with the evidence a topic word needs: the lower Wilson
  bound of the P_trans must reach ``theta5_customer``.  Among a hundred
  customer clusters, a few small clusters of a question every product gets
  ("so where is that package") are answered 6 times in 6 by one product by
  chance, and as triggers they moved the state away from the product being
  talked about.  Measured on the simulated travel agent (10 folds, seed 0),
  proposed right on 79.8% of the ambiguous turns, not 79.0%; with the bound
  on the opening's and the closing's triggers too, topic state fell from 80%
  to 74% (their goodbyes, said 6 to 20 times, lost their trigger).
- An agent action of a topic triggers it unless its P_trans names another
  topic: when the agent says what is only said in one topic, the
  conversation is about that topic.  Measured on the simulated travel agent,
  P_trans alone left package answers that often end a run (before "anything
  else?" or the next package) without a trigger: topic-state accuracy 50% ->
  53% (seed 0), 43% -> 46% (seed 1).  The opening's and the closing's own
  actions trigger them whatever follows: the bike-rental fixture's overview
  ("we rent the city bike and the e-bike") is followed by the city bike's
  answers most often, and as the city bike's trigger it made "what" of
  "what bikes do you have" a city bike word (seed 4).  Measured on that
  fixture (seeds 0-5): single-product probes 85% -> 88% (seed 4: 83% ->
  100%).
- The customer's content words get the same test (:mod:`..topic_words`), and
  a topic with words is named by its most frequent one (:mod:`..topic_names`).
- ``complete_topics``: an action outside every topic cluster whose P_trans
  names a topic joins it.  With the agent's pairs the clusters hold no
  customer action, and leave out agent actions too rare to pass the Fit.
  Measured (seed 0): all actions right 61% -> 76%, clustered actions in the
  right topic 94% -> 90%.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from dataclasses import replace

from cuecard.runtime.fitting import FittedRuleSet, fit_ruleset
from cuecard.runtime.interpreter import Interpreter
from cuecard.runtime.model import MatcherSettings, RuleSet, Topic, trigger_map
from cuecard.runtime.representation import COMBINED_SHARE, embedding_representation
from cuecard.runtime.rule_index import UNKNOWN

from ..p_trans import most_likely_topic, p_trans
from ..progress import counted
from ..replay import EstimatorTracker, add_counts
from ..state import CompileState
from ..topic_names import names_from_words, phases
from ..topic_words import named_by_their_words, topic_words, wilson_lower

REPLAYS = 3  # at most; the replays stop when one changes nothing


def triggers(state: CompileState) -> CompileState:
    params, catalogue = state.params, state.catalogue
    found = [(tid, list(members)) for tid, members in state.topics.topics]
    topic_of = {aid: tid for tid, members in found for aid in members}
    triggering: dict[str, list] = defaultdict(list)
    belongs: dict[str, list] = defaultdict(list)
    phase_of = phases(found, state.sequences)
    for aid, seen in p_trans(state.sequences, topic_of).items():
        likely = most_likely_topic(seen, params.min_trigger_count)
        if likely is None:
            continue
        topic, probability = likely
        if topic_of.get(aid, topic) != topic and topic_of[aid] in phase_of:
            continue  # the opening's and the closing's own actions move the state to them, see the docstring
        if triggers_topic(catalogue[aid].role, seen, topic, topic in phase_of, params):
            triggering[topic].append(aid)
        if probability >= params.theta5 and aid not in topic_of:
            belongs[topic].append(aid)
    named = {a for listed in triggering.values() for a in listed}
    for tid, members in found:
        triggering[tid].extend(a for a in members if a not in named and catalogue[a].role == "agent")
    if params.complete_topics:
        found = [(tid, members + belongs.get(tid, [])) for tid, members in found]
    if params.replayed_triggers:
        member_of = {a: tid for tid, members in found for a in members}
        agent_turns = [(ex.agent, ex.reply) for seq in state.sequences for ex in seq.exchanges if ex.agent]
        named_by = named_by_their_words(
            agent_turns,
            member_of,
            theta5=params.theta5,
            min_count=params.min_trigger_count,
            specific=params.theta5_customer,
        )
        for tid, members in found:
            members.extend(named_by.get(tid, ()))
            triggering[tid].extend(named_by.get(tid, ()))
    phase_of = phases(found, state.sequences)
    # the opening's and the closing's own members, as the topic clustering found them, said mostly at their end of
    # the interactions (see said_under)
    clustered = [a for tid, members in state.topics.topics if tid in phase_of for a in members]
    phase_members = frozenset(phases([(a, [a]) for a in clustered], state.sequences))
    words = _words(state, triggering, phase_of)
    fitted = state.fitted
    for _ in range(REPLAYS if params.replayed_triggers else 0):
        # each replay's new triggers give the words more turns to count, which move the next replay's state
        draft = _draft(state, found, triggering, words)
        fitted = fit_ruleset(draft, like=fitted, reusable=True)
        said = said_under(draft, state.sequences, params, phase_members, fitted=fitted, workers=state.workers)
        if not said:
            break
        moved = {a for listed in said.values() for a in listed}  # those under None leave their topic
        for tid, members in found:
            members[:] = [a for a in members if a not in moved] + said.get(tid, [])
            triggering[tid] = [a for a in triggering[tid] if a not in moved] + said.get(tid, [])
        words = _words(state, triggering, phase_of)
    phase_of = phases(found, state.sequences)
    words = {tid: listed for tid, listed in words.items() if tid not in phase_of}
    texts = (ex.text for seq in state.sequences for ex in seq.exchanges if ex.text)
    names = names_from_words([tid for tid, _ in found], words, phase_of, texts)
    return replace(state, draft=_draft(state, found, triggering, words, names), fitted=fitted)


def triggers_topic(role: str, seen, topic: str, phase: bool, params) -> bool:
    """Does an action of ``role`` whose P_trans counts are ``seen`` trigger ``topic`` (its most likely one)?

    >>> from collections import Counter
    >>> from cuecard.compiler.params import CompileParams
    >>> params = CompileParams()
    >>> triggers_topic("agent", Counter(london=4, desert=2), "london", False, params)
    True
    >>> triggers_topic("customer", Counter(london=6), "london", False, params)  # 6 in 6: a chance, among 100 clusters
    False
    >>> triggers_topic("customer", Counter(london=12), "london", False, params)
    True
    >>> triggers_topic("customer", Counter(closing=6), "closing", True, params)
    True
    """
    share = seen[topic] / sum(seen.values())
    if role != "customer":
        return share >= params.theta5
    if phase:
        return share >= params.theta5_customer
    return wilson_lower(seen[topic], sum(seen.values())) >= params.theta5_customer


def _words(state: CompileState, triggering: dict, phase_of: dict) -> dict:
    """The customer's topic words, by P_trans on the agent triggers' topics (none when ``topic_words`` is off).

    The opening and the closing (``phase_of``) get none: they are where the
    interaction is, not what it is about, and their words ("hi", "sure",
    "help", "over", "see") are everyday words that recognition noise is full
    of; their triggers (greetings, goodbyes, the agent's offers) move the
    state to them.  Nor do turns answered by a move to them count for or
    against a product's word, unless they are nearly all of its turns
    ("thanks"): "i'll take the canon" ends the interaction and names the
    canon, and the camera shop's canon, bought in a reply the topic
    clustering put in the closing, had no word, "canon" being said half the
    time before the canon's answers and half before the closing's (see
    :func:`~..topic_words.topic_words` for the measured shares).
    """
    params, catalogue = state.params, state.catalogue
    if not params.topic_words:
        return {}
    role_of = {aid: action.role for aid, action in catalogue.items()}
    moves_to = trigger_map([Topic(tid, triggers=tuple(listed)) for tid, listed in triggering.items()], role_of, "agent")
    # only utterances the matcher places count, as at run time: recognition noise is made of the corpus's words too
    turns = [
        (ex.text, ex.agent, ex.customer) for seq in state.sequences for ex in seq.exchanges if ex.customer != UNKNOWN
    ]
    return topic_words(
        turns,
        moves_to,
        theta5=params.theta5,
        min_count=params.min_trigger_count,
        theta5_action=params.theta5_customer,
        aside=frozenset(phase_of),
        odds=params.word_odds,
    )


def _draft(state: CompileState, found, triggering, words, names=None) -> RuleSet:
    names = names or {tid: tid for tid, _ in found}
    order = {aid: i for i, aid in enumerate(state.catalogue)}
    topics = tuple(
        Topic(
            names[tid],
            tuple(members),
            tuple(sorted(triggering.get(tid, ()), key=order.__getitem__)),
            words=words.get(tid, ()),
        )
        for tid, members in found
    )
    # the runtime matches as the compiler clustered: with its vectors, and an utterance the compiler would have left
    # unclustered (farther than max_assign_distance from every centroid) is one the runtime does not place.  At the
    # runtime's default threshold (0.25) 71% of the simulated travel agent's recognition nonsense was placed (seed 1),
    # and its words moved the topic; at 0.4, 24%, and 12% of the utterances with minor errors were not placed.
    chosen = state.params.representation
    matcher = MatcherSettings(
        threshold=round(1 - state.params.speech.max_assign_distance, 4),
        keyword_weight=state.params.keyword_weight,
        representation=embedding_representation() if chosen != "ngram" else None,
        embedding_share=COMBINED_SHARE if chosen == "ngram+embedding" else 1.0,
    )
    return RuleSet(name=state.name, actions=tuple(state.catalogue.values()), topics=topics, matcher=matcher)


def said_under(
    draft: RuleSet,
    sequences,
    params,
    stay: frozenset = frozenset(),
    fitted: FittedRuleSet | None = None,
    workers=None,
) -> dict[str | None, list]:
    """Agent actions that the replay, as the runtime would run it, says mostly in a topic they are not members of.

    An action counts for topic t when at least ``theta5`` of its occurrences
    (and ``min_trigger_count`` of them) are replies chosen while the state is
    t.  A product's introduction is the case in point: it follows the
    customer naming the product, and its P_trans is split, since the next
    agent action is as often the next product's or the closing's as the
    product's own.  A member of another topic moves (co-occurrence put one
    product's answer among another's now and then); a member said mostly in
    its own topic stays.

    Under ``None``: members said in every topic, whose occurrences in other
    topics are ``theta5`` or more of those in any topic ("is there anything
    else you would like to know", said after each product's answers).  Their
    co-occurrence placed them in one topic, and there they would move the
    state to it each time the agent says them: they leave it.  An occurrence
    under a state the action itself set (by an earlier occurrence in the
    interaction, nothing having moved it since) does not count: as a trigger,
    such an action keeps the state in its own topic until it is said again,
    and would seem said there.

    The actions in ``stay`` stay: the opening's and the closing's members as
    the topic clustering found them, said mostly at their end of the
    interactions, which move the state to their phase whatever was talked
    about before (see the module's docstring).  A goodbye follows the last
    product's answers, so the replay says it under that product.  (A
    package's price, clustered with the travel agent's closing as the last
    answer before it, is said earlier as often: it moves.)  At 5,000 simulated
    camera-shop interactions (seed 0) the closings said at each camera moved
    into that camera's topic, whose state then stayed set through the
    closing; the next replay said the other cameras' answers there too, and
    one topic held all three cameras (the same corpus keeps them apart with
    the phases fixed).

    ``fitted``: the draft's fit, where the caller has it (:func:`~cuecard.runtime.fitting.fit_ruleset`);
    ``workers``: where the interactions are replayed (:mod:`..workers`; default here).
    """
    member_of = {a: t.id for t in draft.topics for a in t.actions}
    tracker = EstimatorTracker(Interpreter(draft, scorers=[], fitted=fitted))
    if workers is not None and workers.partitioned:
        said, unset = defaultdict(Counter), defaultdict(Counter)
        for part_said, part_unset in workers.map(_said, sequences, "replaying the corpus", tracker=tracker):
            add_counts(said, part_said)
            add_counts(unset, part_unset)
    else:
        said, unset = _said(sequences, tracker)
    out: dict[str | None, list] = defaultdict(list)
    for action, seen in said.items():
        if draft.action(action).role != "agent" or action in stay:
            continue
        total = sum(seen.values())
        likely = most_likely_topic(seen, params.min_trigger_count)
        if likely is not None and seen[likely[0]] / total >= params.theta5 and member_of.get(action) != likely[0]:
            out[likely[0]].append(action)
            continue
        home, under = member_of.get(action), unset.get(action, Counter())
        in_topics = sum(under.values()) - under[None]
        if home is not None and in_topics >= params.min_trigger_count:
            if (in_topics - under[home]) / in_topics >= params.theta5:
                out[None].append(action)
    return out


def _said(sequences, tracker: EstimatorTracker) -> tuple[dict[str, Counter], dict[str, Counter]]:
    """Agent action -> how often the replay chose it under each topic; and the same without the occurrences under
    a state that an earlier occurrence of the action set."""
    said: dict[str, Counter] = defaultdict(Counter)
    unset: dict[str, Counter] = defaultdict(Counter)
    for seq in counted(sequences, "replaying the corpus"):
        topic, set_by = None, None
        for exchange in seq.exchanges:
            heard = tracker.heard(topic, exchange)
            if heard != topic:
                set_by = None
            if exchange.agent is not None:
                said[exchange.agent][heard] += 1
                if set_by != exchange.agent:
                    unset[exchange.agent][heard] += 1
            topic = tracker.replied(heard, exchange)
            if topic != heard:
                set_by = exchange.agent
    return said, unset
