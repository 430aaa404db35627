"""The speech clustering's two cuts of the average-linkage tree: Dynamic Tree Cut and one height."""

import numpy as np
import pytest
from scipy import sparse

from cuecard.compiler.params import CompileParams, SpeechClusteringParams, params_from_options
from cuecard.compiler.speech_clustering import UNCLUSTERED, cluster_speech
from cuecard.runtime.errors import ParameterError


def _unit(rows):
    rows = np.asarray(rows, dtype=np.float64)
    return sparse.csr_matrix(rows / np.linalg.norm(rows, axis=1, keepdims=True))


def _groups(seed=0):
    """Two tight groups of eight around axes 0 and 1, a pair around axis 2, one loner between groups 0 and 1."""
    rng = np.random.default_rng(seed)
    rows = [np.eye(4)[0] + rng.normal(0, 0.05, 4) for _ in range(8)]
    rows += [np.eye(4)[1] + rng.normal(0, 0.05, 4) for _ in range(8)]
    rows += [np.eye(4)[2] + rng.normal(0, 0.05, 4) for _ in range(2)]
    rows += [np.array([1.0, 0.8, 0.0, 0.0])]
    return _unit(np.abs(rows))


def test_the_height_cut_keeps_the_groups_and_places_the_small_ones_by_the_second_pass():
    vectors = _groups()
    params = SpeechClusteringParams(cut="height", cut_height=0.2, min_cluster_size=3)
    found = cluster_speech(vectors, params)
    labels = found.labels
    assert found.n_clusters == 2
    assert len(set(labels[:8])) == 1 and len(set(labels[8:16])) == 1 and labels[0] != labels[8]
    assert (labels[16:18] == UNCLUSTERED).all()  # the pair is too small, and far from both groups
    assert labels[18] != UNCLUSTERED  # the loner, cut off at 0.2, is within max_assign_distance of a group
    wider = cluster_speech(vectors, SpeechClusteringParams(cut="height", cut_height=0.2, min_cluster_size=2))
    assert wider.n_clusters == 3 and len(set(wider.labels[16:18])) == 1 and wider.labels[16] != UNCLUSTERED


def test_a_height_above_the_noise_bar_still_drops_noisy_clusters():
    # at height 1.9 everything merges into one cluster whose members are on average farther apart than 0.3
    found = cluster_speech(_groups(), SpeechClusteringParams(cut="height", cut_height=1.9, max_mean_distance=0.3))
    assert found.n_clusters == 0 and (found.labels == UNCLUSTERED).all()


def test_the_height_cut_changes_nothing_unless_asked():
    vectors = _groups(seed=3)
    default = cluster_speech(vectors, SpeechClusteringParams())
    dynamic = cluster_speech(vectors, SpeechClusteringParams(cut="dynamic", cut_height=0.3))
    assert default.labels.tolist() == dynamic.labels.tolist()
    assert "cut" not in CompileParams().as_dict()["speech"]  # a default compile writes the params it wrote before
    speech = params_from_options(cut="height", cut_height=0.5).as_dict()["speech"]
    assert speech["cut"] == "height" and speech["cut_height"] == 0.5


@pytest.mark.parametrize(
    "options, message",
    [
        ({"cut": "flat"}, "cut must be 'dynamic' or 'height'"),
        ({"cut": "height", "cut_height": 0.0}, "cut_height must be a cosine distance in (0, 2)"),
        ({"cut": "height", "cut_height": 2.0}, "cut_height must be a cosine distance in (0, 2)"),
        ({"cut_height": 0.5}, "cut_height is the height cut's"),
    ],
)
def test_bad_cut_parameters_are_named(options, message):
    with pytest.raises(ParameterError, match=message.replace("(", r"\(").replace(")", r"\)")):
        params_from_options(**options)
