"""Oracle topic: the proposed rules handed the true topic at every turn -- the ceiling."""

from __future__ import annotations

from dataclasses import replace

from cuecard.runtime.interpreter import Interpreter, Turn

from .base import Condition, Responder


class _Told(Responder):
    def __init__(self, interpreter, training):
        self.interpreter, self.training = interpreter, training
        self.reset()

    def reset(self):
        self.state = self.interpreter.initial_state()

    def respond(self, text, location, gold_topic):
        # no topic before it to recall (runtime: the topic recall): the told topic is the one asked about
        told = replace(self.state, topic=self.training.compiled_topic(gold_topic), earlier_topic=None)
        self.state, decision = self.interpreter.step(told, Turn(text, location))
        return self.training.information.of(decision.action)


class _NeverMoves:
    """A topic estimator that never updates: the oracle's topic stands."""

    def predict(self, indices, weights):
        return None, {}


class OracleTopic(Condition):
    name = "oracle-topic"
    description = "the proposed rules, told the gold topic of each turn (mapped to the compiled topic of that name)"

    def fit(self, training):
        interpreter = Interpreter(training.ruleset, scorers=[])
        interpreter.topic_estimator = _NeverMoves()
        return _Told(interpreter, training)
