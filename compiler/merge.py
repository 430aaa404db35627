"""Merge a compiled rule set with the file it replaces, keeping what a person wrote, and write it.

A re-compile onto an existing file keeps every rule marked ``source: hand``
or ``locked: true`` (a compiled rule with the same conditions gives way to
it), the actions those rules name as the file has them (a phrasing added by
hand, a merged act renamed), the topics they need, and the file's plugins; it
reports which rules were added, removed and changed.  The old file is kept
as ``FILE.bak`` and the new one replaces it atomically, only after the
compile has succeeded.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

from cuecard.runtime.atomic_files import atomic_write_text
from cuecard.runtime.errors import CompileError, RuleSetError
from cuecard.runtime.loader import load, loads
from cuecard.runtime.model import RuleSet, Topic
from cuecard.runtime.writer import dump


@dataclass
class RuleDiff:
    added: list = field(default_factory=list)
    removed: list = field(default_factory=list)
    changed: list = field(default_factory=list)  # (old line, new line)
    kept: list = field(default_factory=list)  # hand-written or locked rules carried over

    def summary(self) -> str:
        return (
            f"{len(self.added)} added, {len(self.removed)} removed, {len(self.changed)} changed, "
            f"{len(self.kept)} kept (hand-written or locked)"
        )

    def lines(self) -> list[str]:
        out = [f"+ {line}" for line in self.added]
        out += [f"- {line}" for line in self.removed]
        out += [f"~ {old}\n  -> {new}" for old, new in self.changed]
        out += [f"= {line}   (kept)" for line in self.kept]
        return out


def _key(rule):
    return (bool(rule.says), rule.condition_key)


def merge(compiled: RuleSet, previous: RuleSet | None) -> tuple[RuleSet, RuleDiff]:
    """The compiled rule set with the previous file's hand-written and locked rules kept."""
    diff = RuleDiff()
    if previous is None:
        diff.added = [r.line for r in compiled.rules]
        return compiled, diff
    kept = [r for r in previous.rules if r.source == "hand" or r.locked]
    kept_keys = {_key(r) for r in kept}
    rules = [r for r in compiled.rules if _key(r) not in kept_keys]
    actions = {a.id: a for a in compiled.actions}
    topics = {t.id: t for t in compiled.topics}
    for rule in kept:
        # the act as the file has it, where a kept rule names it: a phrasing or an example added by hand stays, and
        # a merged act renamed by hand keeps its new name and everything it holds
        for cond in rule.conditions:
            if cond.kind in ("customer", "after") and previous.has_action(cond.value):
                actions[cond.value] = previous.action(cond.value)
        for eff in rule.effects:
            if eff.kind == "say" and previous.has_action(eff.value):
                actions[eff.value] = previous.action(eff.value)
        for name in [c.value for c in rule.conditions if c.kind == "topic"] + [
            e.value for e in rule.effects if e.kind == "topic"
        ]:
            if name and name not in topics and name in {t.id for t in previous.topics}:
                old = previous.topic(name)
                topics[name] = Topic(
                    old.id,
                    tuple(a for a in old.actions if a in actions),
                    tuple(a for a in old.triggers if a in actions),
                    old.description,
                    old.words,
                )
        diff.kept.append(rule.line)
    before = {_key(r): r for r in previous.rules}
    after = {_key(r): r for r in rules}
    for key, rule in after.items():
        if key not in before:
            diff.added.append(rule.line)
        elif before[key].line != rule.line:
            diff.changed.append((before[key].line, rule.line))
    diff.removed = [r.line for k, r in before.items() if k not in after and k not in kept_keys]
    merged = RuleSet(
        name=previous.name or compiled.name,
        description=compiled.description,
        actions=tuple(actions.values()),
        topics=tuple(topics.values()),
        rules=tuple(kept) + tuple(rules),
        plugins=previous.plugins,
        matcher=previous.matcher,
        locations=tuple(dict.fromkeys(previous.locations + compiled.locations)),
        compiled=compiled.compiled,
    )
    return merged, diff


def emit(
    compiled: RuleSet, path: str, *, dry_run: bool = False, force: bool = False
) -> tuple[RuleSet, RuleDiff, str | None]:
    """Merge with the file at ``path`` (if any) and write it; returns (rule set, diff, backup path)."""
    previous = None
    if os.path.exists(path):
        try:
            previous = load(path)
        except RuleSetError as exc:
            if not force:
                raise CompileError(
                    f"{path} exists but does not load, so its hand-written rules cannot be kept:\n{exc.render()}\n"
                    "Fix it, or pass --force to replace it (the old file is kept as .bak)."
                ) from None
    merged, diff = merge(compiled, previous)
    text = dump(merged)
    try:
        loads(text, path)
    except RuleSetError as exc:
        # the file the runtime and lint would refuse is never written: the old one, if any, stays as it was
        raise CompileError(
            f"{path}: the compiled rule set would not load, so nothing was written (a fault of cuecard's compiler, "
            f"or of the file's hand-written parts it keeps; please report it):\n{exc.render()}"
        ) from None
    backup = None
    if not dry_run:
        backup = atomic_write_text(path, text, backup=os.path.exists(path))
    return merged, diff, backup
