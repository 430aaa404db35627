"""Compile benchmark: time and peak memory per stage.

Corpora: the travel-agent default (192 interactions) and camera-shop corpora
of 5,000 and (with --full) 50,000 interactions, simulated with seed 0.  Per
stage it prints wall time and the stage's peak resident memory (the kernel's
high-water mark, reset as each stage starts; Linux), and with --tracemalloc
the peak of Python-tracked memory as well (which slows the stages down); at
the end the process's peak resident set and, with --full, the ratio of the
50,000 compile's time to the 5,000 one's.
The topic-clustering stage is shown beside the thesis's 10.0 s per run
(section 4.5.2, 192 interactions).

    python benchmarks/compile.py            # travel agent + camera shop 5,000
    python benchmarks/compile.py --full     # + camera shop 50,000 (the thesis's size)
    python benchmarks/compile.py --full --dask 2   # each again on a local Dask cluster of 2 workers
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import platform
import resource
import sys
import time

from cuecard.compiler.pipeline import compile_corpus
from cuecard.runtime.writer import dump
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

THESIS_TOPIC_SECONDS = 10.0


def _high_water_mib() -> float | None:
    """This process's peak resident memory since the last reset, or None where the kernel does not say."""
    try:
        with open("/proc/self/status") as fh:
            return next(int(line.split()[1]) / 1024 for line in fh if line.startswith("VmHWM:"))
    except (OSError, StopIteration):
        return None


def _reset_high_water() -> None:
    try:
        with open("/proc/self/clear_refs", "w") as fh:
            fh.write("5")  # resets VmHWM to the current resident set
    except OSError:
        pass


def run(scenario: str, n: int, tracemalloc: bool = False, workers=None, interactions=None) -> dict:
    interactions = interactions if interactions is not None else list(simulate(load_scenario(scenario), n, seed=0))
    stage_rss = []

    def stage_starts(message: str) -> None:
        stage_rss.append(_high_water_mib())  # the peak of the stage before (the first: of the simulation)
        _reset_high_water()
        print(f"    {message}", file=sys.stderr, flush=True)

    start = time.perf_counter()
    ruleset, report = compile_corpus(
        interactions,
        name=scenario,
        corpus=f"{scenario} n={n} seed=0",
        progress=stage_starts,
        profile_memory=tracemalloc,
        workers=workers,
    )
    total = time.perf_counter() - start
    stage_rss = stage_rss[1:] + [_high_water_mib()]
    return {
        "corpus": f"{scenario} ({n})" + (" on Dask" if workers is not None else ""),
        "n": n,
        "sha256": hashlib.sha256(dump(ruleset).encode()).hexdigest(),
        "seconds": total,
        "stages": [
            {"name": s.name, "seconds": s.seconds, "peak_rss_mib": rss, "peak_mib": s.peak_mib, "summary": s.summary}
            for s, rss in zip(report.stages, stage_rss)
        ],
        "counts": report.counts,
        # resetting the high-water mark resets getrusage's too: the run's peak is its stages' highest
        "peak_rss_mib": max(
            [resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024] + [r for r in stage_rss if r is not None]
        ),
    }


def _print(r: dict, traced: bool) -> None:
    print(f"\n{r['corpus']}: {r['seconds']:.1f} s, peak RSS {r['peak_rss_mib']:.0f} MiB")
    if "identical" in r:
        print(
            f"  on a local Dask cluster (started in {r['cluster_start_seconds']:.1f} s, not counted; peak RSS of "
            f"this process only): rule set {'identical to' if r['identical'] else 'DIFFERENT from'} "
            "the one-process compile"
        )
    header = f"  {'stage':<20} {'seconds':>8} {'peak RSS MiB':>13}" + (f" {'traced MiB':>11}" if traced else "")
    print(header + "  summary")
    for s in r["stages"]:
        rss = f"{s['peak_rss_mib']:>13.0f}" if s["peak_rss_mib"] is not None else f"{'-':>13}"
        extra = f" {s['peak_mib']:>11.1f}" if traced else ""
        print(f"  {s['name']:<20} {s['seconds']:>8.2f} {rss}{extra}  {s['summary']}")
    topic = next(s for s in r["stages"] if s["name"] == "topics")
    print(f"  topic clustering {topic['seconds']:.2f} s (thesis: {THESIS_TOPIC_SECONDS} s per run on 192 interactions)")
    print(f"  counts: {r['counts']}", flush=True)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--full", action="store_true", help="also compile 50,000 camera-shop interactions")
    parser.add_argument("--only", help="compile just this one, e.g. camera-shop:50000")
    parser.add_argument("--tracemalloc", action="store_true", help="also the peak of Python-tracked memory per stage")
    parser.add_argument(
        "--dask",
        type=int,
        metavar="N",
        help="compile each corpus again on a local Dask cluster of N workers and compare the rule sets' bytes",
    )
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results", "compile.json"))
    args = parser.parse_args(argv)
    plan = [("travel-agent", 192), ("camera-shop", 5000)] + ([("camera-shop", 50000)] if args.full else [])
    if args.only:
        scenario, _, n = args.only.partition(":")
        plan = [(scenario, int(n or 0) or load_scenario(scenario).interactions)]
    results = []

    def done(result: dict) -> None:
        # each corpus is printed and written as it finishes: a 50,000-interaction run takes minutes
        results.append(result)
        _print(result, args.tracemalloc)
        os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
        with open(args.out, "w", encoding="utf-8") as fh:
            json.dump({"machine": platform.platform(), "cpus": os.cpu_count(), "results": results}, fh, indent=2)

    for scenario, n in plan:
        print(f"compiling {scenario} ({n} interactions) ...", file=sys.stderr, flush=True)
        interactions = list(simulate(load_scenario(scenario), n, seed=0))
        done(run(scenario, n, args.tracemalloc, interactions=interactions))
        if args.dask:
            from cuecard.compiler.workers import dask_workers

            start = time.perf_counter()
            with dask_workers(workers=args.dask) as workers:
                started = time.perf_counter() - start
                print(f"  again on Dask ({args.dask} workers, started in {started:.1f} s) ...", file=sys.stderr)
                on_dask = run(scenario, n, args.tracemalloc, workers, interactions)
            on_dask["cluster_start_seconds"] = started
            on_dask["identical"] = on_dask["sha256"] == results[-1]["sha256"]
            done(on_dask)
        del interactions
    print(f"\n{'corpus':<32} {'seconds':>8} {'peak RSS MiB':>13}  same bytes")
    for r in results:
        same = {True: "yes", False: "NO"}.get(r.get("identical"), "")
        print(f"{r['corpus']:<32} {r['seconds']:>8.1f} {r['peak_rss_mib']:>13.0f}  {same}")
    camera = {r["n"]: r["seconds"] for r in results if r["corpus"].startswith("camera-shop") and "identical" not in r}
    if 5000 in camera and 50000 in camera:
        print(f"\ntime(50,000) / time(5,000) = {camera[50000] / camera[5000]:.2f} (aim: at most 12)")
    print(f"\nresults written to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
