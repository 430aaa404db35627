"""Stage 1: turn taking normalised (a strict customer/agent alternation) and the utterances of each role."""

from __future__ import annotations

from dataclasses import replace

from cuecard.corpus.turn_taking import normalise_turns
from cuecard.runtime.model import ROLES

from ..state import CompileState, Utterance


def turns(state: CompileState) -> CompileState:
    normal = tuple(normalise_turns(i) for i in state.interactions)
    utterances = {
        role: tuple(
            Utterance(i, k, turn.text)
            for i, inter in enumerate(normal)
            for k, turn in enumerate(inter.turns)
            if turn.speaker == role and turn.text
        )
        for role in ROLES
    }
    return replace(state, turns=normal, utterances=utterances)
