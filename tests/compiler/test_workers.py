"""The data-parallel steps on workers: cut into parts, in this process or on a Dask cluster, the same rule set."""

import os
from dataclasses import replace

import pytest
from helpers import ROOT, cuecard
from hypothesis import given
from hypothesis import strategies as st

from cuecard.compiler.params import CompileParams
from cuecard.compiler.pipeline import compile_corpus
from cuecard.compiler.workers import InProcess, partitions
from cuecard.corpus.readers import read_corpus
from cuecard.runtime.writer import dump
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

SAMPLE = os.path.join(ROOT, "examples", "travel_agent", "corpus.jsonl")


@given(st.integers(0, 200), st.integers(1, 40))
def test_partitions_are_contiguous_ordered_and_cover_everything(n, parts):
    items = list(range(n))
    cut = partitions(items, parts)
    assert [x for part in cut for x in part] == items
    assert all(part for part in cut) and len(cut) <= max(parts, 1)
    if n:
        sizes = [len(part) for part in cut]
        assert max(sizes) - min(sizes) <= 1 and len(cut) == min(parts, n)


@pytest.fixture(scope="module")
def camera_shop():
    """A corpus past its clustering sample, so that the assignment to centroids runs on the parts too."""
    corpus = list(simulate(load_scenario("camera-shop"), 120, seed=2))
    params = CompileParams()
    return corpus, replace(params, speech=replace(params.speech, sample_size=400))


def _bytes(corpus, params=None, **kwargs) -> str:
    return dump(compile_corpus(corpus, params, name="parts", **kwargs)[0])


@pytest.mark.parametrize("after_rules", [False, True])
def test_a_compile_cut_into_parts_is_the_same_bytes(after_rules):
    corpus = list(read_corpus(SAMPLE))
    params = CompileParams(after_rules=after_rules)
    whole = _bytes(corpus, params)
    assert _bytes(corpus, params, workers=InProcess(parts=7)) == whole
    assert (", after " in whole) == after_rules  # the replies after an action are counted across the parts too


def test_a_sampled_compile_cut_into_parts_is_the_same_bytes(camera_shop):
    corpus, params = camera_shop
    assert _bytes(corpus, params, workers=InProcess(parts=5)) == _bytes(corpus, params)


def test_a_local_dask_cluster_of_two_workers_compiles_the_same_bytes(camera_shop):
    pytest.importorskip("distributed")
    from cuecard.compiler.workers import dask_workers

    corpus, params = camera_shop
    with dask_workers(workers=2) as workers:
        assert len(workers.client.scheduler_info()["workers"]) == 2
        on_dask = _bytes(corpus, params, workers=workers)
    assert on_dask == _bytes(corpus, params)


def test_the_cli_compiles_several_files_as_one_corpus_on_local_workers(tmp_path):
    pytest.importorskip("distributed")
    for name, seed in (("a", 2), ("b", 3)):
        made = cuecard(
            "simulate", "travel-agent", "-n", "40", "--seed", str(seed), "-o", str(tmp_path / f"{name}.jsonl")
        )
        assert made.returncode == 0, made.stderr
    files = [str(tmp_path / "a.jsonl"), str(tmp_path / "b.jsonl")]
    plain = cuecard("compile", *files, "-o", str(tmp_path / "plain.yaml"), "--name", "both", "--no-progress")
    assert plain.returncode == 0, plain.stderr
    dask = cuecard(
        "compile", *files, "-o", str(tmp_path / "dask.yaml"), "--name", "both", "--workers", "2", "--no-progress"
    )
    assert dask.returncode == 0, dask.stderr
    assert "local cluster of 2 workers" in dask.stderr
    text = (tmp_path / "plain.yaml").read_text()
    assert (tmp_path / "dask.yaml").read_text() == text
    assert f"{files[0]}, {files[1]}" in text  # the provenance names both files
    twice = cuecard("compile", files[0], files[0], "-o", str(tmp_path / "twice.yaml"))
    assert twice.returncode == 1 and "is in" in twice.stderr and "Traceback" not in twice.stderr
    assert not (tmp_path / "twice.yaml").exists()
    none = cuecard("compile", files[0], "-o", str(tmp_path / "none.yaml"), "--workers", "0")
    assert none.returncode == 1 and "--workers must be at least 1" in none.stderr
