"""What a compiled file holds, per scenario, size and seed: actions, phrasings, examples, rules, lines and time.

The size a reader faces, at the thesis's scale too (the camera shop of 50,000
interactions, section 2.6's), where compile_quality.py's per-turn measures
would take long: per seed, simulate, compile with the defaults (or the
options given), and count the customer and agent actions, the utterances each
shows (phrasings and examples) and the examples beside its phrasings, the
rules, the lines of the written file, and the compile's seconds.

    python benchmarks/act_counts.py --scenario camera-shop --n 50000 --seeds 1
    python benchmarks/act_counts.py --scenario camera-shop --n 2000 --seeds 0-2
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

from compile_quality import seeds_of
from results_file import write_results

from cuecard.compiler.params import params_from_options
from cuecard.compiler.pipeline import compile_corpus
from cuecard.runtime.writer import dump
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

ROWS = (
    ("customer", "customer actions", "{:.0f}"),
    ("agent", "agent actions", "{:.0f}"),
    ("phrasings", "phrasings per action", "{:.2f}"),
    ("examples", "examples per action (beside its phrasings)", "{:.2f}"),
    ("utterances", "utterances per action (phrasings and examples)", "{:.2f}"),
    ("rules", "rules", "{:.0f}"),
    ("lines", "lines of the file", "{:.0f}"),
    ("seconds", "compile seconds", "{:.0f}"),
)


def measure(scenario: str, n: int, seed: int, params) -> dict:
    corpus = list(simulate(load_scenario(scenario), n, seed=seed))
    start = time.perf_counter()
    ruleset, _ = compile_corpus(corpus, params, name=scenario)
    seconds = time.perf_counter() - start
    actions = [a for a in ruleset.actions if a.says]
    phrasings = [len(getattr(a, "phrasings", (a.says,))) for a in actions]
    return {
        "customer": len(ruleset.actions_of("customer")),
        "agent": len(ruleset.actions_of("agent")),
        "phrasings": statistics.mean(phrasings) if phrasings else 0.0,
        "examples": statistics.mean(len(a.examples) for a in actions) if actions else 0.0,
        "utterances": statistics.mean(len(a.utterances) for a in actions) if actions else 0.0,
        "rules": len(ruleset.rules),
        "lines": len(dump(ruleset).splitlines()),
        "seconds": seconds,
    }


def table(scenario: str, n: int, seeds: list[int], results: list[dict]) -> str:
    head = f"{scenario}, {n} interactions\n\n{'':48}" + "".join(f"{'seed ' + str(s):>10}" for s in seeds)
    lines = [head + (f"{'mean':>10}" if len(seeds) > 1 else "")]
    for key, label, fmt in ROWS:
        values = [r[key] for r in results]
        mean = f"{fmt.format(statistics.mean(values)):>10}" if len(values) > 1 else ""
        lines.append(f"{label:48}" + "".join(f"{fmt.format(v):>10}" for v in values) + mean)
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="camera-shop")
    parser.add_argument("--n", type=int, default=2000, help="interactions per corpus (default 2000)")
    parser.add_argument("--seeds", default="0", help="seeds: 0-2 or 0,3 (default 0)")
    parser.add_argument("--acts", help="both, agent, customer or none (default: the compiler's)")
    parser.add_argument("--results", help="name of the table in benchmarks/results/ (default: by scenario and size)")
    args = parser.parse_args(argv)
    params = params_from_options(**({"acts": args.acts} if args.acts else {}))
    seeds = seeds_of(args.seeds)
    results = []
    for seed in seeds:
        print(f"seed {seed} ...", file=sys.stderr, flush=True)
        results.append(measure(args.scenario, args.n, seed, params))
    text = table(args.scenario, args.n, seeds, results)
    print(text)
    name = args.results or f"act_counts-{args.scenario}-{args.n}"
    print(f"\ntable written to {write_results(name, 'Actions and lines, ' + args.scenario, text)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
