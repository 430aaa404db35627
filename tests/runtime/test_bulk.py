"""The collector's pause around a bulk build, and the hand-over of what it built to the oldest generation."""

import gc

import pytest
from helpers import ROOT

from cuecard.runtime.bulk import collector_paused
from cuecard.runtime.loader import load


def _generation(obj) -> int | None:
    for generation in range(3):
        if any(o is obj for o in gc.get_objects(generation=generation)):
            return generation
    return None


@pytest.mark.parametrize("long_lived, generation", [(False, 0), (True, 2)])
def test_what_a_long_lived_build_made_starts_in_the_oldest_generation(long_lived, generation):
    gc.collect()
    with collector_paused(long_lived=long_lived):
        assert not gc.isenabled()
        built = [[] for _ in range(3)]
    assert gc.isenabled() and _generation(built) == generation


def test_a_nested_pause_leaves_the_collector_to_the_outer_one():
    with collector_paused(long_lived=True):
        with collector_paused(long_lived=True):
            inner = [[]]
        assert not gc.isenabled() and _generation(inner) == 0  # not handed over yet: the outer block goes on
    assert gc.isenabled() and _generation(inner) == 2


def test_the_collector_runs_again_after_an_error():
    with pytest.raises(ValueError), collector_paused(long_lived=True):
        raise ValueError
    assert gc.isenabled()


def test_a_loaded_rule_set_is_in_the_oldest_generation():
    gc.collect()
    ruleset = load(f"{ROOT}/rules/compiled/travel_agent.yaml")
    assert _generation(ruleset.rules) == 2 and _generation(ruleset.actions[0]) == 2
