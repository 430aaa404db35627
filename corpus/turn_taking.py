"""Turn-taking normalisation (thesis sections 3.4.1.2 and 4.3.3).

Consecutive utterances of one speaker with no intervening utterance of the
other are merged into one turn; where a speaker lets the turn pass, an
explicit *yield* turn (no text) is inserted, so every interaction becomes a
strict alternation customer, agent, customer, agent, ... that starts with the
customer and ends with the agent.

>>> from cuecard.corpus.model import Interaction, Turn
>>> raw = Interaction("x", (Turn("agent", "hello"), Turn("customer", "hi"), Turn("customer", "how much is it")))
>>> [(t.speaker, t.text) for t in normalise_turns(raw).turns]
[('customer', None), ('agent', 'hello'), ('customer', 'hi how much is it'), ('agent', None)]
"""

from __future__ import annotations

from .model import Interaction, Turn


def _merge(first: Turn, second: Turn) -> Turn:
    texts = [t for t in (first.text, second.text) if t]
    gold = first.gold
    if second.gold is not None:
        gold = {**(first.gold or {}), **second.gold} if first.gold else second.gold
    spatial = dict(first.spatial)
    spatial.update(second.spatial)
    return Turn(
        speaker=first.speaker,
        text=" ".join(texts) if texts else None,
        location=second.location if second.location is not None else first.location,  # where the turn ended
        spatial=tuple(spatial.items()),
        gold=gold,
    )


def _last_location(turns, speaker):
    for turn in reversed(turns):
        if turn.speaker == speaker and turn.location is not None:
            return turn.location
    return None


def normalise_turns(interaction: Interaction) -> Interaction:
    """Merge same-speaker runs and make yields explicit: a strict customer/agent alternation."""
    merged: list[Turn] = []
    for turn in interaction.turns:
        if merged and merged[-1].speaker == turn.speaker:
            merged[-1] = _merge(merged[-1], turn)
        else:
            merged.append(turn)
    out: list[Turn] = []
    for turn in merged:
        expected = "customer" if len(out) % 2 == 0 else "agent"
        if turn.speaker != expected:
            out.append(Turn(expected, None, _last_location(out, expected)))
        out.append(turn)
    if len(out) % 2 == 1:
        out.append(Turn("agent", None))
    return Interaction(interaction.id, tuple(out), interaction.gold, interaction.source)
