"""Offline evaluation on the travel-agent default corpus, beside the thesis's Table 4.6.

Simulates the default corpus (192 interactions, seed 0), cross-validates every
condition (10 folds by default; --folds loo for the thesis's hold-one-out),
prints the table with Yates' chi-squared tests against proposed, how long it
took, and writes benchmarks/results/offline_eval.json and offline_eval.png.
With ``--seeds`` each seed's corpus in turn (the JSON and chart are the last
seed's); every run writes its tables to benchmarks/results/offline_eval.md.

    python benchmarks/offline_eval.py [--folds 10] [--n 192] [--seed 0]
    python benchmarks/offline_eval.py --seeds 0-2 --folds 5 --conditions proposed,nearest-neighbour
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

from compile_quality import seeds_of
from results_file import write_results

from cuecard.evaluation.offline import THESIS_TABLE_4_6, evaluate, format_table, write_chart
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--folds", default="10")
    parser.add_argument("--n", type=int, default=192)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--seeds", help="several corpora, e.g. '0-2' or '0,3' (instead of --seed)")
    parser.add_argument("--conditions", help="comma-separated conditions (default: all)")
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results", "offline_eval.json"))
    args = parser.parse_args(argv)
    folds = args.folds if args.folds == "loo" else int(args.folds)
    conditions = args.conditions.split(",") if args.conditions else None
    tables = []
    for seed in seeds_of(args.seeds) if args.seeds else [args.seed]:
        interactions = list(simulate(load_scenario("travel-agent"), args.n, seed=seed))
        start = time.perf_counter()
        result = evaluate(
            interactions,
            folds=folds,
            conditions=conditions,
            progress=lambda step: print(f"  fold {step.fold + 1}: {step.condition}", file=sys.stderr, flush=True),
        )
        seconds = time.perf_counter() - start
        tables.append(f"travel-agent, {args.n} interactions (seed {seed}), {result.folds} folds, {seconds:.0f} s\n")
        tables.append(format_table(result) + "\n")
        print(tables[-2])
        print(tables[-1])
        args.seed = seed
    chart = os.path.splitext(args.out)[0] + ".png"
    write_chart(result, chart)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as fh:
        json.dump(
            {
                "interactions": args.n,
                "seed": args.seed,
                "folds": result.folds,
                "seconds": seconds,
                "counts": result.counts(),
                "versus_proposed": result.versus(),
                "proposed": result.diagnostics(),
                "thesis_table_4_6": THESIS_TABLE_4_6,
            },
            fh,
            indent=2,
        )
    table = write_results("offline_eval", "Offline evaluation, travel agent (thesis Table 4.6)", "\n".join(tables))
    print(f"\nresults written to {args.out}, {chart} and {table}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
