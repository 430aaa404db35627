"""Table 4.6 offline: cross-validate every condition over interactions, judge each answer by gold.

Each fold compiles its training interactions only (the compiler never sees
gold); evaluation then reads the training gold to learn what each agent
action carries and which compiled topic stands for which true topic, and
the test gold to judge.  Every customer turn with a gold ``needs`` counts,
split as in Table 4.6 into ambiguous and unambiguous turns.
"""

from __future__ import annotations

import json
import time
from collections import Counter, defaultdict
from dataclasses import dataclass, field

from cuecard.compiler.params import CompileParams
from cuecard.compiler.pipeline import compile_corpus
from cuecard.compiler.state import speech_id
from cuecard.corpus.readers import read_corpus
from cuecard.corpus.turn_taking import normalise_turns
from cuecard.runtime.errors import EvaluationError, ParameterError
from cuecard.runtime.model import ROLES

from .conditions import CONDITIONS, DEFAULT_CONDITIONS, FoldTraining
from .figures import pyplot, save_png
from .folds import group_folds, interaction_folds
from .judge import ActionInformation, is_correct

SUBSETS = ("ambiguous", "unambiguous", "all")

# Table 4.6 of the thesis: percent correct on ambiguous / unambiguous / all customer turns
THESIS_TABLE_4_6 = {
    "nearest-neighbour": (36, 59, 49),
    "without-state": (38, 71, 58),
    "nmf-topic": (47, 73, 62),
    "rnn": (45, 73, 62),
    "lstm": (48, 78, 66),
    "proposed": (62, 75, 69),
}


@dataclass(frozen=True)
class Judgement:
    condition: str
    fold: int
    interaction: str
    turn: int
    ambiguous: bool
    correct: bool
    topic_right: bool | None = None  # proposed only: the state the reply used was the true topic
    matched_right: bool | None = None  # proposed only: the utterance went to an action that means what it meant
    error: str | None = None  # proposed only, wrong answers: one of ERRORS


@dataclass
class Evaluation:
    """Every judgement of an evaluation, and how it ran."""

    judgements: list = field(default_factory=list)
    folds: int = 0
    interactions: int = 0
    seconds: float = 0.0
    fold_topics: list = field(default_factory=list)  # how many topics each fold's compile found

    def as_json(self, corpus: str = "") -> str:
        """Counts, the tests against proposed and proposed's diagnostics, as ``cuecard eval --json`` prints them."""
        return json.dumps(
            {
                "corpus": corpus,
                "folds": self.folds,
                "seconds": round(self.seconds, 1),
                "fold_topics": self.fold_topics,
                "counts": self.counts(),
                "versus_proposed": self.versus(),
                "proposed": self.diagnostics(),
            },
            indent=2,
        )

    def counts(self) -> dict:
        """condition -> subset -> (correct, total)."""
        out: dict = defaultdict(lambda: {s: [0, 0] for s in SUBSETS})
        for j in self.judgements:
            for subset in ("ambiguous" if j.ambiguous else "unambiguous", "all"):
                cell = out[j.condition][subset]
                cell[0] += j.correct
                cell[1] += 1
        return {c: {s: tuple(v) for s, v in by.items()} for c, by in out.items()}

    def diagnostics(self) -> dict:
        """Proposed's topic-state accuracy, matching accuracy and error breakdown (share of its errors)."""
        mine = [j for j in self.judgements if j.condition == "proposed"]
        if not mine:
            return {}
        matched = [j.matched_right for j in mine if j.matched_right is not None]
        topics = [j.topic_right for j in mine if j.topic_right is not None]
        errors = Counter(j.error for j in mine if not j.correct)
        wrong = sum(errors.values())
        return {
            "topic_state_accuracy": sum(topics) / len(topics) if topics else None,
            "matching_accuracy": sum(matched) / len(matched) if matched else None,
            "errors": {e: errors.get(e, 0) for e in ERRORS},
            "error_share": {e: errors.get(e, 0) / wrong if wrong else 0.0 for e in ERRORS},
        }

    def versus(self, baseline: str = "proposed") -> dict:
        """Yates-corrected chi-squared of each condition against ``baseline``, per subset: (chi2, p)."""
        from scipy.stats import chi2_contingency

        counts = self.counts()
        if baseline not in counts:
            return {}
        out = {}
        for condition, by in counts.items():
            if condition == baseline:
                continue
            out[condition] = {}
            for subset in SUBSETS:
                (a, n), (b, m) = by[subset], counts[baseline][subset]
                table = [[a, n - a], [b, m - b]]
                if min(n, m) == 0 or (a + b) in (0, n + m):
                    out[condition][subset] = (0.0, 1.0)
                    continue
                chi2, p, _, _ = chi2_contingency(table, correction=True)
                out[condition][subset] = (float(chi2), float(p))
        return out


def fold_training(train, params: CompileParams) -> FoldTraining:
    """Compile the training interactions, then read their gold for the judge and the oracle."""
    ruleset, report = compile_corpus(train, params, name="fold")
    normal = [normalise_turns(i) for i in train]  # same turn order as the compiler's, gold kept
    utterances, actions = report.state.utterances, report.state.actions
    members, topic_votes, intent_votes = [], defaultdict(Counter), defaultdict(Counter)
    topic_of = {}  # speech cluster -> compiled topic (an agent's cluster is in a topic with its location)
    for topic in ruleset.topics:
        for action in topic.actions:
            topic_of.setdefault(speech_id(action), topic.id)
    for role in ROLES:
        for u, label in zip(utterances[role], actions[role].labels):
            if label < 0:
                continue
            aid, gold = (
                actions[role].ids[label],
                normal[u.interaction].turns[u.turn].gold or {},
            )  # real data: not every turn has gold
            if role == "agent":
                members.append((aid, gold))
            else:
                intent_votes[aid][_meaning(gold)] += 1
            if aid in topic_of and gold.get("topic"):
                topic_votes[topic_of[aid]][gold["topic"]] += 1
    topic_gold = {t: c.most_common(1)[0][0] for t, c in topic_votes.items() if c}
    customer_intent = {a: c.most_common(1)[0][0] for a, c in intent_votes.items()}
    return FoldTraining(
        normal, ruleset, ActionInformation.from_members(members), topic_gold, report, customer_intent, params, train
    )


def _meaning(gold: dict) -> tuple:
    """What a customer utterance means, for matching accuracy: its intent, and the product if it names one."""
    return (gold.get("intent"), None if gold.get("ambiguous") else (gold.get("needs") or {}).get("product"))


ERRORS = ("ASR noise", "unlike any training utterance", "matching error", "topic-state error", "wrong rule")


def diagnose(trace, gold: dict, training: FoldTraining) -> dict:
    """Topic state and matching of one proposed turn, and what went wrong (section 4.7.8's categories).

    ASR noise: the gold says the recognition was nonsense.  Unlike any: the
    matcher placed the utterance nowhere.  Matching error: the action it was
    matched to means something else (its training utterances' majority intent
    and named product differ from the turn's).  Topic-state error: the topic
    the reply was chosen under stands for another gold topic.  Otherwise the
    rule itself was wrong.
    """
    topic = training.topic_gold.get(trace.topic_for_reply)
    matched = training.customer_intent.get(trace.customer_action) if trace.customer_action else None
    # a real corpus may label no topics (STAR, CamRest676) or no customer intents (STAR): then neither is judged
    out = {
        "topic_right": topic == gold["topic"] if "topic" in gold else None,
        "matched_right": matched == _meaning(gold) if trace.utterance and "intent" in gold else None,
    }
    if gold.get("asr") == "nonsense":
        out["error"] = ERRORS[0]
    elif trace.utterance and trace.customer_action is None:
        out["error"] = ERRORS[1]
    elif out["matched_right"] is False:
        out["error"] = ERRORS[2]
    elif out["topic_right"] is False:
        out["error"] = ERRORS[3]
    else:
        out["error"] = ERRORS[4]
    return out


@dataclass(frozen=True)
class Progress:
    """Where an evaluation is: ``done`` of ``total`` (fold, condition) runs, the last ``condition`` on ``fold``."""

    done: int
    total: int
    fold: int
    condition: str


def evaluate(
    interactions,
    *,
    folds: int | str = 10,
    seed: int = 0,
    conditions=None,
    params: CompileParams | None = None,
    progress=None,
    group_by: str | None = None,
) -> Evaluation:
    """Cross-validate ``conditions`` (names; default ``DEFAULT_CONDITIONS``) on gold-labelled interactions.

    ``group_by``: a key of the interactions' gold (``task`` in an imported STAR corpus); the folds then hold out
    whole groups, so that every test interaction's group is unseen in training.

    Returns an :class:`Evaluation`: one :class:`Judgement` per judged customer
    turn and condition; ``counts()`` and ``versus()`` give Table 4.6 and its tests.
    ``progress(Progress)`` is called after each condition of each fold.
    """
    start = time.perf_counter()
    interactions = list(interactions)
    names = list(conditions or DEFAULT_CONDITIONS)
    unknown = [n for n in names if n not in CONDITIONS]
    if unknown:
        raise ParameterError(f"unknown condition(s) {', '.join(unknown)}; known: {', '.join(CONDITIONS)}")
    if not any(t.gold for i in interactions for t in i.turns):
        raise EvaluationError("the corpus has no gold labels: evaluation needs them (a simulated corpus has them)")
    params = params or CompileParams()
    if group_by is None:
        split = interaction_folds(len(interactions), folds, seed)
    else:
        split = group_folds([_group(i, group_by) for i in interactions], folds, seed)
    result = Evaluation(folds=len(split), interactions=len(interactions))
    for f, (train_idx, test_idx) in enumerate(split):
        training = fold_training([interactions[i] for i in train_idx], params)
        result.fold_topics.append(len(training.ruleset.topics))
        tests = [normalise_turns(interactions[i]) for i in test_idx]
        for name in names:
            result.judgements.extend(_judged(name, CONDITIONS[name]().fit(training), tests, f, training))
            if progress:
                progress(Progress(f * len(names) + names.index(name) + 1, len(split) * len(names), f, name))
    result.seconds = time.perf_counter() - start
    return result


def _judged(name: str, responder, tests, fold: int, training) -> list[Judgement]:
    """One condition answering every test interaction's customer turns, each answer judged."""
    out = []
    for test in tests:
        responder.reset()
        for k in range(0, len(test.turns) - 1, 2):
            turn = test.turns[k]
            needs = (turn.gold or {}).get("needs")
            answer = responder.respond(turn.text, turn.location, (turn.gold or {}).get("topic"))
            reply = test.turns[k + 1]
            if reply.text:
                responder.heard_agent(reply.text, reply.location)
            if needs is None:
                continue
            correct = is_correct(needs, answer)
            extra = {}
            if name == "proposed":
                extra = diagnose(responder.last_trace, turn.gold, training)
                if correct:
                    extra["error"] = None
            out.append(Judgement(name, fold, test.id, k // 2, bool(turn.gold.get("ambiguous")), correct, **extra))
    return out


def _group(interaction, key: str) -> str:
    value = (interaction.gold or {}).get(key)
    if value in (None, "", []):
        where = f"{interaction.source[0]}:{interaction.source[1]}: " if interaction.source else ""
        raise EvaluationError(f"{where}interaction {interaction.id!r} has no gold {key!r} to group the folds by")
    return "+".join(map(str, value)) if isinstance(value, list) else str(value)


def evaluate_file(path, **options) -> Evaluation:
    """:func:`evaluate` on the interactions of a corpus file (``options`` as for :func:`evaluate`)."""
    try:
        return evaluate(read_corpus(path), **options)
    except EvaluationError as exc:
        raise EvaluationError(f"{path}: {exc}") from None


def format_table(evaluation: Evaluation) -> str:
    """The terminal table: percent correct per subset beside the thesis, with chi-squared against proposed."""
    counts, tests = evaluation.counts(), evaluation.versus()
    lines = [f"{'condition':<20}" + "".join(f"{s:>22}" for s in SUBSETS), ""]
    for condition in [c for c in CONDITIONS if c in counts] + [c for c in counts if c not in CONDITIONS]:
        row = f"{condition:<20}"
        thesis = THESIS_TABLE_4_6.get(condition)
        for j, subset in enumerate(SUBSETS):
            ok, n = counts[condition][subset]
            stars = ""
            if condition in tests:
                p = tests[condition][subset][1]
                stars = "***" if p < 0.001 else "**" if p < 0.01 else "*" if p < 0.05 else ""
            cell = f"{100 * ok / n:.0f}%{stars} ({n})" if n else "-"
            cell += f" [{thesis[j]}]" if thesis else " [-]"
            row += f"{cell:>22}"
        lines.append(row)
    lines.append("")
    lines.append(
        f"percent correct (turns judged) [thesis, Table 4.6]; {evaluation.folds} folds; "
        "* p<.05 ** p<.01 *** p<.001, Yates' chi-squared against proposed"
    )
    found = evaluation.diagnostics()
    if found:
        lines.append("")

        def percent(value):  # None: the corpus has no gold to judge it by (real corpora label no topics)
            return "not judged (no gold)" if value is None else f"{100 * value:.0f}%"

        lines.append(
            f"proposed: topic-state accuracy {percent(found['topic_state_accuracy'])} [70.3], "
            f"matching accuracy {percent(found['matching_accuracy'])} [91]"
        )
        thesis = dict(zip(ERRORS, (8, 23, 33, 18, 18)))
        lines.append(
            "proposed's errors: " + ", ".join(f"{e} {100 * found['error_share'][e]:.0f}% [{thesis[e]}]" for e in ERRORS)
        )
    lines.append(f"{evaluation.interactions} interactions, {evaluation.seconds:.0f} s")
    return "\n".join(lines)


def write_chart(evaluation: Evaluation, path: str) -> None:
    """A PNG bar chart of percent correct per condition and subset, the thesis's beside where it has one."""
    plt = pyplot()
    counts = evaluation.counts()
    names = [c for c in CONDITIONS if c in counts]
    fig, ax = plt.subplots(figsize=(max(6, 1.3 * len(names)), 4))
    width = 0.8 / len(SUBSETS)
    for j, subset in enumerate(SUBSETS):
        values = [100 * counts[c][subset][0] / max(counts[c][subset][1], 1) for c in names]
        xs = [i + (j - 1) * width for i in range(len(names))]
        ax.bar(xs, values, width, label=subset)
        for x, c in zip(xs, names):
            if c in THESIS_TABLE_4_6:
                ax.plot([x - width / 2, x + width / 2], [THESIS_TABLE_4_6[c][j]] * 2, color="black", linewidth=1.5)
    ax.set_xticks(range(len(names)), names, rotation=20)
    ax.set_ylabel("percent correct")
    ax.set_ylim(0, 110)
    ax.set_title(f"Offline evaluation, {evaluation.folds} folds (black lines: thesis Table 4.6)")
    ax.legend(loc="upper center", ncol=len(SUBSETS), frameon=False)
    fig.tight_layout()
    save_png(fig, path)
