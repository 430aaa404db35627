"""Speech clustering quality against the size of the clustered sample: the curve the default is chosen from.

Beyond ``sample_size`` utterances of a role the compiler clusters a
deterministic sample and assigns the rest to the nearest centroid
(:mod:`cuecard.compiler.speech_clustering`); its distance matrices grow with
the square of the sample.  For each seed this script simulates the scenario,
vectorises both roles as the compiler does, clusters them with each sample
size, and measures against the simulator's gold (intent and topic of each
turn, which the compiler never reads):

- NMI and ARI of the cluster labels against the gold intent+topic of every
  utterance (unclustered utterances count as one label, so dropping
  utterances costs too), and the share clustered;
- clusters found, seconds, and the peak resident memory of the clustering
  (the kernel's high-water mark, reset before each run).

    python benchmarks/sample_size.py                       # camera shop 5,000, seeds 0-2
    python benchmarks/sample_size.py --sizes 2000,8000 --seeds 0 --n 2000
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from dataclasses import replace

import numpy as np
from sklearn.metrics import adjusted_rand_score, normalized_mutual_info_score

from cuecard.compiler.params import CompileParams
from cuecard.compiler.speech_clustering import cluster_speech
from cuecard.compiler.stages.turns import turns
from cuecard.compiler.stages.vectors import vectors
from cuecard.compiler.state import CompileState
from cuecard.corpus.turn_taking import normalise_turns
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

SIZES = (2000, 4000, 8000, 12000, 16000, 25000)


def reset_peak_rss() -> None:
    """Reset the kernel's resident-set high-water mark of this process (Linux)."""
    with open("/proc/self/clear_refs", "w") as fh:
        fh.write("5")


def peak_rss_mib() -> float:
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def measure(scenario: str, n: int, seed: int, sizes) -> list[dict]:
    corpus = list(simulate(load_scenario(scenario), n, seed=seed))
    state = vectors(turns(CompileState.start(corpus, CompileParams(), scenario)))
    normal = [normalise_turns(i) for i in corpus]  # gold stays here; the order matches the compiler's
    rows = []
    for role, found in state.vectors.items():
        utterances = state.utterances[role]
        gold = ["{intent}|{topic}".format(**normal[u.interaction].turns[u.turn].gold) for u in utterances]
        measured = {}
        for size in sizes:
            sample = min(size, len(utterances))
            if sample in measured:  # past the role's size: the whole role, measured once
                rows.append({**measured[sample], "size": size})
                continue
            params = replace(CompileParams().speech, sample_size=sample)
            reset_peak_rss()
            start = time.perf_counter()
            clusters = cluster_speech(found.matrix, params)
            seconds = time.perf_counter() - start
            labels = np.asarray(clusters.labels)
            measured[sample] = {
                "seed": seed,
                "role": role,
                "size": size,
                "utterances": len(utterances),
                "sample": sample,
                "clusters": clusters.n_clusters,
                "clustered": clusters.share_clustered,
                "nmi": normalized_mutual_info_score(gold, labels),
                "ari": adjusted_rand_score(gold, labels),
                "seconds": seconds,
                "peak_mib": peak_rss_mib(),
            }
            rows.append(measured[sample])
            r = rows[-1]
            print(
                f"  seed {seed} {role:<8} sample {r['sample']:>6,}: {r['clusters']:>4} clusters, "
                f"{100 * r['clustered']:.0f}% clustered, NMI {r['nmi']:.3f}, ARI {r['ari']:.3f}, "
                f"{seconds:.1f} s, peak {r['peak_mib']:.0f} MiB",
                file=sys.stderr,
                flush=True,
            )
    return rows


def _mean_sd(values, fmt: str) -> str:
    spread = statistics.stdev(values) if len(values) > 1 else 0.0
    return f"{format(statistics.mean(values), fmt)} ({format(spread, fmt)})"


def _seeds(text: str) -> list[int]:
    if "-" in text:
        low, high = text.split("-")
        return list(range(int(low), int(high) + 1))
    return [int(s) for s in text.split(",")]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="camera-shop")
    parser.add_argument("--n", type=int, default=5000, help="interactions per simulated corpus")
    parser.add_argument("--seeds", default="0-2")
    parser.add_argument("--sizes", default=",".join(map(str, SIZES)))
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results", "sample_size.json"))
    args = parser.parse_args(argv)
    sizes = sorted(int(s) for s in args.sizes.split(","))
    rows = []
    for seed in _seeds(args.seeds):
        print(f"{args.scenario} ({args.n} interactions), seed {seed} ...", file=sys.stderr, flush=True)
        rows.extend(measure(args.scenario, args.n, seed, sizes))
    print(f"\n{args.scenario} ({args.n} interactions): speech clustering against the sample size, mean (sd) over seeds")
    print(
        f"  {'role':<8} {'sample':>16} {'clusters':>12} {'clustered':>11} {'NMI':>13} {'ARI':>13} "
        f"{'seconds':>9} {'peak MiB':>9}"
    )
    for role in ("customer", "agent"):
        for size in sizes:
            got = [r for r in rows if r["role"] == role and r["size"] == size]

            cell = lambda key, fmt, got=got: _mean_sd([r[key] for r in got], fmt)  # noqa: E731
            print(
                f"  {role:<8} {cell('sample', ',.0f'):>16} {cell('clusters', '.0f'):>12} "
                f"{cell('clustered', '.2f'):>11} "
                f"{cell('nmi', '.3f'):>13} {cell('ari', '.3f'):>13} {statistics.mean(r['seconds'] for r in got):>9.1f} "
                f"{max(r['peak_mib'] for r in got):>9.0f}"
            )
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as fh:
        json.dump({"scenario": args.scenario, "n": args.n, "rows": rows}, fh, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
