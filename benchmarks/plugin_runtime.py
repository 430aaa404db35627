"""What the memory plugin costs at run time: start-up and per-turn latency, with the plugin and without.

Simulates a camera shop, compiles it with alternatives for the plugin,
trains a memory plugin of the default size (for a few epochs: its cost does
not depend on how well it was trained), then, on the same rule set, times
loading (``Interpreter.from_file``: the rule set with its plugin, and the
rule set alone) and every customer turn of held-out interactions, with and
without the plugin.  Prints a table and writes ``benchmarks/results/plugin_runtime.json``.

    python benchmarks/plugin_runtime.py            # 600 interactions
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time

from cuecard.compiler.memory import MemoryParams
from cuecard.compiler.params import params_from_options
from cuecard.compiler.pipeline import compile_corpus
from cuecard.corpus.readers import write_corpus
from cuecard.corpus.turn_taking import normalise_turns
from cuecard.evaluation.memory_plugin_file import train_memory_plugin
from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.loader import load
from cuecard.runtime.writer import dump
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

HERE = os.path.dirname(os.path.abspath(__file__))


def turn_times(interpreter, tests) -> list[float]:
    session = Session(interpreter)
    known = set(interpreter.ruleset.locations)
    out = []
    for inter in tests:
        session.reset()
        for customer in normalise_turns(inter).turns[::2]:
            location = customer.location if customer.location in known else None
            started = time.perf_counter()
            session.say(customer.text, location) if customer.text else session.silence(location)
            out.append(time.perf_counter() - started)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=600)
    parser.add_argument("--out", default=os.path.join(HERE, "results", "plugin_runtime.json"))
    args = parser.parse_args(argv)
    interactions = list(simulate(load_scenario("camera-shop"), args.n, seed=0))
    cut = int(0.75 * len(interactions))
    folder = tempfile.mkdtemp(prefix="cuecard-plugin-runtime-")
    rules, corpus = os.path.join(folder, "shop.yaml"), os.path.join(folder, "train.jsonl")
    write_corpus(interactions[:cut], corpus)
    ruleset, _ = compile_corpus(
        interactions[:cut], params_from_options(plugin_alternatives=12, act_earlier="apart"), name="shop"
    )
    with open(rules, "w") as fh:
        fh.write(dump(ruleset))
    train_memory_plugin(rules, corpus, os.path.join(folder, "shop.memory.yaml"), MemoryParams(epochs=2), attach=True)
    rows = {}
    for name, build in (
        ("rules alone", lambda: Interpreter(load(rules), scorers=[])),
        ("rules + memory plugin", lambda: Interpreter.from_file(rules)),
    ):
        starts = []
        for _ in range(5):
            started = time.perf_counter()
            interpreter = build()
            starts.append(time.perf_counter() - started)
        times = sorted(turn_times(interpreter, interactions[cut:]))
        rows[name] = {
            "start_s": round(statistics.median(starts), 4),
            "turn_median_ms": round(1000 * statistics.median(times), 3),
            "turn_p99_ms": round(1000 * times[int(0.99 * (len(times) - 1))], 3),
            "turns": len(times),
        }
    base, plugin = rows["rules alone"], rows["rules + memory plugin"]
    print(f"rule set: {len(ruleset.rules)} rules, {len(ruleset.actions_of('agent'))} agent actions")
    print(f"{'':<24}{'start-up':>10}{'turn median':>13}{'turn p99':>10}")
    for name, r in rows.items():
        print(f"{name:<24}{r['start_s']:>9.3f}s{r['turn_median_ms']:>11.2f}ms{r['turn_p99_ms']:>8.2f}ms")
    print(
        f"ratios, plugin / alone: start-up {plugin['start_s'] / base['start_s']:.2f}, "
        f"turn median {plugin['turn_median_ms'] / base['turn_median_ms']:.2f}, "
        f"p99 {plugin['turn_p99_ms'] / base['turn_p99_ms']:.2f}"
    )
    with open(args.out, "w") as fh:
        json.dump({"n": args.n, "rules": len(ruleset.rules), "rows": rows}, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
