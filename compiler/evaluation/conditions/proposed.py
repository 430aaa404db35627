"""Proposed: the full compiled rule set, through the runtime interpreter a user runs."""

from __future__ import annotations

from cuecard.runtime.interpreter import Interpreter, Session

from .base import Condition, Responder


class _Chat(Responder):
    def __init__(self, interpreter, information):
        self.session = Session(interpreter)
        self.information = information

    def reset(self):
        self.session.reset()

    def respond(self, text, location, gold_topic):
        decision = self.session.say(text, location) if text else self.session.silence(location)
        self.last_trace = decision.trace  # for the error breakdown
        return self.information.of(decision.action)


class Proposed(Condition):
    name = "proposed"
    description = "the compiled rules with topic state (section 4.5), run by the interpreter"

    def fit(self, training):
        return _Chat(Interpreter(training.ruleset, scorers=[]), training.information)
