"""Probe dialogues from a scenario: conversation tests that any rule set compiled from its domain should pass.

A probe asks about one attribute of one product without naming it ("how much
is it?"), after the product was introduced -- directly (*single*: hello,
"tell me about the sahara", the question) or after another product (*switch*:
hello, "tell me about london", "what about the sahara", the question).  The
reply is judged by what it says, not by an action id, so the tests run
against any rule set of the domain: it must contain the product's value for
the attribute and no other product's value.  For a yes/no feature the value
is the phrase every affirmative (or negative) answer of the scenario shares.

Probes are memory-free (no customer reveals what kind of customer they are)
and deterministic: phrasings, pronouns and names rotate through the
scenario's own lists.

>>> from cuecard.simulation.scenario import load_scenario
>>> dialogues = probe_dialogues(load_scenario("travel-agent"))
>>> len(dialogues), dialogues[0]["name"]
(72, 'single desert destination 1')
>>> dialogues[0]["turns"][-1]["customer"], dialogues[0]["turns"][-1]["expect"]["says"]
('where exactly is that', 'the sahara desert in morocco starting in marrakesh')
>>> dialogues[0]["turns"][-1]["expect"]["not"]
['central london in england', 'the antarctic peninsula sailing from ushuaia']
"""

from __future__ import annotations

import yaml

from cuecard.runtime.atomic_files import atomic_write_text
from cuecard.runtime.text import tokens

from .scenario import FIELD, Scenario, fill, load_scenario

SINGLE, SWITCH = 2, 2  # dialogues per product and attribute


def _common_phrase(templates) -> str:
    """The longest run of words every template says, never across a slot; '' if there is none.

    >>> _common_phrase(["yes {it} has a motor", "it has a motor"])
    'has a motor'
    """
    pieces = [[tokens(part) for part in FIELD.split(t)] for t in templates]
    if not pieces:
        return ""
    best: tuple = ()
    for words in pieces[0]:
        for i in range(len(words)):
            for j in range(len(words), i + len(best), -1):
                run = tuple(words[i:j])
                if all(any(_contains(part, run) for part in other) for other in pieces[1:]):
                    best = run
                    break
    return " ".join(best)


def _contains(words, run) -> bool:
    n = len(run)
    return any(tuple(words[k : k + n]) == run for k in range(len(words) - n + 1))


def _value_phrase(scenario: Scenario, attribute, value) -> str:
    """What a right answer says: the value's text, or for a yes/no feature the phrase its answers share."""
    if isinstance(value, str):
        return value
    if value is True:
        return _common_phrase(attribute.answer)
    return _common_phrase(attribute.answer_no) if attribute.answer_no else ""


def _expectation(scenario: Scenario, product, attribute) -> dict | None:
    says = _value_phrase(scenario, attribute, product.values.get(attribute.id))
    if not says:
        return None
    others = []
    for other in scenario.products:
        phrase = _value_phrase(scenario, attribute, other.values.get(attribute.id))
        if other.id != product.id and phrase and phrase != says and phrase not in others:
            others.append(phrase)
    if not others:
        return None  # every product has this value: the question is not ambiguous
    return {"says": says, "not": others}


def probe_dialogues(scenario: Scenario) -> list[dict]:
    """The probe dialogues of a scenario, as conversation-test data (see :mod:`cuecard.runtime.conversation_tests`)."""
    greetings = scenario.phrase_list("greet", "customer") or ("hello",)
    introductions = scenario.phrase_list("tell_me_about", "customer")
    pronouns = scenario.pronouns
    out, count = [], 0
    for product in scenario.products:
        others = [p for p in scenario.products if p.id != product.id]
        for attribute in scenario.attributes:
            expect = _expectation(scenario, product, attribute)
            if expect is None or not attribute.ask:
                continue
            for kind, repeats in (("single", SINGLE), ("switch", SWITCH if others else 0)):
                for k in range(repeats):
                    count += 1

                    def pick(options, shift=0, _n=count):
                        return options[(_n + shift) % len(options)]

                    turns = [{"customer": pick(greetings)}]
                    if kind == "switch":
                        before = others[k % len(others)]
                        turns.append(_turn(scenario, pick(introductions), before, pick(before.names, 1)))
                        switch_to = pick(introductions, 1)
                        turns.append(_turn(scenario, switch_to, product, pick(product.names, 2)))
                    else:
                        turns.append(_turn(scenario, pick(introductions), product, pick(product.names, k)))
                    question = {"customer": fill(pick(attribute.ask, k), {"it": pick(pronouns, k)})}
                    if product.location and scenario.locations:
                        question["at"] = product.location
                    question["expect"] = {"says": expect["says"], "not": list(expect["not"])}  # no YAML aliases
                    turns.append(question)
                    name = f"{kind} {product.id} {attribute.id} {k + 1}"
                    if kind == "switch":
                        name = f"switch {before.id}->{product.id} {attribute.id} {k + 1}"
                    out.append({"name": name, "turns": turns})
    return out


def _turn(scenario: Scenario, template: str, product, name: str) -> dict:
    turn = {"customer": fill(template, {"product": name})}
    if product.location and scenario.locations:
        turn["at"] = product.location
    return turn


def probes_text(scenario: Scenario) -> str:
    """The probe dialogues of a scenario as the text of a conversation-test file."""
    dialogues = probe_dialogues(scenario)
    head = (
        f"# Probe dialogues of the scenario {scenario.name!r}, written by `cuecard simulate --probes`.\n"
        "# Each asks about one attribute of one product without naming it; the reply must say that\n"
        "# product's value and no other product's.  Run them against any rule set of the domain:\n"
        "#   cuecard test RULES.yaml THIS_FILE\n"
    )
    return head + yaml.safe_dump(
        {"cuecard-tests": 1, "dialogues": dialogues}, sort_keys=False, allow_unicode=True, width=4096
    )


def write_probes(scenario: Scenario | str, path: str) -> int:
    """Write the probe dialogues of a scenario (or a scenario file or bundled name) as a conversation-test file.

    Returns how many dialogues were written.
    """
    if isinstance(scenario, str):
        scenario = load_scenario(scenario)
    atomic_write_text(path, probes_text(scenario))
    return len(probe_dialogues(scenario))
