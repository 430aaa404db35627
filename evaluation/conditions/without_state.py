"""Without-state: the compiled rules with every topic and topic rule taken out (section 4.4)."""

from __future__ import annotations

from dataclasses import replace

from cuecard.runtime.interpreter import Interpreter

from .base import Condition
from .proposed import RuleSetResponder


class WithoutState(Condition):
    name = "without-state"
    description = "the compiled rules without topic state: argmax P(agent action | customer action)"

    def fit(self, training):
        ruleset = training.ruleset
        stateless = replace(ruleset, topics=(), rules=tuple(r for r in ruleset.rules if r.condition("topic") is None))
        return RuleSetResponder(Interpreter(stateless, scorers=[]), training.information)
