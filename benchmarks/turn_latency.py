"""Per-turn latency and chat start-up of given rule sets (for instance one per representation), side by side.

For each rule set, in a process of its own (an embedding rule set's encoder
would otherwise keep what the previous one encoded): the load and fit, then
one turn per distinct customer utterance of a corpus that is not among the
rule set's examples (median and p99), then ``cuecard chat`` answering one
line, with an empty load cache and with the cache it wrote.

    python benchmarks/turn_latency.py build/travel-agent.jsonl rules/compiled/travel_agent.yaml \\
        rules/compiled/travel_agent_meaning.yaml
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def measure_turns(rules: str, corpus: str, limit: int) -> dict:
    """In this process: load + fit, then the turns."""
    import numpy as np

    from cuecard.corpus.readers import read_corpus
    from cuecard.runtime.interpreter import Interpreter, Session
    from cuecard.runtime.loader import load

    started = time.perf_counter()
    ruleset = load(rules)
    interpreter = Interpreter(ruleset, scorers=[])
    fit = time.perf_counter() - started
    known = {t for a in ruleset.actions for t in a.utterances}
    said = [t.text for i in read_corpus(corpus) for t in i.turns if t.speaker == "customer" and t.text]
    texts = [t for t in dict.fromkeys(said) if t not in known][:limit]
    session = Session(interpreter)
    times = []
    for text in texts:
        t0 = time.perf_counter()
        session.say(text)
        times.append(time.perf_counter() - t0)
    ms = np.array(times) * 1000
    return {
        "load_and_fit_s": round(fit, 2),
        "turns": len(texts),
        "turn_median_ms": round(float(np.median(ms)), 2) if len(ms) else None,
        "turn_p99_ms": round(float(np.percentile(ms, 99)), 2) if len(ms) else None,
    }


def chat_first_line(rules: str) -> dict:
    """Wall time of ``cuecard chat RULES`` answering one line: with an empty cache, then with the one it wrote."""
    out = {}
    with tempfile.TemporaryDirectory() as folder:
        env = dict(os.environ, CUECARD_CACHE_DIR=os.path.join(folder, "cache"))
        for label in ("uncached_s", "cached_s"):
            t0 = time.perf_counter()
            done = subprocess.run(
                [sys.executable, "-m", "cuecard", "chat", os.path.abspath(rules)],
                input="hello there\n",
                capture_output=True,
                text=True,
                env=env,
                cwd=folder,  # not a checkout: ./cuecard must not shadow the installed package
            )
            if done.returncode != 0:
                raise SystemExit(f"cuecard chat {rules} failed:\n{done.stderr}")
            out[label] = round(time.perf_counter() - t0, 2)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("corpus", help="a corpus whose customer utterances are the turns")
    parser.add_argument("rules", nargs="+", help="rule-set files")
    parser.add_argument("--turns", type=int, default=400, help="distinct utterances per rule set (default 400)")
    parser.add_argument("--one", help=argparse.SUPPRESS)  # the child process: measure this rule set's turns
    parser.add_argument("--out", default=os.path.join(HERE, "results", "turn_latency.json"))
    args = parser.parse_args(argv)
    if args.one:
        print(json.dumps(measure_turns(args.one, args.corpus, args.turns)))
        return 0
    results = []
    print(f"{'rule set':<48}{'load+fit s':>11}{'turns':>7}{'median ms':>11}{'p99 ms':>9}{'chat s':>8}{'cached':>8}")
    for rules in args.rules:
        child = subprocess.run(
            [sys.executable, __file__, args.corpus, rules, "--one", rules, "--turns", str(args.turns)],
            capture_output=True,
            text=True,
        )
        if child.returncode != 0:
            raise SystemExit(f"measuring {rules} failed:\n{child.stderr}")
        row = {"rules": rules, **json.loads(child.stdout.strip().splitlines()[-1]), **chat_first_line(rules)}
        results.append(row)
        print(f"{rules:<48}{row['load_and_fit_s']:>11.2f}{row['turns']:>7}{row['turn_median_ms']:>11.2f}"
              f"{row['turn_p99_ms']:>9.2f}{row['uncached_s']:>8.2f}{row['cached_s']:>8.2f}", flush=True)  # fmt: skip
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as fh:
        json.dump({"corpus": args.corpus, "results": results}, fh, indent=2)
    print(f"results written to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
