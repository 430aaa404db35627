"""Simulator benchmark: 50,000 camera-shop interactions streamed to disk, then corpus stats.

Prints interactions per second, resident memory at checkpoints (it must stay
flat: interactions are written as they are made), and the corpus statistics
beside the thesis's figures for its simulated camera-shop corpus (section
2.4.2 and 2.5.2: 50,000 interactions, 619,848 turns, customer vocabulary 938
and shopkeeper vocabulary 1,255 words).

    python benchmarks/simulate.py                  # 50,000 interactions
    python benchmarks/simulate.py -n 5000 --keep /tmp/cs.jsonl
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import sys
import tempfile
import time

from cuecard.corpus.readers import CorpusReader, write_corpus
from cuecard.corpus.stats import corpus_stats
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import Simulator

THESIS = {"interactions": 50_000, "turns": 619_848, "customer_vocabulary": 938, "agent_vocabulary": 1255}


def rss_mib() -> float:
    with open("/proc/self/status", encoding="ascii") as fh:
        for line in fh:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def peak_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=50_000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--keep", help="keep the corpus at this path (default: a temporary file)")
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results", "simulate.json"))
    args = parser.parse_args(argv)

    scenario = load_scenario("camera-shop")
    folder = tempfile.mkdtemp()
    path = args.keep or os.path.join(folder, "camera_shop.jsonl")
    checkpoints = []
    step = max(1, args.n // 10)
    start = time.perf_counter()

    def watched():
        for i, interaction in enumerate(Simulator(scenario, seed=args.seed).interactions(args.n), start=1):
            yield interaction
            if i % step == 0:
                checkpoints.append((i, time.perf_counter() - start, rss_mib()))
                print(
                    f"  {i:>7} interactions  {checkpoints[-1][1]:6.1f} s  rss {checkpoints[-1][2]:6.1f} MiB",
                    file=sys.stderr,
                    flush=True,
                )

    write_corpus(watched(), path)
    sim_seconds = time.perf_counter() - start
    sim_peak = peak_mib()
    size_mb = os.path.getsize(path) / 1e6

    start = time.perf_counter()
    stats = corpus_stats(CorpusReader(path))
    stats_seconds = time.perf_counter() - start

    print(
        f"\nsimulated {args.n} camera-shop interactions in {sim_seconds:.1f} s: {args.n / sim_seconds:.0f} "
        "interactions/s, "
        f"file {size_mb:.0f} MB, peak RSS {sim_peak:.0f} MiB"
    )
    first, last = checkpoints[0], checkpoints[-1]
    print(
        f"RSS after {first[0]} interactions {first[2]:.1f} MiB, after {last[0]}: {last[2]:.1f} MiB "
        f"({last[2] - first[2]:+.1f} MiB: {'flat' if last[2] - first[2] < 50 else 'GROWING'})"
    )
    print(f"corpus stats read it back in {stats_seconds:.1f} s ({args.n / stats_seconds:.0f} interactions/s)\n")
    rows = [
        ("interactions", stats.interactions, THESIS["interactions"]),
        ("turns (customer/shopkeeper pairs)", stats.turns, THESIS["turns"]),
        (
            "turns per interaction",
            round(stats.turns_per_interaction, 2),
            round(THESIS["turns"] / THESIS["interactions"], 2),
        ),
        ("customer vocabulary (words)", stats.vocabulary["customer"], THESIS["customer_vocabulary"]),
        ("shopkeeper vocabulary (words)", stats.vocabulary["agent"], THESIS["agent_vocabulary"]),
        ("word error rate", f"{100 * stats.word_error_rate:.1f}%", "23% (travel agent, 4.3.3)"),
    ]
    print(f"{'':36} {'cuecard':>12} {'thesis':>26}")
    for name, ours, theirs in rows:
        print(f"{name:36} {ours!s:>12} {theirs!s:>26}")
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as fh:
        json.dump(
            {
                "machine": platform.platform(),
                "cpus": os.cpu_count(),
                "n": args.n,
                "seconds": sim_seconds,
                "interactions_per_second": args.n / sim_seconds,
                "peak_rss_mib": sim_peak,
                "file_mb": size_mb,
                "checkpoints": checkpoints,
                "stats_seconds": stats_seconds,
                "stats": stats.as_dict(),
                "thesis": THESIS,
            },
            fh,
            indent=2,
        )
    print(f"\nresults written to {args.out}")
    if not args.keep:
        os.unlink(path)
        os.rmdir(folder)
    return 0


if __name__ == "__main__":
    sys.exit(main())
