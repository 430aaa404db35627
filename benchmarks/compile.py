"""Compile benchmark: time and peak memory per stage.

Corpora: the travel-agent default (192 interactions) and camera-shop corpora
of 5,000 and (with --full) 50,000 interactions, simulated with seed 0.  Per
stage it prints wall time and the peak of Python-tracked memory
(tracemalloc, numpy included); at the end the process's peak resident set.
The topic-clustering stage is shown beside the thesis's 10.0 s per run
(section 4.5.2, 192 interactions).

    python benchmarks/compile.py            # travel agent + camera shop 5,000
    python benchmarks/compile.py --full     # + camera shop 50,000 (the thesis's size)
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import sys
import time

from cuecard.compiler.pipeline import compile_corpus
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

THESIS_TOPIC_SECONDS = 10.0


def run(scenario: str, n: int) -> dict:
    interactions = list(simulate(load_scenario(scenario), n, seed=0))
    start = time.perf_counter()
    ruleset, report = compile_corpus(
        interactions,
        name=scenario,
        corpus=f"{scenario} n={n} seed=0",
        progress=lambda m: print(f"    {m}", file=sys.stderr, flush=True),
        profile_memory=True,
    )
    total = time.perf_counter() - start
    return {
        "corpus": f"{scenario} ({n})",
        "seconds": total,
        "stages": [
            {"name": s.name, "seconds": s.seconds, "peak_mib": s.peak_mib, "summary": s.summary} for s in report.stages
        ],
        "counts": report.counts,
        "peak_rss_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--full", action="store_true", help="also compile 50,000 camera-shop interactions")
    parser.add_argument("--only", help="compile just this one, e.g. camera-shop:50000")
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results", "compile.json"))
    args = parser.parse_args(argv)
    plan = [("travel-agent", 192), ("camera-shop", 5000)] + ([("camera-shop", 50000)] if args.full else [])
    if args.only:
        scenario, _, n = args.only.partition(":")
        plan = [(scenario, int(n or 0) or load_scenario(scenario).interactions)]
    results = []
    for scenario, n in plan:
        print(f"compiling {scenario} ({n} interactions) ...", file=sys.stderr, flush=True)
        results.append(run(scenario, n))
    for r in results:
        print(f"\n{r['corpus']}: {r['seconds']:.1f} s, peak RSS so far {r['peak_rss_mib']:.0f} MiB")
        print(f"  {'stage':<20} {'seconds':>8} {'peak MiB':>9}  summary")
        for s in r["stages"]:
            print(f"  {s['name']:<20} {s['seconds']:>8.2f} {s['peak_mib']:>9.1f}  {s['summary']}")
        topic = next(s for s in r["stages"] if s["name"] == "topics")
        print(
            f"  topic clustering {topic['seconds']:.2f} s (thesis: {THESIS_TOPIC_SECONDS} s per run on 192 "
            "interactions)"
        )
        print(f"  counts: {r['counts']}")
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as fh:
        json.dump({"machine": platform.platform(), "cpus": os.cpu_count(), "results": results}, fh, indent=2)
    print(f"\nresults written to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
