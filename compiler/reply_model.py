"""What the agent says to a customer action in a topic, when the corpus rarely saw the two together.

The thesis's rule is argmax P(agent action | customer action, topic) over
the counts.  Customer speech clusters are ways of saying something ("how long
is it", "how many nights is that"), each seen a few times, mostly in one or
two topics; so most (customer action, topic) pairs have no count, and the rule
without the topic answers them with the product seen most -- another
product's answer.  The corpus does show what is missing, without labels: the
agent actions that answer the same customer actions in different topics
("fourteen nights", "five nights", "ten days") are one question's answers.

So the choice factors as P(a | c, t) ~ P(a | t) P(c | a):

- P(a | t): how often the agent said a while the topic was t (the replay's
  counts, smoothed toward how often it said a at all, so a greeting back to
  a late "hello" stays possible);
- P(c | a): how often c was answered by a -- or by an action that answers
  the same customer actions as a (kernel-smoothed: agent actions weighted by
  the cosine of what they answer).  "ten days" was rarely said after "how
  many nights is that", but the answers that answer what "ten days" answers
  were.

In the replay's own words: under antarctica, "how many nights is that" gets
the antarctica answer that answers what the other packages' duration answers
answer.

>>> from collections import Counter
>>> by_topic = {("how_long", "desert"): Counter({"fourteen_nights": 6}),
...             ("how_long", "london"): Counter({"five_nights": 5}),
...             ("how_many_nights", "desert"): Counter({"fourteen_nights": 3}),
...             ("how_much", "london"): Counter({"twelve_hundred": 6}),
...             ("how_much", "desert"): Counter({"three_thousand": 5})}
>>> model = ReplyModel.fit(by_topic)
>>> model.best("how_many_nights", "london")[0][0]
'five_nights'
>>> model.best("how_much", "london")[0][0], model.best("how_much", "desert")[0][0]
('twelve_hundred', 'three_thousand')
>>> model.best_anywhere("how_many_nights")[0]  # whatever the topic: where it was said (the desert)
'fourteen_nights'
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse

from cuecard.runtime.rule_index import UNKNOWN

SAME_ANSWER = 0.5  # kernel (cosine squared) from which two actions of one topic are one answer in other words
SHARPNESS = 2  # the kernel is the cosine squared: what two answers share by chance (function words) counts little
TOPIC_PRIOR = 1.0  # pseudo-observations pulling P(a | t) toward P(a)
CUSTOMER_PRIOR = 1.0  # pseudo-observations pulling P(c | a) toward P(c)


@dataclass(frozen=True)
class ReplyModel:
    """P(a | t) and the kernel-smoothed P(c | a), over the counts of a replay."""

    customers: tuple[str, ...]
    agents: tuple[str, ...]
    topics: tuple[str | None, ...]
    said_in: np.ndarray  # topics x agents: P(a | t)
    answers: np.ndarray  # customers x agents: smoothed P(c | a)
    evidence: np.ndarray  # customers x agents: kernel-weighted counts behind answers
    said_count: np.ndarray  # topics x agents: how often a was said in t
    kernel: np.ndarray  # agents x agents: how alike two agent actions' answers are
    home: np.ndarray  # per agent action: the index of the topic it is a member of, or -1
    seen_in: np.ndarray  # customers x topics: how often the customer action was said in each topic

    @classmethod
    def fit(cls, by_topic: dict, contexts: dict | None = None, member_of: dict | None = None) -> ReplyModel:
        """From counts ``(customer key, topic) -> Counter(agent action)``.

        ``contexts`` (agent action -> a vector of what it answers) sets the
        kernel; by default an agent action's context is the customer actions
        it answered.  ``member_of`` maps the topics' member actions to their
        topic: a topic's members gather each other's scores (see :meth:`scores`).
        """
        customers = tuple(dict.fromkeys(c for c, _ in by_topic))
        topics = tuple(dict.fromkeys(t for _, t in by_topic))
        agents = tuple(dict.fromkeys(a for seen in by_topic.values() for a in seen))
        ci, ti, ai = ({x: i for i, x in enumerate(xs)} for xs in (customers, topics, agents))
        counts = np.zeros((len(customers), len(topics), len(agents)))
        for (c, t), seen in by_topic.items():
            for a, n in seen.items():
                counts[ci[c], ti[t], ai[a]] += n
        per_topic = counts.sum(axis=0)  # topics x agents
        per_customer = counts.sum(axis=1)  # customers x agents
        overall = per_topic.sum(axis=0)
        p_agent = overall / max(overall.sum(), 1.0)
        said_in = (per_topic + TOPIC_PRIOR * p_agent) / (per_topic.sum(axis=1, keepdims=True) + TOPIC_PRIOR)
        if contexts is not None:
            kernel = _context_kernel([contexts.get(a) for a in agents])
        else:
            kernel = _answer_kernel(per_customer, [i for i, c in enumerate(customers) if c != UNKNOWN])
        evidence = per_customer @ kernel  # customers x agents
        p_customer = per_customer.sum(axis=1) / max(per_customer.sum(), 1.0)
        answers = (evidence + CUSTOMER_PRIOR * p_customer[:, None]) / (evidence.sum(axis=0) + CUSTOMER_PRIOR)
        member_of = member_of or {}
        home = np.array([ti.get(member_of.get(a), -1) if member_of.get(a) in ti else -1 for a in agents])
        seen_in = counts.sum(axis=2)
        return cls(customers, agents, topics, said_in, answers, evidence, per_topic, kernel, home, seen_in)

    def scores(self, customer: str, topic: str | None) -> np.ndarray:
        """Unnormalised P(a | customer, topic) for every agent action (zeros for a customer or topic never seen).

        A member of the topic gathers the scores of the topic's members that
        answer alike (the kernel): a reply said in five phrasings is one
        answer, not five small ones, and must not lose to another answer said
        in one.  Another topic's members keep their own score only: answering
        alike is what they have in common with this topic's, the topic is what
        tells them apart.  (They are not ruled out: asked for another product
        by name, the agent answers with that product's introduction.)
        """
        if customer not in self.customers or topic not in self.topics:
            return np.zeros(len(self.agents))
        t = self.topics.index(topic)
        own = self.said_in[t] * self.answers[self.customers.index(customer)]
        home = self.home == t
        at_home = own * home
        return own + home * (self.kernel @ at_home - at_home)

    def best_anywhere(self, customer: str, min_said: float = 0.0) -> tuple | None:
        """(agent action, probability, evidence) for a customer action whatever the topic, or None.

        The topics' scores, weighted by how often the customer action was said
        in each: the fallback for a customer action no single reply was seen
        twice for.
        """
        if customer not in self.customers:
            return None
        c = self.customers.index(customer)
        weights = self.seen_in[c] / max(self.seen_in[c].sum(), 1.0)
        scores = sum(w * self.scores(customer, t) for w, t in zip(weights, self.topics) if w > 0)
        scores = np.where(self.said_count.sum(axis=0) >= min_said, scores, 0.0)
        if not np.any(scores):
            return None
        best = int(np.lexsort((np.arange(len(scores)), -scores))[0])
        return self.agents[best], float(scores[best] / scores.sum()), float(self.evidence[c, best])

    def member(self, agent: str) -> str | None:
        """The topic an agent action is a member of, or None."""
        i = self.home[self.agents.index(agent)] if agent in self.agents else -1
        return self.topics[i] if i >= 0 else None

    def same_answer(self, a: str, b: str) -> bool:
        """Are two agent actions one answer in other words: members of one topic (or of none) that answer alike?"""
        if a == b:
            return True
        if a not in self.agents or b not in self.agents:
            return False
        i, j = self.agents.index(a), self.agents.index(b)
        return self.home[i] == self.home[j] and self.kernel[i, j] >= SAME_ANSWER

    def best(
        self, customer: str, topic: str | None, k: int = 4, min_said: float = 0.0, min_share: float = 0.0
    ) -> list[tuple]:
        """Up to ``k`` (agent action, probability, evidence, times said in the topic), best first.

        Only actions said in the topic ``min_said`` times or more, and that
        answer the customer action: with at least ``min_share`` of the
        evidence of its best-evidenced answer.  ``evidence`` counts the
        customer action's answers by a or by actions that answer the same
        (kernel-weighted).

        Without ``min_share``, a topic's own frequent answers win where the
        customer action's real answer is rarely counted in the topic: "bye"
        is answered by a goodbye, which counts for the closing (the rules'
        hindsight), so under the cruise the smoothing prior of P(c | a) let
        "penguin watching", said twice after a misheard "bye", answer it.

        >>> from collections import Counter
        >>> model = ReplyModel.fit({("bye", "closing"): Counter(goodbye=40), ("bye", "cruise"): Counter(penguins=2),
        ...                         ("activities", "cruise"): Counter(penguins=20)})
        >>> model.best("bye", "cruise", min_said=2)[0][0]
        'penguins'
        >>> model.best("bye", "cruise", min_said=2, min_share=0.1)  # no answer of "bye" said in the cruise: no rule
        []
        """
        scores = self.scores(customer, topic)
        if not scores.any():
            return []
        said = self.said_count[self.topics.index(topic)]
        row = self.evidence[self.customers.index(customer)]
        scores = np.where((said >= min_said) & (row >= min_share * row.max()), scores, 0.0)
        if not scores.any():
            return []
        probabilities = scores / scores.sum()
        order = [i for i in np.lexsort((np.arange(len(scores)), -scores))[:k] if scores[i] > 0]
        return [(self.agents[i], float(probabilities[i]), float(row[i]), float(said[i])) for i in order]


def _answer_kernel(per_customer: np.ndarray, informative: list[int]) -> np.ndarray:
    """agents x agents: the cosine of what two agent actions answer (customer actions that were not placed left out)."""
    return _cosine(sparse.csr_matrix(per_customer[informative].T))  # agents x customers


def _context_kernel(rows) -> np.ndarray:
    """agents x agents: the cosine of given context vectors (sparse rows; None: no context)."""
    width = next((r.shape[1] for r in rows if r is not None), 1)
    empty = sparse.csr_matrix((1, width))
    return _cosine(sparse.vstack([r if r is not None else empty for r in rows]).tocsr())


def _cosine(profiles: sparse.csr_matrix) -> np.ndarray:
    norms = np.sqrt(np.asarray(profiles.multiply(profiles).sum(axis=1)).ravel())
    norms[norms == 0] = 1.0
    unit = sparse.diags(1.0 / norms) @ profiles
    kernel = (unit @ unit.T).toarray()
    np.fill_diagonal(kernel, 1.0)
    return kernel**SHARPNESS
