"""A simulated live customer: reacts turn by turn to whatever the robot says, so robots compare in closed loop.

The recorded corpora are human-human: the agent's replies are fixed.  To
compare robots (curious against non-curious, thesis section 3.6.5) without
people, :class:`LiveCustomer` plays a scenario's customer against a rule set
through the runtime.  After each of its turns the robot replies, the customer
*reads* the reply as a person would, by its words against everything the
scenario's agent can say (:class:`AgentReader`; where the words fit several
products, the one at the robot's location or the one being discussed), and
reacts to what it carried:

- a question of the agent ("what sort of pictures do you take?"): an engaged
  customer says what they are (a memory-setting statement), an unengaged one
  is "not sure" or stays silent, by the scenario's ``dispositions``;
- a goodbye: the customer leaves; a decision or "take your time": goodbye;
- a wrong answer to a question: the customer asks again naming the product,
  once; anything else: the customer goes on with their own plan (questions
  about one to three products, backchannels, silences, a decision).

Each conversation is written as an interaction with gold as the offline
simulator writes it (customer turns' ``needs``, agent turns' ``carries`` as
read, plus the rule set's ``action``), so the evaluation's judge scores it.
Conversation ``i`` of seed ``s`` depends only on (s, i) and the robot's replies.
"""

from __future__ import annotations

import random
import re
from collections.abc import Iterator
from dataclasses import dataclass

from cuecard.corpus.model import Interaction, Turn
from cuecard.runtime.interpreter import Session
from cuecard.runtime.interpreter import Turn as CustomerTurn

from .scenario import Scenario, fill
from .simulator import Conversation, Simulator

LIVE_STREAM = 7_919  # the live customers' random stream differs from the recorded corpus's of the same seed
READ_BAR = 60  # below this similarity (rapidfuzz ratio, 0-100) the customer does not understand the robot
MAX_TURNS = 60  # a conversation that goes on this long is cut off (a robot that never says goodbye)


def _norm(text: str) -> str:
    return " ".join(re.sub(r"[^a-z0-9' ]+", " ", text.lower()).split())


@dataclass(frozen=True)
class Reading:
    """What the customer understood the robot's reply to carry."""

    act: str  # yield (said nothing), unknown (understood nothing), or the scenario act
    product: str | None = None
    attribute: str | None = None
    memory: str | None = None

    def carries(self) -> dict:
        out = {"act": self.act}
        for key in ("product", "attribute", "memory"):
            if getattr(self, key) is not None:
                out[key] = getattr(self, key)
        return out


class AgentReader:
    """Every utterance the scenario's agent can say, and what each carries; reads a robot's reply by its words."""

    def __init__(self, scenario: Scenario):
        self.scenario = scenario
        self.table: dict[str, list[Reading]] = {}
        names = [p.name for p in scenario.products]
        listing = ", ".join(names[:-1]) + " and " + names[-1] if len(names) > 1 else names[0]
        for act, roles in scenario.phrases.items():
            for template in roles.get("agent", ()):
                if "{product}" in template:
                    for p in scenario.products:
                        self._add(fill(template, {"product": p.name, "summary": ""}), Reading(act, p.id))
                else:
                    self._add(fill(template, {"products": listing, "summary": ""}), Reading(act))
        phrases = [(None, "")] + [(t.id, " " + m) for t in scenario.customer_types for m in t.memory_phrase]
        for a in scenario.attributes:
            for p in scenario.products:
                value = p.values.get(a.id)
                values = {"value": value if isinstance(value, str) else "", "product": p.name, "it": p.name}
                for kind, templates in (
                    ("answer", a.answer),
                    ("answer", a.answer_no),
                    ("introduce_feature", a.introduce),
                ):
                    for template in templates:
                        for memory, phrase in phrases:
                            text = fill(template, values).rstrip(".!") + phrase
                            self._add(text, Reading(kind, p.id, a.id, memory))
                for template in a.most:
                    self._add(fill(template, values), Reading("most", p.id, a.id))
        self._keys = list(self.table)

    def _add(self, text: str, reading: Reading) -> None:
        readings = self.table.setdefault(_norm(text), [])
        if reading not in readings:
            readings.append(reading)

    def read(
        self, says: str | None, *, at: str | None = None, discussing: str | None = None, asked: str | None = None
    ) -> Reading:
        """What ``says`` carries.  Words that several readings share ("not really no") are read in context, as a
        person would: as the answer to the attribute just ``asked`` about, of the product where the robot stands
        (``at``) or the one being discussed."""
        if not says:
            return Reading("yield")
        from rapidfuzz import fuzz, process

        best = process.extractOne(_norm(says), self._keys, scorer=fuzz.ratio)
        if best is None or best[1] < READ_BAR:
            return Reading("unknown")
        readings = self.table[best[0]]
        products = [p for p in (at, discussing) if p is not None]
        for fits in (
            lambda r: r.attribute == asked and r.product in products,
            lambda r: r.attribute == asked,
            lambda r: r.product in products,
        ):
            for r in readings:
                if fits(r):
                    return r
        return readings[0]


class LiveCustomer:
    """Plays a scenario's customers against a robot (a :class:`~cuecard.runtime.interpreter.Session`)."""

    def __init__(self, scenario: Scenario, *, seed: int = 0, wer: float | None = None):
        self.sim = Simulator(scenario, seed=seed, wer=wer)
        self.scenario = scenario
        self.seed = seed
        self.reader = AgentReader(scenario)
        self.products_at = {p.location: p.id for p in scenario.products if p.location}

    def conversations(self, session: Session, n: int, start: int = 0) -> Iterator[Interaction]:
        for i in range(start, start + n):
            yield self.conversation(session, i)

    def conversation(self, session: Session, index: int) -> Interaction:
        """One conversation with the robot; ``session`` is reset first (the robot meets a new customer)."""
        rng = random.Random((self.seed * 1_000_003 + index) * LIVE_STREAM)
        s = self.scenario
        types = s.customer_types
        ctype = rng.choices(types, weights=[t.weight for t in types])[0]
        conv = Conversation(rng, ctype, customer_at=s.locations.get("door"), agent_at=s.locations.get("counter"))
        if s.dispositions:
            conv.disposition = rng.choices(s.dispositions, weights=[d.weight for d in s.dispositions])[0]
        session.reset()
        play = _Play(self, conv, session)
        play.run()
        gold = {"scenario": s.name, "customer_type": ctype.id, "seed": self.seed, "index": index, "live": True}
        if conv.disposition is not None:
            gold["disposition"] = conv.disposition.id
        gold["ended"] = play.ended
        return Interaction(f"{s.name}-live-{self.seed}-{index:06d}", tuple(conv.turns), gold)


class _Leave(Exception):
    """The conversation is over."""


class _Play:
    """One live conversation: the customer's plan, interrupted by what the robot says."""

    def __init__(self, live: LiveCustomer, conv: Conversation, session: Session):
        self.live, self.sim, self.conv, self.session = live, live.sim, conv, session
        self.flow = live.sim.flow
        self.last = Reading("yield")
        self.answered_type = False
        self.ended = "left"
        self.known_locations = set(session.interpreter.ruleset.locations)

    # -- one exchange ------------------------------------------------------------------

    def say(self, template, values, intent, topic, asked=None, **gold) -> Reading:
        """The customer's turn, the robot's reply to it, and what the customer made of the reply."""
        conv, sim = self.conv, self.sim
        if len(conv.turns) >= 2 * MAX_TURNS:
            self.ended = "cut off"
            raise _Leave
        sim.say(conv, "customer", template, values, intent, topic, **gold)
        heard = conv.turns[-1]
        location = heard.location
        if location not in self.known_locations:
            location = None  # a compiled rule set knows where its agent stood; the customer also stands at the door
        decision = self.session.turn(CustomerTurn(heard.text, location))
        action = self.session.interpreter.ruleset.action(decision.action) if decision.action else None
        if action is not None and action.location is not None and sim.has_space:
            conv.agent_at = action.location
        at = self.live.products_at.get(conv.agent_at)
        reading = self.live.reader.read(
            decision.says, at=at, discussing=conv.product.id if conv.product is not None else None, asked=asked
        )
        labels = {"intent": reading.act, "topic": reading.product or topic, "carries": reading.carries()}
        if decision.action is not None:
            labels["action"] = decision.action
        if conv.memory:
            labels["memory"] = list(conv.memory)
        conv.turns.append(Turn("agent", decision.says or None, conv.agent_at if sim.has_space else None, (), labels))
        self.last = reading
        return reading

    def react(self) -> None:
        """What the robot's last reply calls for, before the customer goes on with their plan."""
        r = self.last
        if r.act == "ask_type" and not self.answered_type:
            self.answered_type = True
            self.answer_type()
        elif r.act == "goodbye":
            self.leave()
        elif r.act in ("decide", "think_over"):
            self.goodbye()

    def answer_type(self) -> None:
        conv, rng = self.conv, self.conv.rng
        d = conv.disposition
        if d is None or rng.random() < d.answers:
            conv.memory.append(conv.customer_type.id)
            self.say(
                rng.choice(conv.customer_type.reveal), {}, "reveal_type", "opening",
                ambiguous=False, memory_setting=conv.customer_type.id, needs={"acts": ["acknowledge"]},
            )  # fmt: skip
        elif rng.random() < d.silent:
            self.say(
                None, {}, "silent", "opening", ambiguous=False, needs={"acts": ["acknowledge", "yield", "overview"]}
            )
        else:
            self.say(
                self.sim.pick(conv, "not_sure", "customer"), {}, "not_sure", "opening",
                ambiguous=False, needs={"acts": ["acknowledge", "yield", "overview"]},
            )  # fmt: skip
        self.react()

    # -- the customer's plan ----------------------------------------------------------------

    def run(self) -> None:
        try:
            self._run()
        except _Leave:
            pass

    def _run(self) -> None:
        conv, sim, flow, rng = self.conv, self.sim, self.flow, self.conv.rng
        if sim.has_space:
            self.say(None, {}, "enter", "opening", ambiguous=False, needs={"acts": ["yield", "greet"]})
            self.react()
        if rng.random() < flow["greet"]:
            sim.approach(conv, None)
            self.say(
                sim.pick(conv, "greet", "customer"), {}, "greet", "opening",
                ambiguous=False, needs={"acts": ["greet", "ask_type"]},
            )  # fmt: skip
            self.react()
        if not self.answered_type and conv.customer_type.reveal and rng.random() < flow["reveal_type"]:
            self.answered_type = True
            conv.memory.append(conv.customer_type.id)
            self.say(
                rng.choice(conv.customer_type.reveal), {}, "reveal_type", "opening",
                ambiguous=False, memory_setting=conv.customer_type.id, needs={"acts": ["acknowledge"]},
            )  # fmt: skip
            self.react()
        low, high = flow["products"]
        count = min(len(sim.scenario.products), rng.randint(low, high))
        for product in rng.sample(sim.scenario.products, count):
            self.discuss(product)
        self.close()

    def discuss(self, product) -> None:
        conv, sim, rng = self.conv, self.sim, self.conv.rng
        conv.product = product
        sim.approach(conv, product)
        if rng.random() < self.flow["tell_me_about"]:
            self.say(
                sim.pick(conv, "tell_me_about", "customer"), {"product": rng.choice(product.names)}, "tell_me_about",
                product.id, ambiguous=False, needs={"product": product.id, "acts": ["introduce"]},
            )  # fmt: skip
            self.react()
        else:
            self.question(product, ambiguous=False)
        mean = sim.follow_ups(conv)
        keep = mean / (1.0 + mean)
        silence = sim.silence_share(conv)
        while rng.random() < keep:
            draw = rng.random()
            if draw < self.flow["backchannel"]:
                self.say(
                    sim.pick(conv, "backchannel", "customer"), {}, "backchannel", product.id, ambiguous=False,
                    needs={"acts": ["anything_else", "introduce_feature", "yield", "ask_type"]},
                )  # fmt: skip
                self.react()
            elif draw < self.flow["backchannel"] + silence:
                self.say(
                    None, {}, "silent", product.id, ambiguous=False,
                    needs={"acts": ["introduce_feature", "yield", "ask_type", "anything_else"]},
                )  # fmt: skip
                self.react()
            else:
                self.question(product, ambiguous=rng.random() < self.flow["ambiguous"])

    def question(self, product, *, ambiguous: bool) -> None:
        conv, sim, rng = self.conv, self.sim, self.conv.rng
        attribute = sim.choose_attribute(conv, product)
        conv.asked.add((product.id, attribute.id))
        needs = {"product": product.id, "attribute": attribute.id}
        memory = sim.memory_for(conv, attribute)
        if memory:
            needs["memory"] = memory
        for attempt in (ambiguous, False):  # a wrong answer: once more, naming the product
            it = rng.choice(sim.scenario.pronouns) if attempt else rng.choice(product.names)
            r = self.say(
                rng.choice(attribute.ask), {"it": it}, f"ask_{attribute.id}", product.id,
                asked=attribute.id, ambiguous=attempt, needs=needs,
            )  # fmt: skip
            if r.product == product.id and r.attribute == attribute.id or r.act in ("ask_type", "goodbye"):
                break
        self.react()

    def close(self) -> None:
        conv, sim, rng = self.conv, self.sim, self.conv.rng
        if rng.random() < self.flow["decide"] and conv.product is not None:
            product = conv.product
            self.say(
                sim.pick(conv, "decide", "customer"), {"product": rng.choice(product.names)}, "decide", "closing",
                ambiguous=False, chosen=product.id, needs={"acts": ["decide"]},
            )  # fmt: skip
        else:
            self.say(
                sim.pick(conv, "think_over", "customer"), {}, "think_over", "closing",
                ambiguous=False, needs={"acts": ["think_over"]},
            )  # fmt: skip
        self.goodbye()

    def goodbye(self) -> None:
        self.say(
            self.sim.pick(self.conv, "goodbye", "customer"), {}, "goodbye", "closing",
            ambiguous=False, needs={"acts": ["goodbye"]},
        )  # fmt: skip
        self.leave()

    def leave(self) -> None:
        conv, sim = self.conv, self.sim
        if sim.has_space:
            conv.customer_at = sim.scenario.locations.get("door")
            self.say(None, {}, "leave", "closing", ambiguous=False, needs={"acts": ["yield"]})
        raise _Leave
