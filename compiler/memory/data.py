"""A corpus as the memory network's training data: per customer turn, the input and the agent action that followed.

Turns are normalised to a customer/agent alternation as the compiler does;
each recorded agent turn is placed on one of the rule set's agent actions
(:class:`~cuecard.runtime.agent_placing.AgentActionPlacer`).  The input of
turn t is the placed previous agent action's words and location and the
customer's utterance and location, as the runtime will see them; a turn
whose agent reply could not be placed is left out of the loss (target -1)
but stays in the sequence, so the memory still sees it.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import numpy as np

from cuecard.corpus.model import strip_gold
from cuecard.corpus.turn_taking import normalise_turns
from cuecard.runtime.agent_placing import AgentActionPlacer
from cuecard.runtime.interpreter import Interpreter
from cuecard.runtime.text import tokens

NO_TARGET = -1


@dataclass(frozen=True)
class Exchange:
    """One customer turn and what followed it."""

    customer_text: str | None
    customer_location: str | None
    customer_action: str | None  # the rule set's match of the utterance, as the runtime hears it (None: none)
    agent_action: str | None  # the placed reply, None when nothing fits
    agent_location: str | None


@dataclass(frozen=True)
class MemoryData:
    """Interactions as exchanges, with the vocabularies and locations the inputs use."""

    interactions: tuple[tuple[str, tuple[Exchange, ...]], ...]  # (interaction id, exchanges)
    customer_vocabulary: tuple[str, ...]
    agent_vocabulary: tuple[str, ...]
    locations: tuple[str, ...]
    actions: tuple[str, ...]  # the rule set's agent actions, in output order
    customer_actions: tuple[str, ...]  # the rule set's customer actions (an input with ``inputs: words+action``)
    placed: float  # share of agent turns placed on an action

    @property
    def turns(self) -> int:
        return sum(len(ex) for _, ex in self.interactions)


def memory_data(ruleset, interactions, *, min_count: int = 2) -> MemoryData:
    """The training data of ``interactions`` (gold stripped here: training never reads it) under ``ruleset``.

    The customer vocabulary keeps words said at least ``min_count`` times
    (recognition noise is mostly words said once); the agent vocabulary is
    the words of what the rule set's agent actions say, which is all the
    runtime can hand the network.
    """
    placer = AgentActionPlacer(ruleset)
    customer_actions = tuple(a.id for a in ruleset.actions_of("customer"))
    heard = set(customer_actions)
    interpreter = Interpreter(ruleset, scorers=[])
    out, words, locations = [], Counter(), {}
    placed = total = 0
    for inter in interactions:
        inter = normalise_turns(strip_gold(inter))
        exchanges = []
        for k in range(0, len(inter.turns) - 1, 2):
            customer, agent = inter.turns[k], inter.turns[k + 1]
            action = placer.place(agent.text, agent.location)
            total += 1
            placed += action is not None
            key = interpreter.customer_key(customer.text)
            exchanges.append(
                Exchange(customer.text, customer.location, key if key in heard else None, action, agent.location)
            )
            words.update(set(tokens(customer.text or "")))
            for loc in (customer.location, agent.location):
                if loc is not None:
                    locations.setdefault(loc, None)
        out.append((inter.id, tuple(exchanges)))
    agents = ruleset.actions_of("agent")
    agent_words = sorted({w for a in agents for w in tokens(a.says or "")})
    for a in agents:
        if a.location is not None:
            locations.setdefault(a.location, None)
    return MemoryData(
        interactions=tuple(out),
        customer_vocabulary=tuple(sorted(w for w, n in words.items() if n >= min_count)),
        agent_vocabulary=tuple(agent_words),
        locations=tuple(sorted(locations)),
        actions=tuple(a.id for a in agents),
        customer_actions=customer_actions,
        placed=placed / total if total else 0.0,
    )


def tensors(data: MemoryData, inputs, ruleset) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Inputs (interactions x longest x features), targets (-1: none) and lengths, as numpy arrays.

    ``inputs`` is the runtime's :class:`~cuecard.runtime.memory_plugin.MemoryInputs`,
    so training encodes a turn exactly as the scorer will.
    """
    index = {a: i for i, a in enumerate(data.actions)}
    longest = max((len(ex) for _, ex in data.interactions), default=1)
    x = np.zeros((len(data.interactions), longest, inputs.n), dtype=np.float32)
    y = np.full((len(data.interactions), longest), NO_TARGET, dtype=np.int64)
    lengths = np.zeros(len(data.interactions), dtype=np.int64)
    for n, (_, exchanges) in enumerate(data.interactions):
        previous = None
        for t, ex in enumerate(exchanges):
            x[n, t] = inputs.vector(previous, ex.customer_text, ex.customer_location, ex.customer_action)
            if ex.agent_action is not None:
                y[n, t] = index[ex.agent_action]
            previous = ex.agent_action
        lengths[n] = len(exchanges)
    return x, y, lengths
