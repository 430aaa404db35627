"""Probe dialogues: written from a scenario, judged by what the reply says, run against any rule set."""

import pytest
import yaml
from helpers import cuecard, fixture

from cuecard.runtime.conversation_tests import load_tests, run_tests
from cuecard.runtime.interpreter import Interpreter
from cuecard.runtime.loader import loads
from cuecard.simulation.probes import probe_dialogues, write_probes
from cuecard.simulation.scenario import load_scenario

# a hand-written rule set of the bike rental fixture, with the scenario's own words in its answers
BIKES = """
cuecard: 1
name: bikes
topics:
  city: {actions: [city_intro]}
  ebike: {actions: [ebike_intro]}
actions:
  hi: {role: customer, says: hi}
  tell_city: {role: customer, says: tell me about the city bike, examples: [tell me about the blue city bike]}
  tell_ebike: {role: customer, says: tell me about the e-bike, examples: [tell me about the electric bike]}
  how_much: {role: customer, says: how much is it, examples: [what does it cost per day]}
  gears: {role: customer, says: how many gears does it have}
  electric: {role: customer, says: is it electric}
  hello: {role: agent, says: hello what can i do for you}
  city_intro: {role: agent, says: the city bike is our best seller}
  ebike_intro: {role: agent, says: the e-bike is our best seller}
  city_price: {role: agent, says: ten euros a day}
  ebike_price: {role: agent, says: it is thirty euros a day}
  city_gears: {role: agent, says: it has three gears}
  ebike_gears: {role: agent, says: it has seven gears}
  motor: {role: agent, says: yes it has a motor}
  pedal: {role: agent, says: no it is pedal only}
rules:
  - IF customer tell_city THEN topic city
  - IF customer tell_ebike THEN topic ebike
  - IF customer hi THEN say hello
  - IF customer tell_city THEN say city_intro
  - IF customer tell_ebike THEN say ebike_intro
  - IF customer how_much THEN say city_price
  - IF customer how_much, topic ebike THEN say ebike_price
  - IF customer gears THEN say city_gears
  - IF customer gears, topic ebike THEN say ebike_gears
  - IF customer electric THEN say pedal
  - IF customer electric, topic ebike THEN say motor
"""


@pytest.fixture(scope="module")
def bikes():
    return load_scenario(fixture("scenarios", "bike_rental.yaml"))


def test_every_product_and_attribute_is_probed_single_and_after_a_switch(bikes):
    dialogues = probe_dialogues(bikes)
    kinds = {(d["name"].split()[0], d["name"].split()[-2]) for d in dialogues}
    assert kinds == {(k, a) for k in ("single", "switch") for a in ("price", "gears", "electric")}
    assert len(dialogues) == 2 * 3 * 4  # products x attributes x (2 single + 2 switch)
    for d in dialogues:
        question = d["turns"][-1]
        assert "expect" in question and all("expect" not in t for t in d["turns"][:-1])
        assert question["expect"]["says"] not in question["expect"]["not"]
        assert not any(
            name in question["customer"] for p in bikes.products for name in p.names
        )  # it does not say which
    electric = next(d for d in dialogues if d["name"] == "single ebike electric 1")["turns"][-1]["expect"]
    assert electric == {"says": "has a motor", "not": ["is pedal only"]}  # a yes/no feature: what the answers share
    assert probe_dialogues(bikes) == dialogues  # deterministic


def test_probes_pass_on_a_rule_set_that_answers_by_product_and_fail_without_topics(bikes, tmp_path):
    path = tmp_path / "bikes.tests.yaml"
    assert write_probes(bikes, str(path)) == 24
    dialogues = load_tests(str(path))
    assert run_tests(Interpreter(loads(BIKES)), dialogues).ok
    no_topics = yaml.safe_load(BIKES)
    no_topics["rules"] = [r for r in no_topics["rules"] if "topic" not in r]
    report = run_tests(Interpreter(loads(yaml.safe_dump(no_topics))), dialogues)
    assert len(report.failures) == 12  # every e-bike question answered with the city bike's value
    failure = report.failures[0]
    assert "expected a reply saying" in failure.summary() and "got" in failure.summary() and failure.explanation


def test_simulate_probes_cli_writes_a_test_file_cuecard_test_runs(tmp_path):
    path = tmp_path / "probes.tests.yaml"
    result = cuecard("simulate", fixture("scenarios", "bike_rental.yaml"), "--probes", "-o", str(path))
    assert result.returncode == 0 and "wrote 24 probe dialogues" in result.stderr
    rules = tmp_path / "bikes.yaml"
    rules.write_text(BIKES)
    ran = cuecard("test", str(rules), str(path), "-q")
    assert ran.returncode == 0 and "24 passed, 0 failed" in ran.stdout


def test_a_says_expectation_must_be_well_formed(tmp_path):
    path = tmp_path / "t.tests.yaml"
    path.write_text("dialogues:\n  - turns:\n      - {customer: hi, expect: {says: [hello]}}\n")
    rules = tmp_path / "bikes.yaml"
    rules.write_text(BIKES)
    result = cuecard("test", str(rules), str(path))
    assert result.returncode == 1 and "t.tests.yaml:3:32: CC102" in result.stderr and "{says: TEXT" in result.stderr


@pytest.mark.parametrize("scenario_name", ["travel-agent", "camera-shop"])
def test_the_paraphrase_probes_ask_in_words_of_their_own(scenario_name):
    """Hand-written probes: each product and attribute asked, single and after a switch, none a template's line."""
    from helpers import ROOT

    folder = scenario_name.replace("-", "_")
    scenario = load_scenario(scenario_name)
    dialogues = load_tests(f"{ROOT}/examples/{folder}/paraphrase_probes.tests.yaml")
    expected = {}
    for d in probe_dialogues(scenario):
        kind, pair, attribute, _ = d["name"].split()
        expect = d["turns"][-1]["expect"]
        expected[(pair.split("->")[-1], attribute)] = (expect["says"], tuple(expect["not"]))
    kinds = {(d.name.split()[0], d.name.split()[1].split("->")[-1], d.name.split()[-1]) for d in dialogues}
    products = {p.id for p in scenario.products}
    attributes = {a for _, _, a in kinds}
    assert kinds == {(k, p, a) for k in ("single", "switch") for p in products for a in attributes}
    if scenario_name == "travel-agent":
        assert attributes == {a for _, a in expected}  # every attribute the scenario's own probes ask
    with open(f"{ROOT}/examples/scenarios/{folder}.yaml", encoding="utf-8") as fh:
        scenario_text = fh.read().lower()
    for d in dialogues:
        last, product, attribute = d.turns[-1], d.name.split()[1].split("->")[-1], d.name.split()[-1]
        assert (last.says, tuple(last.says_not)) == expected[(product, attribute)]  # the scenario's own values
        for turn in d.turns[1:]:
            assert turn.turn.text.lower() not in scenario_text, turn.turn.text
