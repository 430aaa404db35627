"""Run a rule set turn by turn.

The pure step is ``Interpreter.step(state, turn) -> (state, decision)``; the
:class:`Session` around it holds the state and history for the REPL and for
library users.  Per customer turn:

1. vectorise the utterance and match it to a customer action by nearest
   centroid (below the matcher threshold it is *unknown*);
2. update the topic state: to the topic whose word the utterance says
   (``words``, when it says the words of one topic only; a word one slip
   from a topic word counts, :mod:`.typed_words`), else, when it names no
   topic, to the topic the matched action's examples name
   (:meth:`Interpreter.topic_named_by`), else by the estimator (or leave it:
   'no update');
3. apply the most specific matching *topic rule* (a rule with only a topic
   effect), which may set the topic before the reply is chosen;
4. pick the most specific matching rule that says something: customer action
   and topic over customer action alone over topic alone over ``otherwise``;
   equally specific rules go in file order.  Where that rule has no topic and
   says another topic's trigger, while the topic the state was on before has
   a reply of its own to the same customer action, that topic's reply is the
   one (``matcher.topic_recall``): a package question asked after "i'll book
   it" moved the state to the closing is about the package;
5. let the scoring plugins observe the turn (each keeps its own memory of the
   conversation in the state) and rescore the rule's candidates (its action
   and its alternatives), say the best one, and let it move the topic if it is an
   agent topic trigger (a ``topic`` effect on the rule wins over that).

Everything is recorded in a :class:`Trace`.

>>> from cuecard.runtime.loader import loads
>>> rs = loads('''
... cuecard: 1
... name: tiny
... actions:
...   hello: {role: customer, says: hello, examples: [hi, hello there]}
...   hi_there: {role: agent, says: Hi there!}
... rules:
...   - IF customer hello THEN say hi_there
... ''')
>>> Session(Interpreter(rs)).say("hello!").says
'Hi there!'
"""

from __future__ import annotations

import zlib
from collections import Counter
from dataclasses import dataclass, field, replace

from .errors import RuntimeStateError
from .fitting import FittedRuleSet, fit_ruleset
from .load_cache import load_fitted
from .model import Rule, RuleSet
from .plugins import ObservedTurn, load_scorers
from .rule_index import SILENCE, UNKNOWN, customer_key, holds, index_rules
from .text import stem_word, tokens, word_stems
from .typed_words import TopicWordSlips
from .word_meanings import TopicWordMeanings


@dataclass(frozen=True)
class Turn:
    """What the customer did: an utterance, or ``text=None`` for a yield (silence)."""

    text: str | None
    location: str | None = None


@dataclass(frozen=True)
class State:
    """The interpreter's state between turns."""

    topic: str | None = None
    previous_agent_action: str | None = None
    location: str | None = None
    turn: int = 0
    plugin_memory: tuple = ()  # per scoring plugin, in the rule set's order: its memory of this conversation
    topic_for_reply: str | None = None  # the topic the last reply was chosen under, before the reply moved it
    earlier_topic: str | None = None  # the topic the state was on before ``topic`` (the topic recall's)
    earlier_for_reply: str | None = None  # the one before ``topic_for_reply``
    said: tuple[tuple[str, int], ...] = ()  # (agent act, times said) this conversation, in order of first saying
    last_said: str | None = None  # the act the last turn's reply said (an override replaces it in ``said``)
    seed: int | None = None  # where each act's rotation of phrasings starts (None: at its typical phrasing)


@dataclass(frozen=True)
class Candidate:
    action: str
    probability: float
    plugin_scores: tuple[tuple[str, float], ...] = ()
    score: float = 0.0


@dataclass(frozen=True)
class Trace:
    """Why the interpreter did what it did on one turn."""

    turn: int
    utterance: str | None
    location: str | None
    customer_action: str | None  # None: silence or not understood
    understood: bool
    similarity: float | None
    runner_ups: tuple[tuple[str, float], ...]
    topic_before: str | None
    topic_after: str | None
    topic_for_reply: str | None  # the topic the reply was chosen under
    topic_moves: tuple[str, ...]
    topic_probabilities: tuple[tuple[str, float], ...]
    topic_rule: Rule | None
    topic_rule_index: int | None
    rule: Rule | None
    rule_index: int | None
    candidates: tuple[Candidate, ...]
    action: str | None
    says: str | None
    previous_agent_action: str | None = None
    phrasing: int | None = None  # which of the act's phrasings ``says`` is (0: the typical one)
    phrasings: int = 0  # how many phrasings the act has
    plugin_notes: tuple[tuple[str, tuple[str, ...]], ...] = ()  # per plugin kind: what it remembers, in words
    plugin_memory: tuple = field(default=(), repr=False, compare=False)  # the plugins' memories the reply was scored on


@dataclass(frozen=True)
class Decision:
    """The agent's reply to one turn: the action, what it says, and why."""

    action: str | None
    says: str | None
    trace: Trace = field(repr=False)


@dataclass(frozen=True)
class _Heard:
    """What the interpreter made of the customer's turn."""

    key: object
    action: str | None
    similarity: float | None
    runner_ups: tuple
    new_topic: str | None
    probabilities: tuple
    topic_word: str | None = None  # the topic word that set new_topic, if one did
    named_by_action: bool = False  # the topic word is the matched action's examples', not the utterance's
    said_as: tuple | None = None  # (the word the utterance said, "slip" or "meaning") where it said the topic word so


@dataclass(frozen=True)
class Hearing:
    """A customer utterance as the rule set hears it, before the topic state: :meth:`Interpreter.hearing`."""

    ranked: tuple  # the most similar customer actions, best first, as (action id, similarity)
    understood: bool  # the best is similar enough to be the utterance's action
    estimated: str | None  # the estimator's new topic (None: no update, or not understood)
    probabilities: tuple  # (class, P) of the estimator, most likely first
    topic_words: tuple  # (topic, word as the rule set writes it) for each topic the utterance names a word of
    # (topic, the topic word its examples say) of the matched action, when its examples name one topic: the topic
    # an utterance placed on it is about though it names none ("that south pole ship trip")
    action_topic: tuple | None = None
    # topic word -> (the word said, "slip" or "meaning"), for the topic words the utterance said otherwise
    said_as: tuple = ()

    def topic_under(self, topic: str | None) -> tuple[str | None, str | None]:
        """(the topic the utterance moves the state to from ``topic`` or None, the topic word that set it or None).

        With words of two topics, the current topic's word says nothing new: "and london, after the sahara?"
        moves from the desert to london.  Words of two other topics ("london or the sahara?") leave it to the
        estimator.  Without a topic word, the topic the matched action's examples name, if they name one
        (``action_topic``), comes before the estimator.
        """
        said = self.topic_words
        if len(said) > 1:
            said = tuple(kv for kv in said if kv[0] != topic)
        if len(said) == 1:
            return said[0]
        if not said and self.action_topic is not None:
            return self.action_topic
        return self.estimated, None

    @property
    def named_by_action(self) -> bool:
        """Did the matched action's examples, not the utterance's own words, name the topic it moves to?"""
        return not self.topic_words and self.action_topic is not None

    def new_topic(self, topic: str | None) -> str | None:
        """The topic the utterance moves the state to from ``topic`` (None: no update)."""
        return self.topic_under(topic)[0]


@dataclass(frozen=True)
class NearMiss:
    """A rule that would have fired had one thing been different."""

    rule: Rule
    rule_index: int
    differs_on: str  # "topic" | "customer action"
    needed: str | None
    similarity: float | None = None


class Interpreter:
    """Everything the rule set determines, fit once at load; ``step`` is pure."""

    # distinct utterances whose match is kept (a person says "yes" often; a compile replays its corpus several
    # times); past that the rest are matched each time they come, so that a corpus larger than the memo keeps the
    # hits of the utterances it kept rather than clearing it on every pass
    HEARD_KEPT = 300_000

    def __init__(self, ruleset: RuleSet, scorers=None, *, fitted: FittedRuleSet | None = None):
        """``fitted``: the rule set's matcher and estimator, already fit (from the load cache); else fit here."""
        if fitted is None:
            fitted = fit_ruleset(ruleset)
        elif fitted.ruleset is not ruleset:
            raise ValueError("fitted is the fit of another rule set")
        self.ruleset = ruleset
        self.vectorizer, self.matcher, self.topic_estimator = fitted.vectorizer, fitted.matcher, fitted.topic_estimator
        self._heard = fitted.heard  # text -> (vector, best matches, stems): what this matcher made of it before
        self.topic_words = {}  # stem -> (topic, the word as the rule set writes it)
        for topic in ruleset.topics:
            for word in topic.words:
                self.topic_words.setdefault(stem_word(word), (topic.id, word))
        self.topic_word_slips = TopicWordSlips(self.topic_words, self._texts, edits=ruleset.matcher.word_typos)
        self.topic_word_meanings = _word_meanings(ruleset, self.topic_words)
        self._topic_named_by: dict = {}  # customer action -> the topic its examples name, worked out when heard
        self.agent_topic = ruleset.triggers_of("agent")  # agent action -> the topic saying it moves the state to
        self._index_rules()
        self.scorers = load_scorers(ruleset) if scorers is None else list(scorers)

    def topic_named_by(self, action_id: str | None) -> tuple[str, str] | None:
        """(topic, topic word) when the customer action's utterances (its phrasings and examples) name that topic,
        nearly all of them (an utterance placed on "what about the antarctica trip" is about antarctica, though it
        says "that south pole ship trip"); None otherwise, or with ``matcher.topic_from_examples`` off."""
        if action_id is None or not self.ruleset.matcher.topic_from_examples:
            return None
        if action_id not in self._topic_named_by:
            utterances = self.ruleset.action(action_id).utterances
            self._topic_named_by[action_id] = _topic_named(utterances, self.topic_words)
        return self._topic_named_by[action_id]

    def _texts(self):
        """Every text of the rule set: its actions' examples and what they say."""
        for action in self.ruleset.actions:
            yield from action.utterances

    @classmethod
    def from_file(cls, path, *, cache: bool = True) -> Interpreter:
        """Load the rule-set file at ``path`` and fit an interpreter for it (its plugins too).

        With ``cache`` (the default) the loaded and fitted rule set comes from the load cache when this
        exact file was loaded before (:mod:`.load_cache`); ``cache=False`` loads and fits it afresh.
        """
        fitted = load_fitted(path, cache=cache)
        return cls(fitted.ruleset, fitted=fitted)

    # -- rule index ---------------------------------------------------------------

    def _index_rules(self) -> None:
        """Rules by customer key, each list already in order of precedence."""
        self._say_index = index_rules(self.ruleset.rules, says=True)
        self._topic_index = index_rules(self.ruleset.rules, says=False)

    def rules_for(self, key, *, topic_rules: bool = False) -> list[int]:
        index = self._topic_index if topic_rules else self._say_index
        return index.get(key) or index.get(None, [])

    def _first_match(self, key, topic, location, previous, *, topic_rules=False) -> int | None:
        rules = self.ruleset.rules
        for i in self.rules_for(key, topic_rules=topic_rules):
            if holds(rules[i], key, topic, location, previous):
                return i
        return None

    # -- the step -----------------------------------------------------------------

    def initial_state(self, seed: int | None = None) -> State:
        """The state a conversation starts in: no topic, nothing said, and every plugin's memory at its start.

        ``seed`` sets where each act's rotation of phrasings starts (:func:`phrasing_of`); None: at the typical one.
        """
        return State(plugin_memory=tuple(scorer.start() for _, scorer in self.scorers), seed=seed)

    def step(self, state: State, turn: Turn) -> tuple[State, Decision]:
        """One customer turn: the new state and the agent's decision."""
        location = turn.location if turn.location is not None else state.location
        if location is not None and self.ruleset.locations and location not in self.ruleset.locations:
            raise RuntimeStateError(
                f"unknown location {location!r}; the rule set knows: {', '.join(self.ruleset.locations)}"
            )
        heard = self._understand(turn.text, state.topic)
        moves: list[str] = []
        topic = state.topic
        if heard.new_topic is not None and heard.new_topic != topic:
            if heard.named_by_action:
                moves.append(
                    f"{heard.key}, whose examples say {heard.topic_word!r}: {topic or 'none'} -> {heard.new_topic}"
                )
            elif heard.topic_word is not None:
                word = repr(heard.topic_word)
                if heard.said_as is not None:  # "word 'lodon' (a slip of 'london')", "'england' (meaning 'london')"
                    typed, how = heard.said_as
                    word = f"{typed!r} ({'a slip of' if how == 'slip' else 'meaning'} {word})"
                moves.append(f"word {word}: {topic or 'none'} -> {heard.new_topic}")
            else:
                moves.append(
                    f"estimator: {topic or 'none'} -> {heard.new_topic} "
                    f"(p={dict(heard.probabilities)[heard.new_topic]:.2f})"
                )
            topic = heard.new_topic
        previous = state.previous_agent_action
        rules = self.ruleset.rules

        topic_rule_index = self._first_match(heard.key, topic, location, previous, topic_rules=True)
        topic_rule = rules[topic_rule_index] if topic_rule_index is not None else None
        visited = [state.topic, topic]  # the topics the state is on this turn, in order
        if topic_rule is not None:
            topic = self._move(moves, topic, topic_rule.sets_topic.value, f"rule {_where(topic_rule)}")
            visited.append(topic)

        rule_index = self._first_match(heard.key, topic, location, previous)
        if rule_index is not None and topic_rule is None and heard.topic_word is None:
            # the topic the utterance names, or a rule sets, is the one asked about; only a topic the state came to
            # otherwise (the estimator, the agent's last reply) gives way to the one before it
            earlier = _earlier(visited, topic, state.earlier_topic)
            recalled = self._recalled(rule_index, heard.key, topic, earlier, location, previous)
            if recalled is not None:
                said = rules[rule_index].says
                moves.append(f"recall: {topic or 'none'} -> {earlier} (not {self.agent_topic[said]}'s {said})")
                topic, rule_index = earlier, recalled
                visited.append(topic)
        topic_for_reply = topic
        earlier_for_reply = _earlier(visited, topic, state.earlier_topic)

        memories = self._observe(state, turn, heard, location, topic_for_reply)
        rule = rules[rule_index] if rule_index is not None else None
        candidates = self._candidates(rule, memories) if rule is not None else ()
        chosen = candidates[0].action if candidates else None
        if chosen in self.agent_topic:
            topic = self._move(moves, topic, self.agent_topic[chosen], f"agent action {chosen}")
        if rule is not None and rule.sets_topic is not None:
            topic = self._move(moves, topic, rule.sets_topic.value, f"rule {_where(rule)}")
        visited.append(topic)

        phrasing, phrasings, says = None, 0, None
        if chosen:
            options = self.ruleset.action(chosen).phrasings
            phrasings = len(options)
            phrasing = phrasing_of(chosen, phrasings, _times_said(state.said, chosen), state.seed)
            says = options[phrasing] if options else ""
        trace = Trace(
            turn=state.turn + 1,
            utterance=turn.text,
            location=location,
            customer_action=heard.action,
            understood=turn.text is None or heard.action is not None,
            similarity=heard.similarity,
            runner_ups=heard.runner_ups,
            topic_before=state.topic,
            topic_after=topic,
            topic_for_reply=topic_for_reply,
            topic_moves=tuple(moves),
            topic_probabilities=heard.probabilities,
            topic_rule=topic_rule,
            topic_rule_index=topic_rule_index,
            rule=rule,
            rule_index=rule_index,
            candidates=candidates,
            action=chosen,
            says=says,
            previous_agent_action=previous,
            phrasing=phrasing if phrasings else None,
            phrasings=phrasings,
            plugin_notes=self._notes(memories),
            plugin_memory=memories,
        )
        new_state = State(
            topic=topic,
            previous_agent_action=chosen if chosen is not None else previous,
            location=location,
            turn=state.turn + 1,
            plugin_memory=memories,
            topic_for_reply=topic_for_reply,
            earlier_topic=_earlier(visited, topic, state.earlier_topic),
            earlier_for_reply=earlier_for_reply,
            said=_said_once_more(state.said, chosen),
            last_said=chosen,
            seed=state.seed,
        )
        return new_state, Decision(chosen, says, trace)

    def _recalled(self, rule_index: int, key, topic, earlier, location, previous) -> int | None:
        """The rule that answers under ``earlier`` instead, if the topic recall takes this turn there; else None.

        The rule at ``rule_index`` has no topic and says a trigger of a third topic: it answers as it would
        anywhere, with another topic's reply ("five nights" under the closing, about the desert).  Under the
        topic before, a rule on that topic, or one saying that topic's trigger, is an answer about it.
        """
        if earlier is None or not self.ruleset.matcher.topic_recall:
            return None
        rule = self.ruleset.rules[rule_index]
        away = self.agent_topic.get(rule.says)
        if rule.condition("topic") is not None or away is None or away in (topic, earlier):
            return None
        other = self._first_match(key, earlier, location, previous)
        if other is None:
            return None
        condition = self.ruleset.rules[other].condition("topic")
        own = condition is not None and condition.value == earlier
        return other if own or self.agent_topic.get(self.ruleset.rules[other].says) == earlier else None

    def plugin_memory(self, state: State) -> tuple[tuple[str, tuple[str, ...]], ...]:
        """Per plugin kind: what it remembers in ``state``, in words (the REPL's ``:memory``)."""
        return self._notes(state.plugin_memory or tuple(scorer.start() for _, scorer in self.scorers))

    def scorer_memories(self, state: State) -> list[tuple[object, object, object]]:
        """(plugin entry, fitted scorer, its memory in ``state``) per plugin."""
        memories = state.plugin_memory or tuple(scorer.start() for _, scorer in self.scorers)
        return [(plugin, scorer, m) for (plugin, scorer), m in zip(self.scorers, memories)]

    def _notes(self, memories) -> tuple[tuple[str, tuple[str, ...]], ...]:
        return tuple((plugin.kind, tuple(scorer.describe(m))) for (plugin, scorer), m in zip(self.scorers, memories))

    def agent_did(self, state: State, action_id: str | None) -> State:
        """The state after the agent did ``action_id`` instead of what the rules chose.

        For a human operator who overrides the robot (and for replaying a
        recorded interaction): the agent action becomes the previous one and
        the topic is what it would have been had the rules chosen it: the
        topic the reply was chosen under, moved by the action when it is a
        topic trigger.  Whatever the overridden reply did to the topic is
        undone -- it was never said.  Before any turn, the current topic
        stands for the topic of the reply.  ``action_id=None``: the agent
        said something that is no action of the rule set; the rules' reply
        is undone and nothing moves the topic.
        """
        before = state.topic_for_reply if state.turn else state.topic
        earlier = state.earlier_for_reply if state.turn else state.earlier_topic
        if action_id is None:
            said = _said_once_less(state.said, state.last_said)
            return replace(
                state, previous_agent_action=None, topic=before, earlier_topic=earlier, said=said, last_said=None
            )
        if not self.ruleset.has_action(action_id) or self.ruleset.action(action_id).role != "agent":
            raise RuntimeStateError(f"unknown agent action {action_id!r}")
        topic = self.agent_topic.get(action_id, before)
        return replace(
            state,
            previous_agent_action=action_id,
            topic=topic,
            earlier_topic=before if topic != before else earlier,
            said=_said_once_more(_said_once_less(state.said, state.last_said), action_id),
            last_said=action_id,
        )

    @staticmethod
    def _move(moves: list, topic, target, cause: str):
        if target != topic:
            moves.append(f"{cause}: {topic or 'none'} -> {target or 'none'}")
        return target

    def customer_key(self, text: str | None) -> str:
        """The customer action the rules see for ``text``: an action id, ``<unknown>`` or ``<silence>``."""
        return self._understand(text).key

    def estimate_topic(self, text: str | None, topic: str | None = None) -> str | None:
        """The topic a customer utterance moves the state to from ``topic``, or None (no update), as a turn would."""
        return self._understand(text, topic).new_topic

    def hearing(self, text: str) -> Hearing:
        """What a customer utterance says before the topic state enters: the part of a turn that is the text's alone.

        ``hearing(text).new_topic(topic)`` is ``estimate_topic(text, topic)``; a replay of a corpus keeps the
        hearing of each distinct utterance and does the rest per turn.
        """
        matched = self._heard.get(text)
        if matched is None:
            indices, weights = self.vectorizer.vector(text)
            matched = (indices, weights, tuple(self.matcher.match(indices, weights, k=4)), tuple(word_stems(text)))
            if len(self._heard) < self.HEARD_KEPT:
                self._heard[text] = matched
        indices, weights, ranked, stems = matched
        best, similarity = ranked[0] if ranked else (None, 0.0)
        understood = best is not None and similarity >= self.ruleset.matcher.threshold
        estimated, probs = self.topic_estimator.predict(indices, weights)
        # a topic's own word ("sahara") says which topic.  Not in an utterance like nothing in the rule set
        # (below matcher.word_threshold), as for the estimator: recognition noise is made of the corpus's words too
        # (measured on the simulated travel agent while developing it, 5 folds: topic state right on 80% of ambiguous
        # turns, not 76%; docs/compiler.md, "Topic words").  The bar can be lower than the matcher's own: "the cruise
        # sounds interesting" is like no action well enough to be placed, and still names the cruise.
        heard_words = best is not None and similarity >= self.ruleset.matcher.word_threshold
        said = dict(self.topic_words[s] for s in stems if s in self.topic_words) if heard_words else {}
        said_as: dict = {}
        reading = heard_words and (self.topic_word_slips or self.topic_word_meanings)  # words said otherwise
        unread = [w for w, s in zip(tokens(text), stems) if s not in self.topic_words] if reading else []
        if unread and self.topic_word_slips:  # "lodon": a topic word typed with a slip (see .typed_words)
            slips = {word: slip for word in unread if (slip := self.topic_word_slips.find(word)) is not None}
            for typed, (topic, word) in slips.items():
                if topic not in said:
                    said[topic], said_as[word] = word, (typed, "slip")
            unread = [word for word in unread if word not in slips]
        if unread and self.topic_word_meanings:  # "the england one": a topic word in other words (.word_meanings)
            for meaning, (topic, word) in self.topic_word_meanings.find(unread).items():
                if topic not in said:
                    said[topic], said_as[word] = word, (meaning, "meaning")
        return Hearing(
            ranked=ranked,
            understood=understood,
            # an utterance like nothing in the rule set (often recognition noise) is no evidence of a topic
            estimated=estimated if understood else None,
            probabilities=tuple(sorted(probs.items(), key=lambda kv: -kv[1])),
            topic_words=tuple(said.items()),
            action_topic=self.topic_named_by(best) if understood else None,
            said_as=tuple(said_as.items()),
        )

    def _understand(self, text: str | None, topic: str | None = None) -> _Heard:
        """Match an utterance to a customer action and estimate the topic it moves the state to from ``topic``."""
        if text is None:
            return _Heard(SILENCE, None, None, (), None, ())
        hearing = self.hearing(text)
        best, similarity = hearing.ranked[0] if hearing.ranked else (None, 0.0)
        new_topic, topic_word = hearing.topic_under(topic)
        return _Heard(
            key=best if hearing.understood else UNKNOWN,
            action=best if hearing.understood else None,
            similarity=similarity,
            runner_ups=hearing.ranked[1:] if hearing.understood else hearing.ranked,
            new_topic=new_topic,
            probabilities=hearing.probabilities,
            topic_word=topic_word,
            named_by_action=hearing.named_by_action,
            said_as=None if hearing.named_by_action else dict(hearing.said_as).get(topic_word),
        )

    def _observe(self, state: State, turn: Turn, heard: _Heard, location, topic) -> tuple:
        """Every plugin's memory after this customer turn (a state made by hand starts them)."""
        if not self.scorers:
            return ()
        memories = state.plugin_memory or tuple(scorer.start() for _, scorer in self.scorers)
        seen = ObservedTurn(state.turn + 1, state.previous_agent_action, turn.text, heard.action, location, topic)
        return tuple(scorer.observe(memory, seen) for (_, scorer), memory in zip(self.scorers, memories))

    def _candidates(self, rule: Rule, memories) -> tuple[Candidate, ...]:
        primary = rule.probability
        if primary is None:
            primary = max(0.0, 1.0 - sum(p for _, p in rule.alternatives)) if rule.alternatives else 1.0
        options = [(rule.says, primary)] + [(a, p) for a, p in rule.alternatives if a != rule.says]
        if not self.scorers:
            return tuple(Candidate(a, p, (), p) for a, p in options)
        running = list(range(len(options)))  # the candidates still in the running, in the rule's order
        score = [p for _, p in options]
        scores: list[list] = [[] for _ in options]
        for (plugin, scorer), memory in zip(self.scorers, memories):
            utility = getattr(scorer, "combine", "product") == "utility"
            if utility and plugin.weight == 0:
                continue
            if utility:  # only the most appropriate k are explored (thesis section 3.4.2.1) ...
                ranked = sorted(running, key=lambda i: -score[i])
                floor = max(  # ... that are at least this appropriate, alone and beside the most appropriate
                    getattr(scorer, "min_probability_", 0.0), getattr(scorer, "min_share_", 0.0) * score[ranked[0]]
                )
                running = sorted([ranked[0]] + [i for i in ranked[1 : scorer.top_k_] if score[i] >= floor])
            values = scorer.score(memory, tuple(options[i][0] for i in running))
            for i, value in zip(running, values):
                value = max(0.0, min(1.0, float(value)))
                scores[i].append((plugin.kind, value))
                if utility:
                    score[i] = (1.0 - scorer.beta_) * score[i] + scorer.beta_ * value
                else:
                    score[i] *= value**plugin.weight
        out = [Candidate(options[i][0], options[i][1], tuple(scores[i]), score[i]) for i in running]
        # stable sort: the rule's own action wins ties
        return tuple(sorted(out, key=lambda c: -c.score))

    def candidate_notes(self, trace: Trace) -> list[tuple[str, ...]]:
        """Per candidate of ``trace``: what each plugin says of it, in words (for ``:why``)."""
        ids = tuple(c.action for c in trace.candidates)
        out = [[] for _ in ids]
        for (plugin, scorer), memory in zip(self.scorers, trace.plugin_memory):
            for row, note in zip(out, scorer.explain(memory, ids)):
                if note:
                    row.append(f"{plugin.kind}: {note}")
        return [tuple(row) for row in out]

    # -- explanations ---------------------------------------------------------------

    def near_misses(self, trace: Trace, limit: int = 6) -> list[NearMiss]:
        """Rules that would have fired had the topic or the matched action differed."""
        rules = self.ruleset.rules
        out: list[NearMiss] = []
        key = _trace_key(trace)
        state_prev = trace.previous_agent_action
        for i in self.rules_for(key):
            rule = rules[i]
            cond = rule.condition("topic")
            if i == trace.rule_index or cond is None or cond.value == trace.topic_for_reply:
                continue
            if customer_key(rule) == key and holds(rule, key, cond.value, trace.location, state_prev):
                out.append(NearMiss(rule, i, "topic", cond.value))
        for other, sim in trace.runner_ups:
            j = self._first_match(other, trace.topic_for_reply, trace.location, state_prev)
            if j is not None and j != trace.rule_index and rules[j].says != trace.action:
                out.append(NearMiss(rules[j], j, "customer action", other, sim))
        return out[:limit]


def _trace_key(trace: Trace):
    if trace.utterance is None:
        return SILENCE
    return trace.customer_action if trace.customer_action is not None else UNKNOWN


def _earlier(visited, topic, before):
    """The topic the state was on last before ``topic``: the latest other one of ``visited``, else ``before``."""
    for other in reversed(visited):
        if other is not None and other != topic:
            return other
    return before if before != topic else None


def _where(rule: Rule) -> str:
    return f"line {rule.span.line}" if rule.span else repr(rule.line)


class Session:
    """A conversation in progress: holds the state and the history of decisions."""

    def __init__(self, interpreter: Interpreter, *, seed: int | None = None):
        """``seed``: where each act's rotation of phrasings starts, every conversation (None: its typical one)."""
        self.interpreter = interpreter
        self.seed = seed
        self.reset()

    def reset(self) -> None:
        """Start a new conversation: no topic, no decisions, nothing said, every plugin's memory at its start."""
        self.state = self.interpreter.initial_state(self.seed)
        self.decisions: list[Decision] = []

    def turn(self, turn: Turn) -> Decision:
        self.state, decision = self.interpreter.step(self.state, turn)
        if self.decisions and self.decisions[-1].trace.plugin_memory:
            # only the last turn is explained per candidate; a memory can be large (the curiosity plugin's
            # adapted weights), so the history keeps the traces without them
            last = self.decisions[-1]
            self.decisions[-1] = replace(last, trace=replace(last.trace, plugin_memory=()))
        self.decisions.append(decision)
        return decision

    def say(self, text: str, location: str | None = None) -> Decision:
        """The customer says ``text``; returns the agent's decision."""
        return self.turn(Turn(text, location))

    def silence(self, location: str | None = None) -> Decision:
        """The customer yields the turn without speaking."""
        return self.turn(Turn(None, location))

    def agent_did(self, action_id: str | None) -> None:
        """The agent actually did ``action_id``; the next turn follows from it.

        An operator's override, or a recorded agent turn; ``None``: something
        that is no action of the rule set (see :meth:`Interpreter.agent_did`).
        """
        self.state = self.interpreter.agent_did(self.state, action_id)

    def move_to(self, location: str) -> None:
        """The customer is now at ``location`` (takes effect on the next turn)."""
        if self.interpreter.ruleset.locations and location not in self.interpreter.ruleset.locations:
            known = ", ".join(self.interpreter.ruleset.locations)
            raise RuntimeStateError(f"unknown location {location!r}; the rule set knows: {known}")
        self.state = replace(self.state, location=location)

    @property
    def last(self) -> Decision | None:
        return self.decisions[-1] if self.decisions else None


NAMING_SHARE = 0.9  # of an action's examples, naming one topic's words: the action names that topic


def _topic_named(examples, topic_words: dict) -> tuple[str, str] | None:
    """(topic, its word said most) when :data:`NAMING_SHARE` of two or more ``examples`` name that topic's words."""
    if len(examples) < 2 or not topic_words:
        return None
    needed = NAMING_SHARE * len(examples)
    naming: Counter = Counter()  # topic -> examples naming it
    words: Counter = Counter()  # (topic, word) -> examples saying it
    naming_none = 0
    for example in examples:
        said = {topic_words[s] for s in word_stems(example) if s in topic_words}
        if not said:
            naming_none += 1
            # no topic can be named by enough examples any more: most actions name none, and a first turn
            # placed on each of a large rule set's actions would otherwise read all their examples
            if len(examples) - naming_none < needed:
                return None
            continue
        naming.update({topic for topic, _ in said})
        words.update(said)
    # some example named a topic: had none, the loop would have returned (two or more examples need more than one)
    topic, n = naming.most_common(1)[0]
    if n < needed:
        return None
    return topic, max((c, w) for (t, w), c in words.items() if t == topic)[1]


def _word_meanings(ruleset: RuleSet, topic_words: dict) -> TopicWordMeanings | None:
    """The reader of topic words said in other words, where the rule set is matched by a sentence embedding."""
    threshold = ruleset.matcher.word_meaning
    if ruleset.matcher.representation is None or not threshold or not topic_words:
        return None
    from .representation import shared_embedder  # the embedding's module loads only where a rule set asks for it

    def customer_texts():
        for action in ruleset.actions:
            if action.role == "customer":
                yield from action.examples

    def agent_texts():
        out = {}
        for topic in ruleset.topics:
            for action_id in topic.actions:
                action = ruleset.action(action_id)
                if action.role == "agent":
                    out.setdefault(topic.id, []).extend(action.utterances)
        return out

    return TopicWordMeanings(topic_words, customer_texts, agent_texts, shared_embedder(), threshold=threshold)


def phrasing_of(action_id: str, phrasings: int, times_said: int, seed: int | None = None) -> int:
    """Which of an act's ``phrasings`` a reply says, the act having been said ``times_said`` times before.

    The rotation: the first time the typical phrasing (0), then the next one, round and round, so that the robot
    does not say an act the same way twice running while it has other words for it.  With a ``seed`` each act's
    rotation starts at a phrasing of its own (the same for the same seed), so robots of one rule set differ.

    >>> [phrasing_of("goodbye", 3, n) for n in range(4)]
    [0, 1, 2, 0]
    >>> phrasing_of("goodbye", 3, 0, seed=7) == phrasing_of("goodbye", 3, 0, seed=7)
    True
    """
    if phrasings <= 1:
        return 0
    start = 0 if seed is None else zlib.crc32(f"{seed}/{action_id}".encode()) % phrasings
    return (start + times_said) % phrasings


def _times_said(said: tuple, action_id: str) -> int:
    return next((n for a, n in said if a == action_id), 0)


def _said_once_more(said: tuple, action_id: str | None) -> tuple:
    if action_id is None:
        return said
    if not any(a == action_id for a, _ in said):
        return (*said, (action_id, 1))
    return tuple((a, n + 1 if a == action_id else n) for a, n in said)


def _said_once_less(said: tuple, action_id: str | None) -> tuple:
    if action_id is None:
        return said
    return tuple((a, n - 1 if a == action_id else n) for a, n in said if not (a == action_id and n == 1))
