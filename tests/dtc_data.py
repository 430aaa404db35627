"""The Dynamic Tree Cut test data: simulated utterances -> cosine distances -> average-linkage tree.

Shared by the fixture maker (which asks R for reference labels) and the test.
"""

import numpy as np
from scipy.cluster.hierarchy import linkage as scipy_linkage
from scipy.spatial.distance import squareform

from cuecard.runtime.vectorizer import UtteranceVectorizer
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

DATASETS = {"travel_customer": ("travel-agent", "customer", 60), "camera_agent": ("camera-shop", "agent", 40)}
CONFIGS = [
    {"min_cluster_size": 20, "deep_split": 1, "pam_stage": True},
    {"min_cluster_size": 10, "deep_split": 2, "pam_stage": True},
    {"min_cluster_size": 5, "deep_split": 2, "pam_stage": False},
    {"min_cluster_size": 10, "deep_split": 0, "pam_stage": True},
    {"min_cluster_size": 10, "deep_split": 4, "pam_stage": True},
]


def utterances_for(name):
    scenario, role, n = DATASETS[name]
    texts = []
    for interaction in simulate(load_scenario(scenario), n, seed=11):
        texts.extend(t.text for t in interaction.turns if t.speaker == role and t.text)
    return texts


def tree_from(utterances):
    vectors = UtteranceVectorizer().fit_transform(utterances)
    similarity = (vectors @ vectors.T).toarray()
    distances = np.clip(1.0 - similarity, 0.0, None)
    np.fill_diagonal(distances, 0.0)
    distances = (distances + distances.T) / 2
    return distances, scipy_linkage(squareform(distances, checks=False), method="average")


def tree_for(name):
    utterances = utterances_for(name)
    distances, linkage = tree_from(utterances)
    return utterances, distances, linkage
