"""Stage 9: the rules, counted by replaying the corpus through the runtime's own topic estimator.

For each customer action (and ``<silence>``, ``<unknown>``) the most frequent
reply becomes a rule (pairs seen once pruned); under each topic where the
most frequent reply differs, a rule conditioned on the topic.  Then the rule
set keeps only what its rules use, and only examples consistent with its
matcher (:mod:`..example_cleaning`).

The rules are counted in hindsight: when the agent's reply is an action of a
topic, the turn was about that topic whatever the estimator said.  The
runtime still estimates the topic as it goes; this only keeps the
estimator's mistakes out of what the rules learn.  Measured
(benchmarks/compile_quality.py): ambiguous actions with per-topic rules 15 ->
20 (seed 0) and 17 -> 25 (seed 1), the share of those rules giving the
topic's own answer 60% -> 70% and 54% -> 67%; oracle-topic on ambiguous turns
31% -> 35%.

With ``count_as="heard"`` (a departure for human corpora) a training turn counts under the customer action the
rule set's own matcher places it on rather than its speech cluster: the runtime applies the rules to what the
matcher makes of a turn, and on long, varied human turns the two often differ (:func:`..replay.heard_sequences`).

So a topic's rule says one of the topic's own actions, or there is none (the
rule without the topic answers).  With ``topic_rule_check`` (a departure for
human corpora) it is also kept only where, replayed without hindsight, under
the state the runtime would have estimated, its answer was said more often
than the rule without the topic's.  In hindsight every product's answer
counts under its product, and what is left under another topic for a
product question is what was said there without being any topic's: on the
bike-rental fixture (seed 2), where the state was still the opening when
the customer asked "what does that one cost per day" (the city bike's
introduction moved nothing), the topic rule said a cluster of recognition
nonsense ("other over we here", support 11).  Measured on that fixture
(seeds 0-5): single-product probes 58% -> 88% (rules 152 -> 105).
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import replace

from scipy import sparse

from cuecard.runtime.fitting import fit_ruleset
from cuecard.runtime.interpreter import Interpreter
from cuecard.runtime.model import Condition, Effect, Rule, RuleSet, Topic
from cuecard.runtime.rule_index import SILENCE, UNKNOWN, customer_key
from cuecard.runtime.text import stem_word
from cuecard.runtime.vectorizer import UtteranceVectorizer

from ..after_choice import product_choices
from ..answer_families import answer_families
from ..example_cleaning import clean_examples
from ..replay import EstimatorTracker, RuleChoice, decide, heard_sequences, replies_counted
from ..reply_model import ReplyModel
from ..rule_use import undecided
from ..state import CompileState

UNDECIDED_BELOW = 2.5  # times min_support: a rule on a topic seen this often stays though no replayed turn needs it


def rules(state: CompileState) -> CompileState:
    draft, params = state.draft, state.params
    members = {a: t.id for t in draft.topics for a in t.actions}
    interpreter = Interpreter(draft, scorers=[], fitted=fit_ruleset(draft, like=state.fitted))
    tracker = EstimatorTracker(interpreter, hindsight=members)
    sequences = state.sequences
    if params.count_as == "heard":
        sequences = heard_sequences(sequences, interpreter, UNKNOWN)
    counts = replies_counted(state.workers, sequences, tracker, evidence=params.evidence)
    model = ReplyModel.fit(counts.by_topic, answer_contexts(state), members) if params.rules == "smoothed" else None
    found = []
    families = None
    if params.answer_families:
        agents = [a for a in draft.actions if a.role == "agent"]
        families = answer_families(agents, members, params.family_distance)
    # the replies under the topic the runtime would have been in (no hindsight): what a topic's rule must beat
    as_heard = None
    if params.topic_rule_check:
        as_heard = replies_counted(state.workers, sequences, EstimatorTracker(interpreter)).by_topic
    keys = [a.id for a in draft.actions if a.role == "customer"] + [SILENCE, UNKNOWN]
    for key in keys:
        base = decide(counts.overall.get(key, {}), params, families)
        if base is None and model is not None:
            base = _anywhere(model, key, params)
        if base is not None:
            found.append(_rule(key, None, base, counts.evidence[key]))
        for topic in [t.id for t in draft.topics]:
            if model is None:
                choice = decide(counts.by_topic.get((key, topic), {}), params, families)
            else:
                choice = _smoothed(model, key, topic, params)
            if choice is None or (base is not None and _same(model, choice.action, base.action)):
                # the rule without the topic says it; for a plugin the topic may have answers of its own to list
                widen = params.plugin_alternatives and model is not None and base is not None
                choice = topic_rule_for_plugin(model, key, topic, choice, base, params) if widen else None
            elif as_heard is not None and base is not None:
                if not _said_more(as_heard.get((key, topic), {}), choice.action, base.action, families):
                    choice = None
            if choice is not None:
                evidence = counts.evidence_by_topic.get((key, topic)) or counts.evidence[key]
                found.append(_rule(key, topic, choice, evidence))
    if params.after_rules:
        found = _with_after_rules(found, counts, params, families)
    ruleset = _trimmed(draft, in_topic_blocks(found, [t.id for t in draft.topics]))
    if params.drop_undecided:
        dropped = set(undecided(ruleset, state.sequences, below=UNDECIDED_BELOW * params.min_support))
        ruleset = replace(ruleset, rules=tuple(r for i, r in enumerate(ruleset.rules) if i not in dropped))
    return replace(state, ruleset=ruleset)


def in_topic_blocks(rules, topics) -> tuple[Rule, ...]:
    """The rules without a topic first, then each topic's rules, the topics in their order, each block in the order
    the rules were made: the file reads as one table per topic (thesis Table 4.5).

    The order decides only between equally specific rules that can both hold, and a topic's rules hold under that
    topic alone; the rules on the previous action, as specific as a topic's, stay before them (see
    :func:`_with_after_rules`).
    """
    block = {t: k for k, t in enumerate(topics, start=1)}
    keyed = [
        (block.get(r.condition("topic").value, len(block) + 1) if r.condition("topic") else 0, i, r)
        for i, r in enumerate(rules)
    ]
    return tuple(r for _, _, r in sorted(keyed, key=lambda x: (x[0], x[1])))


def _said_more(seen, action: str, other: str, families=None) -> bool:
    """Was ``action`` the reply more often than ``other`` in ``seen`` (a family's members counted as one)?"""
    families = families or {}

    def times(a: str) -> int:
        family = families.get(a, a)
        return sum(n for b, n in seen.items() if families.get(b, b) == family)

    return times(action) > times(other)


def _with_after_rules(found: list[Rule], counts, params, families=None) -> list[Rule]:
    """``found`` and, after each customer action's rule without a topic, its rules conditioned on the agent's
    previous action: where the replies counted after that action chose another answer (``decide``).

    In a human corpus the same "yes", "no" or "okay" answers whatever the agent asked last ("shall I book
    it?", "anything else?"), and the topics, which group what is talked about, do not hold that.  Placed before
    the topic's rules, which are as specific: after that action, the previous action decides.  A rule is kept
    only after an action some rule says, so that the robot (and an evaluation placing recorded replies among
    the rule set's actions) can have said it.
    """
    base = {customer_key(r): r.says for r in found if r.condition("topic") is None}
    product = product_choices(counts, params, families) if params.after_choice == "product" else None
    candidates = []
    for (key, previous), seen in counts.by_previous.items():
        if product is not None:
            choice = product.get((key, previous))
        else:
            choice = decide(seen, params, families) if previous is not None else None
        if choice is not None and choice.action != base.get(key):
            evidence = counts.evidence_by_previous.get((key, previous)) or counts.evidence[key]
            candidates.append(_rule(key, None, choice, evidence, after=previous))
    said = {r.says for r in found}
    while True:  # dropping a rule may leave another after an action nothing says any more
        kept = [r for r in candidates if r.condition("after").value in said | {c.says for c in candidates}]
        if len(kept) == len(candidates):
            break
        candidates = kept
    after: dict = {}
    for rule in candidates:
        after.setdefault(customer_key(rule), []).append(rule)
    out = []
    for rule in found:  # before the first topic rule of their customer action: the base rule, if any, stays first
        if rule.condition("topic") is not None:
            out.extend(after.pop(customer_key(rule), []))
        out.append(rule)
        if rule.condition("topic") is None:
            out.extend(after.pop(customer_key(rule), []))
    for rules in after.values():  # customer actions answered only after some action
        out.extend(rules)
    return out


def answer_contexts(state: CompileState) -> dict:
    """Agent action -> what it answers: the sum of the customer utterances it replied to, delexicalised.

    The customer's topic words read as one placeholder ("tell me about
    <topic>"), so the introductions of two products answer the same thing
    although no customer speech cluster was answered by both.
    """
    masked = frozenset(stem_word(w) for t in state.draft.topics for w in t.words)
    vectorizer = UtteranceVectorizer(keyword_weight=state.params.keyword_weight, masked=masked)
    vectorizer.fit(u.text for u in state.utterances["customer"])
    rows: dict[str, list] = defaultdict(list)
    for seq in state.sequences:
        for ex in seq.exchanges:
            if ex.agent is not None and ex.text and ex.customer != UNKNOWN:
                rows[ex.agent].append(ex.text)
    return {agent: sparse.csr_matrix(vectorizer.transform(texts).sum(axis=0)) for agent, texts in rows.items()}


def _same(model: ReplyModel | None, a: str, b: str) -> bool:
    """Would a rule saying ``a`` say what the rule saying ``b`` says?  (Then the topic's rule is not written.)"""
    return a == b or (model is not None and model.same_answer(a, b))


def _anywhere(model: ReplyModel, key: str, params) -> RuleChoice | None:
    """The reply model's choice whatever the topic, for a customer action no reply was seen twice for."""
    found = model.best_anywhere(key, min_said=params.min_support)
    if found is None or found[2] < params.min_support:
        return None
    return RuleChoice(found[0], int(round(found[2])), round(found[1], 4), ())


def _smoothed(model: ReplyModel, key: str, topic: str, params) -> RuleChoice | None:
    """The reply model's choice, when it rests on enough: the customer action answered so (or by siblings of the
    answer) ``min_support`` times and at least ``min_alternative`` as often as by its best-evidenced answer, the
    answer said in the topic ``min_support`` times, and a member of the topic."""
    k = 1 + max(params.max_alternatives, params.plugin_alternatives)
    ranked = model.best(key, topic, k=k, min_said=params.min_support, min_share=params.min_alternative)
    if not ranked:
        return None
    action, probability, evidence, said = ranked[0]
    if evidence < params.min_support or said < params.min_support:
        return None
    if model.member(action) != topic:
        return None  # a topic's rule says what is said in the topic (see the module docstring)
    alternatives = [
        (a, round(p, 4)) for a, p, _, _ in ranked[1 : 1 + params.max_alternatives] if p >= params.min_alternative
    ]
    if params.plugin_alternatives:
        probability, alternatives = _with_extras(model, key, topic, action, probability, alternatives, params)
    alternatives = tuple(alternatives)
    return RuleChoice(action, int(round(evidence)), round(probability, 4), alternatives)


def topic_rule_for_plugin(model: ReplyModel, key: str, topic: str, choice: RuleChoice | None, base: RuleChoice, params):
    """For a scoring plugin: the topic's rule where the rule without the topic says what it would say, when the
    topic has answers of its own beside it for the plugin to choose from (None: it has none).

    Without it, a customer action whose usual answer is the same in every
    camera's topic had one rule, whose alternatives, counted over all topics,
    were the frequent answers of any camera; the memory-dependent phrasings
    of the camera talked about were rarely among them (and silence, answered
    by waiting in every topic, never listed a camera's introductions).
    """
    # the answers counted over every topic stand beside the topic's own where they are usual answers, not rare ones
    usual = tuple((a, p) for a, p in base.alternatives[: params.max_alternatives] if p >= params.min_alternative)
    own = choice or RuleChoice(base.action, base.support, base.probability, usual)
    if choice is None:
        probability, alternatives = _with_extras(
            model, key, topic, own.action, own.probability, list(own.alternatives), params
        )
        own = RuleChoice(own.action, own.support, probability, tuple(alternatives))
    offered = {own.action} | {a for a, _ in own.alternatives}
    if offered <= {base.action} | {a for a, _ in base.alternatives}:
        return None
    return own


def _with_extras(model: ReplyModel, key: str, topic: str, action: str, probability: float, alternatives, params):
    """The rule's answer and alternatives with up to ``plugin_alternatives`` of the topic's rarer answers added."""
    # however rarely said beside the usual answer (a memory-dependent answer is said for one customer type in
    # ten): the plugin, not the share, decides whether it fits; still said in the topic, and of the topic
    k = 1 + max(params.max_alternatives, params.plugin_alternatives)
    wide = model.best(key, topic, k=1 + k + params.plugin_alternatives, min_said=params.min_support)
    listed = {action} | {a for a, _ in alternatives}
    # on the rule's own scale (the wide ranking normalises over more answers), never above the rule's answer
    scale = probability / next((p for a, p, _, _ in wide if a == action), probability)
    extra = [
        (a, p * scale)
        for a, p, _, _ in wide
        if a not in listed and 0 < p * scale <= probability and model.member(a) == topic
    ]
    alternatives = list(alternatives) + extra[: max(0, params.plugin_alternatives - len(alternatives))]
    # the numbers beside the rule still add up to at most 1 (lint CC502)
    total = probability + sum(p for _, p in alternatives)
    if total > 1:
        probability = probability / total
        alternatives = [(a, p / total) for a, p in alternatives]
    return round(probability, 4), [(a, round(p, 4)) for a, p in alternatives]


def _rule(key: str, topic: str | None, choice: RuleChoice, evidence, after: str | None = None) -> Rule:
    if key == SILENCE:
        conditions = [Condition("silence")]
    elif key == UNKNOWN:
        conditions = [Condition("unknown")]
    else:
        conditions = [Condition("customer", key)]
    if topic is not None:
        conditions.append(Condition("topic", topic))
    if after is not None:
        conditions.append(Condition("after", after))
    return Rule(
        tuple(conditions),
        (Effect("say", choice.action),),
        support=choice.support,
        probability=choice.probability,
        alternatives=choice.alternatives,
        source="compiled",
        evidence=tuple(evidence),
    )


def _trimmed(draft: RuleSet, rules) -> RuleSet:
    """Keep only what the rules use, so the file is lint-clean and readable."""
    said = {r.says for r in rules} | {a for r in rules for a, _ in r.alternatives}
    heard = {c.value for r in rules for c in r.conditions if c.kind == "customer"}
    keep = [
        a for a in draft.actions if (a.role == "agent" and a.id in said) or (a.role == "customer" and a.id in heard)
    ]
    kept_ids = {a.id for a in keep}
    keep = clean_examples(keep, draft.matcher)
    topics = []
    for t in draft.topics:
        triggers = tuple(a for a in t.triggers if a in kept_ids)
        if triggers or t.words:
            topics.append(Topic(t.id, tuple(a for a in t.actions if a in kept_ids), triggers, words=t.words))
    topic_ids = {t.id for t in topics}
    rules = tuple(r for r in rules if not r.condition("topic") or r.condition("topic").value in topic_ids)
    return RuleSet(name=draft.name, actions=tuple(keep), topics=tuple(topics), rules=rules, matcher=draft.matcher)
