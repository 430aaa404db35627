"""Chapter 3's evaluations of the curiosity plugin, judged by gold where they need it.

- :func:`adaptation_scores` (section 3.5): how well the curiosity learner
  predicts each held-out customer action from the one before and the agent's,
  without adaptation, with the thesis's adaptation (the interaction's
  reactions all learned in order, then each predicted: what it remembers of
  the customer) and prospectively (each predicted before it is learned, as at
  run time); top-1 and top-k accuracy, mean curiosity, and the time of an
  online update.
- :func:`exploration_rate` (appendix 3.9, Figure 3.13): the share of turns
  on which the robot does not say the rule's own action, for a given beta.
- :func:`closed_loop` (section 3.6.5): a robot against simulated live
  customers: questions asked and unique agent utterances per interaction,
  the share of replies that gave what the customer's turn needed, and how
  many customer turns a question would have answered rightly (the most
  questions a robot can ask without asking out of turn).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

import numpy as np

from cuecard.compiler.curiosity.data import curiosity_data
from cuecard.runtime.agent_placing import AgentActionPlacer
from cuecard.runtime.curiosity_plugin import adapt, forward, normalised_entropy
from cuecard.runtime.interpreter import Interpreter, Session

from .judge import Information, is_correct

QUESTIONS = ("ask_type", "anything_else")  # the camera shop agent's questions to the customer


@dataclass
class AdaptationScores:
    turns: int = 0
    top1: dict = field(default_factory=lambda: {"none": 0, "after": 0, "prospective": 0})
    topk: dict = field(default_factory=lambda: {"none": 0, "after": 0, "prospective": 0})
    curiosity: dict = field(default_factory=lambda: {"none": 0.0, "after": 0.0})
    update_seconds: list = field(default_factory=list)
    updates: list = field(default_factory=list)

    def summary(self, k: int) -> dict:
        n = max(self.turns, 1)
        return {
            "turns": self.turns,
            "top1": {c: round(100 * v / n, 1) for c, v in self.top1.items()},
            f"top{k}": {c: round(100 * v / n, 1) for c, v in self.topk.items()},
            "mean_curiosity": {c: round(v / n, 3) for c, v in self.curiosity.items()},
            "update_ms_mean": round(1000 * float(np.mean(self.update_seconds)), 3) if self.update_seconds else None,
            "update_ms_sd": round(1000 * float(np.std(self.update_seconds)), 3) if self.update_seconds else None,
            "updates_per_turn": round(float(np.mean(self.updates)), 2) if self.updates else None,
        }


def adaptation_scores(scorer, ruleset, interactions, *, top: int = 5) -> AdaptationScores:
    """Section 3.5's measures on ``interactions`` (held out), with the scorer's th, l and learning rate."""
    data = curiosity_data(ruleset, interactions)
    c_index, a_index, r_index = scorer.customer_index_, scorer.agent_index_, scorer.reaction_index_
    out = AdaptationScores()
    k = scorer.top_k_

    def predict(layers, triples):
        c = np.array([c_index[t.customer] for t in triples])
        a = np.array([a_index[t.agent] for t in triples])
        return forward(layers, c, a)

    def hits(p, triples, condition):
        y = np.array([r_index[t.reaction] for t in triples])
        ranked = np.argsort(-p, axis=1, kind="stable")
        out.top1[condition] += int((ranked[:, 0] == y).sum())
        out.topk[condition] += int((ranked[:, :top] == y[:, None]).any(1).sum())

    for _, triples in data.interactions:
        if not triples:
            continue
        out.turns += len(triples)
        base = scorer.layers_
        p = predict(base, triples)
        hits(p, triples, "none")
        out.curiosity["none"] += float(normalised_entropy(p, k).sum())
        layers = base
        for t in triples:
            p_before = predict(layers, [t])
            hits(p_before, [t], "prospective")
            started = time.perf_counter()
            layers, _, _, n = adapt(
                layers, c_index[t.customer], a_index[t.agent], r_index[t.reaction],
                th=scorer.th_, limit=scorer.limit_, rate=scorer.rate_, scope=scorer.scope_,
            )  # fmt: skip
            out.update_seconds.append(time.perf_counter() - started)
            out.updates.append(n)
        p = predict(layers, triples)
        hits(p, triples, "after")
        out.curiosity["after"] += float(normalised_entropy(p, k).sum())
    return out


def rules_turn_seconds(interpreter, interactions, limit: int = 3000) -> float:
    """The median time of one rules-only turn over the customer turns of ``interactions``."""
    plain = replace_scorers(interpreter, [])
    session = Session(plain)
    times = []
    for inter in interactions:
        session.reset()
        for turn in inter.turns:
            if turn.speaker != "customer":
                continue
            location = turn.location if turn.location in plain.ruleset.locations else None
            started = time.perf_counter()
            session.say(turn.text, location) if turn.text else session.silence(location)
            times.append(time.perf_counter() - started)
            if len(times) >= limit:
                return float(np.median(times))
    return float(np.median(times))


def replace_scorers(interpreter, scorers):
    """An interpreter for the same rule set with other (fitted) plugins."""
    return Interpreter(interpreter.ruleset, scorers=scorers)


def exploration_rate(interpreter, interactions) -> dict:
    """Replay recorded interactions (the robot follows what the recorded agent did, as the offline
    evaluation does) and count the turns whose reply is not the rule's own action."""
    session = Session(interpreter)
    placer = AgentActionPlacer(interpreter.ruleset)
    known = set(interpreter.ruleset.locations)
    turns = explored = 0
    for inter in interactions:
        session.reset()
        for customer, agent in zip(inter.turns[::2], inter.turns[1::2]):
            location = customer.location if customer.location in known else None
            d = session.say(customer.text, location) if customer.text else session.silence(location)
            if d.trace.rule is not None:
                turns += 1
                explored += d.action != d.trace.rule.says
            session.agent_did(placer.place(agent.text, agent.location))
    return {"turns": turns, "explored": explored, "rate": round(100 * explored / max(turns, 1), 1)}


def closed_loop(conversations) -> dict:
    """Per robot: what it did with live customers (conversations from :mod:`cuecard.simulation.live`)."""
    questions, unique, replies, right, ask_type, slots, in_slots = [], [], 0, 0, [], [], []
    for c in conversations:
        agent = [t for t in c.turns if t.speaker == "agent"]
        questions.append(sum((t.gold or {}).get("carries", {}).get("act") in QUESTIONS for t in agent))
        ask_type.append(sum((t.gold or {}).get("carries", {}).get("act") == "ask_type" for t in agent))
        unique.append(len({t.text for t in agent if t.text}))
        slots.append(0)
        in_slots.append(0)
        for customer, reply in zip(c.turns[::2], c.turns[1::2]):
            needs = (customer.gold or {}).get("needs")
            if needs is None:
                continue
            if set(needs.get("acts", ())) & set(QUESTIONS):  # a turn a question answers rightly
                slots[-1] += 1
                in_slots[-1] += (reply.gold or {}).get("carries", {}).get("act") in QUESTIONS
            carries = (reply.gold or {}).get("carries") or {"act": "yield"}
            info = Information(carries.get("act", ""), carries.get("product"), carries.get("attribute"))
            replies += 1
            right += is_correct(needs, info)
    n = max(len(conversations), 1)
    return {
        "interactions": len(conversations),
        "questions_per_interaction": round(sum(questions) / n, 2),
        "ask_type_per_interaction": round(sum(ask_type) / n, 2),
        "question_turns_per_interaction": round(sum(slots) / n, 2),
        "questions_in_turn_per_interaction": round(sum(in_slots) / n, 2),
        "unique_utterances_per_interaction": round(sum(unique) / n, 2),
        "turns_per_interaction": round(sum(len(c.turns) // 2 for c in conversations) / n, 2),
        "replies": replies,
        "appropriate": right,
        "appropriate_share": round(100 * right / max(replies, 1), 1),
    }


def with_options(interpreter, **options):
    """The interpreter with its curiosity plugin refitted under other options (beta, k, ...)."""
    from cuecard.runtime.curiosity_plugin import CuriosityScorer

    scorers = []
    for plugin, scorer in interpreter.scorers:
        if isinstance(scorer, CuriosityScorer):
            merged = {**dict(plugin.options), **options}
            plugin = replace(plugin, options=tuple(merged.items()))
            scorer = CuriosityScorer(**merged).fit(scorer.manifest_.path, interpreter.ruleset)
        scorers.append((plugin, scorer))
    return replace_scorers(interpreter, scorers)
