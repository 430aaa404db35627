"""Dynamic Tree Cut, hybrid method (Langfelder, Zhang and Horvath, 2008).

Written for cuecard from the paper's description of the method and the R
package's documented parameters and defaults -- not translated from the R
code or from the GPL Python port.  The idea:

1. *Tree stage.*  Walk the dendrogram's merges bottom-up, below ``cut_height``.
   Objects join growing *basic* branches.  When two branches meet at height
   ``h``, each is tested as a cluster: at least ``min_cluster_size`` objects,
   a *core scatter* (the mean of the smallest per-object average distances
   among its members, over the branch's core) at most ``max_core_scatter``,
   and a *gap* ``h - core scatter`` of at least ``min_gap``.  If both pass,
   both are kept as clusters and the node becomes *composite*: later objects
   reaching it are left for the second stage.  Otherwise the two merge into
   one basic branch and keep growing.
2. *PAM-like stage.*  Every object left unassigned is given to the cluster
   with the smallest average distance to it, if that is below
   ``max_pam_dist``; with ``pam_respects_dendro`` only clusters of its own
   subtree (below the cut) are candidates; with ``respect_small_clusters``
   the members of a small branch move together.

Defaults follow the package: ``cut_height`` 99% of the way from the 5th
percentile of merge heights to the highest merge; ``deep_split`` 0-4 sets
the core-scatter fraction to 0.64, 0.73, 0.82, 0.91, 0.95 of the range from
that percentile to the cut, and the gap to three quarters of the rest.
Labels: 0 for unassigned, then 1, 2, ... from the largest cluster down.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from cuecard.runtime.errors import ParameterError

CORE_SCATTER_BY_DEEP_SPLIT = (0.64, 0.73, 0.82, 0.91, 0.95)
REFERENCE_QUANTILE = 0.05


@dataclass
class _Branch:
    members: list
    composite: bool = False
    clusters: list = field(default_factory=list)  # of member lists (composite only)
    loose: list = field(default_factory=list)  # groups left for the second stage (composite only)


@dataclass(frozen=True)
class TreeCutParams:
    cut_height: float
    min_cluster_size: int
    max_core_scatter: float  # absolute
    min_gap: float  # absolute
    max_pam_dist: float
    pam_stage: bool
    pam_respects_dendro: bool
    respect_small_clusters: bool


def resolve_params(
    heights,
    *,
    cut_height=None,
    min_cluster_size=20,
    deep_split=1,
    max_core_scatter=None,
    min_gap=None,
    pam_stage=True,
    pam_respects_dendro=True,
    respect_small_clusters=True,
    max_pam_dist=None,
) -> TreeCutParams:
    """The absolute thresholds the cut uses, from the relative parameters."""
    if not (isinstance(deep_split, (int, bool)) and 0 <= int(deep_split) <= 4):
        raise ParameterError(f"deep_split must be an integer 0..4, not {deep_split!r}")
    if min_cluster_size < 1:
        raise ParameterError("min_cluster_size must be at least 1")
    ordered = np.sort(np.asarray(heights, dtype=float))
    reference = ordered[int(round(len(ordered) * REFERENCE_QUANTILE))] if len(ordered) else 0.0
    top = ordered[-1] if len(ordered) else 0.0
    if cut_height is None:
        cut_height = 0.99 * (top - reference) + reference
    cut_height = min(cut_height, top)
    scatter = CORE_SCATTER_BY_DEEP_SPLIT[int(deep_split)] if max_core_scatter is None else max_core_scatter
    gap = (1 - scatter) * 3 / 4 if min_gap is None else min_gap
    span = cut_height - reference
    return TreeCutParams(
        cut_height=float(cut_height),
        min_cluster_size=int(min_cluster_size),
        max_core_scatter=float(reference + scatter * span),
        min_gap=float(gap * span),
        max_pam_dist=float(cut_height if max_pam_dist is None else max_pam_dist),
        pam_stage=pam_stage,
        pam_respects_dendro=pam_respects_dendro,
        respect_small_clusters=respect_small_clusters,
    )


def core_size(n: int, min_cluster_size: int) -> int:
    base = min_cluster_size / 2 + 1
    return n if n <= base else int(base + math.sqrt(n - base))


def core_scatter(distances: np.ndarray, members: list, min_cluster_size: int) -> float:
    """Mean of the smallest per-member average distances, over the branch's core."""
    block = distances[np.ix_(members, members)]
    n = len(members)
    average = (block.sum(axis=1) - np.diagonal(block)) / max(n - 1, 1)
    k = core_size(n, min_cluster_size)
    core = np.argsort(average, kind="stable")[:k]
    if k < 2:
        return 0.0
    inner = block[np.ix_(core, core)]
    return float((inner.sum() - np.trace(inner)) / (k * (k - 1)))


def cutree_hybrid(linkage: np.ndarray, distances: np.ndarray, **options) -> np.ndarray:
    """Cluster labels (0 = unassigned) for a scipy linkage matrix and its square distance matrix."""
    n = linkage.shape[0] + 1
    params = resolve_params(linkage[:, 2], **options)
    tree_clusters, loose_groups, subtree_of = _tree_stage(linkage, distances, params, n)
    labels = np.zeros(n, dtype=np.int64)
    for k, members in enumerate(tree_clusters, start=1):
        labels[members] = k
    if params.pam_stage and tree_clusters:
        _pam_stage(labels, loose_groups, subtree_of, distances, params, len(tree_clusters))
    return renumber_by_size(labels)


def _qualifies(branch: _Branch, height: float, distances, params: TreeCutParams) -> bool:
    if len(branch.members) < params.min_cluster_size:
        return False
    scatter = core_scatter(distances, branch.members, params.min_cluster_size)
    return scatter <= params.max_core_scatter and height - scatter >= params.min_gap


def _tree_stage(linkage, distances, params, n):
    nodes: dict[int, object] = {}  # node id -> int (singleton) or _Branch
    for i in range(n):
        nodes[i] = i
    roots = set(range(n))
    for step, (a, b, height, _) in enumerate(linkage):
        if height > params.cut_height:
            break
        a, b = int(a), int(b)
        node = _merge(nodes.pop(a), nodes.pop(b), height, distances, params)
        roots.discard(a)
        roots.discard(b)
        nodes[n + step] = node
        roots.add(n + step)
    clusters, loose, subtree_of = [], [], np.empty(n, dtype=np.int64)
    for subtree, root in enumerate(sorted(roots)):
        node = nodes[root]
        if isinstance(node, int):
            loose.append(([node], subtree))
            subtree_of[node] = subtree
            continue
        if not node.composite:
            members = node.members
            if _qualifies(node, params.cut_height, distances, params):
                clusters.append(members)
            else:
                loose.append((members, subtree))
        else:
            clusters.extend(node.clusters)
            loose.extend((group, subtree) for group in node.loose)
        for members in [node.members] if not node.composite else [*node.clusters, *node.loose]:
            subtree_of[members] = subtree
    cluster_subtree = [int(subtree_of[c[0]]) for c in clusters]
    return clusters, loose, (subtree_of, cluster_subtree)


def _merge(x, y, height, distances, params):
    if isinstance(x, int) and isinstance(y, int):
        return _Branch([x, y])
    if isinstance(x, int) or isinstance(y, int):
        single, branch = (x, y) if isinstance(x, int) else (y, x)
        if branch.composite:
            branch.loose.append([single])
        else:
            branch.members.append(single)
        return branch
    if not x.composite and not y.composite:
        qx, qy = _qualifies(x, height, distances, params), _qualifies(y, height, distances, params)
        if qx and qy:
            return _Branch(x.members + y.members, composite=True, clusters=[x.members, y.members])
        if qx != qy:
            good, bad = (x, y) if qx else (y, x)
            if len(bad.members) >= params.min_cluster_size:  # a large diffuse branch does not swallow a cluster
                return _Branch(x.members + y.members, composite=True, clusters=[good.members], loose=[bad.members])
        return _Branch(x.members + y.members)
    if x.composite and y.composite:
        return _Branch(x.members + y.members, True, x.clusters + y.clusters, x.loose + y.loose)
    basic, composite = (x, y) if not x.composite else (y, x)
    if _qualifies(basic, height, distances, params):
        composite.clusters.append(basic.members)
    else:
        composite.loose.append(basic.members)
    composite.members = composite.members + basic.members
    return composite


def _pam_stage(labels, loose_groups, subtree_info, distances, params, n_clusters):
    subtree_of, cluster_subtree = subtree_info
    members = [np.flatnonzero(labels == k) for k in range(1, n_clusters + 1)]
    cluster_subtree = np.asarray(cluster_subtree)
    groups = []
    for group, subtree in loose_groups:
        if params.respect_small_clusters and len(group) < params.min_cluster_size:
            groups.append((group, subtree))
        else:
            groups.extend(([obj], subtree) for obj in group)
    for group, subtree in groups:
        candidates = np.arange(n_clusters)
        if params.pam_respects_dendro:
            candidates = candidates[cluster_subtree == subtree]
        if not len(candidates):
            continue
        # average distance of the group to each candidate cluster
        average = np.array([distances[np.ix_(group, members[c])].mean() for c in candidates])
        best = int(np.argmin(average))
        if average[best] <= params.max_pam_dist:
            labels[group] = candidates[best] + 1


def renumber_by_size(labels: np.ndarray) -> np.ndarray:
    """Cluster labels (0 = unassigned) numbered 1, 2, ... from the largest cluster down, ties by the old label."""
    ids, counts = np.unique(labels[labels > 0], return_counts=True)
    order = sorted(range(len(ids)), key=lambda i: (-counts[i], ids[i]))
    mapping = np.zeros(labels.max() + 1 if labels.size else 1, dtype=np.int64)
    for new, i in enumerate(order, start=1):
        mapping[ids[i]] = new
    return mapping[labels]
