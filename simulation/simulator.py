"""Simulate human-human interactions from a scenario file, with gold labels.

The generator follows the structure the thesis observed (section 4.5.1):
an opening (greetings, a customer stating what kind of customer they are, an
overview), runs of questions about one product at a time -- an unambiguous
first question, then follow-ups that often do not name the product -- then a
closing.  With the options of chapter 2's camera shop it also moves people
between locations, lets the agent take the initiative on a customer's silence
(introducing features not yet introduced), lets a customer ask for a product
with more of something, and leaves alone a customer who is just browsing.

Interaction ``i`` of seed ``s`` depends only on (s, i): the same corpus comes
out whatever ``n`` is, and in any order.

Gold labels (for evaluation; the compiler never reads them), per turn:
``intent``, ``topic`` (the true product, or the phase ``opening``/``closing``),
``asr`` (correct, minor or nonsense) and ``clean`` (the text before
recognition errors, where it differs), ``memory`` (the customer-type labels
revealed so far, where any); on customer
turns ``ambiguous`` and ``needs`` (what a correct agent reply must carry); on
agent turns ``carries`` (the information it gives).
"""

from __future__ import annotations

import random
from collections.abc import Iterator
from dataclasses import dataclass, field

from cuecard.corpus.model import Interaction, Turn

from .recognition_noise import NoiseModel, Recogniser
from .scenario import FIELD, Scenario, fill


def _words(scenario: Scenario) -> set[str]:
    texts = [n for p in scenario.products for n in p.names]
    texts += [v for p in scenario.products for v in p.values.values() if isinstance(v, str)]
    for a in scenario.attributes:
        texts += [*a.ask, *a.answer, *a.answer_no, *a.introduce, *a.more, *a.most]
    for t in scenario.customer_types:
        texts += [*t.reveal, *t.memory_phrase]
    texts += [p for roles in scenario.phrases.values() for ps in roles.values() for p in ps]
    return {w for text in texts for w in FIELD.sub(" ", text).lower().replace(",", " ").replace(".", " ").split()}


@dataclass
class Conversation:
    """The state of one interaction being generated."""

    rng: random.Random
    customer_type: object
    turns: list = field(default_factory=list)
    memory: list = field(default_factory=list)
    product: object = None
    asked: set = field(default_factory=set)
    introduced: set = field(default_factory=set)
    browsing: bool = False
    customer_at: str | None = None
    agent_at: str | None = None
    disposition: object = None  # the scenario's Disposition, where it declares any
    asked_type: bool = False  # the agent has asked what the customer is after


class Simulator:
    """Generate interactions of one scenario; deterministic given the seed."""

    def __init__(self, scenario: Scenario, *, seed: int = 0, wer: float | None = None):
        self.scenario = scenario
        self.seed = seed
        asr = dict(scenario.asr)
        if wer is not None:
            asr["wer"] = wer
        self.noise = NoiseModel(**asr)
        self.recogniser = Recogniser(self.noise, _words(scenario))
        self.attributes = {a.id: a for a in scenario.attributes}
        self.flow = scenario.flow
        self.has_space = bool(scenario.locations)

    # -- the corpus ------------------------------------------------------------------

    def interactions(self, n: int, start: int = 0) -> Iterator[Interaction]:
        """Interactions ``start`` .. ``start + n - 1``, lazily."""
        for i in range(start, start + n):
            yield self.interaction(i)

    def interaction(self, index: int) -> Interaction:
        rng = random.Random(self.seed * 1_000_003 + index)
        types = self.scenario.customer_types
        ctype = rng.choices(types, weights=[t.weight for t in types])[0]
        conv = Conversation(
            rng, ctype, customer_at=self.scenario.locations.get("door"), agent_at=self.scenario.locations.get("counter")
        )
        dispositions = self.scenario.dispositions
        if dispositions:  # drawn only where declared, so other scenarios' corpora stay as they were
            conv.disposition = rng.choices(dispositions, weights=[d.weight for d in dispositions])[0]
        self._play(conv)
        gold = {
            "scenario": self.scenario.name,
            "customer_type": ctype.id,
            "seed": self.seed,
            "index": index,
            "wer": self.noise.wer,
        }
        if conv.disposition is not None:
            gold["disposition"] = conv.disposition.id
        return Interaction(f"{self.scenario.name}-{self.seed}-{index:06d}", tuple(conv.turns), gold)

    # -- emitting turns ------------------------------------------------------------------

    def say(self, conv, speaker, template, values, intent, topic, **gold):
        """Append one turn of ``speaker`` to ``conv``: the template filled, through recognition noise, with gold."""
        clean = fill(template, values) if template is not None else None
        text, asr = (None, None) if clean is None else self.recogniser.corrupt(clean, conv.rng)
        labels = {"intent": intent, "topic": topic}
        if conv.memory:
            labels["memory"] = list(conv.memory)
        if clean is not None:
            labels["asr"] = asr
            if text != clean:  # the clean text is kept only where recognition changed it
                labels["clean"] = clean
        labels.update(gold)
        location = conv.customer_at if speaker == "customer" else conv.agent_at
        conv.turns.append(Turn(speaker, text, location if self.has_space else None, (), labels))

    def _pair(self, conv, customer, agent):
        """One customer turn and the agent's reply: each (template|None, values, intent, topic, gold)."""
        self.say(conv, "customer", *customer[:4], **customer[4])
        self.say(conv, "agent", *agent[:4], **agent[4])

    def pick(self, conv, act, role):
        """One of the scenario's phrases of ``act`` spoken by ``role``, drawn from the conversation's stream."""
        return conv.rng.choice(self.scenario.phrase_list(act, role))

    # -- the flow -----------------------------------------------------------------------

    def _play(self, conv) -> None:
        rng, flow = conv.rng, self.flow
        if self.has_space:  # the customer comes in; the agent waits at the counter
            self._pair(
                conv,
                (None, {}, "enter", "opening", {"ambiguous": False, "needs": {"acts": ["yield", "greet"]}}),
                (None, {}, "wait", "opening", {"carries": {"act": "yield"}}),
            )
        if rng.random() < flow["greet"]:
            self.approach(conv, None)
            self._pair(
                conv,
                (
                    self.pick(conv, "greet", "customer"),
                    {},
                    "greet",
                    "opening",
                    {"ambiguous": False, "needs": {"acts": ["greet"]}},
                ),
                (self.pick(conv, "greet", "agent"), {}, "greet", "opening", {"carries": {"act": "greet"}}),
            )
        if flow["just_browsing"] and rng.random() < flow["just_browsing"]:
            if self._browse(conv):
                return
        if conv.customer_type.reveal and rng.random() < flow["reveal_type"]:
            self._reveal(conv)
        elif flow["ask_type"] > 0 and conv.customer_type.reveal and rng.random() < flow["ask_type"]:
            self._ask_type(conv)
        if rng.random() < flow["overview"]:
            names = [p.name for p in self.scenario.products]
            listing = ", ".join(names[:-1]) + " and " + names[-1] if len(names) > 1 else names[0]
            self._pair(
                conv,
                (
                    self.pick(conv, "overview", "customer"),
                    {},
                    "overview",
                    "opening",
                    {"ambiguous": False, "needs": {"acts": ["overview"]}},
                ),
                (
                    self.pick(conv, "overview", "agent"),
                    {"products": listing},
                    "overview",
                    "opening",
                    {"carries": {"act": "overview"}},
                ),
            )
        low, high = flow["products"]
        count = min(len(self.scenario.products), rng.randint(low, high))
        for product in rng.sample(self.scenario.products, count):
            self._discuss(conv, product)
        self._close(conv)

    def approach(self, conv, product) -> None:
        """The customer goes to ``product``'s display and the agent joins them (in a scenario with space)."""
        if self.has_space and product is not None and product.location:
            conv.customer_at = product.location
        if self.has_space:
            conv.agent_at = (
                conv.customer_at
                if conv.customer_at != self.scenario.locations.get("door")
                else self.scenario.locations.get("middle", conv.agent_at)
            )

    def _browse(self, conv) -> bool:
        """The customer is just browsing: the agent leaves them. True if they then leave."""
        self._pair(
            conv,
            (
                self.pick(conv, "just_browsing", "customer"),
                {},
                "just_browsing",
                "opening",
                {"ambiguous": False, "needs": {"acts": ["just_browsing"]}},
            ),
            (
                self.pick(conv, "just_browsing", "agent"),
                {},
                "just_browsing",
                "opening",
                {"carries": {"act": "just_browsing"}},
            ),
        )
        conv.browsing = True
        if self.has_space:
            conv.agent_at = self.scenario.locations.get("counter")
        for product in conv.rng.sample(self.scenario.products, conv.rng.randint(1, len(self.scenario.products))):
            if self.has_space and product.location:
                conv.customer_at = product.location
            # browsing silently: the agent does not re-approach
            self._pair(
                conv,
                (None, {}, "examine", product.id, {"ambiguous": False, "needs": {"acts": ["yield"]}}),
                (None, {}, "yield", product.id, {"carries": {"act": "yield"}}),
            )
        if conv.rng.random() < 0.5:
            self._leave(conv)
            return True
        conv.browsing = False
        return False

    def _reveal(self, conv) -> None:
        ctype = conv.customer_type
        conv.memory.append(ctype.id)
        self._pair(
            conv,
            (
                conv.rng.choice(ctype.reveal),
                {},
                "reveal_type",
                "opening",
                {"ambiguous": False, "memory_setting": ctype.id, "needs": {"acts": ["acknowledge"]}},
            ),
            (
                self.pick(conv, "acknowledge", "agent"),
                {},
                "acknowledge",
                "opening",
                {"carries": {"act": "acknowledge"}},
            ),
        )

    def _ask_type(self, conv) -> None:
        """The customer waits; the agent asks what they are after; they answer by their disposition."""
        conv.asked_type = True
        self._pair(
            conv,
            (None, {}, "silent", "opening", {"ambiguous": False, "needs": {"acts": ["ask_type", "yield"]}}),
            (self.pick(conv, "ask_type", "agent"), {}, "ask_type", "opening", {"carries": {"act": "ask_type"}}),
        )
        self.answer_type(conv)

    def _asks_type_later(self, conv, customer) -> bool:
        """On a silence or a backchannel at a product, while the customer has not said what they are and has not
        been asked, the agent may ask then (``flow.ask_type_later``); the customer answers by their disposition.
        True if it asked."""
        later = self.flow["ask_type_later"]
        if not later or conv.asked_type or conv.memory or not conv.customer_type.reveal:
            return False  # no draw: scenarios without it generate as before
        if conv.rng.random() >= later:
            return False
        conv.asked_type = True
        text, values, intent, topic, gold = customer
        gold = {**gold, "needs": {**gold["needs"], "acts": [*gold["needs"]["acts"], "ask_type"]}}
        self._pair(
            conv,
            (text, values, intent, topic, gold),
            (self.pick(conv, "ask_type", "agent"), {}, "ask_type", topic, {"carries": {"act": "ask_type"}}),
        )
        self.answer_type(conv)
        return True

    def answer_type(self, conv) -> None:
        """The customer's answer to the agent's question, and the agent's acknowledgement."""
        disposition, rng = conv.disposition, conv.rng
        if disposition is None or rng.random() < disposition.answers:
            return self._reveal(conv)
        acknowledge = (
            self.pick(conv, "acknowledge", "agent"),
            {},
            "acknowledge",
            "opening",
            {"carries": {"act": "acknowledge"}},
        )
        needs = {"ambiguous": False, "needs": {"acts": ["acknowledge", "yield", "overview"]}}
        if rng.random() < disposition.silent:
            self._pair(conv, (None, {}, "silent", "opening", needs), acknowledge)
        else:
            self._pair(conv, (self.pick(conv, "not_sure", "customer"), {}, "not_sure", "opening", needs), acknowledge)

    def follow_ups(self, conv) -> float:
        """The mean number of follow-up questions per product for this customer."""
        scale = conv.disposition.questions if conv.disposition is not None else 1.0
        return self.flow["follow_ups"] * scale

    def silence_share(self, conv) -> float:
        d = conv.disposition
        return d.silence if d is not None and d.silence is not None else self.flow["silence"]

    def _discuss(self, conv, product) -> None:
        rng, flow = conv.rng, self.flow
        conv.product = product
        self.approach(conv, product)
        if rng.random() < flow["tell_me_about"]:
            self._introduce(conv, product)
        else:
            self._question(conv, product, ambiguous=False)
        # follow-ups: geometric with the scenario's mean
        mean = self.follow_ups(conv)
        keep = mean / (1.0 + mean)
        silence = self.silence_share(conv)
        while rng.random() < keep:
            draw = rng.random()
            if draw < flow["backchannel"]:
                customer = (
                    self.pick(conv, "backchannel", "customer"),
                    {},
                    "backchannel",
                    conv.product.id,
                    {"ambiguous": False, "needs": {"acts": ["anything_else", "introduce_feature", "yield"]}},
                )
                if self._asks_type_later(conv, customer):
                    continue
                self._pair(
                    conv,
                    customer,
                    (
                        self.pick(conv, "anything_else", "agent"),
                        {},
                        "anything_else",
                        conv.product.id,
                        {"carries": {"act": "anything_else"}},
                    ),
                )
            elif draw < flow["backchannel"] + silence:
                self._silence(conv)
            elif draw < flow["backchannel"] + silence + flow["more"]:
                self._more(conv)
            else:
                self._question(conv, conv.product, ambiguous=rng.random() < flow["ambiguous"])

    def _introduce(self, conv, product) -> None:
        summary_attr = next((a for a in self.scenario.attributes if isinstance(product.values.get(a.id), str)), None)
        summary = product.values[summary_attr.id] if summary_attr else ""
        self._pair(
            conv,
            (
                self.pick(conv, "tell_me_about", "customer"),
                {"product": conv.rng.choice(product.names)},
                "tell_me_about",
                product.id,
                {"ambiguous": False, "needs": {"product": product.id, "acts": ["introduce"]}},
            ),
            (
                self.pick(conv, "introduce", "agent"),
                {"product": product.name, "summary": summary},
                "introduce",
                product.id,
                {"carries": {"act": "introduce", "product": product.id}},
            ),
        )

    def choose_attribute(self, conv, product):
        """What the customer asks about next: an attribute not yet asked, the type's preferred ones likelier."""
        prefers = set(conv.customer_type.prefers)
        options = [a for a in self.scenario.attributes if (product.id, a.id) not in conv.asked] or list(
            self.scenario.attributes
        )
        weights = [self.flow["prefer_weight"] if a.id in prefers else 1.0 for a in options]
        return conv.rng.choices(options, weights=weights)[0]

    def _question(self, conv, product, *, ambiguous: bool) -> None:
        rng = conv.rng
        attribute = self.choose_attribute(conv, product)
        conv.asked.add((product.id, attribute.id))
        it = rng.choice(self.scenario.pronouns) if ambiguous else rng.choice(product.names)
        needs = {"product": product.id, "attribute": attribute.id}
        memory = self.memory_for(conv, attribute)
        if memory:
            needs["memory"] = memory
        self._pair(
            conv,
            (
                rng.choice(attribute.ask),
                {"it": it},
                f"ask_{attribute.id}",
                product.id,
                {"ambiguous": ambiguous, "needs": needs},
            ),
            self._answer(conv, product, attribute, "answer"),
        )

    def memory_for(self, conv, attribute):
        """The customer type an answer about ``attribute`` should speak to, once the type is known; else None."""
        ctype = conv.customer_type
        if ctype.id in conv.memory and attribute.id in ctype.prefers and ctype.memory_phrase:
            return ctype.id
        return None

    def _answer(self, conv, product, attribute, intent, templates=None):
        rng = conv.rng
        value = product.values.get(attribute.id)
        if templates is None:
            templates = attribute.answer_no if value is False and attribute.answer_no else attribute.answer
        template = rng.choice(templates)
        carries = {"act": intent, "product": product.id, "attribute": attribute.id}
        memory = self.memory_for(conv, attribute) if value is not False else None
        if memory:
            template = template.rstrip(".!") + " " + rng.choice(conv.customer_type.memory_phrase)
            carries["memory"] = memory
        values = {"value": value if isinstance(value, str) else "", "product": product.name, "it": product.name}
        return (template, values, intent if not memory else f"{intent}_with_memory", product.id, {"carries": carries})

    def _silence(self, conv) -> None:
        """The customer says nothing; the agent introduces a feature not yet introduced."""
        product = conv.product
        fresh = [
            a
            for a in self.scenario.attributes
            if a.introduce
            and product.values.get(a.id) not in (False, None)
            and (product.id, a.id) not in conv.introduced
            and (product.id, a.id) not in conv.asked
        ]
        customer = (
            None,
            {},
            "silent",
            product.id,
            {"ambiguous": False, "needs": {"acts": ["introduce_feature", "yield"]}},
        )
        if not conv.browsing and self._asks_type_later(conv, customer):
            return
        if conv.browsing or not fresh:
            self._pair(conv, customer, (None, {}, "yield", product.id, {"carries": {"act": "yield"}}))
            return
        attribute = conv.rng.choice(fresh)
        conv.introduced.add((product.id, attribute.id))
        self._pair(conv, customer, self._answer(conv, product, attribute, "introduce_feature", attribute.introduce))

    def _more(self, conv) -> None:
        """'Do you have one with more X?' -> the agent points to the product that has it."""
        rng = conv.rng
        candidates = [a for a in self.scenario.attributes if a.more and a.most]
        if not candidates:
            return self._question(conv, conv.product, ambiguous=True)
        attribute = rng.choice(candidates)
        better = [
            p
            for p in self.scenario.products
            if p.id != conv.product.id and p.values.get(attribute.id) not in (False, None)
        ]
        if not better:
            return self._question(conv, conv.product, ambiguous=True)
        target = rng.choice(better)
        self.say(
            conv,
            "customer",
            rng.choice(attribute.more),
            {"it": rng.choice(self.scenario.pronouns)},
            f"more_{attribute.id}",
            conv.product.id,
            ambiguous=True,
            needs={"product": target.id, "attribute": attribute.id},
        )
        conv.product = target
        self.approach(conv, target)
        self.say(
            conv,
            "agent",
            rng.choice(attribute.most),
            {"product": target.name, "it": target.name},
            f"most_{attribute.id}",
            target.id,
            carries={"act": "most", "product": target.id, "attribute": attribute.id},
        )

    def _close(self, conv) -> None:
        rng = conv.rng
        if rng.random() < self.flow["decide"] and conv.product is not None:
            product = conv.product
            self._pair(
                conv,
                (
                    self.pick(conv, "decide", "customer"),
                    {"product": rng.choice(product.names)},
                    "decide",
                    "closing",
                    {"ambiguous": False, "chosen": product.id, "needs": {"acts": ["decide"]}},
                ),
                (
                    self.pick(conv, "decide", "agent"),
                    {"product": product.name},
                    "decide",
                    "closing",
                    {"carries": {"act": "decide"}},
                ),
            )
        else:
            self._pair(
                conv,
                (
                    self.pick(conv, "think_over", "customer"),
                    {},
                    "think_over",
                    "closing",
                    {"ambiguous": False, "needs": {"acts": ["think_over"]}},
                ),
                (
                    self.pick(conv, "think_over", "agent"),
                    {},
                    "think_over",
                    "closing",
                    {"carries": {"act": "think_over"}},
                ),
            )
        self._pair(
            conv,
            (
                self.pick(conv, "goodbye", "customer"),
                {},
                "goodbye",
                "closing",
                {"ambiguous": False, "needs": {"acts": ["goodbye"]}},
            ),
            (self.pick(conv, "goodbye", "agent"), {}, "goodbye", "closing", {"carries": {"act": "goodbye"}}),
        )
        if self.has_space:
            self._leave(conv)

    def _leave(self, conv) -> None:
        conv.customer_at = self.scenario.locations.get("door")
        conv.agent_at = self.scenario.locations.get("counter")
        self._pair(
            conv,
            (None, {}, "leave", "closing", {"ambiguous": False, "needs": {"acts": ["yield"]}}),
            (None, {}, "yield", "closing", {"carries": {"act": "yield"}}),
        )


def simulate(scenario: Scenario, n: int, *, seed: int = 0, wer: float | None = None) -> Iterator[Interaction]:
    """``n`` interactions of ``scenario``, lazily."""
    return Simulator(scenario, seed=seed, wer=wer).interactions(n)
