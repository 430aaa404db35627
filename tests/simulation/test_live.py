"""Customers who differ, an agent who asks, and the simulated live customer reacting to a robot in closed loop."""

import json
from collections import Counter

import pytest
from helpers import cuecard

from cuecard.corpus.model import interaction_to_record
from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.loader import loads
from cuecard.simulation.live import AgentReader, LiveCustomer
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

# a robot that greets by asking what the customer is after, and answers nothing else
ASKING_ROBOT = """cuecard: 1
name: asking-robot
actions:
  greet: {role: customer, says: hello, examples: [hello, hi, hi there, good afternoon, excuse me]}
  ask: {role: agent, says: what sort of pictures do you take}
  bye: {role: customer, says: thank you, examples: [thank you, thanks bye, thank you very much]}
  goodbye: {role: agent, says: thank you for coming}
rules:
  - IF customer greet THEN say ask
  - IF customer bye THEN say goodbye
"""


@pytest.fixture(scope="module")
def shop():
    return load_scenario("camera-shop")


def _after_question(interactions):
    """(disposition, the customer's intent) for every customer turn right after the agent asked the type."""
    out = []
    for inter in interactions:
        turns = inter.turns
        for prev, turn in zip(turns, turns[1:]):
            if prev.speaker == "agent" and (prev.gold or {}).get("intent") == "ask_type" and turn.speaker == "customer":
                out.append((inter.gold["disposition"], turn.gold["intent"]))
    return out


def test_the_camera_shop_declares_engaged_and_unengaged_customers_and_an_agent_who_asks(shop):
    interactions = list(simulate(shop, 400, seed=0))
    assert {i.gold["disposition"] for i in interactions} == {"engaged", "unengaged"}
    answers = _after_question(interactions)
    assert len(answers) > 20
    revealed = {d: sum(a == "reveal_type" for dd, a in answers if dd == d) / max(1, sum(dd == d for dd, _ in answers))
                for d in ("engaged", "unengaged")}  # fmt: skip
    assert revealed["engaged"] > 0.7 > 0.4 > revealed["unengaged"]
    assert {"not_sure", "silent"} & {a for d, a in answers if d == "unengaged"}
    per = Counter()
    for i in interactions:
        per[i.gold["disposition"]] += sum(
            t.speaker == "customer" and t.gold["intent"].startswith("ask_") for t in i.turns
        )
    assert per["engaged"] > 1.5 * per["unengaged"]  # engaged customers ask more


def test_the_agent_also_asks_later_at_a_camera_while_the_customer_has_not_said_what_they_are(shop):
    later = opening = 0
    for inter in simulate(shop, 400, seed=2):
        turns, asked, known = inter.turns, 0, False
        for i, turn in enumerate(turns):
            gold = turn.gold or {}
            if turn.speaker == "customer" and gold.get("memory_setting"):
                known = True
            if turn.speaker != "agent" or gold.get("intent") != "ask_type":
                continue
            asked += 1
            customer = turns[i - 1]
            assert not known  # never once the customer has said what they are ...
            if customer.gold["topic"] in {p.id for p in shop.products}:  # ... at a camera: on a silence or an "okay"
                later += 1
                assert customer.gold["intent"] in ("silent", "backchannel")
                assert "ask_type" in customer.gold["needs"]["acts"]  # and the question is then an answer that fits
            else:
                opening += 1
        assert asked <= 1  # and once per interaction
    assert later > 20 and opening > 20, (later, opening)


def test_the_reader_reads_the_scenarios_own_agent_turns_back(shop):
    reader = AgentReader(shop)
    clean = wrong = 0
    for inter in simulate(shop, 60, seed=1, wer=0.0):
        product = None
        for turn in inter.turns:
            gold = turn.gold or {}
            product = gold.get("topic") if gold.get("topic") in {p.id for p in shop.products} else product
            if turn.speaker != "agent" or not turn.text:
                continue
            carries = gold["carries"]
            at = {p.location: p.id for p in shop.products}.get(turn.location)
            got = reader.read(turn.text, at=at, discussing=product, asked=carries.get("attribute")).carries()
            clean += 1
            wrong += {k: got.get(k) for k in carries} != carries
    assert clean > 500 and wrong / clean < 0.01, (wrong, clean)


def _live(rules_text, n, seed=0):
    session = Session(Interpreter(loads(rules_text)))
    return list(LiveCustomer(load_scenario("camera-shop"), seed=seed).conversations(session, n))


def test_live_customers_answer_the_robots_question_by_their_disposition():
    conversations = _live(ASKING_ROBOT, 80)
    answers = _after_question(conversations)
    asked = sum(t.gold.get("action") == "ask" for c in conversations for t in c.turns)
    assert len(answers) == asked > 30  # every time the robot asked (a greeting lost to recognition noise: not)
    by = Counter(answers)
    assert by["engaged", "reveal_type"] > by["engaged", "not_sure"] + by["engaged", "silent"]
    assert by["unengaged", "reveal_type"] < by["unengaged", "not_sure"] + by["unengaged", "silent"]
    for c in conversations:  # a reveal sets the memory label from then on, as in the recorded corpus
        said = [t for t in c.turns if t.gold.get("intent") == "reveal_type"]
        if said:
            assert c.turns[-1].gold["memory"] == [c.gold["customer_type"]]


def test_live_conversations_end_and_carry_gold_for_the_judge():
    conversations = _live(ASKING_ROBOT, 20)
    for c in conversations:
        assert c.gold["live"] and c.gold["ended"] in ("left", "cut off")
        assert [t.speaker for t in c.turns] == ["customer", "agent"] * (len(c.turns) // 2)
        assert all("needs" in t.gold for t in c.turns if t.speaker == "customer")
        assert all("carries" in t.gold for t in c.turns if t.speaker == "agent")
    robot_goodbye = [c for c in conversations if any(t.gold.get("action") == "goodbye" for t in c.turns)]
    assert robot_goodbye and all(c.turns[-2].gold["intent"] == "leave" for c in robot_goodbye)


def test_live_conversations_are_deterministic_by_seed():
    def dumps(cs):
        return [json.dumps(interaction_to_record(c), sort_keys=True) for c in cs]

    one = dumps(_live(ASKING_ROBOT, 10))
    assert one == dumps(_live(ASKING_ROBOT, 10)) and one != dumps(_live(ASKING_ROBOT, 10, seed=1))


def test_simulate_live_from_the_command_line(tmp_path):
    rules = tmp_path / "robot.yaml"
    rules.write_text(ASKING_ROBOT)
    out = tmp_path / "live.jsonl"
    result = cuecard("simulate", "camera-shop", "-n", "5", "--live", str(rules), "-o", str(out), "--no-progress")
    assert result.returncode == 0, result.stderr
    records = [json.loads(line) for line in out.read_text().splitlines()]
    assert len(records) == 5 and all(r["gold"]["live"] for r in records)
    missing = cuecard("simulate", "camera-shop", "-n", "5", "--live", str(tmp_path / "no.yaml"), "-o", str(out))
    assert missing.returncode == 1 and "no.yaml" in missing.stderr and "Traceback" not in missing.stderr
