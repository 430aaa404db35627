"""The answer after the agent's previous action, from the customer action's replies and the previous action's.

A rule ``IF customer C, after P`` chosen from the replies counted after that
pair alone (:func:`..replay.decide`) rests on few turns: in all of STAR, 363
customer actions times 246 agent actions spread 31,000 training turns thinly,
and most pairs are seen once or twice.  But each half says much on its own:
what C is usually answered with, and what usually follows P ("could I get your
account number?" is followed by "and your PIN", whatever the customer said).
The *product* choice combines them as two independent experts,

    q(a) ~ P(a | C) * P(a | P) / P(a)

each smoothed towards how often ``a`` is said at all, and then lets the pair's
own replies speak over it, as ``beta`` turns' worth of prior:

    score(a) = (n(C, P, a) + beta * q(a)) / (n(C, P) + beta)

It is a naive-Bayes combination: a log-linear model of two features (the
customer action, the previous action), the simplest one that reads both
without needing them seen together.  A rule is written only for an answer said
after the pair at least once, and, where it was said after the pair fewer than
``min_support`` times (the pruning of every other rule), only where it usually
follows the previous action (:data:`FOLLOWS` of what follows it): a pair seen
once whose answer neither half bears out adds a rule that says what one turn
said.  Measured with ``--preset human`` (docs/evaluation.md,
"On real corpora"): all of STAR 45.6% -> 47.5% right, STAR hotel 45.5% -> 47.0%,
bank 56.4% -> 57.6%; CamRest676 16.3% -> 15.7% and weather 74.7% -> 74.5%,
whose pairs are few; the rule sets grow with the after rules (CamRest676 299
-> 850 rules).
"""

from __future__ import annotations

import math
from collections import Counter, defaultdict

from .replay import RuleChoice

# the smoothing: a reply's share under one expert is (its count + ALPHA * its overall share) / (their count + ALPHA)
ALPHA = 5.0
# the pair's own replies count against the product as this many turns (more: the product decides more)
BETA = 10.0
# a rule after a pair seen fewer than min_support times with its answer is written only where that answer follows
# the previous action this often (its usual follower): otherwise the pair's one reply is all it rests on
FOLLOWS = 0.5


def product_choices(counts, params, families: dict | None = None) -> dict:
    """(customer key, previous action) -> :class:`RuleChoice`, for the pairs ``counts.by_previous`` holds with a
    previous action (not the start of an interaction) whose choice was said after the pair at least once and rests
    on ``params.min_support`` turns or more.

    A choice's support is the turns its answer followed the customer action or the previous action: what the
    product rests on, where the pair itself may have been seen once.

    ``families`` (agent action -> family, :mod:`.answer_families`): a family's replies count as one answer, and
    the choice says the member the pair (or else the customer action, or else anyone) said most.
    """
    families = families or {}

    def family(action):
        return families.get(action, action)

    by_key: dict = defaultdict(Counter)
    by_previous: dict = defaultdict(Counter)
    overall: Counter = Counter()
    members: dict = defaultdict(Counter)  # family -> member -> times said
    for (key, previous), seen in counts.by_previous.items():
        for action, n in seen.items():
            f = family(action)
            by_key[key][f] += n
            by_previous[previous][f] += n
            overall[f] += n
            members[f][action] += n
    total = sum(overall.values())
    if not total:
        return {}
    prior = {f: n / total for f, n in overall.items()}

    out = {}
    for (key, previous), seen in counts.by_previous.items():
        if previous is None:
            continue
        pair: Counter = Counter()
        for action, n in seen.items():
            pair[family(action)] += n
        expert_c, expert_p = by_key[key], by_previous[previous]
        score = product_scores(pair, expert_c, expert_p, prior)
        ranked = sorted(score, key=lambda f: (-score[f], f))
        best = ranked[0]
        if not pair.get(best):
            continue  # an answer never seen after the pair: the rule without it stands
        if pair[best] < params.min_support and not _follows(best, expert_p, params.min_support):
            continue  # the pair too rarely seen, and what follows the previous action no help: the rule without it
        support = expert_c.get(best, 0) + expert_p.get(best, 0) - pair.get(best, 0)
        if support < params.min_support:
            continue
        alternatives = tuple(
            (_said_most(f, seen, members), round(score[f], 4))
            for f in ranked[1 : 1 + params.max_alternatives]
            if score[f] >= params.min_alternative
        )
        if params.plugin_alternatives:  # the rarer answers too, for a scoring plugin to choose from (as replay.decide)
            listed = {best} | {families.get(a, a) for a, _ in alternatives}
            extra = tuple((_said_most(f, seen, members), round(score[f], 4)) for f in ranked[1:] if f not in listed)
            alternatives += extra[: max(0, params.plugin_alternatives - len(alternatives))]
        out[(key, previous)] = RuleChoice(_said_most(best, seen, members), support, round(score[best], 4), alternatives)
    return out


def _follows(answer, after_previous: Counter, min_support: int) -> bool:
    """Does ``answer`` usually follow the previous action, whatever the customer said: in at least
    :data:`FOLLOWS` of the replies after it (``after_previous``), and ``min_support`` times?"""
    return after_previous.get(answer, 0) >= max(min_support, FOLLOWS * sum(after_previous.values()))


def product_scores(pair: Counter, by_customer: Counter, by_previous: Counter, prior: dict) -> dict:
    """Each answer either half has seen -> its score: the product of the two halves' smoothed shares over the
    prior, normalised, with the pair's own replies over it as ``BETA`` turns (the module's formula).

    ``prior``: answer -> its share of all replies (every answer the halves name has one).
    """
    c_total, p_total, n = sum(by_customer.values()), sum(by_previous.values()), sum(pair.values())

    def log_share(seen: Counter, total: int, a) -> float:
        return math.log((seen.get(a, 0) + ALPHA * prior[a]) / (total + ALPHA))

    candidates = set(by_customer) | set(by_previous) | set(pair)
    logs = {
        a: log_share(by_customer, c_total, a) + log_share(by_previous, p_total, a) - math.log(prior[a])
        for a in candidates
    }
    top = max(logs.values())
    z = sum(math.exp(v - top) for v in logs.values())
    return {a: (pair.get(a, 0) + BETA * math.exp(logs[a] - top) / z) / (n + BETA) for a in candidates}


def _said_most(f, seen: Counter, members: dict) -> str:
    """The member of family ``f`` said most after the pair, or else anywhere (ties: the first by name)."""
    here = {a: n for a, n in seen.items() if a in members[f]}
    pool = here or members[f]
    return min(pool, key=lambda a: (-pool[a], a))
