"""Speech clustering (thesis section 4.3.6): utterances of one role -> speech clusters (the actions stage's algorithm).

Average-linkage hierarchical clustering on cosine distance, cut by Dynamic
Tree Cut (or, with ``cut="height"``, at one height: :func:`height_cut`), then
the second pass: clusters whose members are far apart on average (noisy
clusters) are dropped, and their members -- with everything
the cut left unassigned -- go to the nearest remaining centroid unless it is
farther than ``max_assign_distance``; the rest stay unclustered.  Beyond
``sample_size`` utterances a deterministic sample is clustered and the others
are assigned by nearest centroid, so the cost does not grow with the square
of the corpus (a 25,000-utterance sample peaked at 5.2 GB; the default
8,000 at 1 GB, with clusters that agree with gold as well).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse
from scipy.cluster.hierarchy import fcluster, linkage

from .dynamic_tree_cut import cutree_hybrid, renumber_by_size
from .params import SpeechClusteringParams
from .progress import advance
from .workers import partitions

UNCLUSTERED = -1


@dataclass(frozen=True)
class SpeechClusters:
    """Cluster index per utterance (``UNCLUSTERED`` for none) and the unit centroids."""

    labels: np.ndarray
    centroids: sparse.csr_matrix

    @property
    def n_clusters(self) -> int:
        return self.centroids.shape[0]

    @property
    def share_clustered(self) -> float:
        return float((self.labels != UNCLUSTERED).mean()) if len(self.labels) else 0.0


def unit_centroids(vectors: sparse.csr_matrix, labels: np.ndarray, k: int) -> sparse.csr_matrix:
    """Each of ``k`` clusters' centroid (the mean of its members' rows), unit length."""
    rows = np.flatnonzero(labels >= 0)
    member = sparse.csr_matrix((np.ones(len(rows)), (labels[rows], rows)), shape=(k, vectors.shape[0]))
    sums = sparse.csr_matrix(member @ vectors)
    norms = np.sqrt(np.asarray(sums.multiply(sums).sum(axis=1)).ravel())
    norms[norms == 0] = 1.0
    return sparse.csr_matrix(sparse.diags(1.0 / norms) @ sums)


def _nearest(vectors, centroids, max_distance, chunk=4096):
    """Nearest centroid per row (UNCLUSTERED beyond ``max_distance``), in chunks."""
    out = np.full(vectors.shape[0], UNCLUSTERED, dtype=np.int64)
    if centroids.shape[0] == 0:
        return out
    n = vectors.shape[0]
    for start in range(0, n, chunk):
        sims = (vectors[start : start + chunk] @ centroids.T).toarray()
        best = sims.argmax(axis=1)
        ok = 1.0 - sims[np.arange(len(best)), best] <= max_distance
        out[start : start + chunk][ok] = best[ok]
        advance(f"assigning {n:,} utterances to clusters", min(start + chunk, n), n)
    return out


def _distance_rows(vectors: sparse.csr_matrix, block: int, what: str):
    """(first row, float32 cosine distances of ``block`` rows to all rows), block after block.

    Each entry is the same sum in the same order as in the whole product, so
    the distances are identical to those of ``(V @ V.T)`` at once; the whole
    product in float64 would hold twice the float32 result again at its peak.
    """
    transposed = vectors.T.tocsr()  # converted once, not once a block
    n = vectors.shape[0]
    for start in range(0, n, block):
        rows = (vectors[start : start + block] @ transposed).toarray().astype(np.float32)
        np.subtract(1.0, rows, out=rows)
        np.clip(rows, 0.0, 2.0, out=rows)
        advance(f"{what} of {n:,} utterances", start + len(rows), n)
        yield start, rows


def cosine_distances(vectors: sparse.csr_matrix, block: int = 2048) -> np.ndarray:
    """Square cosine distances of unit rows, float32 to halve the memory."""
    n = vectors.shape[0]
    distances = np.empty((n, n), dtype=np.float32)
    for start, rows in _distance_rows(vectors, block, "distances for the cut"):
        distances[start : start + len(rows)] = rows
    np.fill_diagonal(distances, 0.0)
    return distances


def condensed_cosine_distances(vectors: sparse.csr_matrix, block: int = 2048) -> np.ndarray:
    """The upper triangle of :func:`cosine_distances` as the float64 vector ``linkage`` takes.

    Written straight from the blocks, without the square matrix: ``linkage``
    copies its input, so the square one beside it was a third matrix at the
    clustering's peak (7.5 GB for a 25,000-utterance sample; 5 GB without).
    """
    n = vectors.shape[0]
    out = np.empty(n * (n - 1) // 2, dtype=np.float64)
    for start, rows in _distance_rows(vectors, block, "distances for linkage"):
        for k, row in enumerate(rows, start):
            at = k * n - k * (k + 1) // 2  # where row k's entries right of the diagonal begin
            out[at : at + n - k - 1] = row[k + 1 :]
    return out


def _mean_distance(distances: np.ndarray, members: np.ndarray) -> float:
    """The mean distance between two different members (the diagonal is zero)."""
    block = distances[np.ix_(members, members)]
    return block.sum() / max(len(members) * (len(members) - 1), 1)


def height_cut(tree: np.ndarray, height: float, min_cluster_size: int) -> np.ndarray:
    """Cluster labels (0 = unassigned) cutting a linkage ``tree`` at ``height``, numbered from the largest down.

    Every merge at or below ``height`` is kept; a cluster of fewer than
    ``min_cluster_size`` members is left unassigned, as the dynamic cut
    leaves what it cannot place.

    >>> from scipy.cluster.hierarchy import linkage
    >>> points = np.array([[0.0], [0.1], [0.2], [5.0], [5.1], [9.0]])
    >>> height_cut(linkage(points, method="average"), 1.0, 2).tolist()
    [1, 1, 1, 2, 2, 0]
    """
    flat = fcluster(tree, height, criterion="distance")
    ids, counts = np.unique(flat, return_counts=True)
    sizes = counts[np.searchsorted(ids, flat)]
    return renumber_by_size(np.where(sizes >= min_cluster_size, flat, 0))


def cluster_speech(
    vectors: sparse.csr_matrix, params: SpeechClusteringParams | None = None, workers=None
) -> SpeechClusters:
    """Cluster the unit utterance vectors (rows) of one role; ``workers`` assign the rest (:mod:`.workers`)."""
    params = params if params is not None else SpeechClusteringParams()
    n = vectors.shape[0]
    if n < 2:
        return SpeechClusters(np.full(n, UNCLUSTERED), sparse.csr_matrix((0, vectors.shape[1])))
    rng = np.random.default_rng(params.seed)
    sample = np.sort(rng.choice(n, params.sample_size, replace=False)) if n > params.sample_size else np.arange(n)
    sub = vectors[sample]
    condensed = condensed_cosine_distances(sub)
    tree = linkage(condensed, method="average")
    del condensed
    # a height cut under the noise bar leaves no noisy cluster (its members' mean distance is a mean of merge heights,
    # none above the height), so it needs no square matrix; the dynamic cut reads it
    noise_possible = params.cut == "dynamic" or params.cut_height >= params.max_mean_distance
    distances = cosine_distances(sub) if noise_possible else None  # again, now that linkage's copy is gone
    if params.cut == "height":
        cut = height_cut(tree, params.cut_height, params.min_cluster_size) - 1
    else:
        cut = cutree_hybrid(tree, distances, min_cluster_size=params.min_cluster_size, deep_split=params.deep_split) - 1
    keep = list(range(cut.max() + 1))
    if distances is not None:  # second pass: drop noisy clusters
        keep = [k for k in keep if _mean_distance(distances, np.flatnonzero(cut == k)) <= params.max_mean_distance]
    del distances
    remap = np.full(cut.max() + 2, UNCLUSTERED, dtype=np.int64)  # index -1 (unassigned) hits the last slot
    remap[np.array(keep, dtype=np.int64)] = np.arange(len(keep))
    sample_labels = remap[cut]
    centroids = unit_centroids(sub, sample_labels, len(keep))
    labels = np.full(n, UNCLUSTERED, dtype=np.int64)
    labels[sample] = sample_labels
    # everything not in a kept cluster: nearest remaining centroid, or unclustered
    todo = np.flatnonzero(labels == UNCLUSTERED)
    if workers is not None and workers.partitioned:
        parts = [vectors[rows] for rows in partitions(todo, workers.parts)]
        found = workers.map_parts(
            _nearest, parts, "assigning to clusters", centroids=centroids, max_distance=params.max_assign_distance
        )
        labels[todo] = np.concatenate(found) if found else np.empty(0, dtype=np.int64)
    else:
        labels[todo] = _nearest(vectors[todo], centroids, params.max_assign_distance)
    centroids = unit_centroids(vectors, labels, len(keep))
    return SpeechClusters(labels, centroids)
