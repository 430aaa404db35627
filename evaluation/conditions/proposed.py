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
ambiguous turns, not 76%, when the reply's move is undone; README, "Topic
words").
"""

from __future__ import annotations

from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.matcher import fit_matcher

from .base import Condition, Responder


class RuleSetResponder(Responder):
    """A rule set answering through a runtime :class:`~cuecard.runtime.interpreter.Session`.

    Between customer turns it follows what the recorded agent did (see the module's docstring).
    """

    def __init__(self, interpreter, information):
        self.session = Session(interpreter)
        self.information = information
        self._agent_matchers = {}

    def reset(self):
        self.session.reset()

    def respond(self, text, location, gold_topic):
        decision = self.session.say(text, location) if text else self.session.silence(location)
        self.last_trace = decision.trace  # for the error breakdown
        return self.information.of(decision.action)

    def heard_agent(self, text, location):
        self.session.agent_did(self._agent_action(text, location))

    def _agent_action(self, text, location):
        if location not in self._agent_matchers:
            ruleset = self.session.interpreter.ruleset
            agents = [a for a in ruleset.actions_of("agent") if a.says and a.location in (None, location)]
            self._agent_matchers[location] = fit_matcher(agents, ruleset.matcher)[:2] if agents else None
        fitted = self._agent_matchers[location]
        if fitted is None:
            return None
        vectorizer, matcher = fitted
        best = matcher.match(*vectorizer.vector(text), k=1)
        threshold = self.session.interpreter.ruleset.matcher.threshold
        return best[0][0] if best and best[0][1] >= threshold else None


class Proposed(Condition):
    name = "proposed"
    description = "the compiled rules with topic state (section 4.5), run by the interpreter"

    def fit(self, training):
        return RuleSetResponder(Interpreter(training.ruleset, scorers=[]), training.information)
