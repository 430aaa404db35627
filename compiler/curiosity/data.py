"""A corpus as the curiosity learner's training data: what the customer did next after each agent action.

Turns are normalised to a customer/agent alternation as the compiler does.
Each customer turn is placed on the rule set's customer actions by the
runtime's own matcher (silence and an utterance like none of them are
reactions too), each agent turn on its agent actions
(:class:`~cuecard.runtime.agent_placing.AgentActionPlacer`; an agent turn
like none is ``<nothing>``).  Triple t of an interaction is (what the
customer did at t, what the agent did after it) -> what the customer did at
t + 1; the first is (``<start>``, ``<nothing>``) -> the first customer turn.
"""

from __future__ import annotations

from dataclasses import dataclass

from cuecard.corpus.model import strip_gold
from cuecard.corpus.turn_taking import normalise_turns
from cuecard.runtime.agent_placing import AgentActionPlacer
from cuecard.runtime.curiosity_plugin import NOTHING, START, reaction_classes
from cuecard.runtime.interpreter import Interpreter


@dataclass(frozen=True)
class Reaction:
    """One customer reaction and what came before it."""

    customer: str  # what the customer did before (START at the start)
    agent: str  # what the agent did in between (NOTHING: none of the rule set's actions)
    reaction: str  # what the customer did next: a customer action id, <silence> or <unknown>


@dataclass(frozen=True)
class CuriosityData:
    interactions: tuple[tuple[str, tuple[Reaction, ...]], ...]  # (interaction id, reactions in order)
    reactions: tuple[str, ...]  # the network's outputs, in order
    agent_actions: tuple[str, ...]  # the rule set's agent actions, the agent inputs after NOTHING
    placed: float  # share of agent turns placed on an action

    @property
    def triples(self) -> int:
        return sum(len(r) for _, r in self.interactions)


def curiosity_data(ruleset, interactions) -> CuriosityData:
    """The training data of ``interactions`` (gold stripped here: training never reads it) under ``ruleset``."""
    placer = AgentActionPlacer(ruleset)
    interpreter = Interpreter(ruleset, scorers=[])
    out = []
    placed = total = 0
    for inter in interactions:
        inter = normalise_turns(strip_gold(inter))
        reactions = []
        customer, agent = START, NOTHING
        for k in range(0, len(inter.turns) - 1, 2):
            said, reply = inter.turns[k], inter.turns[k + 1]
            key = interpreter.customer_key(said.text)
            reactions.append(Reaction(customer, agent, key))
            action = placer.place(reply.text, reply.location)
            total += 1
            placed += action is not None
            customer, agent = key, action if action is not None else NOTHING
        out.append((inter.id, tuple(reactions)))
    return CuriosityData(
        interactions=tuple(out),
        reactions=reaction_classes(ruleset),
        agent_actions=tuple(a.id for a in ruleset.actions_of("agent")),
        placed=placed / total if total else 0.0,
    )
