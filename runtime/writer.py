"""Write a rule set back to YAML, deterministically.

``dump(load(f))`` is the canonical text of ``f``: fixed key order, one rule per
list item, numbers beside the rule line as structured fields.  Loading the
canonical text gives back an equal rule set (the round trip is the identity).

:func:`format_source` is the tool for hand-edited files: it rewrites only the
rule lines, in place, into their canonical spelling, so every comment and the
person's own layout survive.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass

import yaml

from .atomic_files import atomic_write_text
from .canonical_yaml import one_line_word
from .errors import RuleSetError
from .loader import check_text
from .model import FORMAT_VERSION, MatcherSettings, Rule, RuleSet
from .yamlsource import decode


def to_data(ruleset: RuleSet) -> dict:
    """The rule set as plain data in canonical key order."""
    out: dict = {"cuecard": FORMAT_VERSION, "name": ruleset.name}
    if ruleset.description:
        out["description"] = ruleset.description
    if ruleset.compiled:
        out["compiled"] = dict(ruleset.compiled)
    if ruleset.matcher != MatcherSettings():
        m = ruleset.matcher
        out["matcher"] = {
            "threshold": m.threshold,
            "keyword_weight": m.keyword_weight,
            "prune": m.prune,
            "word_threshold": m.word_threshold,
        }
        if m.word_typos != MatcherSettings.word_typos:
            out["matcher"]["word_typos"] = m.word_typos
        if m.topic_from_examples != MatcherSettings.topic_from_examples:
            out["matcher"]["topic_from_examples"] = m.topic_from_examples
        if m.topic_recall != MatcherSettings.topic_recall:
            out["matcher"]["topic_recall"] = m.topic_recall
        if m.representation is not None:
            out["matcher"]["representation"] = {"name": m.representation[0], "sha256": m.representation[1]}
            if m.embedding_share != MatcherSettings.embedding_share:
                out["matcher"]["representation"]["share"] = m.embedding_share
            if m.word_meaning != MatcherSettings.word_meaning:
                out["matcher"]["representation"]["word_meaning"] = m.word_meaning
    if ruleset.locations:
        out["locations"] = list(ruleset.locations)
    if ruleset.topics:
        out["topics"] = {t.id: _topic(t) for t in ruleset.topics}
    out["rules"] = [_rule(r) for r in ruleset.rules]
    out["actions"] = {a.id: _action(a) for a in ruleset.actions}
    if ruleset.plugins:
        out["plugins"] = [_plugin(p) for p in ruleset.plugins]
    return out


def _action(action) -> dict:
    phrasings = action.phrasings
    out = {"role": action.role, "says": list(phrasings) if len(phrasings) > 1 else action.says}
    if action.motion is not None:
        out["motion"] = action.motion
    if action.location is not None:
        out["location"] = action.location
    if action.size is not None:
        out["size"] = action.size
    if action.examples:
        out["examples"] = list(action.examples)
    return out


def _topic(topic) -> dict:
    out = {}
    if topic.description:
        out["description"] = topic.description
    out["actions"] = list(topic.actions)
    out["triggers"] = list(topic.triggers)
    if topic.words:
        out["words"] = list(topic.words)
    return out


def _rule(rule: Rule):
    plain = rule.source == "hand" and not (
        rule.support is not None or rule.probability is not None or rule.alternatives or rule.locked or rule.evidence
    )
    if plain:
        return rule.line
    out: dict = {"rule": rule.line}
    if rule.support is not None:
        out["support"] = rule.support
    if rule.probability is not None:
        out["probability"] = rule.probability
    if rule.alternatives:
        alternatives = dict(rule.alternatives)
        out["alternatives"] = _OneLineDict(alternatives) if all(map(one_line_word, alternatives)) else alternatives
    out["source"] = rule.source
    if rule.locked:
        out["locked"] = True
    if rule.evidence:
        evidence = list(rule.evidence)
        out["evidence"] = _OneLineList(evidence) if all(map(one_line_word, evidence)) else evidence
    return out


class _OneLineList(list):
    """Written on one line: a rule's evidence is a reference, not something to read item by item."""


class _OneLineDict(dict):
    """Written on one line: a rule's alternatives read as ``{other_act: 0.2, another: 0.1}``."""


def _plugin(plugin) -> dict:
    out = {"kind": plugin.kind, "path": plugin.path}
    if plugin.sha256:
        out["sha256"] = plugin.sha256
    if plugin.weight != 1.0:
        out["weight"] = plugin.weight
    if plugin.options:
        out["options"] = dict(plugin.options)
    return out


class _Dumper(yaml.SafeDumper):
    """Block style, no aliases, wide lines; a rule's evidence and alternatives on one line each."""

    def ignore_aliases(self, data):
        return True

    def increase_indent(self, flow=False, indentless=False):
        return super().increase_indent(flow, False)  # indent lists under their key


_Dumper.add_representer(
    _OneLineList, lambda dumper, data: dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=True)
)
_Dumper.add_representer(
    _OneLineDict, lambda dumper, data: dumper.represent_mapping("tag:yaml.org,2002:map", data, flow_style=True)
)


def dump(ruleset: RuleSet, *, schema: str | None = None) -> str:
    """The canonical YAML text of ``ruleset``; ``schema`` adds an editor modeline.

    A compiled rule set opens with a comment saying what it was compiled from and what it holds, and its rules
    are headed by topic (the rules without a topic, then each topic's; the compiler writes them in that order).
    The comments are made from the rule set itself, so loading and dumping again gives the same text.
    """
    body = yaml.dump(
        to_data(ruleset), Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=4096, default_flow_style=False
    )
    head = f"# yaml-language-server: $schema={schema}\n" if schema else ""
    if ruleset.compiled:
        head += "".join(f"# {line}\n" for line in _summary(ruleset))
        body = _with_block_headings(body, ruleset)
    return head + body


def _summary(ruleset: RuleSet) -> list[str]:
    compiled = dict(ruleset.compiled)
    counts = compiled.get("counts") if isinstance(compiled.get("counts"), dict) else {}
    source = compiled.get("corpus") or "a corpus"
    size = ""
    if counts.get("interactions") is not None:
        size = f" ({counts['interactions']} interactions, {counts.get('turns', '?')} turns)"
    topics = ", ".join(t.id for t in ruleset.topics) or "none"
    acts = f"{len(ruleset.actions_of('customer'))} customer acts, {len(ruleset.actions_of('agent'))} agent acts"
    return [
        f"{ruleset.name}: compiled by cuecard from {source}{size}.",
        f"{len(ruleset.topics)} topics ({topics}), {acts}, {len(ruleset.rules)} rules.",
        "Below: the topics (what moves the state to each: its triggers and words), the rules (those without a",
        "topic, then each topic's), and the acts (what each says, its size, examples).",
        "`cuecard show FILE` prints the rules as a table; `cuecard show FILE --action ACT` one act.",
    ]


def _with_block_headings(body: str, ruleset: RuleSet) -> str:
    """``body`` with a comment line before the first rule of each block (no topic, then each topic)."""
    lines = body.split("\n")
    start = lines.index("rules:") + 1 if "rules:" in lines else len(lines)
    words = {t.id: t.words for t in ruleset.topics}
    out, k, block = lines[:start], 0, ()
    for line in lines[start:]:
        if line.startswith("  - ") and k < len(ruleset.rules):
            topic = ruleset.rules[k].condition("topic")
            here = (topic.value,) if topic is not None else ()
            if k == 0 or here != block:
                out.append(_heading(here, words))
            block, k = here, k + 1
        elif line and not line.startswith(" "):
            k = len(ruleset.rules)  # the next section: no more rules
        out.append(line)
    return "\n".join(out)


def _heading(block: tuple, words: dict) -> str:
    if not block:
        return "  # whatever the topic"
    topic = block[0]
    said = f" (its words: {', '.join(words[topic])})" if words.get(topic) else ""
    return f"  # topic {topic or 'none'}{said}"


_PLAIN_SAFE = re.compile(r"^[A-Za-z][A-Za-z0-9_, \-]*$")


def format_source(text: str, path: str = "<string>") -> str:
    """``text`` with every rule line rewritten canonically; comments and layout kept."""
    result = check_text(text, path)
    errors = [d for d in result.diagnostics if d.severity == "error"]
    if errors:
        raise RuleSetError(errors, text)
    doc = result.document
    edits = []
    for index, entry in enumerate(doc.data.get("rules") or []):
        line_path = ("rules", index) if isinstance(entry, str) else ("rules", index, "rule")
        value = entry if isinstance(entry, str) else entry["rule"]
        rule = result.ruleset.rules[index]
        if value == rule.line:
            continue
        style, begin, end = doc.scalar(line_path)
        edits.append((begin, end, _scalar(rule.line, style)))
    for begin, end, replacement in sorted(edits, reverse=True):
        text = text[:begin] + replacement + text[end:]
    return text


def _scalar(line: str, style) -> str:
    if style is None and _PLAIN_SAFE.match(line):
        return line
    if style == "'":
        return "'" + line.replace("'", "''") + "'"
    return json.dumps(line)


@dataclass(frozen=True)
class FormatResult:
    """What :func:`format_file` did to one file."""

    path: str
    changed: bool  # its rule lines were (or, with ``check``, would be) rewritten
    backup: str | None = None
    checked: bool = False

    def line(self) -> str:
        """One line for a person: what happened to the file ('' when nothing did)."""
        if not self.changed:
            return ""
        if self.checked:
            return f"would reformat {self.path}"
        return f"reformatted {self.path}" + (f" (old file kept as {self.backup})" if self.backup else "")


def format_file(path: str, *, check: bool = False, backup: bool = True) -> FormatResult:
    """Rewrite a rule-set file's rule lines canonically, in place (the old file kept as ``.bak``).

    With ``check`` nothing is written.  Raises :class:`RuleSetError` when the
    file does not load: a file with errors is never rewritten.
    """
    with open(path, "rb") as fh:
        text, problems = decode(path, fh.read())
    if text is None:
        raise RuleSetError(problems)
    new = format_source(text, path)
    if new == text or check:
        return FormatResult(path, new != text, None, check)
    return FormatResult(path, True, atomic_write_text(path, new, backup=backup))
