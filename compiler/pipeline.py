"""The compiler: corpus -> rule set, by running the stages of :mod:`.stages` in order over one state.

    turns      normalise turn taking (merge runs, explicit yields)
    vectors    stem n-grams + keywords, per role (the runtime's vectorizer)
    actions    speech clustering per role, medoids, readable ids
    sequences  each interaction as exchanges of actions, agent location folded in
    topics     support matrix, topic clustering (theta1..theta4)
    triggers   P_trans for actions and for the customer's words; the draft rule set
    topic actions  an agent speech action said in two topics split in two
    acts       clusters the corpus uses interchangeably merged into one act with its phrasings; acts named
    rules      P(agent | customer, topic), smoothed over answers alike; pairs seen once pruned; fallbacks

Every stage is a function of the :class:`~.state.CompileState`;
:func:`compile_corpus` times each one (and, when asked, measures its peak
memory).  The compiler reads ``id``, ``speaker``, ``text`` and ``location``
only: gold labels never reach a stage (the state strips them first, and a
test proves the output does not change when gold is removed from the corpus).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import time
import tracemalloc
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial

from cuecard.corpus.model import interaction_to_record
from cuecard.runtime.model import RuleSet

from .params import CompileParams
from .progress import Reporter, reporting
from .stages.acts import acts
from .stages.rules import rules
from .stages.sequences import sequences
from .stages.speech_actions import speech_actions
from .stages.topic_actions import topic_actions
from .stages.topics import topics
from .stages.triggers import triggers
from .stages.turns import turns
from .stages.vectors import vectors
from .state import CompileState


@dataclass(frozen=True)
class Stage:
    """A compile stage: its name in reports, the function it runs, and a one-line summary of what it made."""

    name: str
    run: Callable[[CompileState], CompileState]
    summary: Callable[[CompileState], str]


def _actions_summary(state: CompileState, role: str) -> str:
    found = state.actions[role]
    return f"{len(found.ids)} clusters, {100 * found.share_clustered:.0f}% of utterances clustered"


def _topics_summary(state: CompileState) -> str:
    clustering = state.topics.clustering
    ending = "cycle" if clustering.converged else "max iterations"
    return f"{len(state.topics.topics)} topics after {clustering.iterations} iterations ({ending})"


STAGES: tuple[Stage, ...] = (
    Stage("turns", turns, lambda s: f"{len(s.turns)} interactions, {sum(len(i.turns) for i in s.turns) // 2} turns"),
    Stage(
        "vectors",
        vectors,
        lambda s: ", ".join(
            f"{role}: {v.matrix.shape[0]} utterances x {v.matrix.shape[1]} features" for role, v in s.vectors.items()
        ),
    ),
    Stage("actions (customer)", partial(speech_actions, role="customer"), partial(_actions_summary, role="customer")),
    Stage("actions (agent)", partial(speech_actions, role="agent"), partial(_actions_summary, role="agent")),
    Stage("sequences", sequences, lambda s: f"{sum(len(seq.exchanges) for seq in s.sequences)} actions in sequence"),
    Stage("topics", topics, _topics_summary),
    Stage(
        "triggers",
        triggers,
        lambda s: (
            f"{sum(len(t.triggers) for t in s.draft.topics)} topic triggers, "
            f"{sum(len(t.words) for t in s.draft.topics)} topic words"
        ),
    ),
    Stage("topic actions", topic_actions, lambda s: f"{len(s.actions['agent'].ids)} agent speech actions"),
    Stage(
        "acts",
        acts,
        lambda s: f"{len(s.actions['customer'].ids)} customer acts, {len(s.actions['agent'].ids)} agent acts",
    ),
    Stage("rules", rules, lambda s: f"{len(s.ruleset.rules)} rules"),
)


@dataclass
class StageTiming:
    """How long a stage took, its peak of Python-tracked memory (None unless profiled), what it made."""

    name: str
    seconds: float
    peak_mib: float | None
    summary: str = ""


@dataclass
class CompileReport:
    """What a compile did: per-stage timings, the counts written into the file, and the final state."""

    stages: list[StageTiming] = field(default_factory=list)
    counts: dict = field(default_factory=dict)
    state: CompileState | None = field(default=None, repr=False)  # every stage's output, for evaluation and debugging


def corpus_checksum(interactions) -> str:
    """SHA-256 of what the compiler reads (gold excluded), so stripping gold keeps it."""
    digest = hashlib.sha256()
    for interaction in interactions:
        digest.update(json.dumps(interaction_to_record(interaction, with_gold=False), sort_keys=True).encode())
        digest.update(b"\n")
    return digest.hexdigest()


def _run(stage: Stage, state: CompileState, profile_memory: bool) -> tuple[CompileState, StageTiming]:
    if profile_memory:
        tracemalloc.start()
    start = time.perf_counter()
    try:
        state = stage.run(state)
        seconds = time.perf_counter() - start
        peak = tracemalloc.get_traced_memory()[1] / 2**20 if profile_memory else None
    finally:
        if profile_memory:
            tracemalloc.stop()
    return state, StageTiming(stage.name, seconds, peak, stage.summary(state))


def compile_corpus(
    interactions,
    params: CompileParams | None = None,
    *,
    name: str = "compiled",
    corpus: str = "",
    progress: Callable[[str], None] = lambda message: None,
    steps: Reporter | None = None,
    profile_memory: bool = False,
    workers=None,
) -> tuple[RuleSet, CompileReport]:
    """Compile interactions into a rule set; returns it and a report of every stage.

    ``corpus`` names the source in the file's provenance; ``progress`` gets a
    line as each stage starts; ``profile_memory`` records each stage's peak
    memory with tracemalloc (which slows the stages down: the benchmarks turn
    it on); ``steps`` gets (what, done, total) from the loops that take long
    on a large corpus (:mod:`.progress`; None: wherever an enclosing
    ``reporting`` sends them); ``workers`` runs the data-parallel steps
    (:class:`~.workers.DaskWorkers` on a cluster; default: this process), with
    the same result.
    """
    params = params if params is not None else CompileParams()
    state = CompileState.start(interactions, params, name, workers)
    report = CompileReport()
    # steps=None leaves the reports where the caller sends them (cuecard eval: each fold's compile)
    with reporting(steps) if steps is not None else contextlib.nullcontext():
        for stage in STAGES:
            progress(f"{stage.name} ...")
            state, timing = _run(stage, state, profile_memory)
            report.stages.append(timing)
    found = state.ruleset
    report.counts = {
        "interactions": len(state.turns),
        "turns": sum(len(i.turns) for i in state.turns) // 2,
        # acts, once the acts stage has merged the speech clusters (with acts "none": the clusters themselves)
        "customer_acts": len(state.actions["customer"].ids),
        "agent_acts": len(state.actions["agent"].ids),
        "customer_clustered": round(state.actions["customer"].share_clustered, 4),
        "agent_clustered": round(state.actions["agent"].share_clustered, 4),
        "topics": len(found.topics),
        "rules": len(found.rules),
    }
    report.state = state
    compiled = {
        "corpus": corpus,
        "corpus_sha256": corpus_checksum(state.interactions),
        "params": params.as_dict(),
        "counts": report.counts,
    }
    locations = tuple(dict.fromkeys(a.location for a in found.actions if a.location))  # in order of first use
    ruleset = RuleSet(
        name=found.name,
        description=f"Compiled by cuecard from {corpus or 'a corpus'}.",
        actions=found.actions,
        topics=found.topics,
        rules=found.rules,
        matcher=found.matcher,
        locations=locations,
        compiled=tuple(compiled.items()),
    )
    return ruleset, report
