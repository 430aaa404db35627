"""The offline evaluation on real human corpora: STAR (per domain, and all of it) and CamRest676.

Each corpus is imported (``cuecard corpus import``) into a temporary folder,
then cross-validated as ``cuecard eval`` does: every fold compiles its
training dialogues, every condition answers the held-out customer turns, and
an answer is right when it carries the act the recorded agent answered with
(see "Importing real corpora" in docs/corpora.md).  Printed per corpus: percent
correct on ambiguous / unambiguous / all judged turns, the topics each
fold's compile found, proposed's error breakdown; with ``--star-compile``,
the time and peak memory of compiling all of STAR in one ``cuecard compile``.

The STAR paper (Mosig et al., 2020) reports next-action prediction with its
own models, metric and splits (only "happy" dialogues, the wizard's templated
replies as classes); its figures are not comparable with a cross-validation
over every dialogue and are not printed here.

    python benchmarks/real_eval.py --data PATH        # CamRest676 and STAR's hotel, bank, weather domains
    python benchmarks/real_eval.py --data PATH --star-domains all --folds 3 --star-compile
    python benchmarks/real_eval.py --data PATH --by-task     # STAR folds over tasks (unseen tasks in test)
    python benchmarks/real_eval.py --data PATH --variants    # and the measured departures (no topic words, ...)
    python benchmarks/real_eval.py --data PATH --preset human   # the folds compiled as --preset human compiles
    python benchmarks/real_eval.py --data PATH --no-camrest --star-domains none --star-compile   # the cost only
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time

from results_file import write_results

from cuecard.compiler.params import HUMAN_CORPUS, PRESETS, params_from_options
from cuecard.compiler.progress import reporting
from cuecard.corpus.importing import import_corpus
from cuecard.corpus.readers import read_corpus
from cuecard.evaluation.offline import ERRORS, SUBSETS, evaluate

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DOMAINS = "hotel,bank,weather"
# departures from the defaults measured on real data (--variants): the compile options, as on its command line
VARIANTS = {
    "no topic words": {"topic_words": False},
    "max assign distance 0.8": {"max_assign_distance": 0.8},
    "both": {"topic_words": False, "max_assign_distance": 0.8},
    "after rules": {"after_rules": True},
    "both and after rules": {"topic_words": False, "max_assign_distance": 0.8, "after_rules": True},
    "after rules, product choice": {"after_rules": True, "after_choice": "product"},
    "answer families": {"answer_families": True},
    "topic rule check": {"topic_rule_check": True},
    "--preset human (all six)": HUMAN_CORPUS,
}
VARIANT_CONDITIONS = ("nearest-neighbour", "without-state", "proposed")


def log(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def progress_lines(name: str, started: float, every: float = 60.0):
    """(evaluation progress, step reporter): lines on stderr, as a log file keeps them (no bars).

    A fold's condition done gives a line with the time so far and an estimate of the time left; a long
    step inside one (a network's epochs, a replay) a line at most every ``every`` seconds.
    """
    last = [time.perf_counter()]

    def fold_done(p) -> None:
        so_far = time.perf_counter() - started
        left = so_far / p.done * (p.total - p.done)
        where = f"fold {p.fold + 1}, {p.condition} done ({p.done}/{p.total}"
        log(f"  {name}: {where}; {so_far:.0f} s, about {left:.0f} s left)")

    def step(what: str, done: int, total: int) -> None:
        now = time.perf_counter()
        if now - last[0] >= every:
            last[0] = now
            log(f"    {what}: {done}/{total}")

    return fold_done, step


def run_eval(name: str, corpus: str, folds: int, conditions, group_by=None, options=None) -> dict:
    interactions = list(read_corpus(corpus))
    log(f"{name}: {len(interactions)} dialogues, {folds} folds{' over tasks' if group_by else ''} ...")
    started = time.perf_counter()
    params = params_from_options(**(options or {}))
    fold_done, step = progress_lines(name, started)
    with reporting(step):
        result = evaluate(
            interactions, folds=folds, conditions=conditions, group_by=group_by, params=params, progress=fold_done
        )
    log(f"{name}: {time.perf_counter() - started:.0f} s")
    return {
        "corpus": name,
        "dialogues": len(interactions),
        "folds": folds,
        "group_by": group_by,
        "compile_options": options or {},
        "seconds": round(result.seconds, 1),
        "fold_topics": result.fold_topics,
        "counts": result.counts(),
        "proposed": result.diagnostics(),
    }


def run_variants(name: str, corpus: str, folds: int) -> list[dict]:
    """The baselines and proposed under each of :data:`VARIANTS`, one line each."""
    out = []
    for variant, options in VARIANTS.items():
        result = run_eval(f"{name}, {variant}", corpus, folds, list(VARIANT_CONDITIONS), options=options)
        cells = ", ".join(
            f"{c} {100 * result['counts'][c]['all'][0] / max(result['counts'][c]['all'][1], 1):.1f}%"
            for c in VARIANT_CONDITIONS
        )
        print(f"  {variant:<26} {cells}; topics per fold {result['fold_topics']}")
        out.append(result)
    return out


def compile_cost(corpus: str, folder: str) -> dict:
    """Wall time and peak RSS of ``cuecard compile CORPUS`` in a fresh process."""
    started = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-m", "cuecard", "compile", corpus, "-o", os.path.join(folder, "star.yaml")],
        capture_output=True,
        text=True,
        cwd=folder,  # not a checkout: ./cuecard must not shadow the installed package
        # the compile fits what it wrote into a load cache, as a user's does, but into the benchmark's own folder
        env=dict(os.environ, CUECARD_CACHE_DIR=os.path.join(folder, "load-cache")),
    )
    seconds = time.perf_counter() - started
    if done.returncode != 0:
        raise SystemExit(f"cuecard compile failed:\n{done.stderr}")
    peak_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return {"seconds": round(seconds, 1), "peak_rss_gb": round(peak_kb / 1024**2, 2)}


def print_table(result: dict) -> None:
    counts = result["counts"]
    print(f"\n{result['corpus']}: {result['dialogues']} dialogues, {result['folds']} folds"
          f"{' over tasks' if result['group_by'] else ''}, {result['seconds']:.0f} s; "
          f"topics per fold's compile: {result['fold_topics']}")  # fmt: skip
    print(f"{'condition':<20}" + "".join(f"{s:>20}" for s in SUBSETS))
    for condition, by in counts.items():
        cells = []
        for subset in SUBSETS:
            ok, n = by[subset]
            cells.append(f"{100 * ok / n:.1f}% ({n})" if n else "-")
        print(f"{condition:<20}" + "".join(f"{c:>20}" for c in cells))
    found = result["proposed"]
    if found:
        shares = ", ".join(f"{e} {100 * found['error_share'][e]:.0f}%" for e in ERRORS)
        matching = found["matching_accuracy"]
        print(f"proposed's errors: {shares}; matching accuracy "
              f"{'not judged' if matching is None else f'{100 * matching:.0f}%'}")  # fmt: skip


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", required=True, help="a folder holding star/ and camrest676/")
    parser.add_argument("--folds", type=int, default=5, help="folds per corpus (default 5)")
    parser.add_argument(
        "--star-domains",
        default=DEFAULT_DOMAINS,
        help=f"single-domain STAR subsets, 'all', or 'none' (default {DEFAULT_DOMAINS})",
    )
    parser.add_argument("--by-task", action="store_true", help="STAR also with folds over tasks")
    parser.add_argument("--star-compile", action="store_true", help="time and peak memory of compiling all of STAR")
    parser.add_argument("--no-camrest", action="store_true", help="skip CamRest676")
    parser.add_argument(
        "--variants", action="store_true", help="also each corpus under the compile options of VARIANTS (3 conditions)"
    )
    parser.add_argument(
        "--conditions", help="comma-separated conditions (default: all but proposed-memory, which must be named)"
    )
    parser.add_argument(
        "--preset",
        choices=sorted(PRESETS),
        help="compile the folds of the main tables with this preset (--variants: each its own)",
    )
    parser.add_argument("--out", default=os.path.join(HERE, "results", "real_eval.json"))
    args = parser.parse_args()
    conditions = [c.strip() for c in args.conditions.split(",")] if args.conditions else None
    main = dict(PRESETS[args.preset]) if args.preset else None  # the main tables' compile options
    star, camrest = os.path.join(args.data, "star"), os.path.join(args.data, "camrest676")
    if not os.path.isdir(star) and not os.path.isdir(camrest):
        print(f"skipped: {args.data} holds neither star/ nor camrest676/", file=sys.stderr)
        return 0
    results, costs = [], {}
    with tempfile.TemporaryDirectory() as folder:
        if os.path.isdir(camrest) and not args.no_camrest:
            corpus = os.path.join(folder, "camrest.jsonl")
            import_corpus("camrest676", camrest, corpus)
            results.append(run_eval("CamRest676", corpus, args.folds, conditions, options=main))
            print_table(results[-1])
            if args.variants:
                results.extend(run_variants("CamRest676", corpus, args.folds))
        if os.path.isdir(star):
            if args.star_domains == "all":
                corpus = os.path.join(folder, "star.jsonl")
                import_corpus("star", star, corpus)
                results.append(run_eval("STAR, all domains", corpus, args.folds, conditions, options=main))
                print_table(results[-1])
            elif args.star_domains != "none":
                for domain in args.star_domains.split(","):
                    corpus = os.path.join(folder, f"star_{domain}.jsonl")
                    import_corpus("star", star, corpus, domains=domain)
                    results.append(run_eval(f"STAR {domain}", corpus, args.folds, conditions, options=main))
                    print_table(results[-1])
                    if args.variants:
                        results.extend(run_variants(f"STAR {domain}", corpus, args.folds))
                    tasks = {(i.gold or {}).get("task") for i in read_corpus(corpus)}
                    if args.by_task and len(tasks) > 1:
                        results.append(run_eval(f"STAR {domain}", corpus, 2, conditions, group_by="task", options=main))
                        print_table(results[-1])
                    elif args.by_task:
                        log(f"STAR {domain}: one task only, no folds over tasks")
            if args.star_compile:
                corpus = os.path.join(folder, "star_all.jsonl")
                report = import_corpus("star", star, corpus)
                costs = {"dialogues": report.interactions, **compile_cost(corpus, folder)}
                print(f"\ncuecard compile on all of STAR ({costs['dialogues']} dialogues): {costs['seconds']:.0f} s, "
                      f"peak RSS {costs['peak_rss_gb']:.2f} GB")  # fmt: skip
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as fh:
        json.dump(
            {"machine": platform.machine(), "cpus": os.cpu_count(), "results": results, "star_compile": costs},
            fh,
            indent=2,
        )
    print(f"\nresults written to {args.out}")
    return 0


class _Tee:
    """What the script prints, kept for its results file too."""

    def __init__(self, out):
        self.out, self.kept = out, []

    def write(self, text):
        self.kept.append(text)
        return self.out.write(text)

    def flush(self):
        self.out.flush()


if __name__ == "__main__":
    tee = _Tee(sys.stdout)
    with contextlib.redirect_stdout(tee):
        code = main()
    if code == 0:
        preset = sys.argv[sys.argv.index("--preset") + 1] if "--preset" in sys.argv[:-1] else "thesis"
        print(f"table written to {write_results(f'real_eval-{preset}', 'Real corpora', ''.join(tee.kept))}")
    sys.exit(code)
