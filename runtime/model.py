"""The rule-set model: plain frozen dataclasses built from a file.

Every object built from a file carries the :class:`~cuecard.runtime.errors.Span`
where it starts, so any later stage (linter, interpreter trace) can point at
the source.  Spans are excluded from equality: two rule sets are equal when they
say the same thing, wherever it was written.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .errors import Span
from .rule_text import format_rule

FORMAT_VERSION = 1
ROLES = ("customer", "agent")
SOURCES = ("compiled", "hand")


def _nospan():
    return field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Action:
    """An act one role performs: what it says (one phrasing or several), example utterances, its size.

    ``says`` is the typical phrasing; ``also_says`` the act's other phrasings
    (a file's ``says: [a, b, c]`` is ``says="a", also_says=("b", "c")``).  An
    agent act says one of its phrasings per turn (the interpreter's rotation);
    a customer act's phrasings are the ways customers put it, and the matcher
    fits one centroid per phrasing (:func:`~cuecard.runtime.matcher.fit_matcher`).
    """

    id: str
    role: str
    says: str
    examples: tuple[str, ...] = ()
    size: int | None = None
    motion: str | None = None
    location: str | None = None
    also_says: tuple[str, ...] = ()
    span: Span | None = _nospan()

    @property
    def phrasings(self) -> tuple[str, ...]:
        """Every phrasing of the act, the typical one first (none for an action that says nothing, ``wait``)."""
        return tuple(t for t in (self.says, *self.also_says) if t)

    @property
    def utterances(self) -> tuple[str, ...]:
        """The utterances that stand for the action: its phrasings, then its examples, once each.

        The matcher's centroids and the topic estimator are fit on these.
        """
        return tuple(dict.fromkeys((*self.phrasings, *(t for t in self.examples if t))))


@dataclass(frozen=True)
class Topic:
    """A topic of conversation (or a phase such as opening/closing).

    ``actions`` is the topic cluster: actions typical of the topic.
    ``triggers`` are the actions that move the topic state here: customer
    triggers train the topic-state estimator, agent triggers set it directly.
    ``words`` move it here too: a customer utterance that says one of them
    (compared by stem) and no word of another topic.
    """

    id: str
    actions: tuple[str, ...] = ()
    triggers: tuple[str, ...] = ()
    description: str | None = None
    words: tuple[str, ...] = ()
    span: Span | None = _nospan()


@dataclass(frozen=True)
class Condition:
    """One condition of a rule line.

    ``kind`` is one of: ``customer`` (value: a customer action id), ``silence``
    (the customer yielded the turn), ``unknown`` (the utterance matched no
    action), ``topic`` (value: a topic id, or None for 'no topic yet'),
    ``at`` (value: a location), ``after`` (value: the previous agent action),
    ``otherwise`` (no condition: the default rule).
    """

    kind: str
    value: str | None = None
    span: Span | None = _nospan()


@dataclass(frozen=True)
class Effect:
    """One effect of a rule line: ``say`` an agent action or set the ``topic``."""

    kind: str
    value: str | None = None
    span: Span | None = _nospan()


CUSTOMER_KINDS = ("customer", "silence", "unknown")


@dataclass(frozen=True)
class Rule:
    """``IF conditions THEN effects`` plus the numbers a reader wants."""

    conditions: tuple[Condition, ...]
    effects: tuple[Effect, ...]
    support: int | None = None
    probability: float | None = None
    alternatives: tuple[tuple[str, float], ...] = ()
    source: str = "hand"
    locked: bool = False
    evidence: tuple[str, ...] = ()
    span: Span | None = _nospan()

    @property
    def customer_condition(self) -> Condition | None:
        """The condition on what the customer did, if any."""
        for cond in self.conditions:
            if cond.kind in CUSTOMER_KINDS:
                return cond
        return None

    def condition(self, kind: str) -> Condition | None:
        for cond in self.conditions:
            if cond.kind == kind:
                return cond
        return None

    def effect(self, kind: str) -> Effect | None:
        for eff in self.effects:
            if eff.kind == kind:
                return eff
        return None

    @property
    def says(self) -> str | None:
        eff = self.effect("say")
        return eff.value if eff else None

    @property
    def sets_topic(self) -> Effect | None:
        return self.effect("topic")

    @property
    def condition_key(self) -> frozenset:
        """The conditions as a set of (kind, value), for comparing rules."""
        return frozenset((c.kind, c.value) for c in self.conditions if c.kind != "otherwise")

    @property
    def specificity(self) -> tuple[int, int]:
        """Customer-conditioned rules beat the rest; then more conditions beat fewer."""
        return (1 if self.customer_condition else 0, len(self.condition_key))

    @property
    def line(self) -> str:
        """The canonical rule line."""
        return format_rule(self.conditions, self.effects)


@dataclass(frozen=True)
class Plugin:
    """A scoring plugin file the runtime loads to rescore candidates."""

    kind: str
    path: str
    sha256: str | None = None
    weight: float = 1.0
    options: tuple[tuple[str, object], ...] = ()
    span: Span | None = _nospan()


@dataclass(frozen=True)
class MatcherSettings:
    """How utterances are matched to customer actions."""

    threshold: float = 0.25
    keyword_weight: float = 0.5
    prune: float = 0.2
    word_threshold: float = 0.25  # topic words count in an utterance at least this like some action
    word_typos: int = 1  # edits a typed word may be from a topic word and count as it (see runtime.typed_words)
    # an utterance naming no topic, placed on an action whose examples name one, is about that topic (interpreter)
    topic_from_examples: bool = True
    # a reply that would answer as anywhere, with a third topic's trigger, is chosen under the topic the state was
    # on before where that topic has its own (interpreter)
    topic_recall: bool = True
    # (model name, SHA-256 of its weights): utterances matched by that sentence embedding; None: by stem n-grams
    representation: tuple[str, str] | None = None
    # with a representation: the embedding's share of an utterance's similarity, the n-grams' the rest (1: none)
    embedding_share: float = 1.0
    # with a representation: the cosine a word no customer example uses must reach to a topic word to count as it
    # (see runtime.word_meanings); 0: off
    word_meaning: float = 0.45


@dataclass(frozen=True)
class RuleSet:
    """A whole rule-set file."""

    name: str
    actions: tuple[Action, ...]
    topics: tuple[Topic, ...] = ()
    rules: tuple[Rule, ...] = ()
    plugins: tuple[Plugin, ...] = ()
    matcher: MatcherSettings = MatcherSettings()
    locations: tuple[str, ...] = ()
    description: str | None = None
    compiled: tuple[tuple[str, object], ...] = ()
    version: int = FORMAT_VERSION
    path: str | None = field(default=None, compare=False, repr=False)

    def action(self, action_id: str) -> Action:
        return self._actions[action_id]

    def topic(self, topic_id: str) -> Topic:
        return self._topics[topic_id]

    @property
    def _actions(self) -> dict[str, Action]:
        cache = self.__dict__.get("_action_index")
        if cache is None:
            cache = {a.id: a for a in self.actions}
            object.__setattr__(self, "_action_index", cache)
        return cache

    @property
    def _topics(self) -> dict[str, Topic]:
        cache = self.__dict__.get("_topic_index")
        if cache is None:
            cache = {t.id: t for t in self.topics}
            object.__setattr__(self, "_topic_index", cache)
        return cache

    def has_action(self, action_id: str) -> bool:
        return action_id in self._actions

    def actions_of(self, role: str) -> tuple[Action, ...]:
        return tuple(a for a in self.actions if a.role == role)

    def triggers_of(self, role: str) -> dict[str, str]:
        """The ``role``'s actions that move the topic state, each to its topic (see :func:`trigger_map`)."""
        return trigger_map(self.topics, {a.id: a.role for a in self.actions}, role)


def trigger_map(topics, role_of: dict[str, str], role: str) -> dict[str, str]:
    """Action id -> the topic it triggers, for the triggers of ``role`` (``role_of``: action id -> role).

    An action listed as the trigger of two topics (a loader error, CC105)
    triggers the first one.  Agent triggers set the topic when said; customer
    triggers are what the topic-state estimator learns from.
    """
    out: dict[str, str] = {}
    for topic in topics:
        for action_id in topic.triggers:
            if role_of.get(action_id) == role:
                out.setdefault(action_id, topic.id)
    return out
