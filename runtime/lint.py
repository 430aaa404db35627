"""Static checks on a (hand-edited) rule set.

Conditions are small discrete tuples (customer action x topic x location x
previous action), so conflicts and shadowing are decided exactly, not guessed.
:func:`lint_file` returns every finding as a :class:`Diagnostic`; the loader's
own errors come first, and checks that need a well-formed file run only when
there are none.

>>> from cuecard.runtime.loader import check_text
>>> text = '''
... cuecard: 1
... name: tiny
... actions:
...   hello: {role: customer, says: hello}
...   hi_there: {role: agent, says: Hi there!}
...   bye: {role: agent, says: Bye!}
... rules:
...   - IF customer hello THEN say hi_there
... '''
>>> [d.code for d in lint_result(check_text(text))]
['CC302']
"""

from __future__ import annotations

import os
import re
from dataclasses import replace

from .curiosity_plugin import MANIFEST_FORMAT as CURIOSITY_FORMAT
from .errors import CuecardError, Diagnostic, Span
from .example_checks import misplaced_examples, repeated_examples
from .lint_codes import CODES, severity
from .loader import LoadResult, check_file
from .memory_plugin import MANIFEST_FORMAT as MEMORY_FORMAT
from .model import RuleSet
from .names import misnamed, name_words
from .plugins import get_scorer, plugin_path, sha256_of
from .rule_index import UNKNOWN, customer_key, holds, index_rules

DEFAULT_MIN_SUPPORT = 2
_NOQA = re.compile(r"#\s*cuecard:\s*noqa(?::\s*(?P<codes>[A-Z0-9, ]+))?", re.IGNORECASE)


def lint_file(path, *, min_support: int = DEFAULT_MIN_SUPPORT) -> list[Diagnostic]:
    """Every finding for one rule-set file, sorted by position."""
    return lint_result(check_file(path), min_support=min_support)


def lint_result(result: LoadResult, *, min_support: int = DEFAULT_MIN_SUPPORT) -> list[Diagnostic]:
    findings = [replace(d, severity=severity(d.code)) for d in result.diagnostics]
    if result.ruleset is not None and not any(d.severity == "error" for d in findings):
        findings.extend(_Checks(result, min_support).run())
    findings = _suppress(findings, result.source)
    return sorted(findings, key=lambda d: (d.span.path, d.span.line, d.span.column, d.code))


def _suppress(findings, source: str | None):
    """Drop findings on lines carrying ``# cuecard: noqa`` (optionally ``: CODE,...``)."""
    if not source:
        return findings
    lines = source.splitlines()
    kept = []
    for d in findings:
        line = lines[d.span.line - 1] if 0 < d.span.line <= len(lines) else ""
        m = _NOQA.search(line)
        if m and (not m.group("codes") or d.code in {c.strip().upper() for c in m.group("codes").split(",")}):
            continue
        kept.append(d)
    return kept


class _Checks:
    def __init__(self, result: LoadResult, min_support: int):
        self.rs: RuleSet = result.ruleset
        self.doc = result.document
        self.min_support = min_support
        self.out: list[Diagnostic] = []

    def add(self, span: Span | None, code: str, message: str) -> None:
        span = span or Span(self.doc.path, 1, 1)
        self.out.append(Diagnostic(span, code, message, CODES[code].severity))

    def run(self) -> list[Diagnostic]:
        self.entered = self.topics_entered()
        for check in (
            self.conflicts,
            self.shadowed,
            self.coverage,
            self.topic_flow,
            self.examples,
            self.names,
            self.evidence,
            self.plugins,
        ):
            check()
        return self.out

    # -- CC2: rules ---------------------------------------------------------------

    def conflicts(self) -> None:
        first: dict = {}
        for i, rule in enumerate(self.rs.rules):
            key = (bool(rule.says), rule.condition_key)
            if key not in first:
                first[key] = i
                continue
            other = self.rs.rules[first[key]]
            where = f"line {other.span.line}" if other.span else "an earlier rule"
            if {(e.kind, e.value) for e in other.effects} == {(e.kind, e.value) for e in rule.effects}:
                self.add(rule.span, "CC202", f"duplicate of the rule at {where}")
            else:
                self.add(
                    rule.span,
                    "CC201",
                    f"conflicts with the rule at {where}: same conditions, different effects "
                    f"({other.line.split(' THEN ')[1]!r} there, {rule.line.split(' THEN ')[1]!r} here); only the "
                    "first fires",
                )

    def shadowed(self) -> None:
        """A rule without a topic condition is dead if, for every topic state, an earlier rule answers."""
        rules = self.rs.rules
        states = [None] + sorted(self.entered)
        duplicates = {d.span for d in self.out if d.code in ("CC201", "CC202")}
        for says in (True, False):
            for key, order in index_rules(rules, says=says).items():
                for pos, i in enumerate(order):
                    rule = rules[i]
                    if rule.span in duplicates or rule.condition("topic") is not None:
                        continue
                    if key is not None and customer_key(rule) is None:
                        continue  # a default rule is judged once, in the list of defaults
                    probe_key = key if key is not None else "<any>"
                    loc = rule.condition("at").value if rule.condition("at") else None
                    prev = rule.condition("after").value if rule.condition("after") else None
                    if all(self._answered_before(order[:pos], probe_key, t, loc, prev, rule) for t in states):
                        self.add(
                            rule.span,
                            "CC203",
                            "rule can never fire: for every topic state "
                            f"({', '.join(t or 'none' for t in states)}) a more specific rule answers first",
                        )

    def _answered_before(self, earlier, key, topic, loc, prev, rule) -> bool:
        for j in earlier:
            other = self.rs.rules[j]
            if other.condition_key - rule.condition_key - {("topic", topic)}:
                continue  # `other` needs something `rule` does not guarantee
            if holds(other, key, topic, loc, prev):
                return True
        return False

    # -- CC3: coverage ----------------------------------------------------------------

    def topics_entered(self) -> set[str]:
        said = {r.says for r in self.rs.rules if r.says} | {a for r in self.rs.rules for a, _ in r.alternatives}
        entered = {topic.id for topic in self.rs.topics if topic.words}  # the customer can say them
        for topic in self.rs.topics:
            for action_id in topic.triggers:
                action = self.rs.action(action_id)
                if action.role == "customer" or action_id in said:
                    entered.add(topic.id)
        entered.update(r.sets_topic.value for r in self.rs.rules if r.sets_topic is not None and r.sets_topic.value)
        return entered

    def coverage(self) -> None:
        named = {customer_key(r) for r in self.rs.rules}
        has_default = None in named or UNKNOWN in named
        said = {r.says for r in self.rs.rules if r.says} | {a for r in self.rs.rules for a, _ in r.alternatives}
        for action in self.rs.actions:
            if action.role == "customer" and action.id not in named:
                tail = "; only a default rule answers it" if has_default else "; the agent will not answer it"
                self.add(action.span, "CC301", f"no rule for customer action {action.id!r}{tail}")
            elif action.role == "agent" and action.id not in said:
                self.add(action.span, "CC302", f"agent action {action.id!r} is never said by any rule")
        for rule in self.rs.rules:
            cond = rule.condition("topic")
            if cond is not None and cond.value is not None and cond.value not in self.entered:
                self.add(cond.span or rule.span, "CC204", f"rule can never fire: nothing enters topic {cond.value!r}")

    def topic_flow(self) -> None:
        customer_triggered = {
            t.id for t in self.rs.topics if t.words or any(self.rs.action(a).role == "customer" for a in t.triggers)
        }
        agent_topic = self.rs.triggers_of("agent")
        for topic in self.rs.topics:
            if topic.id not in self.entered:
                self.add(
                    topic.span,
                    "CC303",
                    f"topic {topic.id!r} is never entered: no word, no customer trigger, no agent trigger a rule "
                    "says, no rule sets it",
                )
                continue
            if customer_triggered - {topic.id}:
                continue
            exits = False
            for rule in self.rs.rules:
                cond = rule.condition("topic")
                if cond is not None and cond.value != topic.id:
                    continue
                targets = {agent_topic.get(rule.says)} if rule.says else set()
                if rule.sets_topic is not None:
                    targets.add(rule.sets_topic.value or "(none)")
                if targets - {None, topic.id}:
                    exits = True
                    break
            if not exits:
                self.add(
                    topic.span,
                    "CC304",
                    f"topic {topic.id!r} is never left: once entered, nothing moves the topic state elsewhere",
                )

    # -- CC4: examples ------------------------------------------------------------------

    def examples(self) -> None:
        for repeat in repeated_examples(self.rs.actions):
            if repeat.first_action != repeat.action:
                self.add(
                    self._example_span(repeat.action, repeat.index),
                    "CC402",
                    f"example {repeat.text!r} is also listed under action {repeat.first_action!r}",
                )
        customers = self.rs.actions_of("customer")
        if not customers:
            return
        try:
            misplaced = misplaced_examples(customers, self.rs.matcher)
        except ValueError as exc:  # a ParameterError from the file's matcher settings, or no utterances at all
            self.add(None, "CC401", f"could not fit the matcher: {exc}")
            return
        for m in misplaced:
            self.add(
                self._example_span(m.action, m.index),
                "CC401",
                f"example {m.text!r} of {m.action!r} matches action {m.matched!r} instead (similarity "
                f"{m.similarity:.2f})",
            )

    def names(self) -> None:
        if not self.rs.compiled:
            return  # a rule set written by hand names its acts as its author means them ("london_price")
        for action, share in misnamed(self.rs):
            words = ", ".join(name_words(action.id))
            self.add(
                self.doc.span(("actions", action.id), key=True),
                "CC403",
                f"action {action.id!r}: its name's words ({words}) are said by {share:.0%} of its utterances "
                f"(what it says and its examples), under half; rename it after what they say",
            )

    def _example_span(self, action_id: str, index: int) -> Span:
        return self.doc.span(("actions", action_id, "examples", index))

    # -- CC5: evidence --------------------------------------------------------------------

    def evidence(self) -> None:
        for rule in self.rs.rules:
            if rule.source == "compiled" and rule.support is not None and rule.support < self.min_support:
                self.add(
                    rule.span,
                    "CC501",
                    f"compiled rule rests on {rule.support} observation(s), below the minimum support "
                    f"{self.min_support}",
                )
            p = rule.probability
            alts = [x for _, x in rule.alternatives]
            # numbers in a file are rounded (the compiler writes 4 decimals): allow for it
            if p is not None and (p + sum(alts) > 1.0 + 1e-3 or any(x > p + 1e-3 for x in alts)):
                self.add(
                    rule.span,
                    "CC502",
                    f"probabilities are inconsistent: the rule's {p:g}, alternatives "
                    f"{', '.join(f'{x:g}' for x in alts)}",
                )

    # -- CC6: plugins ----------------------------------------------------------------------

    def plugins(self) -> None:
        for plugin in self.rs.plugins:
            try:
                cls = get_scorer(plugin.kind)
            except CuecardError as exc:
                self.add(plugin.span, "CC603", str(exc))
                cls = None
            path = plugin_path(plugin, self.rs.path)
            if not os.path.isfile(path):
                self.add(plugin.span, "CC601", f"plugin file {plugin.path!r} not found (looked at {path})")
            elif plugin.sha256 is not None and sha256_of(path) != plugin.sha256:
                self.add(
                    plugin.span,
                    "CC602",
                    f"plugin file {plugin.path!r} fails its checksum (sha256 {sha256_of(path)}, the rule set says "
                    f"{plugin.sha256})",
                )
            elif cls is not None:
                try:  # what the runtime will do at load: the scorer checks its file against the rule set
                    cls(**dict(plugin.options)).fit(path, self.rs)
                except (CuecardError, TypeError) as exc:
                    self.add(plugin.span, "CC604", str(exc))


def lint_paths(paths, *, min_support: int = DEFAULT_MIN_SUPPORT) -> list[Diagnostic]:
    """Lint files and folders (folders: every *.yaml/*.yml not ending in .tests.yaml and no plugin manifest)."""
    out = []
    for path in expand_paths(paths):
        out.extend(lint_file(path, min_support=min_support))
    return out


def expand_paths(paths) -> list[str]:
    files = []
    for path in paths:
        path = os.fspath(path)
        if os.path.isdir(path):
            for folder, dirs, names in os.walk(path):
                dirs[:] = sorted(d for d in dirs if not d.startswith("."))
                files.extend(
                    os.path.join(folder, n)
                    for n in sorted(names)
                    if n.endswith((".yaml", ".yml"))
                    and not n.endswith((".tests.yaml", ".tests.yml"))
                    and not _is_plugin_manifest(os.path.join(folder, n))
                )
        else:
            files.append(path)
    return files


def _is_plugin_manifest(path: str) -> bool:
    """A scoring plugin's manifest beside its rule set (checked through the rule set, CC604), not a rule set."""
    try:
        with open(path, "rb") as fh:
            head = fh.read(4096).decode("utf-8", "replace")
    except OSError:
        return False
    formats = {f"format: {MEMORY_FORMAT}", f"format: {CURIOSITY_FORMAT}"}
    return any(line.strip() in formats for line in head.splitlines())


def select_codes(findings, select=None, ignore=None):
    """Keep findings whose code starts with a selected prefix and no ignored one."""

    def matches(code, prefixes):
        return any(code.startswith(p.strip().upper()) for p in prefixes if p.strip())

    out = []
    for d in findings:
        if select and not matches(d.code, select):
            continue
        if ignore and matches(d.code, ignore):
            continue
        out.append(d)
    return out
