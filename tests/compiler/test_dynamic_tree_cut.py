"""Dynamic Tree Cut against labels from the reference R package (fixtures made by
tests/fixtures/dtc/make_fixtures.py, so CI needs no R)."""

import json

import numpy as np
import pytest
from dtc_data import tree_from
from helpers import fixture
from sklearn.metrics import adjusted_rand_score

from cuecard.compiler.dynamic_tree_cut import core_size, cutree_hybrid, resolve_params

FIXTURES = ["travel_customer", "camera_agent"]


@pytest.fixture(scope="module", params=FIXTURES)
def case(request):
    with open(fixture("dtc", f"{request.param}.json"), encoding="utf-8") as fh:
        data = json.load(fh)
    distances, linkage = tree_from(data["utterances"])
    return request.param, data, distances, linkage


def test_agrees_with_r_on_the_default_parameters(case):
    name, data, distances, linkage = case
    config, reference = data["configs"][0], np.array(data["r_labels"][0])
    assert config == {"min_cluster_size": 20, "deep_split": 1, "pam_stage": True}
    ours = cutree_hybrid(linkage, distances, **config)
    assert adjusted_rand_score(reference, ours) >= 0.95
    assert abs(len(set(ours)) - len(set(reference))) <= 2


def test_agrees_with_r_across_parameters(case):
    name, data, distances, linkage = case
    scores = [
        adjusted_rand_score(np.array(ref), cutree_hybrid(linkage, distances, **cfg))
        for cfg, ref in zip(data["configs"], data["r_labels"])
    ]
    assert min(scores) >= 0.8, scores
    assert np.mean(scores) >= 0.9, scores


def test_labels_are_numbered_by_size(case):
    _, _, distances, linkage = case
    labels = cutree_hybrid(linkage, distances, min_cluster_size=10, deep_split=2)
    sizes = [int((labels == k).sum()) for k in range(1, labels.max() + 1)]
    assert sizes == sorted(sizes, reverse=True) and min(sizes) >= 10


def test_defaults_follow_the_package():
    heights = np.linspace(0.0, 1.0, 101)
    params = resolve_params(heights, min_cluster_size=20, deep_split=1)
    reference = heights[5]
    assert params.cut_height == pytest.approx(0.99 * (1.0 - reference) + reference)
    assert params.max_core_scatter == pytest.approx(reference + 0.73 * (params.cut_height - reference))
    assert params.min_gap == pytest.approx((1 - 0.73) * 0.75 * (params.cut_height - reference))
    assert core_size(5, 20) == 5 and core_size(100, 20) == int(11 + np.sqrt(89))
    with pytest.raises(ValueError):
        resolve_params(heights, deep_split=7)


def test_two_obvious_groups():
    rng = np.random.default_rng(0)
    points = np.vstack([rng.normal(0, 0.05, (30, 2)), rng.normal(3, 0.05, (30, 2))])
    from scipy.cluster.hierarchy import linkage
    from scipy.spatial.distance import pdist, squareform

    condensed = pdist(points)
    labels = cutree_hybrid(linkage(condensed, "average"), squareform(condensed), min_cluster_size=10)
    assert len(set(labels[:30])) == 1 and len(set(labels[30:])) == 1 and labels[0] != labels[30]
