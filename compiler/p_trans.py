"""P_trans (thesis equation 4.5.3): how often what follows an action is in each topic.

For a customer action, what follows is the agent's reply; for an agent
action, the agent's next action.  Counted over the occurrences whose
following agent action has a topic at all: most agent actions belong to none
(the thesis clustered 53% of actions into topics), and counting those as
evidence against every topic would make each small topic's P_trans fall under
theta5.
"""

from __future__ import annotations

from collections import Counter, defaultdict

from cuecard.runtime.rule_index import SILENCE, UNKNOWN


def p_trans(sequences, topic_of: dict[str, str]) -> dict[str, Counter]:
    """Action id -> topic -> how often the agent action that follows it is in the topic."""
    counts: dict[str, Counter] = defaultdict(Counter)
    for seq in sequences:
        exchanges = seq.exchanges
        for t, ex in enumerate(exchanges):
            following = exchanges[t + 1].agent if t + 1 < len(exchanges) else None
            if ex.customer not in (SILENCE, UNKNOWN) and ex.agent in topic_of:
                counts[ex.customer][topic_of[ex.agent]] += 1  # the reply to a customer action
            if ex.agent is not None and following in topic_of:
                counts[ex.agent][topic_of[following]] += 1
    return counts


def most_likely_topic(seen: Counter, min_count: int) -> tuple[str, float] | None:
    """(topic, P_trans) of the topic that most often follows, or None when seen fewer than ``min_count`` times."""
    total = sum(seen.values())
    best, n = max(
        ((tid, c) for tid, c in seen.items() if tid is not None), key=lambda x: (x[1], x[0]), default=(None, 0)
    )
    if best is None or total < min_count:
        return None
    return best, n / total
