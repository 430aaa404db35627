"""Which speech clusters the corpus uses interchangeably: the test that makes acts of phrasings.

Speech clustering groups utterances by their words, so one act said in three
ways ("bye have a nice day", "thank you for coming have a great day", "thanks
for stopping by") is three clusters.  What tells the corpus uses them as one
is where they are said, not what they say.  Two clusters are one act when

1. they are **alike where a rule sees them**: what they answer (for an agent
   cluster the customer's words before it, for a customer cluster the acts that
   reply to it) has a cosine of at least ``act_answers``, and the topics they
   were said under (and, for the agent, where it stood) a cosine of at least
   ``act_topics``; and
2. **no context tells them apart**: over each occurrence's contexts (for an
   agent cluster the customer's words before and after it, its topic, where
   the agent stood and its previous act; for a customer cluster the act that
   replied and the agent's act before it, shuffled within the topic the reply
   was chosen under and where the customer stood), a permutation test of the largest standardised difference of a
   context's rate between the two (all contexts at once, so that testing many
   is not many chances) finds none at level ``act_alpha``; and, for agent
   clusters, the same test on the customer's words earlier in the interaction
   finds none at level ``act_earlier_alpha`` (two statistics, each at half
   of it: the :data:`EARLIER_WORDS` largest differences summed, and all of
   them squared and summed): a phrasing that speaks to what the customer said of
   themselves (thesis chapter 2's memory-dependent phrasings, "... which is
   good value on a student budget") is said after a few words of theirs that
   the plain phrasing is not.

The clusters are merged greedily, the most alike pair first, each merge
tested again on the merged groups; a pair found apart is not tried again
until one of its groups changes; groups seen :data:`POWERED` times are
tried first (see :class:`_Alike`).  Each test sees at most :data:`SAMPLE`
occurrences of a group, drawn with the compile's seed, so the test costs the
same on any corpus and the same corpus gives the same acts.

>>> import numpy as np
>>> from scipy import sparse
>>> labels = np.array([0] * 30 + [1] * 30 + [2] * 30)
>>> context = np.r_[np.zeros(60), np.ones(30)]   # clusters 0 and 1 are said in one context, cluster 2 in another
>>> features = sparse.csr_matrix(np.c_[1 - context, context])
>>> profile = np.c_[1 - context, context]
>>> found = Occurrences(labels, features, ("before", "before"), {"answers": profile})
>>> interchangeable(found, 3, {"answers": 0.5}, alpha=0.01, permutations=200, seed=0)
[[0, 1], [2]]
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse

SAMPLE = 300  # occurrences of a group a test looks at
MIN_COUNT = 2  # a context seen fewer times in a pair cannot tell the two apart
POWERED = 10  # occurrences from which a group is tried first (see _Alike)
# the customer's earlier words are tested by their few largest differences summed (what a customer says of
# themselves, "i'm a student", is a few words, each before a part of the occurrences) and by the squares of all of
# them summed (said in many words, "my budget is small", "money is tight", no few stand out).  Measured on the travel
# agent (seed 0): a plain phrasing of ten occurrences against one said after a budget, p 0.17 by the four largest,
# 0.014 by the squares; two plain phrasings 0.48 and 0.14; the squares alone merged "that is three thousand dollars
# so it should fit your budget" into the plain price act, which the four largest keep apart
EARLIER_WORDS = (4, "squares")
EARLIER = "earlier"  # the family of the customer's words said earlier in the interaction


@dataclass(frozen=True)
class Occurrences:
    """Where one role's speech clusters were said: per occurrence its cluster and its contexts.

    ``features``: occurrences x contexts, 1 where the occurrence had the context; ``families``: per context column
    its family ("before", "topic", ...; :data:`EARLIER` is tested on its own); ``profiles``: per
    alikeness measure, occurrences x dimensions, summed per group and compared by cosine.
    """

    labels: np.ndarray
    features: sparse.csr_matrix
    families: tuple[str, ...]
    profiles: dict
    # per occurrence, the stratum the permutation test shuffles within (the customer's: the topic it was answered
    # under), so that two clusters said in other proportions of the topics differ only where their contexts differ
    # within a topic
    strata: np.ndarray | None = None


def interchangeable(
    found: Occurrences,
    n_clusters: int,
    least: dict,
    *,
    alpha: float,
    permutations: int,
    seed: int,
    earlier_alpha: float = 0.0,
) -> list[list[int]]:
    """The clusters in groups the corpus uses interchangeably, each group's members in order, groups by first member.

    ``least``: per profile name, the cosine two groups must reach to be alike; ``alpha``: the level of the test on
    the contexts, ``earlier_alpha`` of the test on the customer's earlier words (0: not tested).
    """
    rng = np.random.default_rng(seed)
    members = {k: np.flatnonzero(found.labels == k) for k in range(n_clusters)}
    measures = {name: _Measure(profile, found.labels, n_clusters) for name, profile in found.profiles.items()}
    alike = _Alike(measures, least, np.bincount(found.labels[found.labels >= 0], minlength=n_clusters))
    tests = _Tests(found, alpha, permutations, rng, earlier_alpha)
    groups = {k: [k] for k in range(n_clusters)}
    while True:
        pair = alike.best()
        if pair is None:
            break
        a, b = pair
        if tests.apart(members[a], members[b]):
            alike.reject(a, b)
            continue
        groups[a] = sorted(groups[a] + groups.pop(b))
        members[a] = np.concatenate([members[a], members.pop(b)])
        alike.merge(a, b)
    return sorted(groups.values())


class _Measure:
    """One alikeness measure over groups: each group's summed profile (sparse rows), compared by cosine."""

    def __init__(self, profile, labels: np.ndarray, n: int):
        profile = sparse.csr_matrix(profile)
        rows = np.flatnonzero(labels >= 0)
        member = sparse.csr_matrix((np.ones(len(rows)), (labels[rows], rows)), shape=(n, profile.shape[0]))
        self.sums = sparse.lil_matrix(member @ profile)

    def all_cosines(self) -> np.ndarray:
        unit = _unit(self.sums.tocsr())
        return np.asarray((unit @ unit.T).todense())

    def merge(self, a: int, b: int) -> np.ndarray:
        """Group b's sums into group a's; returns a's cosines with every group."""
        self.sums[a] = self.sums[a] + self.sums[b]
        unit = _unit(self.sums.tocsr())
        return np.asarray((unit[a] @ unit.T).todense()).ravel()


def _unit(m: sparse.csr_matrix) -> sparse.csr_matrix:
    norms = np.sqrt(np.asarray(m.multiply(m).sum(axis=1)).ravel())
    norms[norms == 0] = 1.0
    return sparse.csr_matrix(sparse.diags(1.0 / norms) @ m)


class _Alike:
    """The pairs of groups alike enough to try, best first: every measure's cosine at least its bar, scored by
    the product of the cosines.

    Pairs of two groups seen :data:`POWERED` times come first, then a small group with a large one, then two
    small ones: a test of two groups of five occurrences can tell little apart, and two small clusters merged
    early (a memory-dependent phrasing and a plain one) would then join a large group as one, their difference
    diluted.  Tested against a large group, a small one's difference shows.
    """

    def __init__(self, measures: dict, least: dict, sizes: np.ndarray):
        self.measures, self.least = measures, least
        self.sizes = sizes.astype(np.int64).copy()
        n = next(iter(measures.values())).sums.shape[0]
        self.alive = np.ones(n, dtype=bool)
        self.rejected = np.zeros((n, n), dtype=bool)
        self.score = np.ones((n, n))
        self.ok = np.ones((n, n), dtype=bool)
        for name, measure in measures.items():
            cosine = measure.all_cosines()
            self.score *= cosine
            self.ok &= cosine >= least[name] - 1e-12
        np.fill_diagonal(self.ok, False)

    def best(self) -> tuple[int, int] | None:
        candidate = self.ok & ~self.rejected & self.alive[:, None] & self.alive[None, :]
        candidate = np.triu(candidate, 1)
        if not candidate.any():
            return None
        powered = (self.sizes >= POWERED).astype(float)
        score = np.where(candidate, self.score + powered[:, None] + powered[None, :], -1.0)
        a, b = np.unravel_index(int(np.argmax(score)), score.shape)  # ties: the first pair in order
        return int(a), int(b)

    def reject(self, a: int, b: int) -> None:
        self.rejected[a, b] = self.rejected[b, a] = True

    def merge(self, a: int, b: int) -> None:
        """Group b joins group a: a's cosines are computed again, and a may be tried with anyone again."""
        self.alive[b] = False
        self.sizes[a] += self.sizes[b]
        self.rejected[a, :] = self.rejected[:, a] = False
        score, ok = np.ones(len(self.alive)), np.ones(len(self.alive), dtype=bool)
        for name, measure in self.measures.items():
            cosine = measure.merge(a, b)
            score *= cosine
            ok &= cosine >= self.least[name] - 1e-12
        ok[a] = False
        self.score[a, :] = self.score[:, a] = score
        self.ok[a, :] = self.ok[:, a] = ok


class _Tests:
    """Does some context tell two groups of occurrences apart?"""

    def __init__(
        self, found: Occurrences, alpha: float, permutations: int, rng: np.random.Generator, earlier_alpha=0.0
    ):
        families = np.asarray(found.families, dtype=object)
        self.earlier = np.flatnonzero(families == EARLIER)
        self.contexts = np.flatnonzero(families != EARLIER)
        self.features = found.features.tocsr()
        self.strata = found.strata
        self.alpha, self.permutations, self.rng = alpha, permutations, rng
        self.earlier_alpha = earlier_alpha

    def apart(self, a: np.ndarray, b: np.ndarray) -> bool:
        a, b = self._sample(a), self._sample(b)
        if self._differ(a, b, self.contexts, 1, self.alpha):
            return True
        if not self.earlier_alpha or not len(self.earlier):
            return False
        half = self.earlier_alpha / 2  # two statistics, each at half the level
        return any(self._differ(a, b, self.earlier, top, half) for top in EARLIER_WORDS)

    def _sample(self, rows: np.ndarray) -> np.ndarray:
        if len(rows) <= SAMPLE:
            return rows
        return np.sort(self.rng.choice(rows, SAMPLE, replace=False))

    def _splits(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """(len(a) + len(b)) x (permutations + 1): 1 where an occurrence is in the first group; column 0 as the
        groups are, the others shuffled (within each stratum, where there are strata)."""
        n, n_a = len(a) + len(b), len(a)
        split = np.zeros((n, self.permutations + 1))
        split[:n_a, 0] = 1.0
        if self.strata is None:
            for k in range(1, self.permutations + 1):
                split[self.rng.permutation(n)[:n_a], k] = 1.0
            return split
        strata = self.strata[np.concatenate([a, b])]
        for stratum in np.unique(strata):
            rows = np.flatnonzero(strata == stratum)
            in_a = int(split[rows, 0].sum())
            for k in range(1, self.permutations + 1):
                split[rows[self.rng.permutation(len(rows))[:in_a]], k] = 1.0
        return split

    def _differ(self, a: np.ndarray, b: np.ndarray, columns: np.ndarray, top: int | str, alpha: float) -> bool:
        """The permutation test: are the ``top`` largest standardised differences of a context's rate summed (or,
        ``top="squares"``, all of them squared), beyond chance?"""
        x = self.features[np.concatenate([a, b])][:, columns]
        counts = np.asarray(x.sum(axis=0)).ravel()
        seen = np.flatnonzero(counts >= MIN_COUNT)
        x, counts = x[:, seen].tocsc(), counts[seen]
        if x.shape[1] == 0:
            return False
        n, n_a = x.shape[0], len(a)
        rate = counts / n
        spread = np.sqrt(np.clip(rate * (1 - rate), 0.0, None) * (1 / n_a + 1 / (n - n_a)))
        spread[spread <= 1e-12] = np.inf  # a context every occurrence has (or none) tells nothing
        split = self._splits(a, b)
        in_a = np.asarray(x.T @ split) / n_a
        in_b = (counts[:, None] - in_a * n_a) / (n - n_a)
        z = np.abs(in_a - in_b) / spread[:, None]
        if top == "squares":
            largest = np.square(z).sum(axis=0)
        elif top == 1 or z.shape[0] <= top:
            largest = z.max(axis=0) if top == 1 else z.sum(axis=0)
        else:
            largest = -np.partition(-z, top - 1, axis=0)[:top].sum(axis=0)
        p = (1 + np.sum(largest[1:] >= largest[0] - 1e-12)) / (self.permutations + 1)
        return p < alpha
