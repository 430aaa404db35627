"""``cuecard compile`` as one library call: read a corpus file, compile it, merge it into the output file.

:func:`compile_file` returns a :class:`CompileResult` that formats its own
report, so the command line only prints it.  A compile that fails writes
nothing; an output that exists is merged with (hand-written and locked rules
kept, the old file kept as ``.bak``; see :mod:`.merge`).
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from cuecard.corpus.readers import CorpusReader
from cuecard.runtime.errors import CompileError, CorpusError
from cuecard.runtime.model import RuleSet

from .merge import RuleDiff, emit
from .params import CompileParams
from .pipeline import CompileReport, compile_corpus
from .progress import Reporter

SKIPPED_SHOWN = 10


@dataclass(frozen=True)
class CompileResult:
    """What :func:`compile_file` did: the rule set as written (or as it would be, on a dry run), and how."""

    ruleset: RuleSet
    report: CompileReport
    diff: RuleDiff
    output: str
    backup: str | None
    dry_run: bool
    skipped: tuple[CorpusError, ...]
    seconds: float

    def stage_lines(self) -> str:
        """Per stage: seconds, peak memory where it was measured, and what it made."""
        lines = []
        for stage in self.report.stages:
            memory = f"{stage.peak_mib:8.1f} MiB" if stage.peak_mib is not None else " " * 12
            lines.append(f"  {stage.name:<20} {stage.seconds:7.2f} s  {memory}  {stage.summary}")
        return "\n".join(lines)

    def summary(self, *, show_diff: bool = False) -> str:
        """Acts, topics (with their first actions and words), rules and what changed."""
        c, merged = self.report.counts, self.ruleset
        lines = [
            f"acts: {c['customer_acts']} customer ({100 * c['customer_clustered']:.0f}% of utterances "
            f"clustered), {c['agent_acts']} agent ({100 * c['agent_clustered']:.0f}%)",
            f"topics: {len(merged.topics)}",
        ]
        for t in merged.topics:
            words = f"; words: {', '.join(t.words[:5])}" if t.words else ""
            lines.append(f"  {t.id}: {', '.join(t.actions[:3])}{words}")
        customers, agents = merged.actions_of("customer"), merged.actions_of("agent")
        examples = [len(a.examples) for a in merged.actions]
        lines.append(
            f"actions: {len(customers)} customer, {len(agents)} agent; examples per action: "
            f"{sum(examples) / max(len(examples), 1):.1f} on average, {max(examples, default=0)} at most"
        )
        lines.append(f"rules: {len(merged.rules)} ({self.diff.summary()})")
        if show_diff or self.dry_run:
            lines.extend(self.diff.lines())
        return "\n".join(lines)

    def closing_line(self) -> str:
        verb = "would write" if self.dry_run else "wrote"
        extra = f"; the old file is kept as {self.backup}" if self.backup else ""
        return f"{verb} {self.output} in {self.seconds:.1f} s{extra}"

    def skipped_lines(self) -> str:
        """The first malformed records skipped (``skip_bad``), one per line."""
        return "\n".join(f"skipped: {error}" for error in self.skipped[:SKIPPED_SHOWN])


def default_name(output: str) -> str:
    """A rule set's name from its file name: ``rules/travel_agent.yaml`` -> ``travel-agent``."""
    return os.path.splitext(os.path.basename(output))[0].replace("_", "-")


def compile_file(
    corpus: str | Sequence[str],
    output: str,
    params: CompileParams | None = None,
    *,
    name: str | None = None,
    dry_run: bool = False,
    force: bool = False,
    skip_bad: bool = False,
    progress: Callable[[str], None] = lambda message: None,
    steps: Reporter | None = None,
    profile_memory: bool = False,
    workers=None,
) -> CompileResult:
    """Compile the corpus file ``corpus`` (or several, as one corpus in order) into the rule-set file ``output``.

    Raises :class:`~cuecard.runtime.errors.CorpusError` on a malformed record
    (unless ``skip_bad``), :class:`~cuecard.runtime.errors.CompileError` when
    the corpus has no interactions or ``output`` exists but does not load
    (unless ``force``).  ``progress`` gets a line as each step starts, ``steps`` how far the long loops
    inside a stage are (:mod:`.progress`); ``workers`` where the data-parallel steps run (:mod:`.workers`).
    """
    start = time.perf_counter()
    paths = [corpus] if isinstance(corpus, str) else list(corpus)
    interactions, skipped, came_from = [], [], {}
    for number, path in enumerate(paths):
        reader = CorpusReader(path, skip_bad=skip_bad)
        progress(f"reading {path} ...")
        for interaction in reader:
            if came_from.setdefault(interaction.id, number) != number:
                first = paths[came_from[interaction.id]]
                raise CompileError(f"{path}: interaction id {interaction.id!r} is in {first} too")
            interactions.append(interaction)
        skipped.extend(reader.skipped)
    corpus = ", ".join(paths)
    if not interactions:
        raise CompileError(f"{corpus} has no interactions")
    ruleset, report = compile_corpus(
        interactions,
        params,
        name=name or default_name(output),
        corpus=corpus,
        progress=lambda message: progress(f"  {message}"),
        steps=steps,
        profile_memory=profile_memory,
        workers=workers,
    )
    merged, diff, backup = emit(ruleset, output, dry_run=dry_run, force=force)
    return CompileResult(merged, report, diff, output, backup, dry_run, tuple(skipped), time.perf_counter() - start)
