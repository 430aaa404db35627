"""Proposed: the full compiled rule set, through the runtime interpreter a user runs.

Between customer turns the recorded agent's turn is the history, as it is for
every condition (the next customer utterance answers what the recorded agent
said, not what the system would have said): the agent utterance is matched to
the nearest of the rule set's agent actions and handed to the runtime as
``Session.agent_did`` -- the call an operator's override makes -- so an agent
action that is a topic trigger moves the state.  An utterance too far from
every agent action (under the matcher's threshold) is ``agent_did(None)``:
the system's own reply was not said, so its move of the topic is undone
(measured while developing it, 5 folds: topic state right on 80% of the
ambiguous turns, not 76%, when the reply's move is undone; docs/compiler.md, "Topic
words").
"""

from __future__ import annotations

from cuecard.runtime.agent_placing import AgentActionPlacer
from cuecard.runtime.interpreter import Interpreter, Session

from .base import Condition, Responder


class RuleSetResponder(Responder):
    """A rule set answering through a runtime :class:`~cuecard.runtime.interpreter.Session`.

    Between customer turns it follows what the recorded agent did (see the module's docstring).
    """

    def __init__(self, interpreter, information):
        self.session = Session(interpreter)
        self.information = information
        self._placer = AgentActionPlacer(interpreter.ruleset)

    def reset(self):
        self.session.reset()

    def respond(self, text, location, gold_topic):
        known = self.session.interpreter.ruleset.locations
        if known and location not in known:
            # a place no training interaction went to: the runtime refuses a location it does not know (a typo in
            # chat), but a held-out customer may well stand where the training fold never recorded anyone
            location = None
        decision = self.session.say(text, location) if text else self.session.silence(location)
        self.last_trace = decision.trace  # for the error breakdown
        return self.information.of(decision.action)

    def heard_agent(self, text, location):
        self.session.agent_did(self._placer.place(text, location))


class Proposed(Condition):
    name = "proposed"
    description = "the compiled rules with topic state (section 4.5), run by the interpreter"

    def fit(self, training):
        return RuleSetResponder(Interpreter(training.ruleset, scorers=[]), training.information)
