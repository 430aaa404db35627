"""What the compile stages hand each other: one frozen :class:`CompileState`, filled in stage by stage.

Each stage (:mod:`cuecard.compiler.stages`) takes the state and returns a new
one with its own field set; nothing is mutated, so a stage can be run, timed,
tested and replaced on its own, and the evaluation reads what a compile made
(:attr:`CompileReport.state <cuecard.compiler.pipeline.CompileReport>`) by name.

Action ids: an agent's speech action said at a location is one action of the
rule set (thesis section 2.5.3), named ``SPEECH-at-LOCATION``
(:func:`located_id`, :func:`speech_id`); a yield is ``wait`` for the agent and
``<silence>`` for the customer, an utterance in no customer cluster
``<unknown>`` (the runtime's :data:`~cuecard.runtime.rule_index.SILENCE` and
:data:`~cuecard.runtime.rule_index.UNKNOWN`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from scipy import sparse

from cuecard.corpus.model import Interaction, strip_gold

# the id format the runtime reads, named once there (the stages import them from here)
from cuecard.runtime.agent_placing import AT as AT
from cuecard.runtime.agent_placing import WAIT as WAIT
from cuecard.runtime.fitting import FittedRuleSet
from cuecard.runtime.model import Action, RuleSet
from cuecard.runtime.vectorizer import UtteranceVectorizer

from .params import CompileParams
from .topic_clustering import TopicClustering
from .workers import InProcess


def located_id(speech: str, location: str) -> str:
    """The id of agent speech action ``speech`` said at ``location``."""
    return f"{speech}{AT}{location}"


def speech_id(action_id: str) -> str:
    """The speech action an agent action id says (itself, for an action with no location)."""
    return action_id.split(AT, 1)[0]


@dataclass(frozen=True, slots=True)
class Utterance:
    """One non-empty utterance of a role: where it is (indices into the normalised corpus) and what was said."""

    interaction: int
    turn: int
    text: str


@dataclass(frozen=True)
class RoleVectors:
    """One role's utterances as unit vectors (rows, in the order of ``CompileState.utterances[role]``)."""

    vectorizer: UtteranceVectorizer
    matrix: sparse.csr_matrix


@dataclass(frozen=True)
class SpeechActions:
    """One role's speech clusters: a label per utterance and, per cluster, its id, typical utterance, examples, size.

    After the acts stage a "cluster" is an act, several speech clusters the corpus uses interchangeably:
    ``phrasings`` holds, per act, its phrasings after the typical one (empty: the typical utterance alone).
    """

    labels: np.ndarray  # per utterance: cluster index, or UNCLUSTERED (-1)
    ids: tuple[str, ...]
    says: tuple[str, ...]
    examples: tuple[tuple[str, ...], ...]
    sizes: tuple[int, ...]
    share_clustered: float
    also_says: tuple[tuple[str, ...], ...] = ()  # per cluster, when some has more than one phrasing

    def id_of(self, label: int) -> str | None:
        """The action id of a cluster label (None for an unclustered utterance)."""
        return self.ids[label] if label >= 0 else None


@dataclass(frozen=True, slots=True)
class Exchange:
    """One customer turn and the agent's reply, as actions.

    ``customer``: a customer action id, ``<silence>`` or ``<unknown>``;
    ``agent``: an agent action id (located where the agent stood), ``wait``,
    or None for an utterance in no agent cluster; ``text`` and ``reply``: what
    was said (None: a yield); ``turn``: the exchange's number in its interaction.
    """

    customer: str
    agent: str | None
    text: str | None
    reply: str | None
    turn: int


@dataclass(frozen=True)
class Sequence:
    """One interaction as exchanges of actions."""

    interaction: str  # its id
    exchanges: tuple[Exchange, ...]


@dataclass(frozen=True)
class TopicsFound:
    """The topic clusters, named, each member list ranked by support; and how the clustering ended."""

    topics: tuple[tuple[str, tuple[str, ...]], ...]  # (topic id, member action ids)
    clustering: TopicClustering


@dataclass(frozen=True)
class CompileState:
    """Everything the stages have made so far; a stage fills in its own field."""

    params: CompileParams
    name: str
    interactions: tuple[Interaction, ...]  # as the compiler reads them: gold stripped
    # where the data-parallel steps run (:mod:`.workers`): not a result, so never compared
    workers: object = field(default_factory=InProcess, compare=False, repr=False)
    turns: tuple[Interaction, ...] = ()  # turn taking normalised
    utterances: Mapping[str, tuple[Utterance, ...]] = field(default_factory=dict)  # per role
    vectors: Mapping[str, RoleVectors] = field(default_factory=dict)  # per role
    actions: Mapping[str, SpeechActions] = field(default_factory=dict)  # per role
    sequences: tuple[Sequence, ...] = ()
    catalogue: Mapping[str, Action] = field(default_factory=dict)  # every action the rule set may name, by id
    topics: TopicsFound | None = None
    draft: RuleSet | None = None  # actions and topics with their triggers and words; no rules yet
    # the last replayed draft's matcher and estimator: a later draft with the same customer actions reuses its matcher
    fitted: FittedRuleSet | None = None
    ruleset: RuleSet | None = None

    @classmethod
    def start(cls, interactions, params: CompileParams, name: str, workers=None) -> CompileState:
        """The state before the first stage: gold is stripped here, so no stage can read it."""
        interactions = tuple(strip_gold(i) for i in interactions)
        return cls(params=params, name=name, interactions=interactions, workers=workers or InProcess())
