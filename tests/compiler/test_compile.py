"""The compiler end to end on the bundled 50-interaction travel-agent sample."""

import os
from dataclasses import replace

import numpy as np
import pytest
from helpers import ROOT, cuecard

from cuecard.compiler.merge import emit
from cuecard.compiler.params import TopicParams
from cuecard.compiler.pipeline import compile_corpus
from cuecard.compiler.topic_clustering import cluster_topics, fits, support_matrix
from cuecard.corpus.model import strip_gold
from cuecard.corpus.readers import read_corpus
from cuecard.runtime.errors import CompileError
from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.lint import lint_file
from cuecard.runtime.loader import load
from cuecard.runtime.writer import dump

SAMPLE = os.path.join(ROOT, "examples", "travel_agent", "corpus.jsonl")


@pytest.fixture(scope="module")
def compiled():
    return compile_corpus(list(read_corpus(SAMPLE)), name="travel-agent", corpus="sample.jsonl")


def test_compiled_rule_set_runs_and_has_no_lint_errors(compiled, tmp_path):
    ruleset, report = compiled
    path = tmp_path / "rules.yaml"
    path.write_text(dump(ruleset))
    assert not [d for d in lint_file(path) if d.severity == "error"]
    session = Session(Interpreter(load(path)))
    decision = session.say("hello")
    assert decision.action is not None
    assert [s.name for s in report.stages] == [
        "turns",
        "vectors",
        "actions (customer)",
        "actions (agent)",
        "sequences",
        "topics",
        "triggers",
        "topic actions",
        "acts",
        "rules",
    ]
    assert report.counts["rules"] == len(ruleset.rules) > 10
    assert dict(ruleset.compiled)["corpus_sha256"]


def test_compiled_shop_declares_its_locations_and_lints_clean(tmp_path):
    """Locations fold into agent actions (thesis 2.5.3); the file must declare every one it uses."""
    sample = os.path.join(ROOT, "examples", "camera_shop", "corpus.jsonl")
    ruleset, _ = compile_corpus(list(read_corpus(sample)), name="camera-shop")
    used = {a.location for a in ruleset.actions if a.location}
    assert used and set(ruleset.locations) == used
    path = tmp_path / "shop.yaml"
    path.write_text(dump(ruleset))
    assert not [d for d in lint_file(path) if d.severity == "error"]
    decision = Session(Interpreter(load(path))).say("hello", location=ruleset.locations[0])
    assert decision.trace.location == ruleset.locations[0]


def test_gold_never_changes_the_output(compiled):
    stripped = [strip_gold(i) for i in read_corpus(SAMPLE)]
    again, _ = compile_corpus(stripped, name="travel-agent", corpus="sample.jsonl")
    assert dump(again) == dump(compiled[0])


def test_compiled_rules_carry_evidence(compiled):
    ruleset, _ = compiled
    for rule in ruleset.rules:
        assert rule.source == "compiled" and rule.support >= 2 and rule.evidence
        assert all("#" in e for e in rule.evidence)


def test_recompile_keeps_hand_rules_and_reports_the_diff(compiled, tmp_path):
    ruleset, _ = compiled
    path = tmp_path / "rules.yaml"
    emit(ruleset, str(path))
    text = path.read_text()
    first = ruleset.rules[0]
    hand = f"  - IF customer {first.customer_condition.value}, topic none THEN say {first.says}\n"
    text = text.replace("rules:\n", "rules:\n" + hand, 1)
    path.write_text(text)
    previous = load(path)
    assert previous.rules[0].source == "hand"
    merged, diff, backup = emit(ruleset, str(path))
    assert backup and os.path.exists(backup)
    assert merged.rules[0].line == previous.rules[0].line
    assert diff.kept == [previous.rules[0].line]
    assert "0 added, 0 removed, 0 changed, 1 kept" in diff.summary()
    # a dry run writes nothing
    before = path.read_text()
    emit(ruleset, str(path), dry_run=True)
    assert path.read_text() == before


def test_a_failed_compile_leaves_the_old_file(tmp_path):
    target = tmp_path / "rules.yaml"
    target.write_text("keep me\n")
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"id": 1, "turns": [{"speaker": "robot"}]}\n')
    result = cuecard("compile", str(bad), "-o", str(target))
    assert result.returncode == 1 and "field 'turns[0].speaker'" in result.stderr
    assert target.read_text() == "keep me\n"
    refused = cuecard("compile", SAMPLE, "-o", str(target), "--dry-run")
    assert refused.returncode == 1 and "--force" in refused.stderr


def test_a_compiled_rule_set_that_would_not_load_is_never_written(compiled, tmp_path):
    """The topic-actions fault of an earlier release: an action the trigger of two topics (CC105)."""
    ruleset, _ = compiled
    agent = next(a for t in ruleset.topics for a in t.triggers)
    owner = next(t for t in ruleset.topics if agent in t.triggers)
    other = next(t for t in ruleset.topics if t.id != owner.id)
    broken = replace(
        ruleset,
        topics=tuple(replace(t, triggers=t.triggers + (agent,)) if t.id == other.id else t for t in ruleset.topics),
    )
    target = tmp_path / "rules.yaml"
    emit(ruleset, str(target))
    before = target.read_text()
    for dry_run in (False, True):
        with pytest.raises(CompileError, match="would not load, so nothing was written") as caught:
            emit(broken, str(target), dry_run=dry_run)
        assert "CC105" in str(caught.value) and agent in str(caught.value)
    assert target.read_text() == before and not list(tmp_path.glob("*.bak"))
    with pytest.raises(CompileError):
        emit(broken, str(tmp_path / "new.yaml"))
    assert not (tmp_path / "new.yaml").exists()


def test_compile_cli_dry_run(tmp_path):
    out = tmp_path / "r.yaml"
    result = cuecard("compile", SAMPLE, "-o", str(out), "--dry-run")
    assert result.returncode == 0, result.stderr
    assert "rules:" in result.stdout and "added" in result.stdout and not out.exists()
    assert "actions (customer)" in result.stderr  # per-stage timing


def test_support_counts_windows():
    (support, windows_with, n_windows) = support_matrix([[0, 1, 2]], 3, TopicParams())
    # windows: [0,1] [1,2] [0,1,2]
    assert n_windows == 3
    assert support[0, 1] == 2 and support[1, 2] == 2 and support[0, 2] == 1
    assert list(windows_with) == [2, 3, 2]


def test_a_topic_an_add_step_emptied_fits_nothing():
    # the Add step moves a topic's last member to a topic it fits better; the Remove step's fit then sees it empty
    support = np.array([[0.0, 2.0, 1.0], [2.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    fit = fits(support, [{0, 1}, set(), {2}], "mean")
    assert fit.shape == (3, 3) and not fit[:, 1].any()
    assert np.allclose(fit.sum(axis=1), 1.0)


def test_a_member_fits_its_topic_by_its_support_to_the_other_members():
    # action 0 is as close to its two fellow members (1 each) as to action 3, alone in the other topic (1): an even
    # fit.  Averaged over all three members, itself (support 0) included, it would fit its own topic 0.4 and leave it.
    support = np.array([[0, 1, 1, 1], [1, 0, 0, 0], [1, 0, 0, 0], [1, 0, 0, 0]], dtype=float)
    fit = fits(support, [{0, 1, 2}, {3}], "mean")
    assert np.allclose(fit[0], [0.5, 0.5])
    assert np.allclose(fit[3], [1.0, 0.0])  # not a member: the mean over all of them (1, 0, 0)


def bike_corpus(seed):
    from cuecard.simulation.scenario import load_scenario
    from cuecard.simulation.simulator import simulate

    scenario = load_scenario(os.path.join(ROOT, "tests", "fixtures", "scenarios", "bike_rental.yaml"))
    return list(simulate(scenario, 200, seed=seed))


@pytest.mark.parametrize("seed", [2, 3])
def test_the_bike_fixture_has_a_topic_per_bike(seed):
    # a third domain no code knows, 65% of whose interactions ask about both bikes: on these seeds the city bike's
    # topic once took the e-bike's answers too (in a small topic, an answer that joined it left again at once)
    ruleset, _ = compile_corpus(bike_corpus(seed))
    topics = {t.id: t for t in ruleset.topics}
    assert {"city", "e_bike"} <= set(topics)
    saying = lambda words: {a.id for a in ruleset.actions if any(words in p for p in a.phrasings)}  # noqa: E731
    assert saying("three gears") & set(topics["city"].actions)
    assert saying("seven gears") & set(topics["e_bike"].actions)
    # a topic's rule says one of the topic's own actions (else recognition nonsense answered product questions)
    member_of = {a: t.id for t in ruleset.topics for a in t.actions}
    topic_rules = [r for r in ruleset.rules if r.condition("topic")]
    assert topic_rules and all(member_of.get(r.says) == r.condition("topic").value for r in topic_rules)
    # the opening's own actions move the state to the opening, whatever product follows them
    assert not set(topics["opening"].actions) & {a for tid, t in topics.items() if tid != "opening" for a in t.triggers}


def test_the_bike_fixture_compiles_where_a_topic_emptied():
    # a third domain no code knows; on seed 5 the Add/Remove loop once emptied a topic (ZeroDivisionError)
    ruleset, _ = compile_corpus(bike_corpus(5))
    assert ruleset.rules and {t.id for t in ruleset.topics} >= {"opening"}


def test_topic_clustering_finds_topics_and_leaves_out_hubs():
    rng = np.random.default_rng(0)
    sequences = []
    for _ in range(192):
        seq = []
        for topic in rng.permutation(3)[:2]:
            for _ in range(6):
                seq.append(
                    int(rng.integers(5 * topic, 5 * topic + 5)) if rng.random() < 0.7 else int(rng.choice([15, 16]))
                )
        sequences.append(seq)
    result = cluster_topics(sequences, 17, 192, TopicParams(pairs="all"))  # one role: every pair counts
    assert result.topics == ((0, 1, 2, 3, 4), (5, 6, 7, 8, 9), (10, 11, 12, 13, 14))
    assert result.converged


def test_topic_clustering_on_agent_pairs_finds_the_agents_topics():
    # the customer asks 30 or 31 (the same questions in every topic); the agent answers from topic t's 5t..5t+4
    rng = np.random.default_rng(1)
    sequences = []
    for _ in range(192):
        seq = []
        for topic in rng.permutation(6)[:2]:
            for _ in range(4):
                seq += [int(rng.choice([30, 31])), int(rng.integers(5 * topic, 5 * topic + 5))]
        sequences.append(seq)
    result = cluster_topics(sequences, 32, 192, TopicParams(), [True] * 30 + [False] * 2)
    assert result.topics == tuple(tuple(range(5 * t, 5 * t + 5)) for t in range(6))  # the questions in none
    with pytest.raises(ValueError, match="is_agent"):
        cluster_topics(sequences, 32, 192, TopicParams())


@pytest.mark.parametrize(
    "bad", [{"fit": "median"}, {"seeding": "kmeans"}, {"theta3": 1.5}, {"theta4": 0.5}, {"min_window": 1}]
)
def test_topic_params_are_validated_once(bad):
    from cuecard.compiler.params import TopicParams

    with pytest.raises(ValueError, match=next(iter(bad)).replace("min_", "")):
        TopicParams(**bad)


def test_the_compiled_travel_agent_moves_its_topic_on_the_package_names():
    # rules/compiled/travel_agent.yaml is the README command's compile of the default corpus (test_readme)
    ruleset = load(os.path.join(ROOT, "rules", "compiled", "travel_agent.yaml"))
    words = {t.id: t.words for t in ruleset.topics}
    for package, names in (
        ("desert", {"sahara", "desert"}),
        ("london", {"london"}),
        ("antarctica", {"antarctica", "cruise"}),
    ):
        assert package in words, f"no topic named {package!r}: {sorted(words)}"  # named by its most frequent word
        assert names <= set(words[package])
    session = Session(Interpreter(ruleset, scorers=[]))
    session.say("tell me about the sahara desert")
    assert session.state.topic == "desert"
    # completed topics: the customer's questions about a package are among its actions
    desert = ruleset.topic("desert")
    assert any(ruleset.action(a).role == "customer" and "sahara" in ruleset.action(a).says for a in desert.actions)


def test_compile_without_topic_words_writes_none(tmp_path):
    out = tmp_path / "r.yaml"
    result = cuecard("compile", SAMPLE, "-o", str(out), "--no-topic-words")
    assert result.returncode == 0, result.stderr
    assert "topic_words: false" in out.read_text(encoding="utf-8")
    assert all(not t.words for t in load(str(out)).topics)
