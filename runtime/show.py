"""A rule set for reading in the terminal: its rules as a table per topic (thesis Table 4.5), or one act's page.

``cuecard show RULES`` prints :func:`rules_table`, ``--topic T`` one topic's
block of it, ``--action A`` :func:`action_page`: the act's phrasings, examples,
topics and every rule that hears it, says it or lists it as an alternative.

>>> from cuecard.runtime.loader import loads
>>> rs = loads('''
... cuecard: 1
... name: tiny
... actions:
...   how_long: {role: customer, says: how long is it}
...   five_nights: {role: agent, says: [five nights, it lasts five nights]}
... rules:
...   - {rule: IF customer how_long THEN say five_nights, support: 12, probability: 0.8, source: compiled}
... ''')
>>> print(rules_table(rs, width=80))
tiny: 1 rules, 0 topics
<BLANKLINE>
whatever the topic
  IF                      topic  THEN                       support     p
  how_long "how long is   -      say five_nights "five           12  0.80
  it"                            nights"
"""

from __future__ import annotations

import textwrap

from .errors import CuecardError
from .loader import suggest
from .model import Rule, RuleSet

NUMBERS = 15  # the support and p columns, with their gaps


def rules_table(ruleset: RuleSet, *, topic: str | None = None, width: int = 100) -> str:
    """The rules, the ones without a topic first and then each topic's, as one table per block."""
    if topic is not None:
        _known(topic, [t.id for t in ruleset.topics] + ["none"], "topic")
    blocks: dict = {}
    for rule in ruleset.rules:
        condition = rule.condition("topic")
        blocks.setdefault(condition.value if condition else None, []).append(rule)
    if topic is not None:
        blocks = {topic: blocks.get(topic, [])}
    out = [f"{ruleset.name}: {len(ruleset.rules)} rules, {len(ruleset.topics)} topics"]
    words = {t.id: t.words for t in ruleset.topics}
    for block, rules in blocks.items():
        out.append("")
        out.append(_heading(block, words))
        out.extend(_table(ruleset, rules, width))
    return "\n".join(out)


def _heading(block, words: dict) -> str:
    if block is None:
        return "whatever the topic"
    said = f" (its words: {', '.join(words[block])})" if words.get(block) else ""
    return f"topic {block}{said}"


def _table(ruleset: RuleSet, rules: list[Rule], width: int) -> list[str]:
    if not rules:
        return ["  (no rules)"]
    rows = [(_if(ruleset, r), _topic_of(r), _then(ruleset, r), _number(r.support), _p(r.probability)) for r in rules]
    topic_width = max(5, *(len(row[1]) for row in rows))
    text = max(20, width - 2 - topic_width - NUMBERS - 4)
    if_width = then_width = text // 2
    lines = [f"  {'IF':<{if_width}}  {'topic':<{topic_width}}  {'THEN':<{then_width}}  {'support':>7}  {'p':>4}"]
    for condition, topic, effect, support, p in rows:
        left = textwrap.wrap(condition, if_width) or [""]
        right = textwrap.wrap(effect, then_width) or [""]
        for k in range(max(len(left), len(right))):
            first = k == 0
            lines.append(
                f"  {left[k] if k < len(left) else '':<{if_width}}  {topic if first else '':<{topic_width}}  "
                f"{right[k] if k < len(right) else '':<{then_width}}  {support if first else '':>7}  "
                f"{p if first else '':>4}".rstrip()
            )
    return lines


def _said(ruleset: RuleSet, action_id: str) -> str:
    if not ruleset.has_action(action_id):
        return action_id
    says = ruleset.action(action_id).says
    return f'{action_id} "{says}"' if says else action_id


def _if(ruleset: RuleSet, rule: Rule) -> str:
    parts = []
    for c in rule.conditions:
        if c.kind == "customer":
            parts.append(_said(ruleset, c.value))
        elif c.kind in ("silence", "unknown", "otherwise"):
            parts.append(c.kind)
        elif c.kind == "at":
            parts.append(f"at {c.value}")
        elif c.kind == "after":
            parts.append(f"after {c.value}")
    return ", ".join(parts)


def _topic_of(rule: Rule) -> str:
    condition = rule.condition("topic")
    return (condition.value or "none") if condition else "-"


def _then(ruleset: RuleSet, rule: Rule) -> str:
    parts = []
    for e in rule.effects:
        parts.append(f"say {_said(ruleset, e.value)}" if e.kind == "say" else f"topic {e.value}")
    return ", ".join(parts)


def _number(value) -> str:
    return "" if value is None else str(value)


def _p(value) -> str:
    return "" if value is None else f"{value:.2f}"


def action_page(ruleset: RuleSet, action_id: str) -> str:
    """One act: what it says (its phrasings, in the order the robot says them), its examples, its topics, and the
    rules that hear it, say it, or list it as an alternative."""
    _known(action_id, [a.id for a in ruleset.actions], "action")
    action = ruleset.action(action_id)
    size = f", {action.size} utterances in the corpus" if action.size is not None else ""
    where = f", at {action.location}" if action.location else ""
    out = [f"{action.id} ({action.role} act{size}{where})"]
    if action.phrasings:
        how = "says, one phrasing a turn, in turn" if action.role == "agent" else "phrasings"
        out.append(f"  {how}:" if len(action.phrasings) > 1 else "  says:")
        out.extend(f"    {k}. {p}" for k, p in enumerate(action.phrasings, start=1))
    if action.examples:
        out.append("  examples:")
        out.extend(f"    - {e}" for e in action.examples)
    for topic in ruleset.topics:
        roles = [w for w, ids in (("a member", topic.actions), ("a trigger", topic.triggers)) if action.id in ids]
        if roles:
            out.append(f"  topic {topic.id}: {' and '.join(roles)}")
    out.extend(_rules_with(ruleset, action.id))
    return "\n".join(out)


def _rules_with(ruleset: RuleSet, action_id: str) -> list[str]:
    groups = (
        ("rules on it", lambda r: any(c.value == action_id for c in r.conditions if c.kind in ("customer", "after"))),
        ("rules that say it", lambda r: r.says == action_id),
        ("rules that list it as an alternative", lambda r: any(a == action_id for a, _ in r.alternatives)),
    )
    out = []
    for title, holds in groups:
        found = [r for r in ruleset.rules if holds(r)]
        if found:
            out.append(f"  {title}:")
            out.extend(f"    {_where(r)}{r.line}{_numbers(r, action_id)}" for r in found)
    return out


def _where(rule: Rule) -> str:
    return f"line {rule.span.line}: " if rule.span else ""


def _numbers(rule: Rule, action_id: str) -> str:
    bits = []
    if rule.support is not None:
        bits.append(f"support {rule.support}")
    if rule.probability is not None:
        bits.append(f"p {rule.probability:.2f}")
    alternative = dict(rule.alternatives).get(action_id)
    if alternative is not None:
        bits.append(f"as an alternative p {alternative:.2f}")
    return f"   ({', '.join(bits)})" if bits else ""


def _known(name: str, known: list[str], kind: str) -> None:
    if name not in known:
        hint = suggest(name, known)
        raise CuecardError(f"unknown {kind} {name!r}{hint}" if hint else f"unknown {kind} {name!r}")
