"""Runtime benchmark: load time and per-turn latency of the interpreter.

Generates rule sets of 100, 1,000 and 10,000 rules (20 example utterances per
action), writes each to a YAML file, and measures in one run:

- load: reading + validating the file, and fitting the matcher and topic
  estimator (what ``cuecard chat`` does before the first turn), uncached,
  as the first load that writes the load cache, and as a cached load; the
  garbage collector's share of the uncached load, and the reading alone
  from the parser's events against the reader of the writer's layout;
- per-turn latency (median, p99) of ``Interpreter.step`` on held-out
  utterances, each matched afresh (the memo of utterances heard before is off);
- the same utterances through a nearest-neighbour baseline that searches every
  example utterance (section 4.6.1), twice: with the inverted index the
  interpreter's matcher uses (the strong baseline) and as one plain scipy
  sparse matrix-vector product (the straightforward one).  Both share the
  interpreter's vectoriser, so the ratios compare the search alone plus the
  interpreter's own topic and rule work.

Then ``cuecard chat`` on the committed camera shop, in a subprocess: the
wall time to answer its first line without the cache, with an empty one
and with a warm one, beside the time to start Python and import the CLI.

Ratios are computed within the run, so a noisy machine shifts both sides.

    python benchmarks/runtime.py                 # all sizes
    python benchmarks/runtime.py --sizes 100,1000 --turns 500 --no-chat
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import platform
import random
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy import sparse

from cuecard.runtime.bulk import collector_paused
from cuecard.runtime.interpreter import Interpreter, State, Turn
from cuecard.runtime.load_cache import ENVIRONMENT, load_fitted
from cuecard.runtime.loader import load
from cuecard.runtime.matcher import PostingLists
from cuecard.runtime.model import Action, Condition, Effect, Rule, RuleSet, Topic
from cuecard.runtime.writer import dump
from cuecard.runtime.yamlsource import read_yaml

TOPICS = ("alpha", "bravo", "charlie", "delta")
RULES_PER_CUSTOMER_ACTION = 5  # one stateless rule + one per topic
EXAMPLES = 20
OPENERS = ("", "okay ", "um ", "so ", "and ", "well ")
FRAMES = (
    "can you tell me about the {} {}",
    "how about the {} {} please",
    "what is the {} {} like",
    "i want the {} {}",
    "is the {} {} good",
    "tell me more about {} {}",
)


def word(i: int) -> str:
    """A synthetic content word: distinct words share no stems."""
    letters = "bcdfghjklmnpqrstvwxz"
    out = ""
    i += 1
    while i:
        i, r = divmod(i, len(letters))
        out += letters[r] + "aeiou"[r % 5]
    return out + "x"


def phrase(rng: random.Random, words: tuple[str, str], noise_vocab: int) -> str:
    frame = rng.choice(FRAMES).format(*words)
    text = rng.choice(OPENERS) + frame
    if rng.random() < 0.3:  # an ASR-like stray word
        text += " " + word(rng.randrange(noise_vocab))
    return text


def generate(n_rules: int, seed: int = 0) -> tuple[RuleSet, list[tuple[str, str]]]:
    """A rule set with ``n_rules`` rules and held-out (utterance, action) queries."""
    rng = random.Random(seed)
    n_customer = max(1, n_rules // RULES_PER_CUSTOMER_ACTION)
    noise_vocab = 4 * n_customer
    actions, rules, queries = [], [], []
    triggers = {t: [] for t in TOPICS}
    for c in range(n_customer):
        words = (word(2 * c + noise_vocab), word(2 * c + 1 + noise_vocab))
        cid = f"c{c}_{words[0]}_{words[1]}"
        examples = tuple(phrase(rng, words, noise_vocab) for _ in range(EXAMPLES))
        actions.append(Action(cid, "customer", f"tell me about the {words[0]} {words[1]}", examples))
        queries.extend((phrase(rng, words, noise_vocab), cid) for _ in range(2))
        if c % 10 == 0:
            triggers[TOPICS[c % len(TOPICS)]].append(cid)
        answers = [f"a{c}_{k}" for k in range(RULES_PER_CUSTOMER_ACTION)]
        for k, aid in enumerate(answers):
            ex = tuple(f"the answer {k} about {words[0]} {words[1]} {word(j)}" for j in range(EXAMPLES))
            actions.append(Action(aid, "agent", f"Here is answer {k} about {words[0]} {words[1]}.", ex))
        rules.append(Rule((Condition("customer", cid),), (Effect("say", answers[0]),)))
        for k, topic in enumerate(TOPICS[: RULES_PER_CUSTOMER_ACTION - 1], start=1):
            rules.append(Rule((Condition("customer", cid), Condition("topic", topic)), (Effect("say", answers[k]),)))
    topics = tuple(Topic(t, tuple(triggers[t]), tuple(triggers[t])) for t in TOPICS)
    rs = RuleSet(name=f"generated-{n_rules}", actions=tuple(actions), topics=topics, rules=tuple(rules[:n_rules]))
    rng.shuffle(queries)
    return rs, queries


class NearestNeighbour:
    """Baseline: the closest example utterance of any customer action, by cosine."""

    def __init__(self, interpreter: Interpreter):
        self.vectorizer = interpreter.vectorizer
        texts, self.labels = [], []
        for action in interpreter.ruleset.actions_of("customer"):
            for text in action.examples:
                texts.append(text)
                self.labels.append(action.id)
        matrix = self.vectorizer.transform(texts)
        # the same inverted index the interpreter's matcher uses, over every example
        self.examples = PostingLists(matrix)
        self.matrix = matrix  # for the plain scipy product

    def match(self, text: str) -> str | None:
        indices, weights = self.vectorizer.vector(text)
        if not len(indices):
            return None
        sims = self.examples.dot(indices, weights)
        return self.labels[int(np.argmax(sims))]

    def match_scipy(self, text: str) -> str | None:
        """The straightforward implementation: one sparse matrix-vector product."""
        indices, weights = self.vectorizer.vector(text)
        if not len(indices):
            return None
        query = sparse.csr_matrix((weights, indices, [0, len(indices)]), shape=(1, self.matrix.shape[1]))
        sims = (self.matrix @ query.T).toarray().ravel()
        return self.labels[int(np.argmax(sims))]


def percentiles(samples) -> tuple[float, float]:
    arr = np.asarray(samples) * 1e6
    return float(np.median(arr)), float(np.percentile(arr, 99))


def measure(n_rules: int, turns: int, folder: str, repeats: int = 3) -> dict:
    ruleset, queries = generate(n_rules)
    path = os.path.join(folder, f"generated_{n_rules}.yaml")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(dump(ruleset))
    # The process holds what a user's would while loading: not the generated rule set, nor the previous load
    # (the garbage collector's passes during a load walk whatever else is alive).
    del ruleset
    gc.collect()
    # Each load is timed ``repeats`` times and the fastest kept (as timeit does): on a shared machine the slower
    # runs measure the neighbours.
    uncached = []
    loaded = interp = None
    collecting = _CollectorTime()
    for _ in range(repeats):
        del loaded, interp
        gc.collect()
        collecting.seconds = 0.0
        t0 = time.perf_counter()
        with collecting:
            loaded = load(path)
            t1 = time.perf_counter()
            interp = Interpreter(loaded)
        uncached.append((t1 - t0, time.perf_counter() - t1, collecting.seconds))
    load_file_s, fit_s, collector_s = min(uncached, key=lambda times: times[0] + times[1])
    read_events_s, read_layout_s = reading_times(path, repeats)
    t2 = time.perf_counter()
    baseline = NearestNeighbour(interp)
    t3 = time.perf_counter()
    cache = os.path.join(folder, f"cache_{n_rules}")
    load_fitted(path, folder=cache)  # a miss: load, fit and write the entry
    t4 = time.perf_counter()
    cached = []
    for _ in range(repeats):
        a = time.perf_counter()
        entry = load_fitted(path, folder=cache)
        b = time.perf_counter()
        Interpreter(entry.ruleset, scorers=[], fitted=entry)
        cached.append((b - a, time.perf_counter() - b))
    cached_load_s, cached_interpreter_s = min(cached, key=sum)
    queries = (queries * (turns // len(queries) + 1))[:turns]
    # Every timed turn is heard afresh, at every size: the smaller rule sets have fewer held-out queries than turns
    # (40 at 100 rules, each coming back 50 times), and a turn the interpreter's memo of utterances already heard
    # answers measures the memo, not the rule set.
    interp.HEARD_KEPT = 0
    for text, _ in queries[:50]:  # warm caches on both sides
        interp.step(State(), Turn(text))
        baseline.match(text)
    step_times, nn_times, scipy_times, correct, nn_correct = [], [], [], 0, 0
    state = State(topic=TOPICS[0])
    # Blocks of turns per method, alternating: each method runs with its own data
    # warm in cache, as it would in service, and machine drift hits all three.
    for start in range(0, len(queries), 100):
        block = queries[start : start + 100]
        for text, gold in block:
            a = time.perf_counter()
            _, decision = interp.step(state, Turn(text))
            step_times.append(time.perf_counter() - a)
            correct += decision.trace.customer_action == gold
        for text, gold in block:
            a = time.perf_counter()
            nn = baseline.match(text)
            nn_times.append(time.perf_counter() - a)
            nn_correct += nn == gold
        for text, _ in block:
            a = time.perf_counter()
            baseline.match_scipy(text)
            scipy_times.append(time.perf_counter() - a)
    step_med, step_p99 = percentiles(step_times)
    nn_med, nn_p99 = percentiles(nn_times)
    scipy_med, _ = percentiles(scipy_times)
    return {
        "rules": len(loaded.rules),
        "customer_actions": len(loaded.actions_of("customer")),
        "agent_actions": len(loaded.actions_of("agent")),
        "examples": sum(len(a.examples) for a in loaded.actions),
        "file_mb": os.path.getsize(path) / 1e6,
        "repeats": repeats,
        "load_file_s": load_file_s,
        "fit_s": fit_s,
        "collector_s": collector_s,
        "read_events_s": read_events_s,
        "read_layout_s": read_layout_s,
        "baseline_fit_s": t3 - t2,
        "first_cached_load_s": t4 - t3,
        "cached_load_s": cached_load_s,
        "cached_interpreter_s": cached_interpreter_s,
        "cache_entry_mb": sum(os.path.getsize(os.path.join(cache, f)) for f in os.listdir(cache)) / 1e6,
        "turns": len(queries),
        "step_median_us": step_med,
        "step_p99_us": step_p99,
        "nn_median_us": nn_med,
        "nn_p99_us": nn_p99,
        "nn_scipy_median_us": scipy_med,
        "match_accuracy": correct / len(queries),
        "nn_match_accuracy": nn_correct / len(queries),
    }


class _CollectorTime:
    """The seconds the cyclic garbage collector ran inside the block (``gc.callbacks``)."""

    def __init__(self):
        self.seconds, self._started = 0.0, None

    def _callback(self, phase, info):
        if phase == "start":
            self._started = time.perf_counter()
        elif self._started is not None:
            self.seconds += time.perf_counter() - self._started

    def __enter__(self):
        gc.callbacks.append(self._callback)
        return self

    def __exit__(self, *exc):
        gc.callbacks.remove(self._callback)


def reading_times(path: str, repeats: int) -> tuple[float, float]:
    """Seconds to read the file into a YAML document from the parser's events and by the writer's-layout reader.

    Alternated, best of ``repeats`` each, the collector paused as ``load`` pauses it: the reading alone.
    """
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    events, layout = [], []
    for _ in range(repeats):
        for times, use_layout in ((events, False), (layout, True)):
            with collector_paused():
                started = time.perf_counter()
                read_yaml(path, text, layout=use_layout)
                times.append(time.perf_counter() - started)
    return min(events), min(layout)


CAMERA = os.path.join(
    os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "rules", "compiled", "camera_shop.yaml"
)


def chat_first_line(folder: str, rules: str = CAMERA, repeats: int = 3) -> dict:
    """Seconds for ``cuecard chat RULES`` to answer "hello" and exit, in a fresh process (best of ``repeats``)."""
    env = {**os.environ, ENVIRONMENT: os.path.join(folder, "chat_cache")}

    def best(command, stdin=None):
        times = []
        for _ in range(repeats):
            started = time.perf_counter()
            # from the temporary folder: in a checkout, ./cuecard would shadow an installed (non-editable) cuecard
            done = subprocess.run(command, input=stdin, capture_output=True, text=True, env=env, check=True, cwd=folder)
            times.append(time.perf_counter() - started)
        return min(times), done.stdout.strip()

    python = [sys.executable, "-m", "cuecard"]
    imports, _ = best([sys.executable, "-c", "import cuecard.cli"])
    uncached, reply = best([*python, "chat", rules, "--no-cache"], "hello\n")
    started = time.perf_counter()
    subprocess.run(
        [*python, "chat", rules], input="hello\n", capture_output=True, text=True, env=env, check=True, cwd=folder
    )
    first = time.perf_counter() - started  # an empty cache: load, fit, write
    cached, cached_reply = best([*python, "chat", rules], "hello\n")
    if cached_reply != reply:
        raise SystemExit(f"the cached chat answered {cached_reply!r}, the uncached one {reply!r}")
    return {
        "rules": os.path.relpath(rules),
        "reply": reply,
        "import_s": imports,
        "uncached_s": uncached,
        "empty_cache_s": first,
        "cached_s": cached,
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="100,1000,10000", help="comma-separated rule counts")
    parser.add_argument("--turns", type=int, default=2000, help="timed turns per size")
    parser.add_argument("--repeats", type=int, default=3, help="times each load is timed; the fastest is kept")
    parser.add_argument("--no-chat", action="store_true", help="skip timing cuecard chat on the camera shop")
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results", "runtime.json"))
    args = parser.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        measure(10, 10, folder, 1)  # one-off costs (imports, the grammar, the schema validator) out of the first size
        for n in sizes:
            print(f"measuring {n} rules ...", file=sys.stderr, flush=True)
            rows.append(measure(n, args.turns, folder, args.repeats))
        chat = None if args.no_chat else chat_first_line(folder)
    header = (
        f"{'rules':>6} {'c.act':>6} {'examples':>8} {'MB':>5} {'load s':>7} {'fit s':>6} "
        f"{'turn med us':>11} {'p99 us':>7} {'NN med us':>9} {'NN p99':>7} {'NN/turn':>7} {'sp NN us':>8} "
        f"{'acc':>5} {'NN acc':>6}"
    )
    print(header)
    for r in rows:
        print(
            f"{r['rules']:>6} {r['customer_actions']:>6} {r['examples']:>8} {r['file_mb']:>5.1f} "
            f"{r['load_file_s']:>7.2f} "
            f"{r['fit_s']:>6.2f} {r['step_median_us']:>11.0f} {r['step_p99_us']:>7.0f} {r['nn_median_us']:>9.0f} "
            f"{r['nn_p99_us']:>7.0f} {r['nn_median_us'] / r['step_median_us']:>7.1f} {r['nn_scipy_median_us']:>8.0f} "
            f"{r['match_accuracy']:>5.2f} {r['nn_match_accuracy']:>6.2f}"
        )
    print(f"\n{'rules':>6} {'uncached load+fit s':>19} {'first, writing cache s':>22} {'cached s':>8} {'entry MB':>8}")
    for r in rows:
        print(
            f"{r['rules']:>6} {r['load_file_s'] + r['fit_s']:>19.2f} {r['first_cached_load_s']:>22.2f} "
            f"{r['cached_load_s'] + r['cached_interpreter_s']:>8.3f} {r['cache_entry_mb']:>8.1f}"
        )
    print("(aim at 10,000 rules: cached under 0.5 s, uncached under 2 s)")
    print(f"\n{'rules':>6} {'read from events s':>18} {'read by layout s':>16} {'collector during uncached s':>27}")
    for r in rows:
        print(f"{r['rules']:>6} {r['read_events_s']:>18.3f} {r['read_layout_s']:>16.3f} {r['collector_s']:>27.3f}")
    if chat is not None:
        print(
            f"\ncuecard chat {chat['rules']}, first line answered after: {chat['uncached_s']:.2f} s uncached, "
            f"{chat['empty_cache_s']:.2f} s with an empty cache, {chat['cached_s']:.2f} s cached "
            f"(Python start and imports alone: {chat['import_s']:.2f} s)"
        )
    summary = {}
    if len(rows) > 1:
        small, large = rows[0], rows[-1]
        summary = {
            "turn_cost_largest_over_smallest": large["step_median_us"] / small["step_median_us"],
            "nn_over_interpreter_at_largest": large["nn_median_us"] / large["step_median_us"],
            "scipy_nn_over_interpreter_at_largest": large["nn_scipy_median_us"] / large["step_median_us"],
        }
        print(
            f"\nturn at {large['rules']} rules / turn at {small['rules']} rules: "
            f"{summary['turn_cost_largest_over_smallest']:.2f}x (aim: at most 2x)"
        )
        print(
            f"nearest neighbour / interpreter per turn at {large['rules']} rules: "
            f"{summary['nn_over_interpreter_at_largest']:.1f}x with the same inverted index, "
            f"{summary['scipy_nn_over_interpreter_at_largest']:.1f}x with a plain scipy product (aim: at least 10x)"
        )
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as fh:
        json.dump(
            {
                "machine": platform.platform(),
                "python": platform.python_version(),
                "cpus": os.cpu_count(),
                "rows": rows,
                "chat": chat,
                "summary": summary,
            },
            fh,
            indent=2,
        )
    print(f"results written to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
