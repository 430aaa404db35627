"""The compiler: runs the stages in order, corpus -> rule set.

    turns      normalise turn taking (merge runs, explicit yields)
    vectors    stem n-grams + keywords, per role (the runtime's vectorizer)
    actions    speech clustering per role, medoids, readable ids
    sequences  each interaction as action ids, agent location folded in
    topics     support matrix, topic clustering (theta1..theta4)
    triggers   P_trans with theta5 for actions and for the customer's words;
               the runtime's topic estimator refit on them
    rules      argmax P(agent | customer, topic), pairs seen once pruned, fallbacks

Every stage is a function of plain data; ``compile_corpus`` times each one.
The compiler reads ``id``, ``speaker``, ``text`` and ``location`` only: gold
labels never reach it (``strip_gold`` is applied first, and a test proves the
output does not change when gold is removed from the corpus).
"""

from __future__ import annotations

import hashlib
import json
import re
import time
import tracemalloc
from collections import Counter, defaultdict
from dataclasses import dataclass, field

import numpy as np

from cuecard.runtime.interpreter import Interpreter, fit_matcher
from cuecard.runtime.model import Action, Condition, Effect, MatcherSettings, Rule, RuleSet, Topic
from cuecard.runtime.vectorizer import FUNCTION_WORDS, UtteranceVectorizer

from .corpus import interaction_to_record, strip_gold
from .params import CompileParams, SpeechClusteringParams, TopicParams  # noqa: F401 (re-exported)
from .speech_clustering import UNCLUSTERED, cluster_speech
from .topic_words import topic_words
from .topics import cluster_topics
from .turns import normalise_turns
from .typical import medoid, representative, unique_ids

SILENCE, UNKNOWN = "<silence>", "<unknown>"
AT = "-at-"


@dataclass
class StageTiming:
    name: str
    seconds: float
    peak_mib: float
    summary: str = ""


@dataclass
class CompileReport:
    stages: list = field(default_factory=list)
    counts: dict = field(default_factory=dict)
    topics: list = field(default_factory=list)  # (topic id, most typical actions)
    # what the stages made, for evaluation and debugging: turns, utterances, actions, sequences, topics found
    artifacts: dict = field(default_factory=dict, repr=False)


@dataclass(frozen=True)
class _RoleActions:
    labels: np.ndarray  # per utterance: cluster index or UNCLUSTERED
    ids: list  # per cluster
    says: list
    examples: list  # per cluster: list of utterance texts
    sizes: list
    share: float
    n_clusters_raw: int


def corpus_checksum(interactions) -> str:
    """SHA-256 of what the compiler reads (gold excluded), so stripping gold keeps it."""
    digest = hashlib.sha256()
    for interaction in interactions:
        digest.update(json.dumps(interaction_to_record(interaction, with_gold=False), sort_keys=True).encode())
        digest.update(b"\n")
    return digest.hexdigest()


class _Stages:
    """Times each stage and records peak memory (tracemalloc: Python allocations incl. numpy)."""

    def __init__(self, report: CompileReport, progress):
        self.report, self.progress = report, progress

    def run(self, name, fn, *args):
        self.progress(f"{name} ...")
        tracemalloc.start()
        start = time.perf_counter()
        result = fn(*args)
        seconds = time.perf_counter() - start
        peak = tracemalloc.get_traced_memory()[1] / 2**20
        tracemalloc.stop()
        timing = StageTiming(name, seconds, peak)
        self.report.stages.append(timing)
        return result, timing


def compile_corpus(interactions, params: CompileParams = CompileParams(), *, name: str = "compiled", corpus: str = "",
                   progress=lambda message: None) -> tuple[RuleSet, CompileReport]:
    """Compile interactions into a rule set; returns it and a report of every stage."""
    report = CompileReport()
    stages = _Stages(report, progress)
    raw = [strip_gold(i) for i in interactions]
    turns, t = stages.run("turns", lambda: [normalise_turns(i) for i in raw])
    t.summary = f"{len(turns)} interactions, {sum(len(i.turns) for i in turns) // 2} turns"
    utterances = {role: [(i, k, turn.text) for i, inter in enumerate(turns) for k, turn in enumerate(inter.turns)
                         if turn.speaker == role and turn.text] for role in ("customer", "agent")}
    vectors, t = stages.run("vectors", _vectorize, utterances, params.keyword_weight)
    t.summary = ", ".join(f"{r}: {m.shape[0]} utterances x {m.shape[1]} features" for r, (_, m) in vectors.items())
    taken: set[str] = {"wait"}
    actions = {}
    for role in ("customer", "agent"):
        actions[role], t = stages.run(f"actions ({role})", _actions, utterances[role], vectors[role][1], params, taken)
        t.summary = f"{len(actions[role].ids)} clusters, {100 * actions[role].share:.0f}% of utterances clustered"
    sequences, t = stages.run("sequences", _sequences, turns, utterances, actions)
    t.summary = f"{sum(len(s) for s in sequences)} actions in sequence"
    catalogue = _catalogue(actions, sequences)
    topic_result, t = stages.run("topics", _topics, sequences, catalogue, len(turns), params, utterances, actions)
    t.summary = f"{len(topic_result[0])} topics after {topic_result[1].iterations} iterations ({'cycle' if topic_result[1].converged else 'max iterations'})"
    draft, t = stages.run("triggers", _triggers, sequences, catalogue, topic_result[0], params, name)
    t.summary = f"{sum(len(x.triggers) for x in draft.topics)} topic triggers, {sum(len(x.words) for x in draft.topics)} topic words"
    ruleset, t = stages.run("rules", _rules, draft, turns, sequences, params)
    t.summary = f"{len(ruleset.rules)} rules"
    checksum = corpus_checksum(raw)
    report.counts = {
        "interactions": len(turns),
        "turns": sum(len(i.turns) for i in turns) // 2,
        "customer_clusters": len(actions["customer"].ids),
        "agent_clusters": len(actions["agent"].ids),
        "customer_clustered": round(actions["customer"].share, 4),
        "agent_clustered": round(actions["agent"].share, 4),
        "topics": len(ruleset.topics),
        "rules": len(ruleset.rules),
    }
    report.topics = [(t.id, list(t.actions[:4])) for t in ruleset.topics]
    report.artifacts = {"turns": turns, "utterances": utterances, "actions": actions, "sequences": sequences,
                        "topics_found": [(t.id, list(t.actions)) for t in draft.topics]}  # named as in the rule set
    compiled = {"corpus": corpus, "corpus_sha256": checksum, "params": params.as_dict(), "counts": report.counts}
    locations = tuple(dict.fromkeys(a.location for a in ruleset.actions if a.location))  # in order of first use
    ruleset = RuleSet(name=ruleset.name, description=f"Compiled by cuecard from {corpus or 'a corpus'}.", actions=ruleset.actions,
                      topics=ruleset.topics, rules=ruleset.rules, matcher=ruleset.matcher, locations=locations, compiled=tuple(compiled.items()))
    return ruleset, report


# -- stages -----------------------------------------------------------------------


def _vectorize(utterances, keyword_weight):
    out = {}
    for role, items in utterances.items():
        vectorizer = UtteranceVectorizer(keyword_weight=keyword_weight)
        out[role] = (vectorizer, vectorizer.fit_transform([text for _, _, text in items]))
    return out


def _actions(items, vectors, params: CompileParams, taken: set) -> _RoleActions:
    texts = [text for _, _, text in items]
    clusters = cluster_speech(vectors, params.speech)
    labels = clusters.labels
    order = sorted(range(clusters.n_clusters), key=lambda k: (-int((labels == k).sum()), k))
    relabel = np.full(clusters.n_clusters + 1, UNCLUSTERED, dtype=np.int64)
    relabel[np.array(order, dtype=np.int64)] = np.arange(len(order))
    labels = np.where(labels >= 0, relabel[np.maximum(labels, 0)], UNCLUSTERED)
    says, examples, sizes = [], [], []
    rng = np.random.default_rng(params.speech.seed)
    for k in range(len(order)):
        members = np.flatnonzero(labels == k)
        centre = int(members[medoid([texts[i] for i in members], rng)])
        says.append(texts[centre])
        picked = representative(vectors, members, centre, params.max_examples)
        examples.append(list(dict.fromkeys(texts[i] for i in picked)))
        sizes.append(len(members))
    ids = unique_ids(says, taken)
    return _RoleActions(labels, ids, says, examples, sizes, clusters.share_clustered, clusters.n_clusters)


def _sequences(turns, utterances, actions):
    """Per interaction: list of (customer key, agent action id, customer text, turn index)."""
    lookup = {}
    for role in ("customer", "agent"):
        for (i, k, _), label in zip(utterances[role], actions[role].labels):
            lookup[(i, k)] = actions[role].ids[label] if label >= 0 else None
    out = []
    for i, inter in enumerate(turns):
        pairs = []
        for k in range(0, len(inter.turns) - 1, 2):
            c, a = inter.turns[k], inter.turns[k + 1]
            key = SILENCE if c.is_yield else (lookup.get((i, k)) or UNKNOWN)
            agent = ("wait" if a.is_yield else lookup.get((i, k + 1)))
            if agent is not None and a.location:
                agent = f"{agent}{AT}{a.location}"  # thesis 2.5.3: speech cluster + location = action
            pairs.append((key, agent, c.text, k // 2))
        out.append(pairs)
    return out


def _catalogue(actions, sequences):
    """Every action that will appear in the rule set, by id (agent ids with their location)."""
    cat = {}
    for role in ("customer", "agent"):
        ra = actions[role]
        for aid, says, examples, size in zip(ra.ids, ra.says, ra.examples, ra.sizes):
            cat[aid] = Action(aid, role, says, tuple(examples), size)
    located = {}
    for pairs in sequences:
        for _, agent, _, _ in pairs:
            if agent and AT in agent:
                located[agent] = None
    for combined in located:
        base, location = combined.rsplit(AT, 1)
        source = cat.get(base) or Action("wait", "agent", "", (), None)
        cat[combined] = Action(combined, "agent", source.says, source.examples, source.size, "wait" if base == "wait" else None, location)
    cat.setdefault("wait", Action("wait", "agent", "", (), None, "wait"))
    return cat


def _topics(sequences, catalogue, n_interactions, params: CompileParams, utterances, actions):
    index = {aid: i for i, aid in enumerate(catalogue)}
    ids = list(catalogue)
    seqs = []
    for pairs in sequences:
        seq = []
        for key, agent, _, _ in pairs:
            for token in (key, agent):
                if token in index:
                    seq.append(index[token])
        seqs.append(seq)
    result = cluster_topics(seqs, len(ids), n_interactions, params.topics, [catalogue[a].role == "agent" for a in ids])
    freq = np.asarray(result.support.sum(axis=1)).ravel()
    topics = []
    taken = set()
    for members in result.topics:
        ranked = sorted(members, key=lambda m: -freq[m])
        topic_id = _topic_name([catalogue[ids[m]] for m in ranked], catalogue, taken)
        topics.append((topic_id, [ids[m] for m in ranked]))
    return topics, result


def _topic_name(members, catalogue, taken):
    """The content word most over-represented in the topic's (agent) utterances."""
    def words(action):
        return [w for t in (action.says, *action.examples) for w in re.findall(r"[a-z]+", t.lower())
                if w not in FUNCTION_WORDS and len(w) > 2]

    # the agent's words name a topic best: a customer's ambiguous questions ("what is the price?") join
    # package topics by mistake, the agent's answers carry the package's own words
    speaking = [a for a in members if a.role == "agent"] or members
    inside = Counter(w for a in speaking for w in words(a))
    overall = Counter(w for a in catalogue.values() if AT not in a.id for w in words(a))
    total_in, total_all = sum(inside.values()) or 1, sum(overall.values()) or 1
    scored = sorted(inside, key=lambda w: (-(inside[w] / total_in) / (overall[w] / total_all) * np.log1p(inside[w]), w))
    for word in scored:
        if word not in taken and re.fullmatch(r"[a-z][a-z0-9_]*", word):
            taken.add(word)
            return word
    name = f"topic_{len(taken) + 1}"
    taken.add(name)
    return name


def _triggers(sequences, catalogue, topics, params: CompileParams, name):
    """P_trans of equation 4.5.3: how often the next agent action is in each topic.

    Counted over the occurrences whose next agent action has a topic at all:
    most agent actions belong to none (the thesis clustered 53% of actions
    into topics), and counting those as evidence against every topic would
    make each small topic's P_trans fall under theta5.
    """
    topic_of = {aid: tid for tid, members in topics for aid in members}
    counts: dict[str, Counter] = defaultdict(Counter)
    for pairs in sequences:
        for t, (key, agent, _, _) in enumerate(pairs):
            following = pairs[t + 1][1] if t + 1 < len(pairs) else None
            if key not in (SILENCE, UNKNOWN) and agent in topic_of:
                counts[key][topic_of[agent]] += 1  # the reply to a customer action
            if agent is not None and following in topic_of:
                counts[agent][topic_of[following]] += 1
    triggers: dict[str, list] = defaultdict(list)
    belongs: dict[str, list] = defaultdict(list)
    for aid, seen in counts.items():
        total = sum(seen.values())
        best, n = max(((tid, c) for tid, c in seen.items() if tid is not None), key=lambda x: (x[1], x[0]), default=(None, 0))
        if best is None or total < params.min_trigger_count:
            continue
        # a customer action is a way of saying something, and its cluster often holds every product's
        # version of it ("tell me about london / the sahara"); the product's own words move the state
        # (topic_words), so a customer action triggers a topic only when nearly all its replies are in it
        threshold = params.theta5_customer if catalogue[aid].role == "customer" else params.theta5
        if n / total >= threshold:
            triggers[best].append(aid)
        if n / total >= params.theta5 and aid not in topic_of:
            belongs[best].append(aid)  # see complete_topics below
    # An agent action of a topic moves the state to it unless its P_trans names another topic: when the
    # agent says what is only said in one topic, the conversation is about that topic.  Measured on the
    # simulated travel agent, P_trans alone left package answers that often end a run (before "anything
    # else?" or the next package) without a trigger: topic-state accuracy 50% -> 53% (seed 0), 43% -> 46% (seed 1).
    triggering = {a for listed in triggers.values() for a in listed}
    for tid, members in topics:
        triggers[tid].extend(a for a in members if a not in triggering and catalogue[a].role == "agent")
    words = {}
    if params.topic_words:
        moves_to = {a: tid for tid, listed in triggers.items() for a in listed if catalogue[a].role == "agent"}
        words = topic_words([(text, agent) for pairs in sequences for _, agent, text, _ in pairs], moves_to,
                            theta5=params.theta5, min_count=params.min_trigger_count)
    names = _names_from_words([tid for tid, _ in topics], words)
    if params.complete_topics:
        # with the agent's pairs the cluster holds no customer action, and leaves out agent actions
        # too rare to pass the Fit; the actions whose P_trans names a topic belong to it (they do not
        # all trigger it: a customer action triggers only at theta5_customer).  Measured (seed 0):
        # all actions right 61% -> 76%, clustered actions in the right topic 94% -> 90%.
        topics = [(tid, list(members) + belongs.get(tid, [])) for tid, members in topics]
    built = tuple(Topic(names[tid], tuple(members), tuple(sorted(triggers.get(tid, []), key=list(catalogue).index)), words=words.get(tid, ()))
                  for tid, members in topics)
    return RuleSet(name=name, actions=tuple(catalogue.values()), topics=built, matcher=_matcher_settings(params))


def _names_from_words(topic_ids, words) -> dict:
    """A topic is named by its most frequent word when it has one ("sahara"), else keeps its name.

    The customer names the product ("tell me about the sahara"); the agent's
    over-represented words, which named the topic so far, are often a
    detail of one answer ("survival" for the desert trip's guide).
    """
    taken = set()
    names = {}
    for tid in topic_ids:
        name = next((w for w in words.get(tid, ()) if re.fullmatch(r"[a-z][a-z0-9_]*", w) and w not in taken and w not in topic_ids), tid)
        taken.add(name)
        names[tid] = name
    return names


def _rules(draft: RuleSet, turns, sequences, params: CompileParams) -> RuleSet:
    """Replay the corpus through the runtime's own topic estimator (in hindsight, see below), count, argmax, prune."""
    interp = Interpreter(draft, scorers=[])
    agent_topic = interp.agent_topic
    stateful: dict[tuple, Counter] = defaultdict(Counter)
    stateless: dict[str, Counter] = defaultdict(Counter)
    evidence: dict[tuple, list] = defaultdict(list)
    # The rules are counted in hindsight: when the agent's reply is an action of a topic, the turn was about
    # that topic whatever the estimator said.  The runtime still estimates the topic as it goes; this only
    # keeps the estimator's mistakes out of what the rules learn.  Measured (benchmarks/compile_quality.py):
    # ambiguous actions with per-topic rules 15 -> 20 (seed 0) and 17 -> 25 (seed 1), the share of those rules
    # giving the topic's own answer 60% -> 70% and 54% -> 67%; oracle-topic on ambiguous turns 31% -> 35%.
    member_topic = {a: t.id for t in draft.topics for a in t.actions}
    for inter, pairs in zip(turns, sequences):
        topic = None
        for key, agent, text, turn in pairs:
            if text:
                new = interp.estimate_topic(text)
                topic = new if new is not None else topic
            if agent is not None:
                topic = member_topic.get(agent, topic)
                stateful[(key, topic)][agent] += 1
                stateless[key][agent] += 1
                if len(evidence[(key, topic)]) < params.evidence:
                    evidence[(key, topic)].append(f"{inter.id}#{turn}")
                if len(evidence[(key, None, "any")]) < params.evidence:
                    evidence[(key, None, "any")].append(f"{inter.id}#{turn}")
            if agent in agent_topic:
                topic = agent_topic[agent]
    rules = []
    keys = [a.id for a in draft.actions if a.role == "customer"] + [SILENCE, UNKNOWN]
    for key in keys:
        base = _decide(stateless.get(key, Counter()), params)
        if base is not None:
            rules.append(_rule(key, None, base, evidence[(key, None, "any")]))
        for topic in [t.id for t in draft.topics]:
            choice = _decide(stateful.get((key, topic), Counter()), params)
            if choice is not None and (base is None or choice[0] != base[0]):
                rules.append(_rule(key, topic, choice, evidence[(key, topic)]))
    return _trimmed(draft, tuple(rules))


def _decide(seen: Counter, params: CompileParams):
    seen = Counter({a: n for a, n in seen.items() if n >= params.min_support})
    total = sum(seen.values())
    if not total:
        return None
    ranked = sorted(seen.items(), key=lambda x: (-x[1], x[0]))
    best, n = ranked[0]
    alternatives = tuple((a, round(c / total, 4)) for a, c in ranked[1 : 1 + params.max_alternatives] if c / total >= params.min_alternative)
    return best, n, round(n / total, 4), alternatives


def _rule(key, topic, choice, evidence) -> Rule:
    best, n, p, alternatives = choice
    if key == SILENCE:
        conditions = [Condition("silence")]
    elif key == UNKNOWN:
        conditions = [Condition("unknown")]
    else:
        conditions = [Condition("customer", key)]
    if topic is not None:
        conditions.append(Condition("topic", topic))
    return Rule(tuple(conditions), (Effect("say", best),), support=n, probability=p, alternatives=alternatives,
                source="compiled", evidence=tuple(evidence))


def _trimmed(draft: RuleSet, rules) -> RuleSet:
    """Keep only what the rules use, so the file is lint-clean and readable."""
    said = {r.says for r in rules} | {a for r in rules for a, _ in r.alternatives}
    heard = {c.value for r in rules for c in r.conditions if c.kind == "customer"}
    keep = [a for a in draft.actions if (a.role == "agent" and a.id in said) or (a.role == "customer" and a.id in heard)]
    kept_ids = {a.id for a in keep}
    keep = _consistent_examples(keep, draft.matcher)
    topics = []
    for t in draft.topics:
        triggers = tuple(a for a in t.triggers if a in kept_ids)
        if triggers or t.words:
            topics.append(Topic(t.id, tuple(a for a in t.actions if a in kept_ids), triggers, words=t.words))
    topic_ids = {t.id for t in topics}
    rules = tuple(r for r in rules if not r.condition("topic") or r.condition("topic").value in topic_ids)
    return RuleSet(name=draft.name, actions=tuple(keep), topics=tuple(topics), rules=rules, matcher=draft.matcher)


def _matcher_settings(params: CompileParams) -> MatcherSettings:
    """The runtime matches with the vectors the compiler clustered with."""
    return MatcherSettings(keyword_weight=params.keyword_weight)


def _consistent_examples(actions, settings: MatcherSettings, rounds: int = 10):
    """Drop examples the matcher would give to another action, and examples listed twice."""
    seen = set()
    cleaned = []
    for a in actions:
        kept = []
        for text in a.examples:
            norm = " ".join(re.findall(r"[a-z0-9']+", text.lower()))
            if norm and norm not in seen:
                seen.add(norm)
                kept.append(text)
        cleaned.append(Action(a.id, a.role, a.says, tuple(kept), a.size, a.motion, a.location))
    customers = [a for a in cleaned if a.role == "customer"]
    for _ in range(rounds):
        if not customers:
            break
        vectorizer, matcher, _, _ = fit_matcher(customers, settings)  # exactly what the runtime will fit
        changed = False
        fixed = []
        for a in customers:
            good = tuple(t for t in a.examples if matcher.match(*vectorizer.vector(t), k=1)[0][0] == a.id)
            changed |= len(good) != len(a.examples)
            fixed.append(Action(a.id, a.role, a.says, good, a.size, a.motion, a.location))
        customers = fixed
        if not changed:
            break
    by_id = {a.id: a for a in customers}
    return [by_id.get(a.id, a) for a in cleaned]
