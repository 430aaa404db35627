import json
import os
import re

import pytest
from helpers import fixture

from cuecard.corpus.model import interaction_to_record
from cuecard.corpus.stats import corpus_stats
from cuecard.runtime.errors import ScenarioError
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import Simulator, simulate


@pytest.fixture(scope="module")
def travel():
    return load_scenario("travel-agent")


def dumps(interactions):
    return [json.dumps(interaction_to_record(i), sort_keys=True) for i in interactions]


def test_deterministic_by_seed(travel):
    a = dumps(simulate(travel, 20, seed=7))
    assert a == dumps(simulate(travel, 20, seed=7))
    assert a != dumps(simulate(travel, 20, seed=8))
    # interaction i depends only on (seed, i): a longer run starts with the same interactions
    assert dumps(simulate(travel, 30, seed=7))[:20] == a
    assert dumps(Simulator(travel, seed=7).interactions(5, start=10)) == a[10:15]


@pytest.mark.parametrize("wer", [0.10, 0.23, 0.40])
def test_measured_wer_within_two_points(travel, wer):
    stats = corpus_stats(simulate(travel, 300, seed=3, wer=wer))
    assert abs(stats.word_error_rate - wer) <= 0.02, stats.word_error_rate


def test_no_noise_means_no_errors(travel):
    assert corpus_stats(simulate(travel, 20, seed=1, wer=0.0)).word_error_rate == 0.0


def test_ambiguous_turns_do_not_reveal_their_topic(travel):
    """Every ambiguous customer turn has a true topic that its words alone do not name."""
    names = {p.id: p.names for p in travel.products}
    name_words = {
        w
        for ns in names.values()
        for n in ns
        for w in n.split()
        if w not in {"the", "trip", "to", "package", "city", "break", "in", "boat"}
    }
    ambiguous = 0
    for interaction in simulate(travel, travel.interactions, seed=0):
        for turn in interaction.turns:
            gold = turn.gold
            if turn.speaker != "customer" or not gold.get("ambiguous"):
                continue
            ambiguous += 1
            assert gold["topic"] in names
            clean = gold.get("clean", turn.text)
            assert not set(re.findall(r"[a-z']+", clean)) & name_words, clean
    assert ambiguous > 300  # the default corpus has plenty of them


def test_gold_labels_on_every_turn(travel):
    for interaction in simulate(travel, 30, seed=2):
        assert interaction.gold["customer_type"] in {"budget_student", "adventurous", "undecided"}
        for turn in interaction.turns:
            assert {"intent", "topic"} <= set(turn.gold)
            assert ("needs" in turn.gold) == (turn.speaker == "customer")
            assert ("carries" in turn.gold) == (turn.speaker == "agent")


def test_memory_setting_and_memory_dependent_turns():
    shop = load_scenario("camera-shop")
    setting = dependent = 0
    for interaction in simulate(shop, 300, seed=4):
        revealed = None
        for turn in interaction.turns:
            if turn.gold.get("memory_setting"):
                revealed = turn.gold["memory_setting"]
                setting += 1
            memory = turn.gold.get("carries", {}).get("memory")
            if memory:
                assert memory == revealed == interaction.gold["customer_type"]
                dependent += 1
    assert setting > 100 and dependent > 50


def test_camera_shop_rules_of_chapter_2():
    shop = load_scenario("camera-shop")
    for interaction in simulate(shop, 400, seed=5):
        introduced, browsing = set(), False
        for turn in interaction.turns:
            gold = turn.gold
            if gold["intent"] == "just_browsing" and turn.speaker == "customer":
                browsing = True
            if turn.speaker == "agent" and gold["intent"].startswith("introduce_feature"):
                key = (gold["carries"]["product"], gold["carries"]["attribute"])
                assert key not in introduced  # features are not re-introduced
                introduced.add(key)
                assert not browsing  # a browsing customer is not approached
            if turn.speaker == "customer" and gold["intent"] not in ("examine", "just_browsing", "leave"):
                browsing = False
            assert turn.location in {"door", "counter", "middle", "nikon", "sony", "canon"}


def test_third_scenario_needs_no_code():
    bikes = load_scenario(fixture("scenarios", "bike_rental.yaml"))
    interactions = list(simulate(bikes, bikes.interactions, seed=1))
    assert len(interactions) == 30
    texts = " ".join(t.gold.get("clean", t.text or "") for i in interactions for t in i.turns)
    assert "pedal only" in texts or "has a motor" in texts
    assert abs(corpus_stats(interactions).word_error_rate - 0.15) < 0.05


def test_scenario_errors_have_positions(tmp_path):
    text = open(fixture("scenarios", "bike_rental.yaml"), encoding="utf-8").read()
    bad = text.replace('ask: ["is {it} electric"]', 'ask: ["is {thing} electric"]').replace(
        "prefers: [price]", "prefers: [colour]"
    )
    path = tmp_path / "bad.yaml"
    path.write_text(bad)
    with pytest.raises(ScenarioError) as info:
        load_scenario(str(path))
    found = {(d.span.line, d.message.split(" (")[0]) for d in info.value.diagnostics}
    assert (22, "unknown template field {thing}") in found
    assert (27, "customer type 'tourist' prefers unknown attribute 'colour'") in found


def test_unknown_scenario_name_lists_bundled_ones():
    with pytest.raises(ScenarioError, match="bundled: camera-shop, travel-agent"):
        load_scenario("pet-shop")


@pytest.mark.parametrize("name", ["travel_agent", "camera_shop"])
def test_bundled_samples_are_what_the_simulator_makes(tmp_path, name):
    """docs/corpora.md says the samples are `cuecard simulate NAME -n 50 --seed 1`."""
    from helpers import ROOT

    from cuecard.corpus.readers import write_corpus

    out = tmp_path / "sample.jsonl"
    write_corpus(simulate(load_scenario(name.replace("_", "-")), 50, seed=1), out)
    with open(os.path.join(ROOT, "examples", name, "corpus.jsonl"), "rb") as fh:
        assert out.read_bytes() == fh.read()
