"""Compile quality, measured with the simulator's gold, per seed and as mean and spread, beside the thesis.

Only this script (and the evaluation) reads gold; the compiler never does.
For each seed it simulates the scenario, compiles the corpus with the
defaults (or the parameters given), and measures:

- topics: how many the rule set has, and which gold topic each stands for
  (the majority gold topic of its member actions' utterances; thesis: five,
  three packages, opening, closing);
- the probe share: the scenario's probe dialogues (``cuecard simulate
  --probes``: an ambiguous question after a product was introduced, or after a
  switch from another product) answered with the right product's value and
  no other's, single and switch dialogues apart; and the same for the
  scenario's hand-written paraphrase probes where it has them
  (``examples/<scenario>/paraphrase_probes.tests.yaml``: other words than
  the templates', never in a corpus or a tuning);
- topic-state accuracy: the rule set's estimator replayed over the corpus
  against each customer turn's gold topic (thesis 70.3%);
- matching accuracy: 10-fold cross-validation of the nearest-centroid matcher
  on the clustered customer utterances, a centroid per phrasing of an act as the
  runtime fits them (thesis 91%); and the rule set's own
  matcher, fit on the file's examples only, on every clustered customer
  utterance of an action the file keeps (what keeping few examples costs);
- clustered actions in the right topic (thesis 90%), utterances clustered (82%);
- the nonsense share of the file's example utterances (gold ``asr: nonsense``);
- actions (customer, agent), rules, examples per action, and the lines of the written file;
- what the names and examples say: the actions whose name's content words are said by at least half of
  their utterances (lint CC403), and the actions whose utterances carry one gold intent (customer) or one
  gold act, product and attribute (agent; an utterance's gold is the majority of the corpus turns saying it);
- with ``--live N``: the compiled robot in closed loop with N of the scenario's simulated live customers
  (``cuecard simulate --live``): unique agent utterances per interaction and the share of replies that gave
  what the customer's turn needed.

    python benchmarks/compile_quality.py --seeds 0-4
    python benchmarks/compile_quality.py --seeds 0,3 --theta2 0.06 --scenario camera-shop --n 2000
    python benchmarks/compile_quality.py --seeds 0-2 --live 150
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from collections import Counter, defaultdict

import numpy as np
from results_file import write_results

from cuecard.compiler.params import params_from_options
from cuecard.compiler.pipeline import compile_corpus
from cuecard.compiler.replay import EstimatorTracker, replay
from cuecard.compiler.state import speech_id
from cuecard.corpus.turn_taking import normalise_turns
from cuecard.evaluation.curiosity_eval import closed_loop
from cuecard.runtime.conversation_tests import load_tests, load_tests_text, run_tests
from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.matcher import NearestCentroidMatcher
from cuecard.runtime.model import ROLES
from cuecard.runtime.names import SUPPORTED, support_of_names
from cuecard.runtime.vectorizer import UtteranceVectorizer
from cuecard.runtime.writer import dump
from cuecard.simulation.live import LiveCustomer
from cuecard.simulation.probes import probes_text
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

HERE = os.path.dirname(os.path.abspath(__file__))
PARAPHRASES = os.path.join(HERE, "..", "examples", "{}", "paraphrase_probes.tests.yaml")
THESIS = {"topics": 5, "in_right_topic": 0.90, "clustered": 0.82, "matching": 0.91, "topic_state": 0.703}
PARAMETERS = (
    "min_cluster_size",
    "deep_split",
    "cut",
    "cut_height",
    "theta1",
    "theta2",
    "theta3",
    "theta4",
    "theta5",
    "theta5_customer",
    "word_odds",
    "pairs",
    "max_examples",
    "examples",
    "rules",
    "seeding",
    "resolution",
    "max_mean_distance",
    "sample_size",
    "representation",
    "after_choice",
    "count_as",
    "acts",
    "act_answers",
    "act_replies",
    "act_topics",
    "act_alpha",
    "act_earlier_alpha",
    "act_earlier",
    "act_phrasing_share",
)
TEXT_PARAMETERS = (
    "pairs",
    "examples",
    "rules",
    "seeding",
    "representation",
    "cut",
    "after_choice",
    "count_as",
    "acts",
    "act_earlier",
)
SWITCHES = ("after_rules", "answer_families", "topic_rule_check")  # departures that are off by default


def majority(counter: Counter, share: float = 0.6) -> str:
    if not counter:
        return "other"
    label, n = counter.most_common(1)[0]
    return label if n / sum(counter.values()) >= share else "other"


def seeds_of(text: str) -> list[int]:
    """'0-4' or '0,2,5' -> seeds."""
    out = []
    for part in text.split(","):
        low, _, high = part.partition("-")
        out.extend(range(int(low), int(high or low) + 1))
    return out


def gold_of_texts(normal) -> dict:
    """(role, text) -> the majority gold label of the corpus turns that say it: the intent of a customer turn,
    (act, product, attribute) of an agent turn."""
    votes: dict = defaultdict(Counter)
    for interaction in normal:
        for turn in interaction.turns:
            if not turn.text:
                continue
            gold = turn.gold or {}
            if turn.speaker == "customer":
                votes[("customer", turn.text)][gold.get("intent")] += 1
            else:
                carries = gold.get("carries") or {}
                votes[("agent", turn.text)][(carries.get("act"), carries.get("product"), carries.get("attribute"))] += 1
    return {key: counter.most_common(1)[0][0] for key, counter in votes.items()}


def file_measures(ruleset, normal) -> dict:
    """What a person reads in the file: its lines, names its utterances say, actions of one gold label."""
    gold = gold_of_texts(normal)
    judged = [s for a, s in support_of_names(ruleset) if s is not None]
    pure = {}
    for role in ROLES:
        labels = [
            {gold[(role, t)] for t in a.utterances if (role, t) in gold} for a in ruleset.actions_of(role) if a.says
        ]
        labels = [found for found in labels if found]
        pure[role] = sum(len(found) == 1 for found in labels) / max(len(labels), 1)
    return {
        "lines": len(dump(ruleset).splitlines()),
        "names_supported": sum(s >= SUPPORTED for s in judged) / max(len(judged), 1),
        "customer_one_intent": pure["customer"],
        "agent_one_act": pure["agent"],
    }


def live_measures(scenario, ruleset, seed: int, n: int) -> dict:
    """The compiled robot (no plugins) with ``n`` simulated live customers."""
    session = Session(Interpreter(ruleset, scorers=[]))
    found = closed_loop(list(LiveCustomer(scenario, seed=seed).conversations(session, n)))
    return {"live_unique": found["unique_utterances_per_interaction"], "live_appropriate": found["appropriate_share"]}


def measure(scenario_name: str, n: int, seed: int, params, live: int = 0) -> dict:
    scenario = load_scenario(scenario_name)
    corpus = list(simulate(scenario, n, seed=seed))
    start = time.perf_counter()
    ruleset, report = compile_corpus(corpus, params, name=scenario_name)
    seconds = time.perf_counter() - start
    made = report.state  # what the compiler's stages made (they never saw the gold)
    normal = [normalise_turns(i) for i in corpus]  # gold stays on the turns; the order matches the compiler's
    gold = lambda u: normal[u.interaction].turns[u.turn].gold  # noqa: E731

    topic_of_action, asr_of_text = defaultdict(Counter), defaultdict(Counter)
    clustered = total = 0
    for role in ROLES:
        for u, label in zip(made.utterances[role], made.actions[role].labels):
            total += 1
            asr_of_text[u.text][gold(u).get("asr")] += 1
            if label >= 0:
                clustered += 1
                topic_of_action[made.actions[role].ids[label]][gold(u)["topic"]] += 1
    action_gold = {aid: majority(c) for aid, c in topic_of_action.items()}
    topic_gold = {
        t.id: majority(sum((topic_of_action[speech_id(a)] for a in t.actions), Counter()), share=0.0)
        for t in ruleset.topics
    }
    members = {speech_id(a): t.id for t in ruleset.topics for a in t.actions}
    in_topic = [a for a in action_gold if a in members]
    right_in = sum(action_gold[a] == topic_gold[members[a]] for a in in_topic)

    rows = [
        (u.text, made.actions["customer"].ids[label])
        for u, label in zip(made.utterances["customer"], made.actions["customer"].labels)
        if label >= 0
    ]
    folds = np.random.default_rng(0).permutation(len(rows)) % 10
    matched = 0
    phrasings = _phrasings_of(made.actions["customer"])
    for f in range(10):
        train = [rows[j] for j in np.flatnonzero(folds != f)]
        vectorizer = UtteranceVectorizer()
        vectors = vectorizer.fit_transform([t for t, _ in train])
        owners = [a for _, a in train]
        matcher = NearestCentroidMatcher(prune=0.2).fit_vectors(
            vectors, owners, parts=_nearest_phrasings(vectorizer, vectors, owners, phrasings)
        )
        for j in np.flatnonzero(folds == f):
            text, action = rows[j]
            if len(vectorizer.vector(text)[0]):
                matched += matcher.match(*vectorizer.vector(text), k=1)[0][0] == action

    interpreter = Interpreter(ruleset, scorers=[])
    # the rule set's own matcher (fit on the file's examples only) on every clustered customer utterance
    kept = {a.id for a in ruleset.actions_of("customer")}
    in_file = [(text, action) for text, action in rows if action in kept]
    file_matched = sum(interpreter.customer_key(text) == action for text, action in in_file)
    hits = turns = 0
    position = {seq.interaction: i for i, seq in enumerate(made.sequences)}
    for seq, exchange, topic in replay(made.sequences, EstimatorTracker(interpreter)):
        if exchange.text:
            turns += 1
            hits += (
                topic_gold.get(topic, "none")
                == normal[position[seq.interaction]].turns[2 * exchange.turn].gold["topic"]
            )

    probes = load_tests_text(probes_text(scenario), f"{scenario_name} probes")
    failed = {f.dialogue.name for f in run_tests(interpreter, probes).failures}
    probe = {}
    for kind in ("single", "switch"):
        names = [d.name for d in probes if d.name.startswith(kind)]
        probe[kind] = (sum(name not in failed for name in names), len(names))
    paraphrase_file = PARAPHRASES.format(scenario_name.replace("-", "_"))
    if os.path.isfile(paraphrase_file):
        paraphrases = load_tests(paraphrase_file)
        failed_paraphrases = {f.dialogue.name for f in run_tests(interpreter, paraphrases).failures}
        for kind in ("single", "switch"):
            names = [d.name for d in paraphrases if d.name.startswith(kind)]
            probe["paraphrase " + kind] = (sum(name not in failed_paraphrases for name in names), len(names))
        # of the failed ones, those whose state at the question is not the package asked about (the name's last
        # product): the introduction in new words did not move the topic state there
        off_topic = 0
        for dialogue in paraphrases:
            if dialogue.name in failed_paraphrases:
                session = Session(interpreter)
                for turn in dialogue.turns:
                    decision = session.say(turn.turn.text)
                off_topic += decision.trace.topic_after != dialogue.name.split()[1].split("->")[-1]
        probe["paraphrase failures off topic"] = (off_topic, len(failed_paraphrases))

    examples = [t for a in ruleset.actions for t in a.examples]
    nonsense = sum(
        asr_of_text[t]["nonsense"] > 0 and asr_of_text[t]["nonsense"] >= sum(asr_of_text[t].values()) / 2
        for t in examples
    )
    return {
        **file_measures(ruleset, normal),
        **(live_measures(scenario, ruleset, seed, live) if live else {"live_unique": None, "live_appropriate": None}),
        "seed": seed,
        "seconds": round(seconds, 1),
        "topics": [f"{t.id}={topic_gold[t.id]}" for t in ruleset.topics],
        "n_topics": len(ruleset.topics),
        "probe_single": probe["single"][0] / max(probe["single"][1], 1),
        "probe_switch": probe["switch"][0] / max(probe["switch"][1], 1),
        "paraphrase_single": _share(probe.get("paraphrase single")),
        "paraphrase_switch": _share(probe.get("paraphrase switch")),
        "paraphrase_off_topic": _share(probe.get("paraphrase failures off topic")),
        "probe_counts": probe,
        "topic_state": hits / max(turns, 1),
        "matching": matched / max(len(rows), 1),
        "file_matching": file_matched / max(len(in_file), 1),
        "in_right_topic": right_in / max(len(in_topic), 1),
        "clustered": clustered / max(total, 1),
        "nonsense_examples": nonsense / max(len(examples), 1),
        "customer_actions": len(ruleset.actions_of("customer")),
        "agent_actions": len(ruleset.actions_of("agent")),
        "rules": len(ruleset.rules),
        "examples_per_action": len(examples) / max(len(ruleset.actions), 1),
        "failed_probes": sorted(failed),
    }


def _phrasings_of(found) -> dict:
    """Customer act id -> its phrasings, as the matcher fits a centroid for each (one: the typical utterance)."""
    also = getattr(found, "also_says", ()) or ((),) * len(found.ids)
    return {aid: (says, *more) for aid, says, more in zip(found.ids, found.says, also)}


def _nearest_phrasings(vectorizer, vectors, owners, phrasings):
    """Per training row, which of its act's phrasings it is nearest (the runtime matcher's parts), or None."""
    if all(len(p) < 2 for p in phrasings.values()):
        return None
    parts = np.zeros(len(owners), dtype=np.int64)
    by_act: dict = defaultdict(list)
    for i, owner in enumerate(owners):
        by_act[owner].append(i)
    for owner, rows in by_act.items():
        said = phrasings.get(owner, ())
        if len(said) > 1:
            similarity = (vectors[rows] @ vectorizer.transform(list(said)).T).toarray()
            parts[rows] = similarity.argmax(axis=1)
    return parts


def _share(counts):
    return None if counts is None else counts[0] / max(counts[1], 1)


ROWS = [  # (key, label, format, thesis); a row whose values are None (no paraphrase file) is left out
    ("n_topics", "topics", "{:.0f}", "5"),
    ("probe_single", "probe, single", "{:.0%}", "-"),
    ("probe_switch", "probe, switch", "{:.0%}", "-"),
    ("paraphrase_single", "paraphrase probe, single", "{:.0%}", "-"),
    ("paraphrase_switch", "paraphrase probe, switch", "{:.0%}", "-"),
    ("paraphrase_off_topic", "  failed ones, topic not the package", "{:.0%}", "-"),
    ("topic_state", "topic-state accuracy", "{:.0%}", "70.3%"),
    ("matching", "matching accuracy (10-fold)", "{:.0%}", "91%"),
    ("file_matching", "the file's matcher on all members", "{:.0%}", "-"),
    ("in_right_topic", "topic members in the right topic", "{:.0%}", "90%"),
    ("clustered", "utterances clustered", "{:.0%}", "82%"),
    ("nonsense_examples", "nonsense among examples", "{:.1%}", "-"),
    ("customer_actions", "customer actions", "{:.0f}", "-"),
    ("agent_actions", "agent actions", "{:.0f}", "-"),
    ("rules", "rules", "{:.0f}", "-"),
    ("examples_per_action", "examples per action", "{:.1f}", "-"),
    ("lines", "lines of the file", "{:.0f}", "-"),
    ("names_supported", "names said by half the utterances", "{:.1%}", "-"),
    ("customer_one_intent", "customer actions of one gold intent", "{:.1%}", "-"),
    ("agent_one_act", "agent actions of one gold act", "{:.1%}", "-"),
    ("live_unique", "live: unique agent utterances", "{:.2f}", "-"),
    ("live_appropriate", "live: replies that gave what was needed", "{:.1f}%", "-"),
]


def table(results: list[dict]) -> str:
    head = (
        f"{'':34}" + "".join(f"{'seed ' + str(r['seed']):>10}" for r in results) + f"{'mean':>10}{'sd':>8}{'thesis':>8}"
    )
    lines = [head]
    for key, label, fmt, thesis in ROWS:
        values = [r[key] for r in results]
        if any(v is None for v in values):
            continue
        spread = statistics.pstdev(values) if len(values) > 1 else 0.0
        lines.append(
            f"{label:34}"
            + "".join(f"{fmt.format(v):>10}" for v in values)
            + f"{fmt.format(statistics.mean(values)):>10}{fmt.format(spread):>8}{thesis:>8}"
        )
    lines.append("")
    for r in results:
        lines.append(f"seed {r['seed']} topics: {', '.join(r['topics'])}")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="0-4", help="seeds to simulate: 0-4 or 0,3 (default 0-4)")
    parser.add_argument("--scenario", default="travel-agent")
    parser.add_argument("--n", type=int, default=192, help="interactions per corpus (default 192)")
    for name in PARAMETERS:
        parser.add_argument("--" + name.replace("_", "-"), type=str if name in TEXT_PARAMETERS else float)
    for name in SWITCHES:
        parser.add_argument("--" + name.replace("_", "-"), action="store_true", default=None)
    parser.add_argument("--live", type=int, default=0, help="closed loop: live customers per seed (default 0: none)")
    parser.add_argument("--results", help="name of the table in benchmarks/results/ (default: by scenario and size)")
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results", "compile_quality.json"))
    args = parser.parse_args(argv)
    options = {name: getattr(args, name) for name in PARAMETERS + SWITCHES}
    for name in ("min_cluster_size", "deep_split", "max_examples", "sample_size"):
        options[name] = int(options[name]) if options[name] is not None else None
    params = params_from_options(**options)
    results = []
    for seed in seeds_of(args.seeds):
        print(f"seed {seed} ...", file=sys.stderr, flush=True)
        results.append(measure(args.scenario, args.n, seed, params, args.live))
    text = f"{args.scenario}, {args.n} interactions per seed\n\n" + table(results)
    print(text)
    name = args.results or f"compile_quality-{args.scenario}-{args.n}"
    print(f"\ntable written to {write_results(name, 'Compile quality, ' + args.scenario, text)}")
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as fh:
        json.dump(
            {"scenario": args.scenario, "n": args.n, "params": params.as_dict(), "results": results}, fh, indent=2
        )
    print(f"\nresults written to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
