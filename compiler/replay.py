"""Replay a corpus's action sequences under a topic state, and count the agent's replies.

One loop serves the compiler's rules stage, the evaluation's NMF-topic
condition and the quality benchmark: :func:`replay` walks every exchange of
every sequence with a *tracker* that says what the topic state is when the
agent replies and after it has replied; :func:`count_replies` counts the
agent actions seen per customer action and topic; :func:`decide` turns one
such count into a rule's choice (argmax, pairs seen fewer than
``min_support`` times pruned, alternatives kept).

>>> from collections import Counter
>>> decide(Counter({"london_price": 5, "desert_price": 2, "hello": 1}), CompileParams())
RuleChoice(action='london_price', support=5, probability=0.7143, alternatives=(('desert_price', 0.2857),))
"""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Iterator
from dataclasses import dataclass, field, replace
from typing import Protocol

from .params import CompileParams
from .progress import counted
from .state import Exchange, Sequence


class TopicTracker(Protocol):
    """How the topic state moves during a replay."""

    def heard(self, topic: str | None, exchange: Exchange) -> str | None:
        """The topic the agent's reply to ``exchange`` is chosen under."""

    def replied(self, topic: str | None, exchange: Exchange) -> str | None:
        """The topic after the agent's reply."""


def replay(sequences, tracker: TopicTracker) -> Iterator[tuple[Sequence, Exchange, str | None]]:
    """Every exchange, in order, with the topic its reply was chosen under; each interaction starts with no topic."""
    for seq in counted(sequences, "replaying the corpus"):
        topic = None
        for exchange in seq.exchanges:
            topic = tracker.heard(topic, exchange)
            yield seq, exchange, topic
            topic = tracker.replied(topic, exchange)


class EstimatorTracker:
    """The runtime's own topic-state estimate, as a turn of the interpreter makes it.

    A customer utterance moves the state by the interpreter's estimate (topic
    words, then the estimator); an agent action that triggers a topic moves it
    after the reply.  With ``hindsight`` (the action -> topic of a rule set's
    topic clusters), a reply that is an action of a topic sets the topic the
    reply counts under, whatever the estimate said: the compiler counts rules
    this way so that the estimator's mistakes stay out of what they learn.
    """

    KEPT = 300_000  # distinct utterances whose hearing is kept; the rest are heard each time (see Interpreter)

    def __init__(self, interpreter, hindsight: dict[str, str] | None = None):
        self.interpreter = interpreter
        self.agent_topic = interpreter.agent_topic
        self.hindsight = hindsight or {}
        # What an utterance says is the same every time it is said: a corpus says the same few things again and
        # again (a 5,000-interaction simulated camera shop: 36% of its customer utterances are distinct).
        self._hearings: dict = {}

    def heard(self, topic, exchange):
        if exchange.text:
            hearing = self._hearings.get(exchange.text)
            if hearing is None:
                hearing = self.interpreter.hearing(exchange.text)
                if len(self._hearings) < self.KEPT:
                    self._hearings[exchange.text] = hearing
            new = hearing.new_topic(topic)
            topic = new if new is not None else topic
        return self.hindsight.get(exchange.agent, topic)

    def replied(self, topic, exchange):
        return self.agent_topic.get(exchange.agent, topic)


@dataclass
class ReplyCounts:
    """Agent actions seen per (customer action, topic) and per customer action, with a few source turns each."""

    by_topic: dict = field(default_factory=lambda: defaultdict(Counter))  # (customer key, topic) -> Counter
    overall: dict = field(default_factory=lambda: defaultdict(Counter))  # customer key -> Counter
    evidence_by_topic: dict = field(default_factory=lambda: defaultdict(list))  # (customer key, topic) -> ["id#turn"]
    evidence: dict = field(default_factory=lambda: defaultdict(list))  # customer key -> ["id#turn"]
    # (customer key, the agent's previous action in the interaction) -> Counter; None: there was none (the start,
    # or a reply in no speech cluster), as the runtime has it after ``agent_did(None)``
    by_previous: dict = field(default_factory=lambda: defaultdict(Counter))
    evidence_by_previous: dict = field(default_factory=lambda: defaultdict(list))


def heard_sequences(sequences, interpreter, unknown: str) -> list[Sequence]:
    """``sequences`` with each spoken customer turn's action the one ``interpreter``'s matcher places it on
    (``unknown``: none is similar enough), not its speech cluster.

    The rules are counted from the corpus and applied to what the runtime's matcher makes of a turn; the matcher
    (nearest centroid of the kept examples) and the clustering (average linkage over a sample, the rest assigned)
    do not always agree: on STAR's bank domain with ``--preset human`` on 76% of the customer turns.  Counted as
    heard, a rule's replies are those its condition will meet.
    """
    out = []
    for seq in sequences:
        exchanges = []
        for ex in seq.exchanges:
            if ex.text:
                hearing = interpreter.hearing(ex.text)
                ex = replace(ex, customer=hearing.ranked[0][0] if hearing.understood else unknown)
            exchanges.append(ex)
        out.append(replace(seq, exchanges=tuple(exchanges)))
    return out


def replies_counted(workers, sequences, tracker: TopicTracker, evidence: int = 0) -> ReplyCounts:
    """``count_replies(replay(sequences, tracker), evidence)``, the interactions replayed on ``workers``.

    Each interaction's replay starts with no topic, so parts of the corpus replay apart; their counts,
    merged in corpus order, are the whole corpus's (:func:`merged_counts`).
    """
    if not workers.partitioned:
        return count_replies(replay(sequences, tracker), evidence)
    parts = workers.map(_replies_of, sequences, "replaying the corpus", tracker=tracker, evidence=evidence)
    return merged_counts(parts, evidence)


def _replies_of(sequences, tracker, evidence: int) -> ReplyCounts:
    return count_replies(replay(sequences, tracker), evidence)


def add_counts(into: dict, counts: dict) -> None:
    """Add ``counts`` (key -> Counter) of the next part of a corpus to ``into``: new keys go last, in their order,
    so merging parts in corpus order gives the keys in the order one pass over the corpus would."""
    for key, seen in counts.items():
        into[key].update(seen)


def merged_counts(parts, evidence: int) -> ReplyCounts:
    """The counts of consecutive parts of a corpus as one: every key and count in first-seen order, and the first
    ``evidence`` source turns, as counting the whole corpus at once gives them."""
    out = ReplyCounts()
    for part in parts:
        add_counts(out.by_topic, part.by_topic)
        add_counts(out.overall, part.overall)
        add_counts(out.by_previous, part.by_previous)
        for mine, theirs in (
            (out.evidence_by_topic, part.evidence_by_topic),
            (out.evidence, part.evidence),
            (out.evidence_by_previous, part.evidence_by_previous),
        ):
            for key, listed in theirs.items():
                kept = mine[key]
                kept.extend(listed[: max(0, evidence - len(kept))])
    return out


def count_replies(replayed, evidence: int = 0) -> ReplyCounts:
    """Count the replies of a :func:`replay`, keeping up to ``evidence`` source turns per count."""
    counts = ReplyCounts()
    current, previous = None, None
    for seq, ex, topic in replayed:
        if seq is not current:  # each interaction starts with no previous action
            current, previous = seq, None
        before, previous = previous, ex.agent
        if ex.agent is None:
            continue  # the agent said something in no speech cluster
        counts.by_topic[(ex.customer, topic)][ex.agent] += 1
        counts.overall[ex.customer][ex.agent] += 1
        counts.by_previous[(ex.customer, before)][ex.agent] += 1
        where = f"{seq.interaction}#{ex.turn}"
        for listed in (
            counts.evidence_by_topic[(ex.customer, topic)],
            counts.evidence[ex.customer],
            counts.evidence_by_previous[(ex.customer, before)],
        ):
            if len(listed) < evidence:
                listed.append(where)
    return counts


@dataclass(frozen=True)
class RuleChoice:
    """What a rule says, how often it was seen, its probability, and its alternatives with theirs."""

    action: str
    support: int
    probability: float
    alternatives: tuple[tuple[str, float], ...]


def decide(seen: Counter, params: CompileParams, families: dict | None = None) -> RuleChoice | None:
    """The most frequent reply among those seen ``min_support`` times or more (None: none was).

    With ``families`` (agent action -> its family, :mod:`.answer_families`) a family's replies count together,
    and the rule says the family's member said most.
    """
    families = families or {}
    totals: Counter = Counter()
    said_most: dict = {}  # family -> its member said most (without families, each reply is its own)
    for action, n in sorted(seen.items(), key=lambda x: (-x[1], x[0])):
        family = families.get(action, action)
        totals[family] += n
        said_most.setdefault(family, action)
    totals = Counter({f: n for f, n in totals.items() if n >= params.min_support})
    total = sum(totals.values())
    if not total:
        return None
    ranked = [(said_most[f], n) for f, n in sorted(totals.items(), key=lambda x: (-x[1], said_most[x[0]]))]
    best, n = ranked[0]
    alternatives = tuple(
        (a, round(c / total, 4))
        for a, c in ranked[1 : 1 + params.max_alternatives]
        if c / total >= params.min_alternative
    )
    if params.plugin_alternatives:  # the rarer replies too, for a scoring plugin to choose from (CompileParams)
        listed = {a for a, _ in alternatives}
        extra = tuple((a, round(c / total, 4)) for a, c in ranked[1:] if a not in listed)
        alternatives += extra[: max(0, params.plugin_alternatives - len(alternatives))]
    return RuleChoice(best, n, round(n / total, 4), alternatives)
