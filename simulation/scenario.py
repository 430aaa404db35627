"""Scenario files: a simulated domain as data (``examples/scenarios/*.yaml``).

A scenario names the products (the topics of conversation) with their
attribute values, how each attribute is asked about and answered, the customer
types with what they reveal about themselves (memory-setting) and what the
agent then relates its answers to (memory-dependent), the phrasings of the
social acts, and the probabilities of the dialogue flow.  A new domain is a
new file; no code.  The format is ``grammars/scenario.schema.json``.

Templates are phrases with ``{field}`` slots filled by the simulator; the
fields a template may use are fixed per kind and checked at load (no Python
format strings: a scenario file is untrusted data).
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass, field

from cuecard.runtime.errors import Diagnostic, ScenarioError, Span
from cuecard.runtime.schema import validate
from cuecard.runtime.yamlsource import MAX_BYTES, decode, read_yaml

SCHEMA = "scenario.schema.json"
FIELD = re.compile(r"\{([a-z_]+)\}")

# The acts the simulator plays, the roles that speak them, and the fields their phrases may use.
ACTS = {
    "greet": ({"customer", "agent"}, set()),
    "acknowledge": ({"agent"}, set()),
    "overview": ({"customer", "agent"}, {"products"}),
    "tell_me_about": ({"customer"}, {"product"}),
    "introduce": ({"agent"}, {"product", "summary"}),
    "backchannel": ({"customer"}, set()),
    "anything_else": ({"agent"}, set()),
    "decide": ({"customer", "agent"}, {"product"}),
    "think_over": ({"customer", "agent"}, set()),
    "goodbye": ({"customer", "agent"}, set()),
    "just_browsing": ({"customer", "agent"}, set()),
    "not_understood": ({"agent"}, set()),
    "ask_type": ({"agent"}, set()),  # the agent asks what the customer is after ("what sort of pictures ...?")
    "not_sure": ({"customer"}, set()),  # a customer's answer to it that says nothing
}
ATTRIBUTE_FIELDS = {
    "ask": {"it"},
    "answer": {"value", "product", "it"},
    "answer_no": {"product", "it"},
    "introduce": {"value", "product", "it"},
    "more": {"it"},
    "most": {"product", "it"},
}
FLOW_DEFAULTS = {
    "greet": 0.9,
    "reveal_type": 0.5,
    "overview": 0.5,
    "products": (1, 3),
    "tell_me_about": 0.5,
    "follow_ups": 3.0,
    "ambiguous": 0.8,
    "prefer_weight": 3.0,
    "backchannel": 0.1,
    "silence": 0.0,
    "more": 0.0,
    "just_browsing": 0.0,
    "decide": 0.5,
    "ask_type": 0.0,
    "ask_type_later": 0.0,
}


@dataclass(frozen=True)
class Product:
    id: str
    names: tuple[str, ...]
    values: dict
    location: str | None = None

    @property
    def name(self) -> str:
        return self.names[0]


@dataclass(frozen=True)
class Attribute:
    id: str
    ask: tuple[str, ...]
    answer: tuple[str, ...]
    answer_no: tuple[str, ...] = ()
    introduce: tuple[str, ...] = ()
    more: tuple[str, ...] = ()
    most: tuple[str, ...] = ()


@dataclass(frozen=True)
class CustomerType:
    id: str
    weight: float = 1.0
    reveal: tuple[str, ...] = ()
    prefers: tuple[str, ...] = ()
    memory_phrase: tuple[str, ...] = ()


@dataclass(frozen=True)
class Disposition:
    """How a kind of customer takes part (thesis section 3.6.5's engaged and unengaged customers).

    ``questions`` scales the flow's follow-up questions; ``answers`` is the
    chance of saying what they are when the agent asks (else "not sure", or
    silence with chance ``silent``); ``silence`` replaces the flow's share of
    silent turns between questions.
    """

    id: str
    weight: float = 1.0
    questions: float = 1.0
    answers: float = 1.0
    silent: float = 0.0
    silence: float | None = None


@dataclass(frozen=True)
class Scenario:
    name: str
    products: tuple[Product, ...]
    attributes: tuple[Attribute, ...]
    customer_types: tuple[CustomerType, ...]
    phrases: dict  # act -> {role: tuple of phrases}
    flow: dict
    pronouns: tuple[str, ...] = ("it", "that", "that one")
    interactions: int = 100
    asr: dict = field(default_factory=dict)
    locations: dict = field(default_factory=dict)
    dispositions: tuple[Disposition, ...] = ()
    path: str | None = None

    def phrase_list(self, act: str, role: str) -> tuple[str, ...]:
        return self.phrases.get(act, {}).get(role, ())

    def product(self, product_id: str) -> Product:
        return next(p for p in self.products if p.id == product_id)


def bundled_scenarios_dir() -> str:
    """``examples/scenarios`` of the source tree this package runs from."""
    here = os.path.dirname(os.path.abspath(__file__))
    return os.path.join(os.path.dirname(here), "examples", "scenarios")


def resolve_scenario(name_or_path: str) -> str:
    """A scenario file from a path, or from a bundled name such as ``travel-agent``."""
    if os.path.isfile(name_or_path):
        return name_or_path
    stem = name_or_path.replace("-", "_")
    for folder in (os.path.join(os.getcwd(), "examples", "scenarios"), bundled_scenarios_dir()):
        candidate = os.path.join(folder, stem + ".yaml")
        if os.path.isfile(candidate):
            return candidate
    known = (
        sorted(n[:-5].replace("_", "-") for n in os.listdir(bundled_scenarios_dir()) if n.endswith(".yaml"))
        if os.path.isdir(bundled_scenarios_dir())
        else []
    )
    raise ScenarioError(
        [
            Diagnostic(
                Span(name_or_path, 1, 1),
                "CC101",
                f"no scenario file or bundled scenario {name_or_path!r}; bundled: {', '.join(known) or 'none'}",
            )
        ]
    )


def load_scenario(name_or_path: str) -> Scenario:
    """Load and check a scenario file; raise :class:`ScenarioError` listing every problem."""
    path = resolve_scenario(name_or_path)
    with open(path, "rb") as fh:
        raw = fh.read(MAX_BYTES + 1)
    text, diags = decode(path, raw)
    if text is None:
        raise ScenarioError(diags)
    doc = read_yaml(path, text)
    diags = list(doc.diagnostics)
    if not doc.fatal:
        if not isinstance(doc.data, dict):
            diags.append(Diagnostic(doc.span(()), "CC102", "a scenario is a YAML mapping"))
        else:
            diags.extend(validate(doc, SCHEMA))
    if diags:
        raise ScenarioError(diags, text)
    scenario = _build(doc.data, path)
    problems = _check(scenario, doc)
    if problems:
        raise ScenarioError(problems, text)
    return scenario


def _tuple(value) -> tuple:
    return tuple(value or ())


def _build(data: dict, path: str) -> Scenario:
    products = tuple(
        Product(pid, _tuple(p["names"]), dict(p["values"]), p.get("location")) for pid, p in data["products"].items()
    )
    attributes = tuple(
        Attribute(
            aid,
            _tuple(a["ask"]),
            _tuple(a["answer"]),
            _tuple(a.get("answer_no")),
            _tuple(a.get("introduce")),
            _tuple(a.get("more")),
            _tuple(a.get("most")),
        )
        for aid, a in data["attributes"].items()
    )
    types = tuple(
        CustomerType(
            tid,
            float(t.get("weight", 1.0)),
            _tuple(t.get("reveal")),
            _tuple(t.get("prefers")),
            _tuple(t.get("memory_phrase")),
        )
        for tid, t in (data.get("customer_types") or {"anyone": {}}).items()
    )
    phrases = {act: {role: _tuple(v) for role, v in roles.items()} for act, roles in data["phrases"].items()}
    flow = dict(FLOW_DEFAULTS)
    flow.update(data.get("flow") or {})
    flow["products"] = tuple(flow["products"])
    return Scenario(
        name=data["name"],
        products=products,
        attributes=attributes,
        customer_types=types,
        phrases=phrases,
        flow=flow,
        pronouns=_tuple(data.get("pronouns")) or ("it", "that", "that one"),
        interactions=int(data.get("interactions", 100)),
        asr=dict(data.get("asr") or {}),
        locations=dict(data.get("locations") or {}),
        dispositions=tuple(
            Disposition(
                did,
                float(d.get("weight", 1.0)),
                float(d.get("questions", 1.0)),
                float(d.get("answers", 1.0)),
                float(d.get("silent", 0.0)),
                float(d["silence"]) if "silence" in d else None,
            )
            for did, d in (data.get("dispositions") or {}).items()
        ),
        path=path,
    )


def _check(s: Scenario, doc) -> list[Diagnostic]:
    """What the schema cannot say: references, template fields, acts the flow needs."""
    out: list[Diagnostic] = []

    def err(path, message):
        out.append(Diagnostic(doc.span(path), "CC104", message))

    attribute_ids = {a.id for a in s.attributes}
    for product in s.products:
        for aid in product.values:
            if aid not in attribute_ids:
                err(
                    ("products", product.id, "values", aid),
                    f"product {product.id!r} has a value for unknown attribute {aid!r}",
                )
        for aid in attribute_ids - set(product.values):
            err(("products", product.id, "values"), f"product {product.id!r} has no value for attribute {aid!r}")
    for ctype in s.customer_types:
        for i, aid in enumerate(ctype.prefers):
            if aid not in attribute_ids:
                err(
                    ("customer_types", ctype.id, "prefers", i),
                    f"customer type {ctype.id!r} prefers unknown attribute {aid!r}",
                )
    for act, roles in s.phrases.items():
        if act not in ACTS:
            err(("phrases", act), f"unknown act {act!r} (known: {', '.join(sorted(ACTS))})")
            continue
        allowed_roles, fields = ACTS[act]
        for role, templates in roles.items():
            if role not in allowed_roles:
                err(("phrases", act, role), f"act {act!r} is not spoken by the {role}")
            out.extend(_check_templates(doc, ("phrases", act, role), templates, fields))
    for attribute in s.attributes:
        for kind, fields in ATTRIBUTE_FIELDS.items():
            out.extend(_check_templates(doc, ("attributes", attribute.id, kind), getattr(attribute, kind), fields))
    needed = [
        ("greet", "customer"),
        ("greet", "agent"),
        ("tell_me_about", "customer"),
        ("introduce", "agent"),
        ("goodbye", "customer"),
        ("goodbye", "agent"),
    ]
    if s.flow["overview"] > 0:
        needed += [("overview", "customer"), ("overview", "agent")]
    if s.flow["decide"] > 0:
        needed += [("decide", "customer"), ("decide", "agent")]
    if s.flow["decide"] < 1:
        needed += [("think_over", "customer"), ("think_over", "agent")]
    if s.flow["just_browsing"] > 0:
        needed += [("just_browsing", "customer"), ("just_browsing", "agent")]
    if s.flow["backchannel"] > 0:
        needed += [("backchannel", "customer"), ("anything_else", "agent")]
    asks = s.flow["ask_type"] > 0 or s.flow["ask_type_later"] > 0
    if s.flow["reveal_type"] > 0 or asks:
        needed += [("acknowledge", "agent")]
    if asks:
        needed += [("ask_type", "agent"), ("not_sure", "customer")]
    for act, role in needed:
        if not s.phrase_list(act, role):
            err(("phrases",), f"the flow needs phrases for act {act!r} spoken by the {role}")
    return out


def _check_templates(doc, path, templates, allowed) -> list[Diagnostic]:
    out = []
    for i, template in enumerate(templates):
        for name in FIELD.findall(template):
            if name not in allowed:
                hint = (
                    f" (allowed here: {', '.join('{' + f + '}' for f in sorted(allowed))})"
                    if allowed
                    else " (no fields allowed here)"
                )
                out.append(Diagnostic(doc.span(path + (i,)), "CC104", f"unknown template field {{{name}}}{hint}"))
    return out


def fill(template: str, values: dict) -> str:
    """Replace ``{field}`` slots; fields were checked at load."""
    return FIELD.sub(lambda m: str(values.get(m.group(1), m.group(0))), template)
