"""Chapter 2's offline evaluation (section 2.6, Table 2.4), judged by the simulator's gold.

Every system answers each customer turn of held-out interactions; between
turns the recorded agent's reply, placed on the rule set's agent actions, is
the history (``Session.agent_did`` for the rule-based systems, the network's
previous-action input for the networks).  An answer is right when it carries
the information the turn needed and, with the memory judge
(:func:`~.judge.is_correct_with_memory`), speaks to the customer's type
exactly where the recorded agent did.  Turns are split as the thesis split
them: *customer-type-memory-dependent* (the recorded reply carried a memory
phrase) and *other*.  Also counted: inappropriate repetitions (a wrong
answer that repeats what the agent already said in the interaction, section
2.6.5) and, for a rule set, whether a right answer was among the rule's
candidates at all (candidate recall).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from cuecard.corpus.turn_taking import normalise_turns
from cuecard.runtime.agent_placing import AgentActionPlacer
from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.memory_plugin import MemoryInputs, MemoryNetwork

from .judge import SILENT, ActionInformation, Information, carried, is_correct_with_memory

SUBSETS = ("overall", "memory-dependent", "other")
NOT_REPEATS = ("yield", "acknowledge", "")


@dataclass
class MemoryScore:
    """One system's judgements."""

    name: str
    correct: dict = field(default_factory=lambda: dict.fromkeys(SUBSETS, 0))
    total: dict = field(default_factory=lambda: dict.fromkeys(SUBSETS, 0))
    repeated: int = 0
    recalled: int | None = None  # memory-dependent turns with a right answer among the rule's candidates

    def add(self, subset: str, right: bool) -> None:
        for s in ("overall", subset):
            self.total[s] += 1
            self.correct[s] += right

    def percent(self, subset: str) -> float:
        return 100.0 * self.correct[subset] / self.total[subset] if self.total[subset] else float("nan")

    def as_dict(self) -> dict:
        out = {
            "correct": dict(self.correct),
            "total": dict(self.total),
            "percent": {s: round(self.percent(s), 2) for s in SUBSETS},
            "repeated": self.repeated,
            "repeated_percent": round(100.0 * self.repeated / max(self.total["overall"], 1), 2),
        }
        if self.recalled is not None:
            out["candidate_recall_percent"] = round(100.0 * self.recalled / max(self.total["memory-dependent"], 1), 2)
        return out


class RulesAnswer:
    """A rule set (with or without its plugins) through a runtime session."""

    def __init__(self, interpreter):
        self.session = Session(interpreter)
        self.last_candidates = ()
        self.locations = set(interpreter.ruleset.locations)

    def reset(self):
        self.session.reset()

    def answer(self, text, location) -> str | None:
        if self.locations and location not in self.locations:
            location = None  # a compiled rule set knows where the agent stood; the customer also stands at the door
        decision = self.session.say(text, location) if text else self.session.silence(location)
        self.last_candidates = tuple(c.action for c in decision.trace.candidates)
        return decision.action

    def agent_did(self, action):
        self.session.agent_did(action)


class NetworkAnswer:
    """A memory network (or the perceptron) alone: the most probable of all agent actions."""

    def __init__(self, scorer, ruleset):
        self.network = MemoryNetwork(scorer.manifest_, scorer.weights_)
        # the matched customer action, matched only where the network reads it
        reads = scorer.manifest_.customer_actions
        self.hear = Interpreter(ruleset, scorers=[]).customer_key if reads else (lambda text: None)
        self.inputs: MemoryInputs = scorer.inputs_
        self.actions = scorer.manifest_.actions
        self.last_candidates = ()
        self.reset()

    def reset(self):
        self.h = np.zeros(self.network.units, dtype=np.float32)
        self.previous = None

    def answer(self, text, location) -> str | None:
        step = self.network.step(self.h, self.inputs.vector(self.previous, text, location, self.hear(text)))
        self.h = step.h
        return self.actions[int(np.argmax(step.logits))]

    def agent_did(self, action):
        self.previous = action


def information_of(ruleset, interactions) -> ActionInformation:
    """Agent action -> the majority information (with memory phrases) of the training agent turns placed on it."""
    placer = AgentActionPlacer(ruleset)
    members = []
    for inter in interactions:
        for turn in normalise_turns(inter).turns[1::2]:
            action = placer.place(turn.text, turn.location)
            if action is not None and turn.text:
                members.append((action, turn.gold))
    return ActionInformation.from_members(members, memory=True, located=True)


def evaluate_memory(
    ruleset, tests, systems: dict, information: ActionInformation, *, progress: Callable | None = None
) -> dict[str, MemoryScore]:
    """Judge every system (name -> answerer) on every customer turn of ``tests`` that has gold needs."""
    placer = AgentActionPlacer(ruleset)
    scores = {name: MemoryScore(name) for name in systems}
    for name, system in systems.items():
        if isinstance(system, RulesAnswer):
            scores[name].recalled = 0
    for n, inter in enumerate(tests):
        turns = normalise_turns(inter).turns
        for system in systems.values():
            system.reset()
        said_before: set[Information] = set()
        for k in range(0, len(turns) - 1, 2):
            customer, agent = turns[k], turns[k + 1]
            gold = customer.gold or {}
            needs = gold.get("needs")
            reply = carried(agent.gold, memory=True)
            known = set(gold.get("memory") or ())
            placed = placer.place(agent.text, agent.location)
            subset = "memory-dependent" if reply is not None and reply.memory else "other"
            for name, system in systems.items():
                action = system.answer(customer.text, customer.location)
                system.agent_did(placed)
                if needs is None:
                    continue
                answer = information.of(action) if action else SILENT
                right = is_correct_with_memory(needs, answer, reply, known)
                scores[name].add(subset, right)
                if not right and answer.act not in NOT_REPEATS and _plain(answer) in said_before:
                    scores[name].repeated += 1
                if subset == "memory-dependent" and scores[name].recalled is not None:
                    scores[name].recalled += any(
                        is_correct_with_memory(needs, information.of(c), reply, known) for c in system.last_candidates
                    )
            if reply is not None:
                said_before.add(_plain(reply))
        if progress is not None:
            progress(n + 1, len(tests))
    return scores


NONSENSE = "nonsense"  # the simulator's recognition-noise label for a turn whose every word was replaced


def heard_ceiling(trains, tests) -> MemoryScore:
    """The most any system that hears the recognised text can get right on ``tests``, judged as :func:`evaluate_memory`.

    A turn the recogniser turned into nonsense (gold ``asr``: every word replaced by an unrelated one) tells
    nothing of what was asked, so the best a system can do there is guess from the context; every other turn
    (heard right, with minor errors, or a silence) counts as answered right.  The guess is the commonest reply
    (its information, by gold) to the ``trains`` turns in the same context: the customer types stated so far,
    where the customer stands and what the agent said last.  Read from gold, which no system sees; an upper bound
    on the intelligible turns, an estimate on the nonsense ones (a cleverer guess could get a few more of those).
    """
    guesses: dict[tuple, Counter] = {}
    for inter in trains:
        turns = normalise_turns(inter).turns
        for k in range(0, len(turns) - 1, 2):
            reply = carried(turns[k + 1].gold, memory=True)
            if reply is not None:
                guesses.setdefault(_context(turns, k), Counter())[reply] += 1
    score = MemoryScore("ceiling")
    for inter in tests:
        turns = normalise_turns(inter).turns
        for k in range(0, len(turns) - 1, 2):
            gold = turns[k].gold or {}
            needs = gold.get("needs")
            if needs is None:
                continue
            reply = carried(turns[k + 1].gold, memory=True)
            subset = "memory-dependent" if reply is not None and reply.memory else "other"
            if gold.get("asr") != NONSENSE:
                score.add(subset, True)
                continue
            seen = guesses.get(_context(turns, k))
            guess = max(seen.items(), key=lambda kv: (kv[1], repr(kv[0])))[0] if seen else SILENT
            score.add(subset, is_correct_with_memory(needs, guess, reply, set(gold.get("memory") or ())))
    return score


def _context(turns, k: int) -> tuple:
    gold = turns[k].gold or {}
    before = carried(turns[k - 1].gold, memory=True) if k else None
    return tuple(sorted(gold.get("memory") or ())), turns[k].location, before


def _plain(info: Information) -> Information:
    return Information(info.act, info.product, info.attribute)
