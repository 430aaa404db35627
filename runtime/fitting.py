"""What a rule set determines beyond its text: the matcher and the topic estimator, fit from its examples.

The rule set is the only source of truth; these are derived from it every
time it is loaded (a hand-added example takes effect on the next load), or
read back from the load cache (:mod:`.load_cache`), which holds exactly
what this fit gives.
"""

from __future__ import annotations

from dataclasses import dataclass

from .bulk import collector_paused
from .matcher import NearestCentroidMatcher, fit_matcher
from .model import RuleSet
from .topic_state import TopicStateEstimator
from .vectorizer import UtteranceVectorizer


@dataclass(frozen=True)
class FittedRuleSet:
    """A rule set with its refitted matcher and topic-state estimator: what an interpreter runs on."""

    ruleset: RuleSet
    vectorizer: UtteranceVectorizer
    matcher: NearestCentroidMatcher
    topic_estimator: TopicStateEstimator


def fit_ruleset(ruleset: RuleSet) -> FittedRuleSet:
    """Fit the matcher on the customer actions' utterances and the topic estimator on the same vectors."""
    with collector_paused():
        vectorizer, matcher, vectors, owners = fit_matcher(ruleset.actions_of("customer"), ruleset.matcher)
        estimator = TopicStateEstimator().fit_vectors(vectors, owners, ruleset)
    return FittedRuleSet(ruleset, vectorizer, matcher, estimator)
