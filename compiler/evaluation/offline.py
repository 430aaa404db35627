"""Table 4.6 offline: cross-validate every condition over interactions, judge each answer by gold.

Each fold compiles its training interactions only (the compiler never sees
gold); evaluation then reads the training gold to learn what each agent
action carries and which compiled topic stands for which true topic, and
the test gold to judge.  Every customer turn with a gold ``needs`` counts,
split as in Table 4.6 into ambiguous and unambiguous turns.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from dataclasses import dataclass, field

from ..pipeline import CompileParams, compile_corpus
from ..turns import normalise_turns
from .conditions import CONDITIONS, FoldTraining
from .folds import interaction_folds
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


@dataclass
class Evaluation:
    judgements: list = field(default_factory=list)
    folds: int = 0

    def counts(self) -> dict:
        """condition -> subset -> (correct, total)."""
        out: dict = defaultdict(lambda: {s: [0, 0] for s in SUBSETS})
        for j in self.judgements:
            for subset in ("ambiguous" if j.ambiguous else "unambiguous", "all"):
                cell = out[j.condition][subset]
                cell[0] += j.correct
                cell[1] += 1
        return {c: {s: tuple(v) for s, v in by.items()} for c, by in out.items()}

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
    utterances, actions = report.artifacts["utterances"], report.artifacts["actions"]
    members, topic_votes = [], defaultdict(Counter)
    topic_of = {}  # speech cluster -> compiled topic (an agent's cluster is in a topic with its location)
    for topic in ruleset.topics:
        for action in topic.actions:
            topic_of.setdefault(action.split("-at-")[0], topic.id)
    for role in ("customer", "agent"):
        for (i, k, _), label in zip(utterances[role], actions[role].labels):
            if label < 0:
                continue
            aid, gold = actions[role].ids[label], normal[i].turns[k].gold
            if role == "agent":
                members.append((aid, gold))
            if aid in topic_of and gold.get("topic"):
                topic_votes[topic_of[aid]][gold["topic"]] += 1
    topic_gold = {t: c.most_common(1)[0][0] for t, c in topic_votes.items() if c}
    return FoldTraining(normal, ruleset, ActionInformation.from_members(members), topic_gold, report)


def evaluate(interactions, *, folds: int | str = 10, seed: int = 0, conditions=None, params: CompileParams | None = None,
             progress=None) -> Evaluation:
    """Cross-validate ``conditions`` (names; default all) on gold-labelled interactions.

    Returns an :class:`Evaluation`: one :class:`Judgement` per judged customer
    turn and condition; ``counts()`` and ``versus()`` give Table 4.6 and its tests.
    ``progress(fold, condition)`` is called after each condition of each fold.
    """
    interactions = list(interactions)
    names = list(conditions or CONDITIONS)
    unknown = [n for n in names if n not in CONDITIONS]
    if unknown:
        raise ValueError(f"unknown condition(s) {', '.join(unknown)}; known: {', '.join(CONDITIONS)}")
    if not any(t.gold for i in interactions for t in i.turns):
        raise ValueError("the corpus has no gold labels: evaluation needs them (a simulated corpus has them)")
    split = interaction_folds(len(interactions), folds, seed)
    result = Evaluation(folds=len(split))
    for f, (train_idx, test_idx) in enumerate(split):
        training = fold_training([interactions[i] for i in train_idx], params or CompileParams())
        for name in names:
            responder = CONDITIONS[name]().fit(training)
            for i in test_idx:
                test = normalise_turns(interactions[i])
                responder.reset()
                for k in range(0, len(test.turns) - 1, 2):
                    turn = test.turns[k]
                    needs = (turn.gold or {}).get("needs")
                    answer = responder.respond(turn.text, turn.location, (turn.gold or {}).get("topic"))
                    if needs is not None:
                        result.judgements.append(Judgement(name, f, test.id, k // 2, bool(turn.gold.get("ambiguous")),
                                                           is_correct(needs, answer)))
            if progress:
                progress(f, name)
    return result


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
    lines.append(f"percent correct (turns judged) [thesis, Table 4.6]; {evaluation.folds} folds; "
                 "* p<.05 ** p<.01 *** p<.001, Yates' chi-squared against proposed")
    return "\n".join(lines)
