"""Offline evaluation: the judge, the fold split, and every condition on a trivial corpus."""

import json

import pytest
from helpers import cuecard, fixture

from cuecard.compiler.params import CompileParams
from cuecard.corpus.model import strip_gold
from cuecard.corpus.readers import write_corpus
from cuecard.evaluation.folds import group_folds, interaction_folds
from cuecard.evaluation.judge import SILENT, ActionInformation, Information, is_correct
from cuecard.evaluation.offline import ERRORS, SUBSETS, evaluate, write_chart
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import Simulator

LONDON_PRICE = {"product": "london", "attribute": "price"}


@pytest.mark.parametrize(
    "needs, answer, right",
    [
        (LONDON_PRICE, Information("answer", "london", "price"), True),
        (LONDON_PRICE, Information("answer_with_memory", "london", "price"), True),  # memory is not judged here
        (LONDON_PRICE, Information("answer", "desert", "price"), False),  # the right attribute of the wrong package
        (LONDON_PRICE, Information("answer", "london", "duration"), False),
        (LONDON_PRICE, Information("anything_else"), False),
        (LONDON_PRICE, None, False),
        ({"acts": ["greet"]}, Information("greet"), True),
        ({"acts": ["greet"]}, Information("goodbye"), False),
        ({"acts": ["anything_else", "yield"]}, None, True),  # saying nothing is a yield
        ({"acts": ["anything_else", "yield"]}, SILENT, True),
        ({"product": "london", "acts": ["introduce"]}, Information("introduce", "london"), True),
        ({"product": "london", "acts": ["introduce"]}, Information("introduce", "antarctica"), False),
    ],
)
def test_judge_on_hand_made_cases(needs, answer, right):
    assert is_correct(needs, answer) is right


def test_an_action_carries_the_majority_of_its_training_utterances():
    gold = lambda product: {"carries": {"act": "answer", "product": product, "attribute": "price"}}  # noqa: E731
    info = ActionInformation.from_members(
        [
            ("it_costs", gold("london")),
            ("it_costs", gold("london")),
            ("it_costs", gold("desert")),
            ("hello", {"carries": {"act": "greet"}}),
            ("noise", {}),
        ]
    )
    assert info.of("it_costs") == Information("answer", "london", "price")
    assert info.of("it_costs-at-desk") == info.of("it_costs")  # located actions carry what their speech does
    assert info.of("hello") == Information("greet")
    assert info.of("wait") == SILENT and info.of(None) == SILENT
    assert not is_correct({"acts": ["greet"]}, info.of("never_seen"))


@pytest.mark.parametrize("n, k", [(10, 3), (192, 10), (7, "loo")])
def test_folds_partition_the_interactions(n, k):
    folds = interaction_folds(n, k, seed=1)
    assert len(folds) == (n if k == "loo" else k)
    tested = [i for _, test in folds for i in test]
    assert sorted(tested) == list(range(n))  # every interaction is tested exactly once
    for train, test in folds:
        assert not set(train) & set(test) and sorted(train + test) == list(range(n))
    assert max(len(t) for _, t in folds) - min(len(t) for _, t in folds) <= 1
    assert interaction_folds(n, k, seed=1) == folds


def test_group_folds_hold_out_whole_groups():
    groups = [f"task{i % 7}" for i in range(40)]
    folds = group_folds(groups, 3, seed=2)
    assert sorted(i for _, test in folds for i in test) == list(range(40))
    for train, test in folds:
        assert {groups[i] for i in train}.isdisjoint({groups[i] for i in test}) and test
    assert group_folds(groups, 3, seed=2) == folds
    with pytest.raises(ValueError, match="at least 8 groups"):
        group_folds(groups, 8)


@pytest.mark.parametrize("n, k", [(5, 10), (10, 1), (10, "two"), (10, True)])
def test_bad_fold_counts_are_refused(n, k):
    with pytest.raises(ValueError, match="folds"):
        interaction_folds(n, k)


@pytest.fixture(scope="module")
def trivial():
    """Bike rental without recognition errors: every condition should answer plain questions right."""
    scenario = load_scenario(fixture("scenarios", "bike_rental.yaml"))
    interactions = list(Simulator(scenario, seed=0, wer=0.0).interactions(60))
    return interactions, evaluate(interactions, folds=3)


def test_each_condition_learns_a_trivial_corpus(trivial):
    _, result = trivial
    counts = result.counts()
    learners = {"nearest-neighbour", "without-state", "nmf-topic", "rnn", "lstm", "proposed", "oracle-topic"}
    assert set(counts) == learners | {"most-frequent"}
    judged = {c: by["all"][1] for c, by in counts.items()}
    assert len(set(judged.values())) == 1 and judged["proposed"] > 300  # every condition answers the same turns
    # saying one thing to everyone gets only the turns that need that thing: every learner does far better
    floor = counts["most-frequent"]["all"][0] / judged["proposed"]
    assert 0 < floor < 0.5
    for condition in learners:
        by = counts[condition]
        ok, n = by["unambiguous"]
        assert ok / n >= 0.85, (condition, ok, n)
        assert by["ambiguous"][1] + by["unambiguous"][1] == by["all"][1]
    # handed the true topic, the rules must do better on ambiguous turns than with no topic at all
    assert counts["oracle-topic"]["ambiguous"][0] > counts["without-state"]["ambiguous"][0]


def test_recurrent_networks_read_sparse_inputs_past_the_dense_limit(trivial, monkeypatch):
    """Past DENSE_LIMIT the same networks train on sparse inputs, a batch at a time, and learn the corpus as well."""
    import torch
    from torch import nn

    from cuecard.evaluation.conditions import recurrent
    from cuecard.runtime.vectorizer import UtteranceVectorizer

    texts = [["how much is it", "", "and the nile trip"], ["hello there", "what about egypt please"]]
    vectorizer = UtteranceVectorizer().fit([t for ts in texts for t in ts if t])
    x = torch.zeros((2, 3, vectorizer.n_features))
    for n, ts in enumerate(texts):
        x[n, : len(ts)] = torch.from_numpy(recurrent._dense(vectorizer, ts))
    for cell in (nn.RNN, nn.LSTM):
        net = recurrent._network(cell, vectorizer.n_features, 4)
        batch = torch.tensor([1, 0])
        dense = recurrent._DenseInputs(x).logits(net, batch)
        sparse = recurrent._SparseInputs(vectorizer, texts).logits(net, batch)
        torch.testing.assert_close(sparse, dense)
        # the sparse product's own backward: the same gradients as nn's dense one, for every weight
        target = torch.randn_like(dense)
        gradients = []
        for logits in (dense, sparse):
            net.zero_grad()
            (logits * target).sum().backward(retain_graph=True)
            gradients.append({name: p.grad.clone() for name, p in net.named_parameters()})
        for name, gradient in gradients[0].items():
            assert gradient.abs().sum() > 0, name
            torch.testing.assert_close(gradients[1][name], gradient, msg=name)
        # answering turn by turn from the n-grams alone (a silence included) gives the dense network's logits
        state, stepped = None, []
        for text in texts[0] + [""]:
            logits, state = net.step(*vectorizer.vector(text), state)
            stepped.append(logits)
        padded = torch.cat([x[:1], torch.zeros((1, 1, vectorizer.n_features))], dim=1)
        with torch.no_grad():
            torch.testing.assert_close(torch.stack(stepped), net(padded)[0][0])
    monkeypatch.setattr(recurrent, "DENSE_LIMIT", 0)
    interactions, dense_result = trivial
    counts = evaluate(interactions, folds=3, conditions=["rnn", "lstm"]).counts()
    for condition in ("rnn", "lstm"):
        ok, n = counts[condition]["unambiguous"]
        assert n == dense_result.counts()[condition]["unambiguous"][1] and ok / n >= 0.85, (condition, ok, n)


def test_proposed_with_its_memory_plugin_rescores_the_rules_candidates(trivial):
    """Named (never by default), proposed-memory trains a memory GRU per fold and answers through its scores."""
    from cuecard.evaluation.conditions.proposed_memory import ProposedMemory
    from cuecard.evaluation.offline import fold_training

    interactions, result = trivial
    counts = evaluate(interactions, folds=3, conditions=["proposed-memory"]).counts()["proposed-memory"]
    plain = result.counts()["proposed"]
    assert counts["all"][1] == plain["all"][1]
    ok, n = counts["unambiguous"]
    assert ok / n >= 0.85, (ok, n)
    training = fold_training(interactions[:40], CompileParams())
    responder = ProposedMemory().fit(training)
    responder.reset()
    turn = interactions[40].turns[0]
    responder.respond(turn.text, turn.location, None)
    candidates = responder.last_trace.candidates
    assert len(candidates) > 1  # the fold was compiled with alternatives for the plugin to choose among
    assert all([kind for kind, _ in c.plugin_scores] == ["memory-gru"] for c in candidates)


def test_chi_squared_against_proposed(trivial):
    _, result = trivial
    tests = result.versus()
    others = {"most-frequent", "nearest-neighbour", "without-state", "nmf-topic", "rnn", "lstm", "oracle-topic"}
    assert set(tests) == others
    for by in tests.values():
        assert set(by) == set(SUBSETS) and all(0.0 <= p <= 1.0 for _, p in by.values())


def test_eval_cli_json_and_errors(tmp_path, trivial):
    interactions, _ = trivial
    path = tmp_path / "bikes.jsonl"
    write_corpus(interactions[:30], path)
    chart = tmp_path / "chart.png"
    result = cuecard(
        "eval",
        str(path),
        "--folds",
        "2",
        "--conditions",
        "nearest-neighbour,proposed",
        "--json",
        "--no-progress",
        "--chart",
        str(chart),
        timeout=300,
    )
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["folds"] == 2 and set(report["counts"]) == {"nearest-neighbour", "proposed"}
    assert "topic_state_accuracy" in report["proposed"] and chart.exists()
    bad = cuecard("eval", str(path), "--conditions", "telepathy", "--no-progress")
    assert bad.returncode == 1 and "unknown condition(s) telepathy" in bad.stderr
    write_corpus([strip_gold(i) for i in interactions[:12]], tmp_path / "nogold.jsonl")
    nogold = cuecard("eval", str(tmp_path / "nogold.jsonl"), "--folds", "2", "--no-progress")
    assert nogold.returncode == 1 and "no gold labels" in nogold.stderr
    # each fold compiles with the compile's own options
    tuned = cuecard("eval", str(path), "--folds", "2", "--conditions", "proposed", "--after-rules", "--json",
                    "--no-progress", timeout=300)  # fmt: skip
    assert tuned.returncode == 0, tuned.stderr
    out_of_range = cuecard("eval", str(path), "--theta3", "1.5", "--no-progress")
    assert out_of_range.returncode != 0 and "theta3" in out_of_range.stderr


def test_proposed_diagnostics_account_for_every_error(trivial, tmp_path):
    _, result = trivial
    found = result.diagnostics()
    wrong = sum(1 for j in result.judgements if j.condition == "proposed" and not j.correct)
    assert set(found["errors"]) == set(ERRORS) and sum(found["errors"].values()) == wrong
    assert 0.0 <= found["topic_state_accuracy"] <= 1.0 and 0.5 <= found["matching_accuracy"] <= 1.0
    assert found["errors"]["ASR noise"] == 0  # the trivial corpus has no recognition errors
    chart = tmp_path / "out" / "chart.png"
    write_chart(result, str(chart))
    assert chart.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and [p.name for p in chart.parent.iterdir()] == ["chart.png"]


def test_proposed_follows_the_recorded_agent(trivial):
    from cuecard.evaluation.conditions.proposed import Proposed
    from cuecard.evaluation.offline import fold_training

    interactions, _ = trivial
    training = fold_training(interactions[:40], CompileParams())
    chat = Proposed().fit(training)
    interpreter = chat.session.interpreter
    trigger, topic = next(iter(interpreter.agent_topic.items()))
    chat.reset()
    chat.heard_agent(
        interpreter.ruleset.action(trigger).says, None
    )  # the recorded agent said the trigger's typical line
    assert chat.session.state.topic == topic and chat.session.state.previous_agent_action == trigger
    chat.heard_agent("zzz qqq", None)  # like nothing the agent says: no change
    assert chat.session.state.topic == topic


def test_the_heard_ceiling_counts_intelligible_turns_and_guesses_the_rest():
    from cuecard.corpus.turn_taking import normalise_turns
    from cuecard.evaluation.memory_eval import NONSENSE, heard_ceiling

    interactions = list(Simulator(load_scenario("camera-shop"), seed=3).interactions(60))
    judged = intelligible = silent_will_do = 0
    for inter in interactions:
        turns = normalise_turns(inter).turns
        for k in range(0, len(turns) - 1, 2):
            gold = turns[k].gold or {}
            if gold.get("needs") is None:
                continue
            judged += 1
            if gold.get("asr") != NONSENSE:
                intelligible += 1
            elif "yield" in (gold["needs"].get("acts") or ()) and not (turns[k + 1].gold or {}).get("carries", {}).get(
                "memory"
            ):
                silent_will_do += 1  # with nothing to guess from, the ceiling says nothing, which a yield allows
    assert 0 < intelligible < judged  # the camera shop's recogniser makes nonsense of some turns
    blind = heard_ceiling([], interactions)
    assert blind.total["overall"] == judged
    assert blind.correct["overall"] == intelligible + silent_will_do
    # guessing from the same interactions' contexts gets some of the nonsense turns right, and never fewer
    informed = heard_ceiling(interactions, interactions)
    assert blind.correct["overall"] < informed.correct["overall"] < judged


def test_a_held_out_customer_may_stand_where_no_training_customer_stood():
    """The runtime refuses an unknown location (a typo in chat); the evaluation answers the turn regardless."""
    from cuecard.evaluation.conditions.proposed import Proposed
    from cuecard.evaluation.offline import fold_training
    from cuecard.runtime.errors import RuntimeStateError
    from cuecard.runtime.interpreter import Turn

    interactions = list(Simulator(load_scenario("camera-shop"), seed=0).interactions(40))
    chat = Proposed().fit(fold_training(interactions, CompileParams()))
    interpreter = chat.session.interpreter
    assert interpreter.ruleset.locations and "loading_dock" not in interpreter.ruleset.locations
    with pytest.raises(RuntimeStateError, match="unknown location"):
        interpreter.step(interpreter.initial_state(), Turn("hello", "loading_dock"))
    chat.reset()
    assert chat.respond("hello", "loading_dock", None) is not None
