"""How much of the next agent action the rules' own conditions can hold, against what the customer's words hold.

For each fold (as ``cuecard eval`` makes them) the training dialogues are
compiled and replayed through the rule set's own runtime, as the evaluation
replays the held-out ones: each customer turn gets the customer action the
matcher placed it on, the agent action the recorded agent did before it (the
turn's ``after``), the topic the reply was chosen under, and, in training,
the agent action the recorded reply was placed on (its answer family's first
member, with ``--answer-families``, as the compiler counts).  Then models of the reply
are fitted on the training turns and judged on the held-out ones exactly as
proposed is (the reply right when it carries the act the recorded agent
answered with):

- *proposed*: the compiled rules, through the interpreter;
- *table, customer action*: its most frequent reply (what a rule without
  conditions but the customer's says);
- *table, customer action and previous*: the pair's most frequent reply, else
  the customer action's;
- *product, customer action x previous*: the two halves combined as
  ``--after-choice product`` combines them, for every pair, seen or not;
- *logistic, customer action + previous + topic*: a logistic regression over
  the three as one-hot features (the most a model of the rules' conditions,
  fitted discriminatively, gets out of them);
- *logistic, words + previous*: over the customer's word uni- and bigrams
  (tf-idf) and the previous action: what no rule can write down;
- with gold dialogue domains (STAR), *product, previous x gold domain*: the
  previous action's half told the dialogue's domain, an oracle the compiler
  does not have (it never reads gold).

    python benchmarks/rule_ceiling.py build/star_bank.jsonl --preset human
    python benchmarks/rule_ceiling.py build/star_all.jsonl --folds 3 --max-folds 1 --preset human

Prints the table and writes ``benchmarks/results/rule_ceiling.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from collections import Counter, defaultdict

from cuecard.compiler.after_choice import product_scores
from cuecard.compiler.answer_families import answer_families
from cuecard.compiler.params import PRESETS, params_from_options
from cuecard.compiler.state import speech_id
from cuecard.corpus.readers import read_corpus
from cuecard.corpus.turn_taking import normalise_turns
from cuecard.evaluation.conditions.proposed import RuleSetResponder
from cuecard.evaluation.folds import interaction_folds
from cuecard.evaluation.judge import is_correct
from cuecard.evaluation.offline import fold_training
from cuecard.runtime.agent_placing import AgentActionPlacer
from cuecard.runtime.interpreter import Interpreter

HERE = os.path.dirname(os.path.abspath(__file__))
START = "<start>"  # no agent action before the turn


def replayed(interactions, responder: RuleSetResponder, placer: AgentActionPlacer):
    """One row per customer turn: what the runtime made of it, what came before, what the recorded agent did.

    ``responder`` answers as the evaluation's proposed condition does; the recorded reply, placed once, is then
    what the agent did.
    """
    rows = []
    for interaction in interactions:
        dialogue = normalise_turns(interaction)
        responder.reset()
        domain = "+".join((interaction.gold or {}).get("domains") or []) or None
        previous = START
        for k in range(0, len(dialogue.turns) - 1, 2):
            turn, reply = dialogue.turns[k], dialogue.turns[k + 1]
            responder.respond(turn.text, turn.location, None)
            trace = responder.last_trace
            placed = placer.place(reply.text, reply.location) if reply.text else None
            rows.append(
                {
                    "customer": trace.customer_action,
                    "previous": previous,
                    "topic": trace.topic_for_reply,
                    "text": turn.text or "",
                    "domain": domain,
                    "said": trace.action,
                    "target": placed,
                    "needs": (turn.gold or {}).get("needs"),
                }
            )
            if reply.text:
                responder.session.agent_did(placed)
            previous = placed or "<none>"
    return rows


def majority(train, key):
    counts = defaultdict(Counter)
    for r in train:
        counts[key(r)][r["target"]] += 1
    return {k: c.most_common(1)[0][0] for k, c in counts.items()}


def product_model(train, half):
    """The customer action's replies times ``half``'s (a row -> key), as ``--after-choice product`` scores them,
    for every pair, seen in training or not."""
    overall = Counter(r["target"] for r in train)
    total = sum(overall.values())
    prior = {a: n / total for a, n in overall.items()}
    by_c, by_h, by_pair = defaultdict(Counter), defaultdict(Counter), defaultdict(Counter)
    for r in train:
        by_c[r["customer"]][r["target"]] += 1
        by_h[half(r)][r["target"]] += 1
        by_pair[(r["customer"], half(r))][r["target"]] += 1
    empty = Counter()

    def predict(r):
        c, h = by_c.get(r["customer"], empty), by_h.get(half(r), empty)
        if not c and not h:
            return overall.most_common(1)[0][0]
        score = product_scores(by_pair.get((r["customer"], half(r)), empty), c, h, prior)
        return min(score, key=lambda a: (-score[a], a))

    return predict


def logistic(train, test, features):
    from scipy import sparse
    from sklearn.feature_extraction.text import TfidfVectorizer
    from sklearn.linear_model import LogisticRegression
    from sklearn.preprocessing import OneHotEncoder

    blocks_train, blocks_test = [], []
    for feature in features:
        if feature == "words":
            encoder = TfidfVectorizer(ngram_range=(1, 2), min_df=2, sublinear_tf=True)
            blocks_train.append(encoder.fit_transform([r["text"] for r in train]))
            blocks_test.append(encoder.transform([r["text"] for r in test]))
        else:
            encoder = OneHotEncoder(handle_unknown="ignore")
            blocks_train.append(encoder.fit_transform([[str(r[feature])] for r in train]))
            blocks_test.append(encoder.transform([[str(r[feature])] for r in test]))
    model = LogisticRegression(C=5.0, max_iter=300)
    model.fit(sparse.hstack(blocks_train).tocsr(), [speech_id(r["target"]) for r in train])
    return list(model.predict(sparse.hstack(blocks_test).tocsr()))


def fold_scores(train_rows, test_rows, information) -> dict:
    train = [r for r in train_rows if r["target"] is not None]
    test = [r for r in test_rows if r["needs"]]

    def right(answers):
        return sum(is_correct(r["needs"], information.of(a)) for r, a in zip(test, answers))  # as the evaluation judges

    by_c = majority(train, lambda r: r["customer"])
    by_pair = majority(train, lambda r: (r["customer"], r["previous"]))
    fallback = Counter(r["target"] for r in train).most_common(1)[0][0]
    scores = {
        "proposed": right([r["said"] for r in test]),
        "table, customer action": right([by_c.get(r["customer"], fallback) for r in test]),
        "table, customer action and previous": right(
            [by_pair.get((r["customer"], r["previous"]), by_c.get(r["customer"], fallback)) for r in test]
        ),
    }
    previous = product_model(train, lambda r: r["previous"])
    scores["product, customer action x previous"] = right([previous(r) for r in test])
    if len({r["domain"] for r in train + test} - {None}) > 1:  # a dialogue without gold domains: its own value
        oracle = product_model(train, lambda r: (r["previous"], r["domain"]))
        scores["product, previous x gold domain (oracle)"] = right([oracle(r) for r in test])
    scores["logistic, customer action + previous + topic"] = right(
        logistic(train, test, ["customer", "previous", "topic"])
    )
    scores["logistic, words + previous"] = right(logistic(train, test, ["words", "previous"]))
    return {"judged": len(test), "right": scores}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("corpus", help="a corpus with gold (cuecard corpus import ...)")
    parser.add_argument("--folds", type=int, default=5)
    parser.add_argument("--max-folds", type=int, default=None, help="stop after this many folds (large corpora)")
    parser.add_argument("--preset", choices=tuple(PRESETS), default=None, help="compile the folds with this preset")
    parser.add_argument("--out", default=os.path.join(HERE, "results", "rule_ceiling.json"))
    args = parser.parse_args(argv)
    interactions = list(read_corpus(args.corpus))
    params = params_from_options(args.preset)
    folds = interaction_folds(len(interactions), args.folds, 0)[: args.max_folds]
    per_fold = []
    for f, (train_idx, test_idx) in enumerate(folds):
        started = time.perf_counter()
        training = fold_training([interactions[i] for i in train_idx], params)
        responder = RuleSetResponder(Interpreter(training.ruleset, scorers=[]), training.information)
        placer = AgentActionPlacer(training.ruleset)
        train_rows = replayed([interactions[i] for i in train_idx], responder, placer)
        if params.answer_families:  # the replies one template with other values count as one, as the compiler counts
            members = {a: t.id for t in training.ruleset.topics for a in t.actions}
            agents = [a for a in training.ruleset.actions if a.role == "agent"]
            families = answer_families(agents, members, params.family_distance)
            for row in train_rows:
                row["target"] = families.get(row["target"], row["target"])
        test_rows = replayed([interactions[i] for i in test_idx], responder, placer)
        per_fold.append(fold_scores(train_rows, test_rows, training.information))
        print(f"  fold {f + 1} of {len(folds)}: {time.perf_counter() - started:.0f} s", file=sys.stderr, flush=True)
    judged = sum(f["judged"] for f in per_fold)
    names = list(per_fold[0]["right"])
    print(f"\n{args.corpus}: {len(folds)} of {args.folds} folds, {judged} judged customer turns")
    print(f"{'model of the reply':48s} {'all':>7s}   per fold")
    table = {}
    for name in names:
        share = sum(f["right"][name] for f in per_fold) / judged
        table[name] = share
        folds_text = " ".join(f"{100 * f['right'][name] / f['judged']:.1f}" for f in per_fold)
        print(f"{name:48s} {100 * share:6.1f}%   {folds_text}")
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as fh:
        json.dump({"corpus": args.corpus, "folds": args.folds, "per_fold": per_fold, "all": table}, fh, indent=2)
    print(f"\nresults written to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
