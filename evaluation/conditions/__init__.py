"""The systems Table 4.6 compares, one module each, one interface (:mod:`.base`).

A condition is fitted on a fold's training interactions (with what the fold's
compile made, shared by the rule-based ones) and returns a responder that
answers a test interaction's customer turns one at a time.
"""

from .base import Condition, FoldTraining, Responder
from .most_frequent import MostFrequent
from .nearest_neighbour import NearestNeighbour
from .nmf_topic import NmfTopic
from .oracle_topic import OracleTopic
from .proposed import Proposed
from .proposed_memory import ProposedMemory
from .recurrent import Lstm, Rnn
from .without_state import WithoutState

CONDITIONS = {
    c.name: c
    for c in (MostFrequent, NearestNeighbour, WithoutState, NmfTopic, Rnn, Lstm, Proposed, OracleTopic, ProposedMemory)
}
# what an evaluation runs unless told: Table 4.6's systems (proposed-memory trains a network per fold; named, it runs)
DEFAULT_CONDITIONS = tuple(name for name in CONDITIONS if name != ProposedMemory.name)

__all__ = [
    "CONDITIONS",
    "Condition",
    "DEFAULT_CONDITIONS",
    "FoldTraining",
    "MostFrequent",
    "NearestNeighbour",
    "Lstm",
    "NmfTopic",
    "OracleTopic",
    "Proposed",
    "ProposedMemory",
    "Responder",
    "Rnn",
    "WithoutState",
]
