"""Chapter 2's offline evaluation (Table 2.4) on a simulated camera shop, judged by its gold.

Per seed: simulate the camera shop, compile the first 75% of the
interactions (section 2.6.2's split) with alternatives kept for the plugin
(``plugin_alternatives``), train the memory GRU and the no-memory perceptron
on the same 75%, annotate the GRU's units from the gold memory labels, and
answer every customer turn of the held-out 25% with: the rules alone, the
rules + memory plugin, the perceptron alone and the GRU alone.  Printed
beside Table 2.4: percent correct overall, on customer-type-memory-dependent
turns and on the others, Yates' chi-squared of each system against rules +
plugin, the inappropriate-repetition rate (thesis: 1.4% GRU, 4.4% NMP),
the rules' candidate recall on memory-dependent turns, training time, the
parameter count and what the thesis's network would cost here, and the
annotation table beside Table 2.5.

    python benchmarks/memory_eval.py                       # 2,000 interactions, seed 0
    python benchmarks/memory_eval.py --n 5000 --seeds 0,1
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time

import numpy as np
from scipy.stats import chi2_contingency

from cuecard.compiler.memory import MemoryParams, memory_data, train_memory
from cuecard.compiler.memory.export import write_plugin
from cuecard.compiler.memory.network import parameter_count
from cuecard.compiler.memory.training import INPUTS
from cuecard.compiler.params import params_from_options
from cuecard.compiler.pipeline import compile_corpus
from cuecard.evaluation.memory_annotation import annotate, run_network
from cuecard.evaluation.memory_eval import (
    SUBSETS,
    NetworkAnswer,
    RulesAnswer,
    evaluate_memory,
    heard_ceiling,
    information_of,
)
from cuecard.runtime.interpreter import Interpreter
from cuecard.runtime.memory_plugin import MemoryInputs, MemoryNetwork, MemoryScorer
from cuecard.runtime.model import Plugin
from cuecard.runtime.writer import dump
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

HERE = os.path.dirname(os.path.abspath(__file__))
THESIS = {  # Table 2.4 and section 2.6.5
    "perceptron alone": {"overall": 70.3, "memory-dependent": 13.6, "other": 73.0, "repeated": 4.4},
    "GRU alone": {"overall": 85.8, "memory-dependent": 66.7, "other": 87.5, "repeated": 1.4},
}
TABLE_2_5 = {  # MI (bits) of the best unit per memory label
    "art_school": 0.116,
    "everyday_photos": 0.072,
    "expert_user": 0.099,
    "family_and_friends": 0.080,
    "nighttime": 0.089,
    "novice_user": 0.057,
    "outdoors": 0.048,
    "pets": 0.061,
    "sports": 0.051,
    "travel": 0.061,
}
THESIS_NETWORK = {"inputs": 2203, "dense": (800, 800, 800), "gru_units": 800, "actions": 1479}


def yates(a, b) -> tuple[float, float]:
    table = [[a.correct["overall"], a.total["overall"] - a.correct["overall"]]]
    table.append([b.correct["overall"], b.total["overall"] - b.correct["overall"]])
    if min(min(r) for r in table) == 0 and table[0] == table[1]:
        return 0.0, 1.0
    chi2, p, _, _ = chi2_contingency(table, correction=True)
    return float(chi2), float(p)


def thesis_cost(n_turn_batches: int, params: MemoryParams, seconds_per_epoch: float, small_parameters: int) -> dict:
    """Time a few training steps of the thesis-size network on random input of this data's shape."""
    import torch

    from cuecard.compiler.memory.network import MemoryNetwork as Net

    t = THESIS_NETWORK
    net = Net(t["inputs"], t["dense"], t["gru_units"], t["actions"])
    optimiser = torch.optim.Adam(net.parameters())
    x = torch.rand(params.batch, 20, t["inputs"])
    y = torch.randint(0, t["actions"], (params.batch, 20))
    loss_fn = torch.nn.CrossEntropyLoss()
    steps = 3
    started = time.perf_counter()
    for _ in range(steps):
        optimiser.zero_grad()
        loss = loss_fn(net(x).reshape(-1, t["actions"]), y.reshape(-1))
        loss.backward()
        optimiser.step()
    per_batch = (time.perf_counter() - started) / steps
    parameters = parameter_count(t["inputs"], t["dense"], t["gru_units"], t["actions"], gru_biases=1)
    return {
        "parameters": parameters,
        "seconds_per_batch": round(per_batch, 3),
        "seconds_per_epoch_here": round(per_batch * n_turn_batches, 1),
        "hours_for_200_epochs_here": round(per_batch * n_turn_batches * 200 / 3600, 2),
        "ours_seconds_per_epoch": round(seconds_per_epoch, 2),
        "parameter_ratio": round(parameters / small_parameters, 1),
    }


def type_probe(scorer, ruleset, data, train, test, min_count) -> dict:
    """How well the customer's stated type can be read from the GRU's state: a linear probe on held-out turns.

    Logistic regression from the state to the gold type, fit on the training
    turns after the type was stated, scored on the held-out ones; beside it
    the share of the most common type (chance).
    """
    from sklearn.linear_model import LogisticRegression

    network, inputs = MemoryNetwork(scorer.manifest_, scorer.weights_), MemoryInputs(scorer.manifest_, ruleset)

    def states(interactions, prepared):
        activity = run_network(network, inputs, prepared, interactions)
        labels = np.array([sorted(t)[0] if t else "" for t in activity.labels])
        return activity.h[labels != ""], labels[labels != ""]

    h_train, y_train = states(train, data)
    h_test, y_test = states(test, memory_data(ruleset, test, min_count=min_count))
    probe = LogisticRegression(max_iter=2000).fit(h_train, y_train)
    chance = max(float(np.mean(y_test == t)) for t in set(y_test))
    return {
        "train": round(probe.score(h_train, y_train), 4),
        "test": round(probe.score(h_test, y_test), 4),
        "chance": round(chance, 4),
    }


def one_seed(seed: int, n: int, params: MemoryParams, alternatives: int, log, weights=(1.0,)) -> dict:
    scenario = load_scenario("camera-shop")
    interactions = list(simulate(scenario, n, seed=seed))
    cut = int(0.75 * len(interactions))
    train, test = interactions[:cut], interactions[cut:]
    started = time.perf_counter()
    ruleset, _ = compile_corpus(
        train, params_from_options(plugin_alternatives=alternatives, act_earlier="apart"), name="camera-shop"
    )
    compile_seconds = time.perf_counter() - started
    log(f"seed {seed}: compiled {len(train)} interactions in {compile_seconds:.0f} s")
    folder = tempfile.mkdtemp(prefix="cuecard-memory-eval-")
    rules_path = os.path.join(folder, "camera.yaml")
    with open(rules_path, "w") as fh:
        fh.write(dump(ruleset))
    data = memory_data(ruleset, train, min_count=params.min_count)
    trained, scorers = {}, {}
    for arch in ("gru", "perceptron"):
        p = MemoryParams(**{**params.__dict__, "architecture": arch})
        trained[arch] = train_memory(ruleset, data, p)
        path = os.path.join(folder, f"{arch}.yaml")
        write_plugin(trained[arch], path, ruleset_path=rules_path, corpus_path=None)
        scorers[arch] = MemoryScorer().fit(path, ruleset)
        log(f"seed {seed}: trained the {arch} in {trained[arch].seconds:.0f} s ({len(trained[arch].history)} epochs)")
    gru = scorers["gru"]
    activity = run_network(
        MemoryNetwork(gru.manifest_, gru.weights_), MemoryInputs(gru.manifest_, ruleset), data, train
    )
    notes = annotate(activity, Interpreter(ruleset, scorers=[]), seed=seed)
    probe = type_probe(gru, ruleset, data, train, test, params.min_count)
    information = information_of(ruleset, train)
    systems = {
        "rules alone": RulesAnswer(Interpreter(ruleset, scorers=[])),
        "rules + memory plugin": RulesAnswer(Interpreter(ruleset, scorers=[(Plugin("memory-gru", "gru.yaml"), gru)])),
        **{
            f"rules + plugin, weight {w:g}": RulesAnswer(
                Interpreter(ruleset, scorers=[(Plugin("memory-gru", "gru.yaml", weight=w), gru)])
            )
            for w in weights
            if w != 1
        },
        "perceptron alone": NetworkAnswer(scorers["perceptron"], ruleset),
        "GRU alone": NetworkAnswer(gru, ruleset),
    }
    scores = evaluate_memory(ruleset, test, systems, information)
    reference = scores["rules + memory plugin"]
    out = {"seed": seed, "interactions": n, "train": len(train), "test": len(test), "systems": {}}
    for name, score in scores.items():
        row = score.as_dict()
        if name != "rules + memory plugin":
            row["yates_chi2"], row["p"] = (round(v, 4) for v in yates(score, reference))
        out["systems"][name] = row
    out["ceiling"] = heard_ceiling(train, test).as_dict()
    g = trained["gru"]
    batches = -(-int(len(data.interactions) * (1 - params.validation)) // params.batch)
    out["training"] = {
        arch: {"seconds": round(t.seconds, 1), "epochs": len(t.history), "parameters": t.parameters}
        for arch, t in trained.items()
    }
    out["thesis_network"] = thesis_cost(batches, params, g.seconds / max(len(g.history), 1), g.parameters)
    out["type_probe"] = probe
    out["annotations"] = notes["annotations"]
    out["gates"] = notes["gates"]
    out["compile_seconds"] = round(compile_seconds, 1)
    out["agent_turns_placed"] = round(data.placed, 4)
    return out


def print_table(results: list[dict]) -> None:
    names = list(results[0]["systems"])
    print(f"\n{'system':<24}{'overall':>10}{'mem-dep':>10}{'other':>10}{'repeated':>10}{'recall':>9}  vs rules+plugin")
    for name in names:
        rows = [r["systems"][name] for r in results]
        mean = {k: sum(r["percent"][k] for r in rows) / len(rows) for k in ("overall", "memory-dependent", "other")}
        rep = sum(r["repeated_percent"] for r in rows) / len(rows)
        recalls = [r["candidate_recall_percent"] for r in rows if "candidate_recall_percent" in r]
        recall = sum(recalls) / len(recalls) if recalls else None
        chi = "; ".join(f"chi2={r['yates_chi2']:.2f} p={r['p']:.3g}" for r in rows if "yates_chi2" in r)
        recall_text = f"{recall:>8.1f}%" if recall is not None else " " * 9
        print(
            f"{name:<24}{mean['overall']:>9.1f}%{mean['memory-dependent']:>9.1f}%{mean['other']:>9.1f}%"
            f"{rep:>9.1f}%{recall_text}  {chi}"
        )
    ceiling = {k: sum(r["ceiling"]["percent"][k] for r in results) / len(results) for k in SUBSETS}
    print(
        f"{'ceiling (heard text)':<24}{ceiling['overall']:>9.1f}%{ceiling['memory-dependent']:>9.1f}%"
        f"{ceiling['other']:>9.1f}%  every turn not recognised as nonsense right, those guessed from context"
    )
    for name, row in THESIS.items():
        print(
            f"{'thesis ' + name.split()[0]:<24}{row['overall']:>9.1f}%{row['memory-dependent']:>9.1f}%"
            f"{row['other']:>9.1f}%{row['repeated']:>9.1f}%"
        )
    r = results[0]
    mem = r["systems"]["rules alone"]["total"]
    print(f"\nturns judged: {mem['overall']} ({mem['memory-dependent']} memory-dependent) per seed (seed {r['seed']})")
    for arch, t in r["training"].items():
        print(f"{arch}: {t['parameters']:,} parameters, {t['epochs']} epochs in {t['seconds']:.0f} s")
    th = r["thesis_network"]
    print(
        f"the thesis's network: {th['parameters']:,} parameters ({th['parameter_ratio']}x), "
        f"{th['seconds_per_epoch_here']:.0f} s per epoch here (ours {th['ours_seconds_per_epoch']:.1f} s), "
        f"{th['hours_for_200_epochs_here']:.1f} h for its 200 epochs"
    )
    print(f"\n{'memory label':<22}{'unit':>6}{'MI bits':>9}{'Table 2.5':>11}  set by")
    for a in r["annotations"]:
        setters = "; ".join(repr(s["says"]) for s in a["set_by"][:2])
        print(
            f"{a['label']:<22}{a['unit']:>6}{a['mi_bits']:>9.3f}"
            f"{TABLE_2_5.get(a['label'], float('nan')):>11.3f}  {setters}"
        )
    for res in results:
        p = res["type_probe"]
        print(
            f"seed {res['seed']}: the customer's type read from the GRU's state by a linear probe on "
            f"{100 * p['test']:.0f}% of held-out turns (chance {100 * p['chance']:.0f}%, "
            f"training {100 * p['train']:.0f}%)"
        )
    gates = r["gates"]["binary_share_all_units"]
    print(
        f"gate values within 0.1 of 0 or 1: update {100 * gates['update']:.1f}%, reset {100 * gates['reset']:.1f}% "
        "(thesis, Figure 2.4: 98.5% and 99.4% in the first or last bin)"
    )


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=2000, help="interactions per seed (default 2000)")
    parser.add_argument("--seeds", default="0", help="comma-separated seeds (default 0)")
    parser.add_argument("--epochs", type=int, default=MemoryParams().epochs)
    parser.add_argument(
        "--thesis",
        action="store_true",
        help="the thesis's recipe: bags of words only, a weight row per action, no recall loss",
    )
    parser.add_argument("--inputs", default=MemoryParams().inputs, choices=INPUTS)
    parser.add_argument(
        "--stop-on",
        default=MemoryParams().stop_on,
        choices=("accuracy", "loss"),
        help="what early stopping watches on the validation turns (default %(default)s)",
    )
    parser.add_argument("--alternatives", type=int, default=12, help="plugin_alternatives of the compile (default 12)")
    parser.add_argument(
        "--weights",
        default="1",
        help="comma-separated plugin weights to judge rules + plugin with (default 1, the rule set's default)",
    )
    parser.add_argument("--out", default=os.path.join(HERE, "results", "memory_eval.json"))
    args = parser.parse_args(argv)
    weights = tuple(float(w) for w in args.weights.split(","))
    params = MemoryParams(epochs=args.epochs, inputs=args.inputs, stop_on=args.stop_on)
    if args.thesis:
        params = MemoryParams(
            epochs=args.epochs,
            inputs="words",
            readout="actions",
            recall=0.0,
            dropout=0.0,
            learning_rate=1e-3,
            patience=8,
            stop_on=args.stop_on,
        )
    results = []
    for seed in (int(s) for s in args.seeds.split(",")):
        results.append(
            one_seed(seed, args.n, params, args.alternatives, lambda m: print(m, file=sys.stderr, flush=True), weights)
        )
    print_table(results)
    with open(args.out, "w") as fh:
        json.dump({"params": params.as_dict(), "alternatives": args.alternatives, "results": results}, fh, indent=1)
    print(f"\nwrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
