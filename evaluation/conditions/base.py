"""The interface every condition implements, and what a fold's training shares."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from ..judge import ActionInformation, Information


@dataclass
class FoldTraining:
    """One fold's training interactions (gold kept: only evaluation reads it) and their compile."""

    interactions: list  # normalised turns, gold on them
    ruleset: object  # the compiled RuleSet
    information: ActionInformation  # agent action -> what it carries
    topic_gold: dict  # compiled topic id -> the gold topic most of its members' utterances had
    report: object = None  # the fold's CompileReport (its state: what every stage made)
    customer_intent: dict = None  # customer action id -> (intent, product) most of its training utterances had
    params: object = None  # the fold's CompileParams
    compiled: list = None  # the training interactions as the fold's compile read them (before normalising)

    def compiled_topic(self, gold_topic: str | None) -> str | None:
        """The compiled topic standing for ``gold_topic`` (the oracle's state), or None."""
        return self._by_gold.get(gold_topic) if gold_topic else None

    def __post_init__(self):
        sizes = Counter()
        for topic in self.ruleset.topics:
            sizes[topic.id] = len(topic.actions)
        self._by_gold = {}
        for tid in sorted(self.topic_gold, key=lambda t: -sizes[t]):
            self._by_gold.setdefault(self.topic_gold[tid], tid)


class Responder:
    """Answers one test interaction's customer turns in order."""

    def reset(self) -> None:
        """A new interaction starts."""

    def respond(self, text: str | None, location: str | None, gold_topic: str | None) -> Information:
        """What the agent says to this customer turn (``gold_topic`` is for the oracle only)."""
        raise NotImplementedError

    def heard_agent(self, text: str, location: str | None) -> None:
        """The recorded agent's utterance after the turn just answered: the history the next turn follows."""


class Condition:
    """A system under evaluation: ``fit`` a fold's training, get a responder."""

    name = ""
    description = ""

    def fit(self, training: FoldTraining) -> Responder:
        raise NotImplementedError
