"""Which rule applies: precedence of rules and whether a rule's conditions hold.

Shared by the interpreter (to pick a rule) and the linter (to prove a rule can
never fire), so both agree on the semantics by construction.
"""

from __future__ import annotations

from .model import Rule

SILENCE = "<silence>"
UNKNOWN = "<unknown>"


def customer_key(rule: Rule):
    """What a rule needs the customer to have done: an action id, SILENCE, UNKNOWN or None."""
    cond = rule.customer_condition
    if cond is None:
        return None
    if cond.kind == "silence":
        return SILENCE
    if cond.kind == "unknown":
        return UNKNOWN
    return cond.value


def precedence(rule_ids, rules, specificity=None) -> list[int]:
    """Rule indices in the order they are tried: more specific first, then file order.

    ``specificity``: each rule's :attr:`~cuecard.runtime.model.Rule.specificity`, by index, where the caller
    has worked it out once for many calls.
    """
    if specificity is None:
        specificity = {i: rules[i].specificity for i in rule_ids}
    return sorted(rule_ids, key=lambda i: (-specificity[i][0], -specificity[i][1], i))


def index_rules(rules, *, says: bool) -> dict:
    """For each customer key, the rules that may answer it, in precedence order.

    ``says`` selects the rules with a ``say`` effect; the others are topic rules.
    Key None holds the rules that do not depend on what the customer did.
    """
    table: dict[object, list[int]] = {}
    specificity = {}
    for i, rule in enumerate(rules):
        if bool(rule.says) == says:
            table.setdefault(customer_key(rule), []).append(i)
            specificity[i] = rule.specificity
    defaults = table.get(None, [])
    merged = {key: precedence(own + defaults, rules, specificity) for key, own in table.items() if key is not None}
    merged[None] = precedence(defaults, rules, specificity)
    return merged


def holds(rule: Rule, key, topic, location, previous) -> bool:
    """Do all of ``rule``'s conditions hold for this turn?"""
    for cond in rule.conditions:
        kind = cond.kind
        if kind == "customer":
            ok = cond.value == key
        elif kind == "silence":
            ok = key == SILENCE
        elif kind == "unknown":
            ok = key == UNKNOWN
        elif kind == "topic":
            ok = cond.value == topic
        elif kind == "at":
            ok = cond.value == location
        elif kind == "after":
            ok = cond.value == previous
        else:  # otherwise
            ok = True
        if not ok:
            return False
    return True
