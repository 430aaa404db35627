"""Topic clustering from action co-occurrence (thesis section 4.5.2, Table 4.4): the topics stage's algorithm.

The support of a pair of actions is the number of subsequences (contiguous
windows of 2 to 5 actions) that contain both; a sparse window x action
incidence matrix W gives all of them at once as W.T @ W.  The thresholds and
their defaults are in :mod:`.params`; where cuecard departs from the thesis
(seeds as communities with a lift condition, Fit on cosine-normalised
support, theta2 = 20/192, theta4 = 2), the functions below say why.
"""

from __future__ import annotations

from dataclasses import dataclass

import networkx as nx
import numpy as np
from scipy import sparse

from cuecard.runtime.errors import ParameterError

from .params import TopicParams


@dataclass(frozen=True)
class TopicClustering:
    topics: tuple[tuple[int, ...], ...]  # action indices per topic
    iterations: int
    converged: bool  # a cycle of states was detected (else: stopped at max_iterations)
    support: sparse.csr_matrix


def support_matrix(sequences: list[list[int]], n_actions: int, params: TopicParams):
    """Pair support counts over all windows of length min_window..max_window.

    Returns (support, windows containing each action, number of windows).
    """
    rows, cols = [], []
    window = 0
    for seq in sequences:
        for length in range(params.min_window, params.max_window + 1):
            for start in range(0, len(seq) - length + 1):
                members = set(seq[start : start + length])
                rows.extend([window] * len(members))
                cols.extend(members)
                window += 1
    incidence = sparse.csr_matrix((np.ones(len(rows), dtype=np.float32), (rows, cols)), shape=(window, n_actions))
    support = sparse.csr_matrix(incidence.T @ incidence)
    windows_with = support.diagonal().astype(np.float64)
    windows_with[windows_with == 0] = 1.0
    support.setdiag(0)
    support.eliminate_zeros()
    return support, windows_with, window


def fits(support: sparse.csr_matrix, topics: list[set[int]], kind: str = "mean") -> np.ndarray:
    """Fit(a, topic) of equation 4.5.2 for every action (rows) and topic (columns).

    ``kind="sum"`` is the equation as written: an action's support to a
    topic's members, summed, over its support to all topic members.  Summed
    support favours big topics: once one topic is larger than the others,
    every action that touches it fits it best, it grows, and on the
    simulated travel agent it swallowed every other topic (one topic at
    every theta2 tried; started from the gold topics, too).  ``kind="mean"``
    divides each topic's share by its size -- the average support per member
    -- which keeps the criteria (theta3, theta4) and the Add/Remove loop as
    they are.  ``cluster_topics`` may pass a normalised support matrix (see
    ``weighted_support``); this function only sums or averages it.

    A member's mean is over the *other* members: its support to itself is
    not counted, and dividing by the whole topic's size lowered a member's
    Fit below a non-member's with the same support, by n-1 : n.  In a small
    topic that is enough to undo the Add step: on the bike-rental fixture
    (seed 3) "it has seven gears" joined the e-bike's five answers (Fit 0.54
    against 0.25 for the closing) and left again at once (0.49 against 0.27,
    under theta4 = 2) in a cycle, as did most of the e-bike's answers; one
    topic then held both bikes.  Measured (bike-rental fixture, seeds 0-5):
    a topic per bike on 6 seeds, not 2; topic-state accuracy 61% -> 78% on
    average; on the travel agent (seeds 0-4) topics, probes and topic state unchanged.
    """
    n = support.shape[0]
    if not topics:
        return np.zeros((n, 0))
    if kind not in ("mean", "sum"):
        raise ParameterError(f"fit must be 'mean' or 'sum', not {kind!r}")
    member = np.zeros((n, len(topics)))
    for j, topic in enumerate(topics):
        if topic:  # an Add step can empty a topic (its last member fits another better): it fits nothing
            member[list(topic), j] = 1.0 / len(topic) if kind == "mean" else 1.0
    to_topic = np.asarray(support @ member)
    if kind == "mean":
        for j, topic in enumerate(topics):
            if len(topic) > 1:
                # a member's support to itself is not counted (the diagonal is zero): its mean is over the others
                to_topic[list(topic), j] *= len(topic) / (len(topic) - 1)
    total = to_topic.sum(axis=1, keepdims=True)
    total[total == 0] = 1.0
    return to_topic / total


def weighted_support(
    support: sparse.csr_matrix, windows_with: np.ndarray, n_windows: int, fit: str
) -> tuple[sparse.csr_matrix, str]:
    """The support the Fit is computed on, and how it is aggregated ('sum' or 'mean').

    ``cosine`` (the default) divides the support of a pair by the geometric
    mean of how many windows hold each action, then averages per member.
    The opening and closing actions occur in nearly every interaction, so
    their raw support with whatever stands next to them is high; a
    package's actions are many and each is rare.  Raw support (``mean``)
    pulls a package's introductions into the opening topic, lift
    (support x windows / both counts) over-rewards rare actions that met by
    chance.  The cosine lies between.  Measured on the simulated travel
    agent (benchmarks/compile_quality.py, seeds 0 and 1): started from the
    gold topics, the loop keeps 86% of its clustered actions in the right
    topic with cosine, 77% with mean; from the seeds, topic-state accuracy
    53% and 46% with cosine, 51% and 47% with mean, and more ambiguous
    questions answered per topic (15 and 17 actions, against 15 and 7).
    """
    if fit in ("sum", "mean"):
        return support, fit
    coo = support.tocoo()
    if fit == "cosine":
        data = coo.data / np.sqrt(windows_with[coo.row] * windows_with[coo.col])
    elif fit == "lift":
        data = coo.data * n_windows / (windows_with[coo.row] * windows_with[coo.col])
    else:
        raise ParameterError(f"fit must be 'cosine', 'mean', 'sum' or 'lift', not {fit!r}")
    return sparse.csr_matrix((data, (coo.row, coo.col)), shape=support.shape), "mean"


def _meets(fit_row: np.ndarray, params: TopicParams) -> int | None:
    """The topic an action belongs to by the Fit criteria, or None."""
    if not len(fit_row):
        return None
    order = np.argsort(-fit_row, kind="stable")
    best = fit_row[order[0]]
    second = fit_row[order[1]] if len(order) > 1 else 0.0
    if best >= params.theta3 and best >= params.theta4 * second:
        return int(order[0])
    return None


def seed_topics(
    support: sparse.csr_matrix,
    windows_with: np.ndarray,
    n_windows: int,
    high: float,
    min_lift: float,
    seeding: str = "communities",
    resolution: float = 1.0,
) -> list[set[int]]:
    """Seed topics from the pairs with very high support (theta2).

    The thesis takes connected components of those pairs.  cuecard adds a
    condition: a seed pair must also co-occur ``min_lift`` times more often
    than chance (lift = support x windows / (windows with a x windows with
    b)) -- an action that co-occurs with everything (a backchannel, "anything
    else?") has high support with every action and bridges all topics into one
    component, but its lift stays near 1.  And by default (``seeding =
    "communities"``) the pairs' graph, weighted by lift, is split into Louvain
    communities rather than components: each package's actions are spread
    over many phrasing clusters, so at any theta2 a package either seeds
    several small components that the loop never merges, or its components
    join another topic's.  Measured on the simulated travel agent with every
    pair counted: components gave 6 topics with packages split (theta2
    40/192), communities the thesis's five -- three packages, opening,
    closing (theta2 20/192); on the agent's pairs, theta2 10/192 and
    resolution 0.4 give the five.
    """
    pairs = sparse.triu(support.multiply(support >= high), k=1).tocoo()
    lift = pairs.data * n_windows / (windows_with[pairs.row] * windows_with[pairs.col])
    keep = lift >= min_lift
    graph = nx.Graph()
    for a, b, weight in zip(pairs.row[keep].tolist(), pairs.col[keep].tolist(), lift[keep].tolist()):
        graph.add_edge(a, b, weight=weight)
    if seeding == "components":
        groups = nx.connected_components(graph)
        smallest = 2
    elif seeding == "communities":
        groups = nx.community.louvain_communities(graph, weight="weight", resolution=resolution, seed=0)
        smallest = 3
    else:
        raise ParameterError(f"seeding must be 'communities' or 'components', not {seeding!r}")
    return [set(c) for c in sorted(groups, key=min) if len(c) >= smallest]


LOUVAIN_RUNS = 10  # Louvain is greedy: of this many runs (seeds 0, 1, ...) the partition of highest modularity


def modularity_seeds(weighted: sparse.csr_matrix, resolution: float = 0.9, smallest: int = 3) -> list[set[int]]:
    """Seed topics as the Louvain communities of the whole filtered support graph (the default seeding).

    Every pair above theta1 is an edge, weighted by the support the Fit uses
    (``weighted_support``: cosine-normalised by default), and the graph is
    split where modularity says it is densest.  The seeds of
    :func:`seed_topics` rest on the few pairs above theta2, and how many
    topics they gave changed with the corpus: on the simulated travel agent
    (agent pairs) its 192-interaction corpora gave the five gold topics (three
    packages, opening, closing) 3 times in the first 10 seeds.  One Louvain
    run at the standard resolution of 1 gave them on 18 of seeds 0 to 19 and
    on 6 of the 10 training sets of seed 0's 10-fold evaluation (the others
    had a sixth, small topic: one package's introductions, or
    budget-conscious customers' answers); the best of ``LOUVAIN_RUNS`` runs
    at resolution 0.9 on all 20 seeds and all 10 training sets.
    """
    coo = sparse.triu(weighted, k=1).tocoo()
    graph = nx.Graph()
    for a, b, weight in zip(coo.row.tolist(), coo.col.tolist(), coo.data.tolist()):
        graph.add_edge(a, b, weight=weight)
    if graph.number_of_edges() == 0:
        return []
    best, best_quality = None, -np.inf
    for seed in range(LOUVAIN_RUNS):
        groups = nx.community.louvain_communities(graph, weight="weight", resolution=resolution, seed=seed)
        quality = nx.community.modularity(graph, groups, weight="weight", resolution=resolution)
        if quality > best_quality + 1e-12:  # ties keep the earlier seed: deterministic
            best, best_quality = groups, quality
    return [set(c) for c in sorted(best, key=min) if len(c) >= smallest]


def role_support(support: sparse.csr_matrix, is_agent, pairs: str) -> sparse.csr_matrix:
    """The support the topic stage clusters on: every pair (the thesis), or the agent's pairs only.

    ``pairs="agent"`` (the default) keeps the support between two agent
    actions.  A customer's ambiguous question ("how long is that trip?")
    stands next to every package's answer, and its pairs with them -- a
    question and its answer, the dialogue act, not the topic -- bridge the
    packages: seeds and topics mixed the three packages' duration answers.
    Two agent answers in one window are about one package.  Customer actions
    then join topics after the loop, by P_trans (equation 4.5.3: the topic
    of the agent's replies; ``CompileParams.complete_topics``), and move the
    state as triggers, as before.
    The figures, measured on the simulated travel agent, are in docs/compiler.md
    ("The compiler", the departures from the thesis): more actions in the
    right topic, and ambiguous questions answered by topic far more often.
    """
    if pairs == "all":
        return support
    if pairs != "agent":
        raise ParameterError(f"pairs must be 'agent' or 'all', not {pairs!r}")
    if is_agent is None:
        raise ParameterError("pairs='agent' needs is_agent: which actions are the agent's")
    keep = sparse.diags(np.asarray(is_agent, dtype=np.float64))
    masked = sparse.csr_matrix(keep @ support @ keep)
    masked.eliminate_zeros()  # the customer's pairs, zeroed, would still be stored
    return masked


def cluster_topics(
    sequences: list[list[int]], n_actions: int, n_interactions: int, params: TopicParams | None = None, is_agent=None
) -> TopicClustering:
    """Table 4.4: filter, seed, then Add and Remove until a cycle.

    ``is_agent`` (one bool per action) is needed when ``params.pairs`` is
    "agent" (the default), see :func:`role_support`.
    """
    params = params if params is not None else TopicParams()
    support, windows_with, n_windows = support_matrix(sequences, n_actions, params)
    support = role_support(support, is_agent, params.pairs)
    low = params.theta1 * n_interactions
    filtered = support.multiply(support >= low).tocsr()
    weighted, kind = weighted_support(filtered, windows_with, n_windows, params.fit)
    if params.seeding == "modularity":
        topics = modularity_seeds(weighted, params.resolution)
    else:
        topics = seed_topics(
            filtered,
            windows_with,
            n_windows,
            params.theta2 * n_interactions,
            params.min_lift,
            params.seeding,
            params.resolution,
        )
    topics, iteration, converged = _add_remove(weighted, kind, topics, n_actions, params)
    return TopicClustering(tuple(tuple(sorted(t)) for t in topics), iteration, converged, support)


def _add_remove(filtered, kind, topics, n_actions, params: TopicParams):
    """Add and Remove until a state repeats (a cycle) or max_iterations; returns (topics, iterations, converged)."""
    seen: dict[tuple, int] = {}
    converged = False
    iteration = 0
    for iteration in range(1, params.max_iterations + 1):
        state = tuple(tuple(sorted(t)) for t in topics)
        if state in seen:
            converged = True
            break
        seen[state] = iteration
        # Add: every action that meets the criteria joins its best-fitting topic
        fit = fits(filtered, topics, kind)
        for action in range(n_actions):
            best = _meets(fit[action], params)
            if best is not None and action not in topics[best]:
                for topic in topics:
                    topic.discard(action)
                topics[best].add(action)
        # Remove: members that no longer meet the criteria for their own topic leave it
        fit = fits(filtered, topics, kind)
        for j, topic in enumerate(topics):
            for action in list(topic):
                if _meets(fit[action], params) != j:
                    topic.discard(action)
        topics = [t for t in topics if t]
    return topics, iteration, converged
