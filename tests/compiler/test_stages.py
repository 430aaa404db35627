"""The stage runner: each stage fills in its own field of the state; memory profiling is opt-in."""

import os
from dataclasses import fields

import pytest
from helpers import ROOT

from cuecard.compiler.params import CompileParams, params_from_options
from cuecard.compiler.pipeline import STAGES, compile_corpus
from cuecard.compiler.replay import EstimatorTracker, count_replies, replay
from cuecard.compiler.state import CompileState, located_id, speech_id
from cuecard.corpus.readers import read_corpus
from cuecard.runtime.errors import CuecardError, ParameterError
from cuecard.runtime.interpreter import Interpreter

SAMPLE = os.path.join(ROOT, "examples", "travel_agent", "corpus.jsonl")


@pytest.fixture(scope="module")
def interactions():
    return list(read_corpus(SAMPLE))


def test_each_stage_fills_in_only_its_own_fields(interactions):
    state = CompileState.start(interactions[:30], CompileParams(), "stages")
    assert all(not t.gold for i in state.interactions for t in i.turns)  # gold is gone before the first stage
    for stage in STAGES:
        before = {f.name: getattr(state, f.name) for f in fields(state)}
        state = stage.run(state)
        changed = {name for name, value in before.items() if getattr(state, name) is not value}
        assert changed, stage.name
        assert changed <= {
            "turns",
            "utterances",
            "vectors",
            "actions",
            "sequences",
            "catalogue",
            "topics",
            "draft",
            "ruleset",
        }, (stage.name, changed)
        assert stage.summary(state)
    assert state.ruleset.rules and state.draft.topics is not None


def test_memory_is_profiled_only_when_asked(interactions):
    _, plain = compile_corpus(interactions[:20])
    _, profiled = compile_corpus(interactions[:20], profile_memory=True)
    assert all(s.peak_mib is None for s in plain.stages)
    assert all(s.peak_mib is not None and s.peak_mib >= 0 for s in profiled.stages)
    assert [s.summary for s in plain.stages] == [s.summary for s in profiled.stages]


def test_replay_counts_what_the_rules_stage_counted(interactions):
    ruleset, report = compile_corpus(interactions)
    state = report.state
    members = {a: t.id for t in state.draft.topics for a in t.actions}
    counts = count_replies(replay(state.sequences, EstimatorTracker(Interpreter(state.draft, scorers=[]), members)))
    for rule in ruleset.rules:
        customer, topic = rule.condition("customer"), rule.condition("topic")
        if customer is None:
            continue
        seen = counts.by_topic[(customer.value, topic.value)] if topic else counts.overall[customer.value]
        assert seen[rule.says] == rule.support


def test_located_ids_round_trip():
    assert speech_id(located_id("hello_there", "door")) == "hello_there"
    assert speech_id("wait") == "wait"


def test_params_from_options_routes_each_option_to_its_stage():
    params = params_from_options(min_cluster_size=8, theta2=20 / 192, pairs="all", theta5=0.7, max_examples=None)
    assert params.speech.min_cluster_size == 8 and params.topics.theta2 == 20 / 192 and params.topics.pairs == "all"
    assert params.theta5 == 0.7 and params.max_examples == CompileParams().max_examples
    with pytest.raises(ParameterError, match="unknown compile parameter"):
        params_from_options(theta9=1)
    with pytest.raises(ValueError, match="theta3"):  # a ParameterError is a ValueError, as in scikit-learn ...
        params_from_options(theta3=1.5)
    with pytest.raises(CuecardError):  # ... and a CuecardError, so the CLI reports it cleanly
        params_from_options(deep_split=9)
