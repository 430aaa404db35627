"""The memory plugin end to end: training, the files it writes, loading them back, refusing bad ones."""

import hashlib
import json
import re

import pytest
import yaml
from helpers import cuecard
from memory_toy import write_toy

from cuecard.compiler.memory import MemoryParams
from cuecard.evaluation.memory_plugin_file import train_memory_plugin
from cuecard.runtime.errors import PluginError
from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.loader import load
from cuecard.runtime.memory_plugin import MemoryScorer, read_manifest

# sized so that the toy trains in seconds; the toy's answer needs many passes over its 80 interactions
TOY = {"dense": (32,), "gru_units": 16, "epochs": 300, "patience": 300, "learning_rate": 1e-2}


@pytest.fixture(scope="module")
def toy(tmp_path_factory):
    """The toy rule set with a trained GRU plugin attached, and a perceptron's manifest beside it."""
    folder = tmp_path_factory.mktemp("toy")
    rules, corpus = write_toy(folder)
    gru = train_memory_plugin(
        str(rules), str(corpus), str(folder / "toy.memory.yaml"), MemoryParams(**TOY), attach=True
    )
    perceptron = train_memory_plugin(
        str(rules),
        str(corpus),
        str(folder / "toy.perceptron.yaml"),
        MemoryParams(architecture="perceptron", **{k: v for k, v in TOY.items() if k != "gru_units"}),
    )
    return folder, rules, corpus, gru, perceptron


def _answers(interpreter):
    """What the agent says to 'is it light' three turns after each kind of customer said what they do."""
    session = Session(interpreter)
    out = {}
    for kind, first in (("travel", "i travel a lot"), ("night", "mostly night pictures")):
        session.reset()
        for line in ("hello", first, "okay", "i see"):
            session.say(line)
        out[kind] = session.say("is it light")
    return out


def test_the_gru_answers_from_what_was_said_three_turns_earlier(toy):
    _, rules, *_ = toy
    answers = _answers(Interpreter.from_file(str(rules)))
    assert answers["travel"].action == "light_travel"
    assert answers["night"].action == "light_night"
    scores = {c.action: dict(c.plugin_scores)["memory-gru"] for c in answers["night"].trace.candidates}
    assert scores["light_night"] == 1.0 and scores["light_travel"] < 1.0


def test_the_perceptron_cannot(toy):
    folder, rules, _, _, perceptron = toy
    ruleset = load(str(rules))
    scorer = MemoryScorer().fit(perceptron.manifest_path, ruleset)
    plugin = type("P", (), {"kind": "memory-gru", "weight": 1.0})()
    answers = _answers(Interpreter(ruleset, scorers=[(plugin, scorer)]))
    assert answers["travel"].action == answers["night"].action  # it only hears 'is it light'


def test_the_manifest_round_trips(toy):
    folder, rules, corpus, gru, _ = toy
    manifest = read_manifest(gru.manifest_path)
    with open(gru.manifest_path) as fh:
        data = yaml.safe_load(fh)
    assert data == gru.manifest == manifest.data
    assert manifest.actions == tuple(a.id for a in load(str(rules)).actions_of("agent"))
    assert data["trained_against"]["corpus"]["sha256"] == hashlib.sha256(corpus.read_bytes()).hexdigest()
    assert data["weights"]["sha256"] == hashlib.sha256(open(gru.weights_path, "rb").read()).hexdigest()
    assert {a["label"] for a in data["annotations"]} == {"night", "travel"}
    assert all(a["mi_bits"] > 0.3 for a in data["annotations"])
    assert 0.0 <= data["gates"]["binary_share_all_units"]["update"] <= 1.0


def test_the_rule_set_names_the_plugin_with_its_checksum(toy):
    folder, rules, _, gru, _ = toy
    (plugin,) = load(str(rules)).plugins
    assert plugin.kind == "memory-gru" and plugin.path == "toy.memory.yaml"
    assert plugin.sha256 == hashlib.sha256(open(gru.manifest_path, "rb").read()).hexdigest()
    assert (folder / "toy.yaml.bak").exists()


def test_the_same_seed_gives_the_same_weights(tmp_path):
    rules, corpus = write_toy(tmp_path, n=30)
    quick = MemoryParams(dense=(16,), gru_units=8, epochs=3)
    one = train_memory_plugin(str(rules), str(corpus), str(tmp_path / "a.yaml"), quick, annotations=False)
    two = train_memory_plugin(str(rules), str(corpus), str(tmp_path / "b.yaml"), quick, annotations=False)
    other = train_memory_plugin(
        str(rules),
        str(corpus),
        str(tmp_path / "c.yaml"),
        MemoryParams(**{**quick.__dict__, "seed": 1}),
        annotations=False,
    )
    weights = [open(r.weights_path, "rb").read() for r in (one, two, other)]
    assert weights[0] == weights[1] and weights[0] != weights[2]


def test_training_never_reads_gold(tmp_path):
    rules, corpus = write_toy(tmp_path, n=30)
    stripped = tmp_path / "stripped.jsonl"
    with open(corpus) as fh, open(stripped, "w") as out:
        for line in fh:
            record = json.loads(line)
            for turn in record["turns"]:
                turn.pop("gold", None)
            out.write(json.dumps(record) + "\n")
    quick = MemoryParams(dense=(16,), gru_units=8, epochs=3)
    with_gold = train_memory_plugin(str(rules), str(corpus), str(tmp_path / "a.yaml"), quick, annotations=False)
    without = train_memory_plugin(str(rules), str(stripped), str(tmp_path / "b.yaml"), quick, annotations=False)
    assert open(with_gold.weights_path, "rb").read() == open(without.weights_path, "rb").read()


def _copy(toy, tmp_path):
    """The toy's rule set and plugin files in a fresh folder, to spoil."""
    folder, rules, *_ = toy
    for name in ("toy.yaml", "toy.memory.yaml", "toy.memory.safetensors"):
        (tmp_path / name).write_bytes((folder / name).read_bytes())
    return tmp_path


def _reseal(folder):
    """Record the manifest's new sha256 in the rule set, as a careless edit would."""
    digest = hashlib.sha256((folder / "toy.memory.yaml").read_bytes()).hexdigest()
    rules = folder / "toy.yaml"
    rules.write_text(re.sub(r"sha256: [0-9a-f]{64}", f"sha256: {digest}", rules.read_text()))


def _refused(folder, *message):
    result = cuecard("chat", str(folder / "toy.yaml"), stdin="hello\n")
    assert result.returncode == 1
    assert "Traceback" not in result.stderr
    for part in message:
        assert part in result.stderr, result.stderr
    return result


def test_a_tampered_weights_file_is_refused(toy, tmp_path):
    folder = _copy(toy, tmp_path)
    weights = bytearray((folder / "toy.memory.safetensors").read_bytes())
    weights[-1] ^= 0xFF
    (folder / "toy.memory.safetensors").write_bytes(bytes(weights))
    _refused(folder, "toy.memory.safetensors", "fails its checksum")


def test_a_manifest_for_other_actions_is_refused_and_linted(toy, tmp_path):
    folder = _copy(toy, tmp_path)
    manifest = folder / "toy.memory.yaml"
    manifest.write_text(manifest.read_text().replace("- light_night\n", "- light_for_sports\n"))
    _reseal(folder)
    _refused(folder, "no longer match", "light_night", "light_for_sports", "cuecard train memory")
    lint = cuecard("lint", str(folder / "toy.yaml"))
    assert lint.returncode == 1 and "CC604" in lint.stdout and "no longer match" in lint.stdout


def test_linting_a_folder_lints_the_rule_set_not_the_plugin_manifests_beside_it(toy, tmp_path):
    folder = _copy(toy, tmp_path)
    lint = cuecard("lint", str(folder))
    assert lint.returncode == 0, lint.stdout
    assert "memory.yaml" not in lint.stdout and "perceptron.yaml" not in lint.stdout


def test_a_truncated_weights_file_is_refused(toy, tmp_path):
    folder = _copy(toy, tmp_path)
    weights = folder / "toy.memory.safetensors"
    weights.write_bytes(weights.read_bytes()[:100])
    manifest = folder / "toy.memory.yaml"
    digest = hashlib.sha256(weights.read_bytes()).hexdigest()
    manifest.write_text(
        re.sub(r"(weights:\n  file: \S+\n  sha256: )[0-9a-f]{64}", rf"\g<1>{digest}", manifest.read_text())
    )
    _reseal(folder)
    _refused(folder, "not a readable safetensors file")


def test_a_truncated_manifest_is_refused(toy, tmp_path):
    folder = _copy(toy, tmp_path)
    manifest = folder / "toy.memory.yaml"
    manifest.write_text(manifest.read_text()[:400])
    _reseal(folder)
    _refused(folder, "toy.memory.yaml")


def test_the_repl_shows_what_the_plugin_remembers(toy):
    _, rules, *_ = toy
    result = cuecard(
        "chat", str(rules), stdin="hello\ni travel a lot\nokay\ni see\nis it light\n:why\n:memory\n:reset\n:memory\n"
    )
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "light which makes it good for travel" in out
    assert "memory-gru 1.00" in out  # the plugin's score beside the rule's in :why
    why_to_memory = out.split("(new conversation)")
    assert "units:" in why_to_memory[0] and any(w in why_to_memory[0] for w in ("kept", "added to", "overwrote"))
    assert "remembers none of night, travel" in why_to_memory[1]  # :reset forgot it


def test_training_from_the_command_line(tmp_path):
    rules, corpus = write_toy(tmp_path, n=30)
    result = cuecard(
        "train",
        "memory",
        str(rules),
        str(corpus),
        "-o",
        str(tmp_path / "cli.memory.yaml"),
        "--dense",
        "16",
        "--gru-units",
        "8",
        "--epochs",
        "2",
        "--attach",
    )
    assert result.returncode == 0, result.stderr
    assert "training memory" in result.stderr and "val_acc" in result.stderr  # the progress bar
    assert "parameters" in result.stdout
    assert load(str(rules)).plugins[0].kind == "memory-gru"
    bad = cuecard("train", "memory", str(rules), str(corpus), "-o", str(tmp_path / "x.yaml"), "--dense", "a,b")
    assert bad.returncode == 1 and bad.stderr.startswith("Error: --dense")


def test_an_unfitted_scorer_is_refused():
    with pytest.raises(PluginError, match="not fitted"):
        MemoryScorer().start()


def test_explain_memory_draws_the_units_over_an_interaction(toy, tmp_path):
    folder, rules, corpus, gru, _ = toy
    picture = tmp_path / "toy.png"
    result = cuecard(
        "explain", "memory", gru.manifest_path, str(corpus), "--interaction", "toy-003", "-o", str(picture)
    )
    assert result.returncode == 0, result.stderr
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and "6 turns" in result.stderr
    missing = cuecard("explain", "memory", gru.manifest_path, str(corpus), "--interaction", "nope", "-o", str(picture))
    assert missing.returncode == 1 and "no interaction with id 'nope'" in missing.stderr


def test_memory_without_a_plugin_says_so():
    result = cuecard("chat", "rules/travel_agent.yaml", stdin=":memory\n")
    assert result.returncode == 0 and "no scoring plugin" in result.stdout


def test_compile_with_the_memory_plugin_twice(tmp_path):
    """Compile, train and name the plugin; again onto the same file: one entry, its checksum updated, lint-clean."""
    out = tmp_path / "shop.yaml"
    for _ in range(2):
        result = cuecard(
            "compile",
            "examples/camera_shop/corpus.jsonl",
            "-o",
            str(out),
            "--plugin",
            "memory",
            "--epochs",
            "2",
            "--dense",
            "16",
            "--gru-units",
            "8",
            "--no-progress",
            timeout=600,
        )
        assert result.returncode == 0, result.stderr
    (plugin,) = load(str(out)).plugins
    assert plugin.path == "shop.memory.yaml"
    assert plugin.sha256 == hashlib.sha256((tmp_path / "shop.memory.yaml").read_bytes()).hexdigest()
    assert any(len(r.alternatives) > 3 for r in load(str(out)).rules)  # --plugin keeps alternatives to choose from
    lint = cuecard("lint", str(out))
    assert lint.returncode == 0 and lint.stdout == "", lint.stdout


def test_the_matched_customer_action_as_an_input_too(tmp_path):
    rules, corpus = write_toy(tmp_path)
    trained = train_memory_plugin(
        str(rules),
        str(corpus),
        str(tmp_path / "toy.memory.yaml"),
        MemoryParams(inputs="words+action", **TOY),
        attach=True,
    )
    manifest = read_manifest(trained.manifest_path)
    assert set(manifest.customer_actions) == {"hello", "travel", "night", "okay", "light", "bye"}
    assert yaml.safe_load(open(trained.manifest_path))["network"]["inputs"] == manifest.n_inputs
    answers = _answers(Interpreter.from_file(str(rules)))
    assert (answers["travel"].action, answers["night"].action) == ("light_travel", "light_night")
    # the rule set's customer actions changed since: the plugin would read a one-hot that means something else
    rules.write_text(
        rules.read_text()
        .replace("  night: {role: customer", "  night_pictures: {role: customer")
        .replace("customer night ", "customer night_pictures ")
    )
    with pytest.raises(PluginError, match="customer actions the plugin reads no longer match.*night"):
        Interpreter.from_file(str(rules))
