"""The curiosity plugin end to end: training, online adaptation, the utility, the files, refusing bad ones."""

import dataclasses
import hashlib
import json
import re

import numpy as np
import pytest
import yaml
from curiosity_toy import write_toy
from helpers import cuecard

from cuecard.compiler.curiosity import CuriosityParams
from cuecard.compiler.curiosity.plugin_file import train_curiosity_plugin
from cuecard.runtime.curiosity_plugin import CuriosityScorer, normalised_entropy, read_manifest
from cuecard.runtime.errors import PluginError
from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.loader import load
from cuecard.runtime.plugins import ObservedTurn

TOY = CuriosityParams(hidden=(32, 32, 32), epochs=200, patience=20, learning_rate=1e-2)
SCRIPT = ["hello", "not sure really", "okay", "is it light", "hello", "okay", "thanks bye"]


@pytest.fixture(scope="module")
def toy(tmp_path_factory):
    folder = tmp_path_factory.mktemp("toy")
    rules, corpus = write_toy(folder)
    trained = train_curiosity_plugin(str(rules), str(corpus), str(folder / "toy.curiosity.yaml"), TOY, attach=True)
    return folder, rules, corpus, trained


def _scorer(rules, **options):
    ruleset = load(str(rules))
    (plugin,) = ruleset.plugins
    plugin = dataclasses.replace(plugin, options=tuple(options.items()))
    scorer = CuriosityScorer(**options).fit(str(rules.parent / plugin.path), ruleset)
    return ruleset, plugin, scorer


def _turn(n, previous, text, action):
    return ObservedTurn(n, previous, text, action, None, None)


def test_adaptation_makes_the_observed_reaction_the_top_prediction_within_the_limit(toy):
    _, rules, *_ = toy
    _, _, scorer = _scorer(rules)
    start = scorer.start()
    after_hello = scorer.observe(start, _turn(1, None, "hello", "hello"))
    # before: to the question after a hello, the toy's customers answer 'dog' or 'not sure', never 'is it light'
    before = scorer.predict(after_hello, ("ask_type",))[0]
    light = scorer.manifest_.reactions.index("light")
    assert before.argmax() != light
    learned = scorer.observe(after_hello, _turn(2, "ask_type", "is it light", "light"))
    entry = learned.learned[-1]
    assert (entry.before, entry.agent, entry.reaction) == ("hello", "ask_type", "light")
    assert 1 <= entry.updates <= scorer.limit_ and entry.p_after > entry.p_before
    again = dataclasses.replace(learned, customer="hello")  # the same situation again, later in the conversation
    assert scorer.predict(again, ("ask_type",))[0].argmax() == light
    # the trained weights are untouched: the memory before the update still predicts as it did
    assert np.array_equal(scorer.predict(after_hello, ("ask_type",))[0], before)
    assert learned.layers is not start.layers and after_hello.layers.out[0] is start.layers.out[0]


def test_the_online_updates_stop_at_the_threshold_or_the_limit(toy):
    _, rules, *_ = toy
    _, _, scorer = _scorer(rules, l=2, th=0.0)
    memory = scorer.observe(scorer.start(), _turn(1, None, "hello", "hello"))
    memory = scorer.observe(memory, _turn(2, "ask_type", "is it light", "light"))
    assert memory.learned[-1].updates == 2  # th 0 is never reached: the limit stops it
    _, _, lenient = _scorer(rules, th=100.0)
    memory = lenient.observe(lenient.start(), _turn(1, None, "hello", "hello"))
    assert memory.learned[-1].updates == 0  # any loss is below th 100: nothing to learn


def test_curiosity_is_the_normalised_entropy_of_the_top_k_reactions():
    p = np.array([[0.25, 0.25, 0.25, 0.25, 0.0], [1.0, 0.0, 0.0, 0.0, 0.0], [0.5, 0.3, 0.1, 0.05, 0.05]])
    h = normalised_entropy(p, 4)
    assert h[0] == pytest.approx(1.0) and h[1] == pytest.approx(0.0)
    top = np.array([0.5, 0.3, 0.1, 0.05]) / 0.95
    assert h[2] == pytest.approx(-(top * np.log(top)).sum() / np.log(4))


def _choices(interpreter, script=SCRIPT):
    session = Session(interpreter)
    return [session.say(line).action for line in script]


def test_beta_zero_gives_exactly_the_rules_choice(toy):
    _, rules, *_ = toy
    ruleset, plugin, scorer = _scorer(rules, beta=0)
    with_plugin = _choices(Interpreter(ruleset, scorers=[(plugin, scorer)]))
    assert with_plugin == _choices(Interpreter(ruleset, scorers=[]))


def test_the_curious_robot_asks_then_learns_the_answer_and_explores_elsewhere(toy):
    """Figure 3.11's story on the toy: the uncertain question first; once this customer's answer is known, not."""
    _, rules, *_ = toy
    session = Session(Interpreter.from_file(str(rules)))
    first = session.say("hello")
    assert first.action == "ask_type"  # engaged or not: the reaction to the question is the least predictable
    session.say("not sure really")
    session.say("okay")
    again = session.say("hello")
    assert again.action != "ask_type"
    ask = next(c for c in again.trace.candidates if c.action == "ask_type")
    first_ask = next(c for c in first.trace.candidates if c.action == "ask_type")
    assert dict(ask.plugin_scores)["curiosity-mlp"] < dict(first_ask.plugin_scores)["curiosity-mlp"]
    # utility = (1 - beta) appropriateness + beta curiosity, over the rule's candidates
    for c in again.trace.candidates:
        assert c.score == pytest.approx(0.1 * c.probability + 0.9 * dict(c.plugin_scores)["curiosity-mlp"])


def test_only_the_top_k_candidates_are_explored(toy):
    _, rules, *_ = toy
    ruleset, plugin, scorer = _scorer(rules, k=2)
    decision = Session(Interpreter(ruleset, scorers=[(plugin, scorer)])).say("hello")
    assert sorted(c.action for c in decision.trace.candidates) == ["ask_type", "hi"]  # popular (0.15) is third


def test_the_same_seed_gives_the_same_weights_and_choices(toy, tmp_path):
    folder, rules, corpus, trained = toy
    quick = CuriosityParams(hidden=(16, 16, 16), epochs=3)
    runs = []
    for name, seed in (("a", 0), ("b", 0), ("c", 1)):
        target = tmp_path / name
        target.mkdir()
        (target / "toy.yaml").write_text(rules.read_text().split("plugins:")[0])
        result = train_curiosity_plugin(
            str(target / "toy.yaml"),
            str(corpus),
            str(target / "toy.curiosity.yaml"),
            dataclasses.replace(quick, seed=seed),
            attach=True,
        )
        runs.append((open(result.weights_path, "rb").read(), _choices(Interpreter.from_file(str(target / "toy.yaml")))))
    assert runs[0] == runs[1] and runs[0][0] != runs[2][0]


def test_training_never_reads_gold(toy, tmp_path):
    _, rules, corpus, _ = toy
    stripped = tmp_path / "stripped.jsonl"
    with open(corpus) as fh, open(stripped, "w") as out:
        for line in fh:
            record = json.loads(line)
            record.pop("gold", None)
            out.write(json.dumps(record) + "\n")
    quick = CuriosityParams(hidden=(16, 16, 16), epochs=3)
    one = train_curiosity_plugin(str(rules), str(corpus), str(tmp_path / "a.yaml"), quick)
    two = train_curiosity_plugin(str(rules), str(stripped), str(tmp_path / "b.yaml"), quick)
    assert open(one.weights_path, "rb").read() == open(two.weights_path, "rb").read()


def test_a_new_conversation_forgets_what_was_learned(toy):
    _, rules, *_ = toy
    interpreter = Interpreter.from_file(str(rules))
    session = Session(interpreter)
    fresh = [session.say(line).trace.candidates for line in SCRIPT[:4]]
    session.reset()
    assert [session.say(line).trace.candidates for line in SCRIPT[:4]] == fresh
    assert _choices(interpreter) == _choices(interpreter)  # and two sessions never share it


def test_the_manifest_round_trips_and_names_what_it_was_trained_against(toy):
    folder, rules, corpus, trained = toy
    manifest = read_manifest(trained.manifest_path)
    with open(trained.manifest_path) as fh:
        data = yaml.safe_load(fh)
    assert data == trained.manifest == manifest.data
    assert (manifest.beta, manifest.k, manifest.th, manifest.l) == (0.9, 5, 0.05, 10)
    assert manifest.reactions[-2:] == ("<silence>", "<unknown>")
    assert data["trained_against"]["corpus"]["sha256"] == hashlib.sha256(corpus.read_bytes()).hexdigest()
    assert data["weights"]["sha256"] == hashlib.sha256(open(trained.weights_path, "rb").read()).hexdigest()
    assert 0.0 <= data["metrics"]["top1"] <= data["metrics"]["top5"] <= 1.0
    (plugin,) = load(str(rules)).plugins
    assert plugin.kind == "curiosity-mlp" and plugin.path == "toy.curiosity.yaml"


def _copy(toy, tmp_path):
    folder, *_ = toy
    tmp_path.mkdir(parents=True, exist_ok=True)
    for name in ("toy.yaml", "toy.curiosity.yaml", "toy.curiosity.safetensors"):
        (tmp_path / name).write_bytes((folder / name).read_bytes())
    return tmp_path


def _reseal(folder):
    digest = hashlib.sha256((folder / "toy.curiosity.yaml").read_bytes()).hexdigest()
    rules = folder / "toy.yaml"
    rules.write_text(re.sub(r"sha256: [0-9a-f]{64}", f"sha256: {digest}", rules.read_text()))


def _refused(folder, *message):
    result = cuecard("chat", str(folder / "toy.yaml"), stdin="hello\n")
    assert result.returncode == 1
    assert "Traceback" not in result.stderr
    for part in message:
        assert part in result.stderr, result.stderr


def test_a_tampered_weights_file_is_refused(toy, tmp_path):
    folder = _copy(toy, tmp_path)
    weights = bytearray((folder / "toy.curiosity.safetensors").read_bytes())
    weights[-1] ^= 0xFF
    (folder / "toy.curiosity.safetensors").write_bytes(bytes(weights))
    _refused(folder, "toy.curiosity.safetensors", "fails its checksum")


def test_a_tampered_manifest_is_refused(toy, tmp_path):
    folder = _copy(toy, tmp_path)
    manifest = folder / "toy.curiosity.yaml"
    manifest.write_text(manifest.read_text().replace("beta: 0.9", "beta: 0.1"))
    _refused(folder, "toy.curiosity.yaml", "fails its checksum")


def test_a_manifest_for_other_actions_is_refused_and_linted(toy, tmp_path):
    folder = _copy(toy, tmp_path)
    manifest = folder / "toy.curiosity.yaml"
    manifest.write_text(manifest.read_text().replace("- ask_type\n", "- ask_budget\n"))
    _reseal(folder)
    _refused(folder, "no longer match", "ask_type", "ask_budget", "cuecard train curiosity")
    lint = cuecard("lint", str(folder / "toy.yaml"))
    assert lint.returncode == 1 and "CC604" in lint.stdout and "no longer match" in lint.stdout


def test_linting_a_folder_lints_the_rule_set_not_the_manifest_beside_it(toy, tmp_path):
    folder = _copy(toy, tmp_path)
    lint = cuecard("lint", str(folder))
    assert lint.returncode == 0, lint.stdout
    assert "curiosity.yaml" not in lint.stdout


def test_a_truncated_weights_file_or_manifest_is_refused(toy, tmp_path):
    folder = _copy(toy, tmp_path / "weights")
    weights = folder / "toy.curiosity.safetensors"
    weights.write_bytes(weights.read_bytes()[:100])
    manifest = folder / "toy.curiosity.yaml"
    digest = hashlib.sha256(weights.read_bytes()).hexdigest()
    manifest.write_text(
        re.sub(r"(weights:\n  file: \S+\n  sha256: )[0-9a-f]{64}", rf"\g<1>{digest}", manifest.read_text())
    )
    _reseal(folder)
    _refused(folder, "not a readable safetensors file")
    folder = _copy(toy, tmp_path / "manifest")
    manifest = folder / "toy.curiosity.yaml"
    manifest.write_text(manifest.read_text()[:300])
    _reseal(folder)
    _refused(folder, "toy.curiosity.yaml")


def test_a_bad_option_in_the_rule_set_is_refused(toy, tmp_path):
    folder = _copy(toy, tmp_path)
    rules = folder / "toy.yaml"
    rules.write_text(rules.read_text().replace("kind: curiosity-mlp,", "kind: curiosity-mlp, options: {beta: 2},"))
    _refused(folder, "option beta must be a number in [0.0, 1.0]")


def test_the_repl_explains_each_candidate_and_shows_what_was_learned(toy):
    _, rules, *_ = toy
    result = cuecard("chat", str(rules), stdin="hello\nnot sure really\n:why\n:curiosity\n:reset\n:curiosity\n")
    assert result.returncode == 0, result.stderr
    why, after_reset = result.stdout.split("(new conversation)")
    assert "curiosity-mlp 0." in why and "reactions 'okay'" in why  # per candidate: curiosity, the reactions
    assert "after 'hello' and 'what sort of pictures do you take', the customer did 'not sure really'" in why
    assert "has learned nothing about this customer yet" in after_reset
    plain = cuecard("chat", "rules/travel_agent.yaml", stdin=":curiosity\n")
    assert plain.returncode == 0 and "no curiosity plugin" in plain.stdout


def test_training_from_the_command_line(tmp_path):
    rules, corpus = write_toy(tmp_path, n=30)
    result = cuecard(
        "train", "curiosity", str(rules), str(corpus), "-o", str(tmp_path / "cli.curiosity.yaml"),
        "--hidden", "16,16,16", "--epochs", "2", "--beta", "0.5", "--attach",
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert "training curiosity" in result.stderr and "val_top1" in result.stderr  # the progress bar
    assert "top-5" in result.stdout and "beta 0.5" in result.stdout
    assert load(str(rules)).plugins[0].kind == "curiosity-mlp"
    bad = cuecard("train", "curiosity", str(rules), str(corpus), "-o", str(tmp_path / "x.yaml"), "--k", "1")
    assert bad.returncode == 1 and "k must be at least 2" in bad.stderr and "Traceback" not in bad.stderr


def test_an_unfitted_scorer_is_refused():
    with pytest.raises(PluginError, match="not fitted"):
        CuriosityScorer().start()


def test_the_evaluation_measures_adaptation_and_exploration_on_the_toy(toy):
    from cuecard.corpus.readers import read_corpus
    from cuecard.evaluation.curiosity_eval import adaptation_scores, exploration_rate, with_options

    _, rules, corpus, _ = toy
    interactions = list(read_corpus(str(corpus)))[:30]
    interpreter = Interpreter.from_file(str(rules))
    _, _, scorer = _scorer(rules)
    scores = adaptation_scores(scorer, interpreter.ruleset, interactions).summary(5)
    assert scores["turns"] == sum(len(i.turns) // 2 for i in interactions)
    # learning the interaction's own reactions can only make them likelier, and the robot surer of them
    assert scores["top1"]["after"] >= scores["top1"]["none"]
    assert scores["mean_curiosity"]["after"] < scores["mean_curiosity"]["none"]
    assert exploration_rate(with_options(interpreter, beta=0.0), interactions)["explored"] == 0
    assert exploration_rate(with_options(interpreter, beta=1.0), interactions)["explored"] > 0


def test_an_update_of_the_agent_column_only_changes_that_column(toy):
    _, rules, *_ = toy
    _, _, scorer = _scorer(rules, scope="agent", learning_rate=1.0)
    start = scorer.start()
    memory = scorer.observe(
        scorer.observe(start, _turn(1, None, "hello", "hello")), _turn(2, "ask_type", "is it light", "light")
    )
    assert memory.layers.out is start.layers.out and memory.layers.hidden == start.layers.hidden
    assert memory.layers.first[1] is start.layers.first[1]
    before, after = start.layers.first[0], memory.layers.first[0]  # by input: one row per input
    changed = np.flatnonzero(np.abs(after - before).sum(axis=1) > 0)
    agents = {scorer.agent_index_["ask_type"], scorer.agent_index_["<nothing>"]}  # the two turns' agent actions
    assert set(changed) <= agents and scorer.agent_index_["ask_type"] in set(changed)


def test_candidates_less_appropriate_than_min_probability_are_not_explored(toy):
    _, rules, *_ = toy
    ruleset, plugin, scorer = _scorer(rules, min_probability=0.2)
    decision = Session(Interpreter(ruleset, scorers=[(plugin, scorer)])).say("hello")
    assert sorted(c.action for c in decision.trace.candidates) == ["ask_type", "hi"]  # popular (0.15) is below 0.2
    with pytest.raises(PluginError, match="option scope must be one of all, agent"):
        CuriosityScorer(scope="everything").fit(scorer.manifest_.path, ruleset)


def test_candidates_less_appropriate_than_min_share_of_the_best_are_not_explored(toy):
    _, rules, *_ = toy
    # hello: hi 0.6, ask_type 0.25, popular 0.15; a third of the best is 0.2
    for share, kept in ((1 / 3, ["ask_type", "hi"]), (0.5, ["hi"]), (0.2, ["ask_type", "hi", "popular"])):
        ruleset, plugin, scorer = _scorer(rules, min_share=share)
        decision = Session(Interpreter(ruleset, scorers=[(plugin, scorer)])).say("hello")
        assert sorted(c.action for c in decision.trace.candidates) == kept, share
    with pytest.raises(PluginError, match=r"option min_share must be a number in \[0.0, 1.0\], not 1.5"):
        CuriosityScorer(min_share=1.5).fit(scorer.manifest_.path, ruleset)


def test_a_session_keeps_the_adapted_weights_of_the_last_turn_only(toy):
    _, rules, *_ = toy
    session = Session(Interpreter.from_file(str(rules)))
    for line in SCRIPT[:3]:
        session.say(line)
    assert [bool(d.trace.plugin_memory) for d in session.decisions] == [False, False, True]
    assert "reactions" in "\n".join(n for row in session.interpreter.candidate_notes(session.last.trace) for n in row)


def test_the_closed_loop_counts_questions_and_the_turns_a_question_fits():
    from cuecard.corpus.model import Interaction, Turn
    from cuecard.evaluation.curiosity_eval import closed_loop

    def pair(needs, act, text):
        return (
            Turn("customer", "okay", gold={"needs": {"acts": needs}}),
            Turn("agent", text, gold={"carries": {"act": act}}),
        )

    turns = (
        *pair(["greet", "ask_type"], "greet", "hello can i help you"),  # a question fitted; a greeting said
        *pair(["anything_else", "yield"], "anything_else", "anything else"),  # fitted and asked
        *pair(["acknowledge"], "ask_type", "what sort of pictures do you take"),  # asked out of turn
    )
    out = closed_loop([Interaction("a", turns)])
    assert out["questions_per_interaction"] == 2
    assert out["ask_type_per_interaction"] == 1
    assert out["question_turns_per_interaction"] == 2
    assert out["questions_in_turn_per_interaction"] == 1
    assert (out["replies"], out["appropriate"]) == (3, 2)
    assert out["unique_utterances_per_interaction"] == 3
