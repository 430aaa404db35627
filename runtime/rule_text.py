"""The canonical text of rule lines: the grammar's surface syntax, printed.

Kept apart from the parser (:mod:`.rule_parser`) so that the model can print a
rule without importing lark: the parser builds model objects, the model prints
itself, and neither imports the other.

>>> from cuecard.runtime.model import Condition, Effect
>>> format_rule((Condition("customer", "how_much"), Condition("topic", None)), (Effect("say", "which_one"),))
'IF customer how_much, topic none THEN say which_one'
"""

from __future__ import annotations

NO_TOPIC = "none"
RESERVED = frozenset({"customer", "silence", "unknown", "topic", "at", "after", "otherwise", "say", "IF", "THEN"})


def format_rule(conditions, effects) -> str:
    """The canonical text of a rule line."""
    return f"IF {', '.join(map(format_condition, conditions))} THEN {', '.join(map(format_effect, effects))}"


def format_condition(cond) -> str:
    if cond.kind in ("silence", "unknown", "otherwise"):
        return cond.kind
    if cond.kind == "topic":
        return f"topic {cond.value or NO_TOPIC}"
    return f"{cond.kind} {cond.value}"


def format_effect(eff) -> str:
    if eff.kind == "topic":
        return f"topic {eff.value or NO_TOPIC}"
    return f"{eff.kind} {eff.value}"
