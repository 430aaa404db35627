"""Does a refactor change what the compiler writes?  SHA-256 of the rule sets compiled from fixed corpora.

Corpora: the travel agent (192 interactions) of seeds 0 to 4 with the
default parameters, and the camera shop (2,000 interactions, seed 0) with
the defaults too.  Each rule set is
compiled with the name ``identity`` and its corpus label as provenance, so
the bytes depend on the corpus and the compiler only.  The script compares
each checksum with ``benchmarks/compile_identity.reference.json`` and exits 1
on any difference; ``--record`` writes the current checksums there instead
(do that only for a change that is meant to change the output, and say so).

    python benchmarks/compile_identity.py                 # all six, about 1 minute on 2 cores
    python benchmarks/compile_identity.py --only travel   # the five travel-agent corpora, about 20 seconds
    python benchmarks/compile_identity.py --record "the new topic naming"
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
import time

from cuecard.compiler.params import params_from_options
from cuecard.compiler.pipeline import compile_corpus
from cuecard.runtime.writer import dump
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

REFERENCE = os.path.join(os.path.dirname(__file__), "compile_identity.reference.json")
CORPORA = [(f"travel-agent seed {seed}", "travel-agent", 192, seed, {}) for seed in range(5)]
CORPORA.append(("camera-shop 2000 seed 0", "camera-shop", 2000, 0, {}))


def checksum(scenario: str, n: int, seed: int, options: dict, label: str) -> str:
    corpus = list(simulate(load_scenario(scenario), n, seed=seed))
    ruleset, _ = compile_corpus(corpus, params_from_options(**options), name="identity", corpus=label)
    return hashlib.sha256(dump(ruleset).encode("utf-8")).hexdigest()


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", help="compile only the corpora whose label contains this text")
    parser.add_argument("--record", metavar="WHY", help="write the checksums as the new reference, saying why")
    args = parser.parse_args(argv)
    reference = {}
    if os.path.exists(REFERENCE):
        with open(REFERENCE, encoding="utf-8") as fh:
            reference = json.load(fh)["sha256"]
    found, differ = {}, []
    for label, scenario, n, seed, options in CORPORA:
        if args.only and args.only not in label:
            continue
        start = time.perf_counter()
        found[label] = checksum(scenario, n, seed, options, label)
        same = reference.get(label) == found[label]
        verdict = (
            "recorded" if args.record else ("same" if same else "DIFFERENT" if label in reference else "no reference")
        )
        print(f"{label:<36} {found[label][:16]}  {verdict:<12} {time.perf_counter() - start:6.1f} s", flush=True)
        if not args.record and not same:
            differ.append(label)
    if args.record:
        os.makedirs(os.path.dirname(REFERENCE), exist_ok=True)
        with open(REFERENCE, "w", encoding="utf-8") as fh:
            json.dump({"recorded_with": args.record, "sha256": {**reference, **found}}, fh, indent=2)
            fh.write("\n")
        print(f"checksums written to {REFERENCE}")
        return 0
    print(f"\n{len(found) - len(differ)} of {len(found)} rule sets byte-identical to the reference")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
