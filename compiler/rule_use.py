"""Which rules decide a turn when the corpus is replayed through the rule set, as the runtime would answer it.

The rules are counted in hindsight (a reply that is a topic's act counts under that topic), so a topic's rule can
hold for a customer act and topic the runtime's own state never reaches together on the corpus: a rule that
decides no replayed turn changes nothing the corpus shows, and only lengthens the file.  :func:`undecided` finds
them; the rules stage drops those among the rules on a topic or a previous action whose customer act keeps a rule,
and whose acts other rules still say, so that nothing else in the rule set changes with them.
"""

from __future__ import annotations

from cuecard.runtime.fitting import fit_ruleset
from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.model import RuleSet

from .progress import counted


def decided(ruleset: RuleSet, sequences) -> set[int]:
    """The indices of the rules (answering or topic rules) that decided some turn of a replay of ``sequences``:
    each customer turn answered by the rule set, the recorded agent's act then taken as what was said."""
    session = Session(Interpreter(ruleset, scorers=[], fitted=fit_ruleset(ruleset)))
    known = {a.id for a in ruleset.actions_of("agent")}
    used: set[int] = set()
    for seq in counted(sequences, "replaying the rules"):
        session.reset()
        for exchange in seq.exchanges:
            decision = session.say(exchange.text) if exchange.text else session.silence()
            for index in (decision.trace.rule_index, decision.trace.topic_rule_index):
                if index is not None:
                    used.add(index)
            session.agent_did(exchange.agent if exchange.agent in known else None)
    return used


def undecided(ruleset: RuleSet, sequences, below: int) -> list[int]:
    """The rules that may go: conditioned on a topic or a previous action, seen fewer than ``below`` times,
    deciding no replayed turn, their customer act answered by another rule that stays, and every act they say or
    list said or listed by one too.  (A rule seen more often that no replayed turn reaches may still answer a
    conversation the corpus did not have.)"""
    used = decided(ruleset, sequences)
    rules = ruleset.rules
    drop = [
        i
        for i, r in enumerate(rules)
        if i not in used
        and (r.condition("topic") is not None or r.condition("after") is not None)
        and r.says
        and (r.support or 0) < below
    ]
    dropping = set(drop)
    kept = [r for i, r in enumerate(rules) if i not in dropping]
    said = {r.says for r in kept} | {a for r in kept for a, _ in r.alternatives}
    heard = {c.value for r in kept for c in r.conditions if c.kind == "customer"}
    out = []
    for i in drop:
        rule = rules[i]
        own = {rule.says} | {a for a, _ in rule.alternatives}
        customer = rule.condition("customer")
        if own <= said and (customer is None or customer.value in heard):
            out.append(i)
    return out
