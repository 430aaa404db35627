"""Stage 4: each interaction as exchanges of actions, and the catalogue of every action the rule set may name.

The agent's location is folded into its action (thesis section 2.5.3: a
speech cluster said at a location is one action, ``SPEECH-at-LOCATION``);
yields are ``<silence>`` (customer) and ``wait`` (agent); a customer
utterance in no cluster is ``<unknown>``.
"""

from __future__ import annotations

from dataclasses import replace

from cuecard.runtime.model import Action
from cuecard.runtime.rule_index import SILENCE, UNKNOWN

from ..state import AT, WAIT, CompileState, Exchange, Sequence, located_id


def sequences(state: CompileState) -> CompileState:
    action_of = {}
    for role, found in state.actions.items():
        for u, label in zip(state.utterances[role], found.labels):
            action_of[(u.interaction, u.turn)] = found.id_of(label)
    out = []
    for i, inter in enumerate(state.turns):
        exchanges = []
        for k in range(0, len(inter.turns) - 1, 2):
            customer, agent = inter.turns[k], inter.turns[k + 1]
            key = SILENCE if customer.is_yield else (action_of.get((i, k)) or UNKNOWN)
            reply = WAIT if agent.is_yield else action_of.get((i, k + 1))
            if reply is not None and agent.location:
                reply = located_id(reply, agent.location)
            exchanges.append(Exchange(key, reply, customer.text, agent.text, k // 2))
        out.append(Sequence(inter.id, tuple(exchanges)))
    return replace(state, sequences=tuple(out), catalogue=_catalogue(state, out))


def _catalogue(state: CompileState, sequences) -> dict[str, Action]:
    """Every speech action, then every located agent action in order of first use, then ``wait``."""
    catalogue = {}
    for role, found in state.actions.items():
        also = found.also_says or ((),) * len(found.ids)
        for aid, says, examples, size, more in zip(found.ids, found.says, found.examples, found.sizes, also):
            catalogue[aid] = Action(aid, role, says, examples, size, also_says=more)
    located = dict.fromkeys(ex.agent for seq in sequences for ex in seq.exchanges if ex.agent and AT in ex.agent)
    for combined in located:
        speech, location = combined.split(AT, 1)
        source = catalogue.get(speech) or Action(WAIT, "agent", "", (), None)
        motion = WAIT if speech == WAIT else None
        catalogue[combined] = replace(source, id=combined, role="agent", motion=motion, location=location)
    catalogue.setdefault(WAIT, Action(WAIT, "agent", "", (), None, WAIT))
    return catalogue
