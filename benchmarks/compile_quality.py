"""Compile quality on the travel-agent default corpus, measured with gold, beside the thesis.

Only this script reads gold (the compiler never does).  Figures:

- topics found (thesis 5: three packages, opening, closing), each named by the
  majority gold topic of its member actions' utterances;
- share of clustered actions in the right topic (thesis 90%) and of all
  actions in the right topic or rightly left out (75%); an action's gold
  topic is the majority gold topic of its utterances, or 'other' when no
  topic has 60% of them (ambiguous actions, which belong in no topic);
- share of utterances clustered (thesis 82%);
- utterance-to-action matching accuracy, 10-fold cross-validation of the
  nearest-centroid matcher on the clustered customer utterances (thesis 91%);
- topic-state accuracy: the runtime's estimator replayed over the corpus
  against the gold topic of each customer turn (thesis 70.3%);
- whether one ambiguous question is answered differently per topic (Table 4.5).

    python benchmarks/compile_quality.py [--n 192] [--seed 0]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections import Counter, defaultdict

import numpy as np

from cuecard.compiler.params import CompileParams
from cuecard.compiler.pipeline import compile_corpus
from cuecard.compiler.replay import EstimatorTracker, replay
from cuecard.compiler.state import speech_id
from cuecard.corpus.turn_taking import normalise_turns
from cuecard.runtime.interpreter import Interpreter
from cuecard.runtime.matcher import NearestCentroidMatcher
from cuecard.runtime.model import ROLES
from cuecard.runtime.vectorizer import UtteranceVectorizer
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

THESIS = {
    "topics": 5,
    "clustered_in_right_topic": 0.90,
    "all_right": 0.75,
    "utterances_clustered": 0.82,
    "matching_accuracy": 0.91,
    "topic_state_accuracy": 0.703,
}


def majority(counter: Counter, share: float = 0.6) -> str:
    if not counter:
        return "other"
    label, n = counter.most_common(1)[0]
    return label if n / sum(counter.values()) >= share else "other"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=192)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--min-cluster-size", type=int, default=CompileParams().speech.min_cluster_size)
    parser.add_argument("--deep-split", type=int, default=CompileParams().speech.deep_split)
    parser.add_argument("--theta2", type=float, help="per interaction")
    parser.add_argument("--max-window", type=int)
    parser.add_argument("--fit", choices=("sum", "mean", "lift", "cosine"))
    parser.add_argument("--theta4", type=float)
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results", "compile_quality.json"))
    args = parser.parse_args(argv)
    gold_corpus = list(simulate(load_scenario("travel-agent"), args.n, seed=args.seed))
    from dataclasses import replace

    params = CompileParams()
    topic_changes = {
        k: v
        for k, v in (
            ("theta2", args.theta2),
            ("max_window", args.max_window),
            ("fit", args.fit),
            ("theta4", args.theta4),
        )
        if v is not None
    }
    params = replace(
        params,
        speech=replace(params.speech, min_cluster_size=args.min_cluster_size, deep_split=args.deep_split),
        topics=replace(params.topics, **topic_changes),
    )
    ruleset, report = compile_corpus(gold_corpus, params, name="travel-agent")

    made = report.state  # what the compiler's stages made (they never saw the gold)
    utterances, actions, sequences = made.utterances, made.actions, made.sequences
    found = [(t.id, list(t.actions)) for t in made.draft.topics]  # as found, named as in the rule set, before trimming
    normal = [normalise_turns(i) for i in gold_corpus]  # gold stays on the turns; the order matches the compiler's
    gold_of = defaultdict(Counter)
    clustered = total = 0
    for role in ROLES:
        for u, label in zip(utterances[role], actions[role].labels):
            total += 1
            if label >= 0:
                clustered += 1
                gold_of[actions[role].ids[label]][normal[u.interaction].turns[u.turn].gold["topic"]] += 1
    action_gold = {aid: majority(c) for aid, c in gold_of.items()}

    # topics: as found by the topic stage (before the rule set keeps those with triggers)
    topic_gold = {}
    in_topic = {}
    for tid, members in found:
        base = [speech_id(m) for m in members]
        topic_gold[tid] = majority(sum((gold_of[b] for b in base), Counter()), share=0.0)
        for b in base:
            in_topic[b] = tid
    named = sorted(action_gold)
    right_in = sum(action_gold[a] == topic_gold[in_topic[a]] for a in named if a in in_topic)
    n_in = sum(a in in_topic for a in named)
    all_right = sum(
        (a in in_topic and action_gold[a] == topic_gold[in_topic[a]])
        or (a not in in_topic and action_gold[a] == "other")
        for a in named
    )

    # matching accuracy: 10-fold CV over clustered customer utterances
    rows = [
        (u.text, actions["customer"].ids[label])
        for u, label in zip(utterances["customer"], actions["customer"].labels)
        if label >= 0
    ]
    rng = np.random.default_rng(0)
    folds = rng.permutation(len(rows)) % 10
    correct = 0
    for f in range(10):
        train = [rows[j] for j in np.flatnonzero(folds != f)]
        test = [rows[j] for j in np.flatnonzero(folds == f)]
        vectorizer = UtteranceVectorizer()
        matcher = NearestCentroidMatcher(prune=0.2).fit_vectors(
            vectorizer.fit_transform([t for t, _ in train]), [a for _, a in train]
        )
        correct += sum(
            matcher.match(*vectorizer.vector(t), k=1)[0][0] == a for t, a in test if len(vectorizer.vector(t)[0])
        )
    matching = correct / len(rows)

    # topic-state accuracy of the compiled rule set's estimator, replayed over the corpus
    # (the agent action the corpus shows moves the state after each reply, as at run time)
    mapping = {t.id: topic_gold.get(t.id, "other") for t in ruleset.topics}
    hits = n_turns = 0
    confusion = Counter()
    position = {seq.interaction: i for i, seq in enumerate(sequences)}
    for seq, exchange, topic in replay(sequences, EstimatorTracker(Interpreter(ruleset, scorers=[]))):
        if exchange.text:
            n_turns += 1
            truth = normal[position[seq.interaction]].turns[2 * exchange.turn].gold["topic"]
            hits += mapping.get(topic, "none") == truth
            confusion[(truth, mapping.get(topic, "none"))] += 1
    topic_state = hits / n_turns if n_turns else 0.0

    # Table 4.5: ambiguous customer actions answered per topic.  An action is ambiguous when most of its
    # utterances are (gold); an answer is right for a topic when most of its utterances carry that topic's product.
    ambiguous_share = defaultdict(Counter)
    carries = defaultdict(Counter)
    for role in ROLES:
        for u, label in zip(utterances[role], actions[role].labels):
            if label >= 0:
                g = normal[u.interaction].turns[u.turn].gold
                aid = actions[role].ids[label]
                if role == "customer":
                    ambiguous_share[aid][bool(g.get("ambiguous"))] += 1
                else:
                    carries[aid][(g.get("carries") or {}).get("product") or g["topic"]] += 1
    ambiguous_actions = {a for a, c in ambiguous_share.items() if c[True] > c[False]}
    table45 = defaultdict(dict)
    for rule in ruleset.rules:
        who, topic_cond = rule.condition("customer"), rule.condition("topic")
        if who is not None and who.value in ambiguous_actions:
            table45[who.value][topic_cond.value if topic_cond else None] = rule.says
    per_topic = {a: t for a, t in table45.items() if len({s for s in t.values()}) > 1 and len(t) > 1}
    right_rules = total_rules = 0
    for by_topic in per_topic.values():
        for topic, says in by_topic.items():
            if topic is not None:
                total_rules += 1
                right_rules += majority(carries[speech_id(says)], share=0.0) == topic_gold.get(topic)
    table45_text = []
    for a in sorted(per_topic, key=lambda a: -actions["customer"].sizes[actions["customer"].ids.index(a)])[:3]:
        table45_text.append(
            f"  {a}: "
            + "; ".join(f"{topic_gold.get(t, 'any') if t else 'any'} -> {s}" for t, s in per_topic[a].items())
        )

    rows_out = [
        ("topics found", len(found), THESIS["topics"]),
        ("topics kept in the rule set (with triggers)", len(ruleset.topics), "-"),
        ("clustered actions in the right topic", f"{right_in / max(n_in, 1):.0%} ({right_in}/{n_in})", "90%"),
        ("all actions right (in topic or left out)", f"{all_right / len(named):.0%} ({all_right}/{len(named)})", "75%"),
        ("utterances clustered", f"{clustered / total:.0%}", "82%"),
        ("matching accuracy, 10-fold CV", f"{matching:.0%}", "91%"),
        ("topic-state accuracy (customer turns)", f"{topic_state:.0%}", "70.3%"),
        ("ambiguous actions answered per topic (Table 4.5)", f"{len(per_topic)}/{len(ambiguous_actions)}", "-"),
        ("  their topic rules giving that topic's answer", f"{right_rules}/{total_rules}", "-"),
    ]
    print(f"travel-agent, {args.n} interactions, seed {args.seed}\n")
    print(f"{'':46} {'cuecard':>14} {'thesis':>8}")
    for name, ours, theirs in rows_out:
        print(f"{name:46} {ours!s:>14} {theirs!s:>8}")
    print("\nTable 4.5, most frequent ambiguous actions with per-topic rules (gold topic -> answer):")
    print("\n".join(table45_text) or "  none")
    print(
        "\ntopic state (gold -> estimated), most frequent:",
        ", ".join(f"{g}->{e} {n}" for (g, e), n in confusion.most_common(12)),
    )
    print("\ntopics:", ", ".join(f"{tid} -> {topic_gold[tid]} ({len(m)} actions)" for tid, m in found))
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as fh:
        json.dump(
            {"rows": rows_out, "topics": {tid: topic_gold[tid] for tid, _ in found}, "counts": report.counts},
            fh,
            indent=2,
            default=str,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
