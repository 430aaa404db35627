"""Place a recorded agent turn on one of a rule set's agent actions.

An agent action of a compiled rule set is a speech action said at a place
(``..-at-nikon``); a recorded agent turn is placed on the nearest action said
where the agent stood (or anywhere, for actions with no location), by the
same matcher the runtime uses for customer turns.  A turn below the matcher's
threshold is no action (None); a yield is the rule set's ``wait`` there, if
it has one.  The evaluation's rule-set conditions and the memory plugin's
training place agent turns this way.
"""

from __future__ import annotations

from .matcher import fit_matcher

WAIT = "wait"  # the agent's yield: an action that says nothing
AT = "-at-"  # a located agent action's id: speech action, AT, location


class AgentActionPlacer:
    def __init__(self, ruleset):
        self.ruleset = ruleset
        self._matchers = {}

    def place(self, text: str | None, location: str | None) -> str | None:
        """The agent action id a recorded agent turn is, or None."""
        if not text:
            for candidate in (f"{WAIT}{AT}{location}" if location else None, WAIT):
                if candidate and self.ruleset.has_action(candidate):
                    return candidate
            return None
        if location not in self._matchers:
            agents = [a for a in self.ruleset.actions_of("agent") if a.says and a.location in (None, location)]
            self._matchers[location] = fit_matcher(agents, self.ruleset.matcher)[:2] if agents else None
        fitted = self._matchers[location]
        if fitted is None:
            return None
        vectorizer, matcher = fitted
        best = matcher.match(*vectorizer.vector(text), k=1)
        return best[0][0] if best and best[0][1] >= self.ruleset.matcher.threshold else None
