"""Chapter 3's evaluations of the curiosity plugin on a simulated camera shop, beside the thesis's figures.

Per seed: simulate the camera shop, compile the first 75% of the
interactions with the thesis's k = 5 candidates kept (``plugin_alternatives``
4), train the curiosity learner on the same 75%, then:

1. section 3.5 on the held-out 25%: the next customer action's top-1 and
   top-5 accuracy without adaptation, with the thesis's (the interaction
   learned in order, then each reaction predicted) and prospectively (each
   predicted before it is learned); mean curiosity without and with; the
   time of one online update against one rules-only turn; and the same
   for other online settings (``VARIANTS``: learning rates, and updates of
   the agent action's input column only);
2. appendix 3.9: the exploration rate (turns whose reply is not the rule's
   own action) against beta from 0 to 1, replaying the first ``--explore``
   held-out interactions; written as a PNG (Figure 3.13);
3. section 3.6.5 in closed loop: the curious robot (beta 0.9; with the
   defaults, and with the ``LOOP_VARIANTS``: candidate floors) and the non-curious one (the
   rules alone) each meet the same simulated live customers (``cuecard
   simulate --live``): questions asked and unique agent utterances per
   interaction, and the share of replies that gave what the customer's turn
   needed, with Yates' chi-squared of each curious robot against the rules.

    python benchmarks/curiosity_eval.py                     # 2,000 interactions, seeds 0-2
    python benchmarks/curiosity_eval.py --seeds 0 --live 100 --quick     # the defaults only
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

from cuecard.compiler.curiosity import CuriosityParams, curiosity_data, train_curiosity
from cuecard.compiler.curiosity.export import write_plugin
from cuecard.compiler.params import params_from_options
from cuecard.compiler.pipeline import compile_corpus
from cuecard.evaluation.curiosity_eval import (
    adaptation_scores,
    closed_loop,
    exploration_rate,
    replace_scorers,
    rules_turn_seconds,
    with_options,
)
from cuecard.runtime.curiosity_plugin import CuriosityScorer
from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.model import Plugin
from cuecard.runtime.writer import dump
from cuecard.simulation.live import LiveCustomer
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

HERE = os.path.dirname(os.path.abspath(__file__))
THESIS = {
    "top1": {"none": 15, "after": 45},
    "top5": {"none": 20, "after": 76},
    "mean_curiosity": {"none": 0.55, "after": 0.30},
    "update_ms_gpu": 55.7,
    "exploration_at_beta_1": 77,
    "questions": {"curious": 2.4, "non-curious": 0.6},
    "unique": {"curious": 30.6, "non-curious": 21.3},
}
BETAS = tuple(round(0.1 * i, 1) for i in range(11))
# online settings beside the defaults (the thesis gives no learning rate; "agent": an update changes only the
# first layer's column of the agent action, so what is learned about one action does not spread to the others)
VARIANTS = {
    "all layers, rate 0.003": {"learning_rate": 0.003},
    "all layers, rate 0.01": {},
    "all layers, rate 0.03": {"learning_rate": 0.03},
    "agent column, rate 1": {"scope": "agent", "learning_rate": 1.0},
}
# in closed loop beside the defaults: exploring only candidates at least this share as probable as the most
# appropriate one (min_share; the thesis explores the whole top k)
LOOP_VARIANTS = {"min_share 0.5": {"min_share": 0.5}, "min_share 0.9": {"min_share": 0.9}}


def yates(a: dict, b: dict) -> tuple[float, float]:
    table = [[a["appropriate"], a["replies"] - a["appropriate"]], [b["appropriate"], b["replies"] - b["appropriate"]]]
    if table[0] == table[1]:
        return 0.0, 1.0
    chi2, p, _, _ = chi2_contingency(table, correction=True)
    return float(chi2), float(p)


def one_seed(
    seed: int, n: int, params: CuriosityParams, live_n: int, explore_n: int, variants: dict, loop_variants, log
) -> dict:
    scenario = load_scenario("camera-shop")
    interactions = list(simulate(scenario, n, seed=seed))
    cut = int(0.75 * len(interactions))
    train, test = interactions[:cut], interactions[cut:]
    started = time.perf_counter()
    ruleset, _ = compile_corpus(train, params_from_options(plugin_alternatives=params.k - 1), name="camera-shop")
    log(f"seed {seed}: compiled {len(train)} interactions in {time.perf_counter() - started:.0f} s")
    trained = train_curiosity(curiosity_data(ruleset, train), params)
    log(f"seed {seed}: trained the curiosity learner in {trained.seconds:.0f} s ({len(trained.history)} epochs)")
    with tempfile.TemporaryDirectory() as tmp:
        rules_path = os.path.join(tmp, "shop.yaml")
        with open(rules_path, "w", encoding="utf-8") as fh:
            fh.write(dump(ruleset))
        manifest = os.path.join(tmp, "shop.curiosity.yaml")
        write_plugin(trained, manifest, ruleset_path=rules_path, corpus_path=None)
        plugin = Plugin("curiosity-mlp", "shop.curiosity.yaml")
        scorer = CuriosityScorer().fit(manifest, ruleset)
        curious = Interpreter(ruleset, scorers=[(plugin, scorer)])
        plain = replace_scorers(curious, [])

        scores = adaptation_scores(scorer, ruleset, test).summary(params.k)
        rules_ms = 1000 * rules_turn_seconds(plain, test)
        scores["rules_turn_ms_median"] = round(rules_ms, 3)
        scores["update_over_rules_turn"] = round(scores["update_ms_mean"] / rules_ms, 2)
        log(f"seed {seed}: adaptation measured on {scores['turns']} held-out customer turns")
        by_variant = {}
        for name, options in variants.items():  # on fewer interactions: each online update costs milliseconds
            other = CuriosityScorer(**options).fit(manifest, ruleset)
            by_variant[name] = adaptation_scores(other, ruleset, test[:explore_n]).summary(params.k)

        exploration = {}
        for beta in BETAS:
            exploration[str(beta)] = exploration_rate(with_options(curious, beta=beta), test[:explore_n])
        rates = ", ".join(f"{b}: {e['rate']}%" for b, e in exploration.items())
        log(f"seed {seed}: exploration rate at beta {rates}")

        robots = {"non-curious": plain, "curious": curious}
        robots.update({f"curious, {name}": with_options(curious, **options) for name, options in loop_variants.items()})
        loop = {}
        for name, robot in robots.items():
            customers = LiveCustomer(scenario, seed=seed)  # the same customers for every robot
            loop[name] = closed_loop(list(customers.conversations(Session(robot), live_n)))
            if name != "non-curious":
                chi2, p = yates(loop[name], loop["non-curious"])
                loop[name]["yates"] = {"chi2": round(chi2, 2), "p": p}
        log(f"seed {seed}: closed loop with {live_n} live customers per robot")
    return {
        "seed": seed,
        "interactions": n,
        "train": len(train),
        "test": len(test),
        "ruleset": {
            "customer_actions": len(ruleset.actions_of("customer")),
            "agent_actions": len(ruleset.actions_of("agent")),
            "rules": len(ruleset.rules),
        },
        "training": {
            "seconds": round(trained.seconds, 1),
            "epochs": len(trained.history),
            "best_epoch": trained.best_epoch,
            "parameters": trained.parameters,
            **trained.validation,
        },
        "adaptation": scores,
        "variants": by_variant,
        "exploration": exploration,
        "closed_loop": loop,
    }


def _mean_sd(values, digits: int = 1) -> str:
    values = [v for v in values if v is not None]
    if not values:
        return "-"
    if len(values) == 1:
        return f"{values[0]:.{digits}f}"
    return f"{np.mean(values):.{digits}f} ± {np.std(values):.{digits}f}"


def print_tables(results: list[dict], k: int) -> None:
    seeds = ", ".join(str(r["seed"]) for r in results)
    print(f"\nSection 3.5: next customer action on held-out turns (seeds {seeds}; mean ± sd over seeds)")
    print(f"{'':<34}{'no adaptation':>16}{'adapted (thesis)':>18}{'prospective':>14}{'thesis':>14}")
    for key, label in (("top1", "top-1 accuracy %"), (f"top{k}", f"top-{k} accuracy %")):
        cells = [_mean_sd([r["adaptation"][key][c] for r in results]) for c in ("none", "after", "prospective")]
        thesis = THESIS.get(key, {})
        figure = f"{thesis.get('none')} -> {thesis.get('after')}"
        print(f"{label:<34}{cells[0]:>16}{cells[1]:>18}{cells[2]:>14}{figure:>14}")
    cur = [_mean_sd([r["adaptation"]["mean_curiosity"][c] * 100 for r in results]) for c in ("none", "after")]
    print(f"{'mean curiosity (x100)':<34}{cur[0]:>16}{cur[1]:>18}{'':>14}{'55 -> 30':>14}")
    a = [r["adaptation"] for r in results]
    update, steps = _mean_sd([x["update_ms_mean"] for x in a], 2), _mean_sd([x["updates_per_turn"] for x in a], 2)
    turn = _mean_sd([x["rules_turn_ms_median"] for x in a], 2)
    ratio = _mean_sd([x["update_over_rules_turn"] for x in a], 2)
    print(
        f"one online update: {update} ms ({steps} gradient steps); one rules-only turn: {turn} ms; "
        f"ratio {ratio} (thesis: 55.7 ms per update on a GPU)"
    )
    variants = list(results[0]["variants"])
    if variants:
        print("\nOther online settings (the defaults: all layers, rate 0.01): as the thesis measures / prospectively")
        print(f"{'':<26}{'top-1':>14}{f'top-{k}':>14}{'top-1 prosp.':>14}{'curiosity':>14}{'steps':>12}{'ms':>14}")
        for name in variants:
            rs = [r["variants"][name] for r in results]
            cells = (
                _mean_sd([x["top1"]["after"] for x in rs]),
                _mean_sd([x[f"top{k}"]["after"] for x in rs]),
                _mean_sd([x["top1"]["prospective"] for x in rs]),
                _mean_sd([x["mean_curiosity"]["after"] for x in rs], 2),
                _mean_sd([x["updates_per_turn"] for x in rs]),
                _mean_sd([x["update_ms_mean"] for x in rs], 2),
            )
            print(f"{name:<26}" + "".join(f"{c:>14}" for c in cells[:4]) + f"{cells[4]:>12}{cells[5]:>14}")
    print("\nAppendix 3.9: exploration rate (% of turns not saying the rule's own action) against beta")
    print("beta  " + "".join(f"{b:>7}" for b in BETAS))
    print("rate  " + "".join(f"{np.mean([r['exploration'][str(b)]['rate'] for r in results]):>7.1f}" for b in BETAS))
    print("(thesis Figure 3.13: 77% at beta 1)")
    print("\nSection 3.6.5: closed loop with simulated live customers, per interaction (mean over seeds)")
    robots = list(results[0]["closed_loop"])
    print(f"{'':<34}" + "".join(f"{name[:24]:>26}" for name in robots) + f"{'thesis':>16}")
    for key, label, thesis in (
        ("questions_per_interaction", "questions asked", "2.4 vs 0.6"),
        ("ask_type_per_interaction", "... of them 'what sort of ...'", ""),
        ("questions_in_turn_per_interaction", "... on turns a question fits", ""),
        ("question_turns_per_interaction", "turns a question fits (ceiling)", ""),
        ("unique_utterances_per_interaction", "unique agent utterances", "30.6 vs 21.3"),
        ("turns_per_interaction", "turns", ""),
        ("appropriate_share", "replies appropriate by gold %", ""),
    ):
        cells = [_mean_sd([r["closed_loop"][name][key] for r in results], 2) for name in robots]
        print(f"{label:<34}" + "".join(f"{c:>26}" for c in cells) + f"{thesis:>16}")
    base = [np.mean([r["closed_loop"]["non-curious"][key] for r in results]) for key in ("questions_per_interaction",
            "unique_utterances_per_interaction")]  # fmt: skip
    for name in robots[1:]:
        q = np.mean([r["closed_loop"][name]["questions_per_interaction"] for r in results])
        u = np.mean([r["closed_loop"][name]["unique_utterances_per_interaction"] for r in results])
        ys = [(r["seed"], r["closed_loop"][name]["yates"]) for r in results]
        tests = "; ".join(f"seed {seed} chi2 {y['chi2']}, p = {y['p']:.3g}" for seed, y in ys)
        print(
            f"{name}: questions x{q / base[0] if base[0] else float('nan'):.2f}, unique utterances "
            f"x{u / base[1] if base[1] else float('nan'):.2f} (thesis x4.0, x1.4); appropriate vs the rules: {tests}"
        )


def write_png(results: list[dict], path: str) -> None:
    from cuecard.evaluation.figures import pyplot

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5, 3.2))
    for r in results:
        ax.plot(BETAS, [r["exploration"][str(b)]["rate"] for b in BETAS], marker="o", label=f"seed {r['seed']}")
    ax.axhline(THESIS["exploration_at_beta_1"], color="grey", linestyle=":", label="thesis at beta 1")
    ax.set_xlabel("beta")
    ax.set_ylabel("exploration rate (%)")
    ax.set_ylim(0, 100)
    ax.legend(fontsize=7)
    ax.set_title("Turns not saying the rule's own action (cf. Figure 3.13)", fontsize=9)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=2000, help="interactions per seed (default 2000)")
    parser.add_argument("--seeds", default="0,1,2", help="comma-separated seeds (default 0,1,2)")
    parser.add_argument("--live", type=int, default=200, help="live customers per robot and seed (default 200)")
    parser.add_argument(
        "--explore", type=int, default=100, help="held-out interactions replayed per beta and per other online setting"
    )
    parser.add_argument("--quick", action="store_true", help="the defaults only: no other online settings")
    parser.add_argument("--out", default=os.path.join(HERE, "results", "curiosity_eval.json"))
    parser.add_argument("--png", default=os.path.join(HERE, "results", "curiosity_exploration.png"))
    args = parser.parse_args(argv)
    params = CuriosityParams()
    results = []
    for seed in (int(s) for s in args.seeds.split(",")):
        variants, loop_variants = ({}, {}) if args.quick else (VARIANTS, LOOP_VARIANTS)
        results.append(
            one_seed(
                seed,
                args.n,
                params,
                args.live,
                args.explore,
                variants,
                loop_variants,
                lambda m: print(m, file=sys.stderr, flush=True),
            )
        )
    print_tables(results, params.k)
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as fh:
        json.dump({"params": params.as_dict(), "thesis": THESIS, "results": results}, fh, indent=1)
    write_png(results, args.png)
    print(f"\nwrote {args.out} and {args.png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
