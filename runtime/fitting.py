"""What a rule set determines beyond its text: the matcher and the topic estimator, fit from its examples.

The rule set is the only source of truth; these are derived from it every
time it is loaded (a hand-added example takes effect on the next load), or
read back from the load cache (:mod:`.load_cache`), which holds exactly
what this fit gives.
"""

from __future__ import annotations

from dataclasses import dataclass, field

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
    # what the matcher was fit on, so that a rule set with the same customer actions can reuse it (None: not kept)
    examples: tuple | None = field(default=None, repr=False, compare=False)
    # text -> what the vectorizer and matcher made of it: a function of the two alone, so shared with every fit that
    # reuses them (the interpreter fills it in, bounded)
    heard: dict = field(default_factory=dict, repr=False, compare=False)


def fit_ruleset(ruleset: RuleSet, like: FittedRuleSet | None = None, *, reusable: bool = False) -> FittedRuleSet:
    """Fit the matcher on the customer actions' utterances and the topic estimator on the same vectors.

    ``like``: a fit of another rule set.  When that one has the same customer actions and matcher settings, its
    vectorizer and matcher are this one's too (they are a function of those alone) and only the topic estimator,
    which depends on the topics' triggers, is fit again: the compiler replays its corpus under several drafts of
    one rule set that differ in their topics only.  ``reusable`` keeps what the matcher was fit on, so that a
    later fit can be ``like`` this one (the example vectors: tens of MB for a large rule set, so not by default).
    """
    customer = ruleset.actions_of("customer")
    with collector_paused():
        if like is not None and like.examples is not None and like.examples[:2] == (customer, ruleset.matcher):
            _, _, vectors, owners = like.examples
            vectorizer, matcher, heard = like.vectorizer, like.matcher, like.heard
        else:
            vectorizer, matcher, vectors, owners = fit_matcher(customer, ruleset.matcher)
            heard = {}
        estimator = TopicStateEstimator().fit_vectors(vectors, owners, ruleset)
    examples = (customer, ruleset.matcher, vectors, owners) if reusable else None
    return FittedRuleSet(ruleset, vectorizer, matcher, estimator, examples, heard)
