"""Offline evaluation on the travel-agent default corpus, beside the thesis's Table 4.6.

Simulates the default corpus (192 interactions, seed 0), cross-validates every
condition (10 folds by default; --folds loo for the thesis's hold-one-out),
prints the table with Yates' chi-squared tests against proposed, how long it
took, and writes benchmarks/results/offline_eval.json and offline_eval.png.

    python benchmarks/offline_eval.py [--folds 10] [--n 192] [--seed 0]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

from cuecard.evaluation.offline import THESIS_TABLE_4_6, evaluate, format_table, write_chart
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--folds", default="10")
    parser.add_argument("--n", type=int, default=192)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results", "offline_eval.json"))
    args = parser.parse_args(argv)
    folds = args.folds if args.folds == "loo" else int(args.folds)
    interactions = list(simulate(load_scenario("travel-agent"), args.n, seed=args.seed))
    start = time.perf_counter()
    result = evaluate(
        interactions,
        folds=folds,
        progress=lambda step: print(f"  fold {step.fold + 1}: {step.condition}", file=sys.stderr, flush=True),
    )
    seconds = time.perf_counter() - start
    print(f"travel-agent, {args.n} interactions (seed {args.seed}), {result.folds} folds, {seconds:.0f} s\n")
    print(format_table(result))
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
    print(f"\nresults written to {args.out} and {chart}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
