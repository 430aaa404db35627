"""The corpus model: interactions made of turns, as plain frozen dataclasses.

One interaction per JSONL line::

    {"id": "ta-0001",
     "turns": [{"speaker": "customer", "text": "hello", "location": "door"},
               {"speaker": "agent", "text": "hi there how can i help"}],
     "gold": {...}}

``text`` may be null or missing: the speaker did not speak (a yield, or a turn
that is only a movement).  Any other key of a turn (``motion``, ``target``,
...) is kept as a spatial field.  ``gold`` holds labels for evaluation only;
the compiler never reads it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

SPEAKERS = ("customer", "agent")


@dataclass(frozen=True)
class Turn:
    """One speaker's turn: what they said (None: nothing), where, and any gold labels."""

    speaker: str
    text: str | None = None
    location: str | None = None
    spatial: tuple[tuple[str, object], ...] = ()
    gold: dict | None = field(default=None, compare=True)

    @property
    def is_yield(self) -> bool:
        """The speaker let the turn pass without speaking."""
        return not self.text


@dataclass(frozen=True)
class Interaction:
    """One recorded (or simulated) conversation."""

    id: str
    turns: tuple[Turn, ...]
    gold: dict | None = None
    source: tuple[str, int] | None = field(default=None, compare=False)  # (file, line) it was read from


def turn_to_record(turn: Turn, *, with_gold: bool = True) -> dict:
    out: dict = {"speaker": turn.speaker}
    if turn.text is not None:
        out["text"] = turn.text
    if turn.location is not None:
        out["location"] = turn.location
    for key, value in turn.spatial:
        out[key] = value
    if with_gold and turn.gold is not None:
        out["gold"] = turn.gold
    return out


def interaction_to_record(interaction: Interaction, *, with_gold: bool = True) -> dict:
    """The JSON-ready form of an interaction (``with_gold=False`` strips every gold field)."""
    out: dict = {"id": interaction.id, "turns": [turn_to_record(t, with_gold=with_gold) for t in interaction.turns]}
    if with_gold and interaction.gold is not None:
        out["gold"] = interaction.gold
    return out


def strip_gold(interaction: Interaction) -> Interaction:
    """The same interaction with no gold anywhere."""
    turns = tuple(Turn(t.speaker, t.text, t.location, t.spatial, None) for t in interaction.turns)
    return Interaction(interaction.id, turns, None, interaction.source)
