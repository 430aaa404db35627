"""The compiler's parameters, one frozen dataclass per stage, validated once.

Kept apart from the stages so that ``cuecard compile --help`` can show the
defaults without importing numpy, scipy or networkx.  The thesis's
thresholds are counts on its 192-interaction corpus; theta1 and theta2 are
stored per interaction and multiplied by the corpus size, so they transfer to
corpora of other sizes.  Where a default differs from the thesis, docs/compiler.md
("Departures from the thesis") says why, with the figures measured.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace

from cuecard.runtime.errors import ParameterError

THESIS_INTERACTIONS = 192

FITS = ("cosine", "mean", "sum", "lift")
SEEDINGS = ("modularity", "communities", "components")
PAIRS = ("agent", "all")
RULES = ("smoothed", "argmax")
EXAMPLES = ("typical", "covering")
AFTER_CHOICES = ("counts", "product")
COUNT_AS = ("clusters", "heard")
REPRESENTATIONS = ("ngram", "embedding", "ngram+embedding")
CUTS = ("dynamic", "height")
MERGES = ("both", "agent", "customer", "none")
EARLIER = ("fold", "apart", "merge")
# SpeechClusteringParams.cut_height per representation of the clustered vectors: the middle of the heights at which
# the height cut found DSTC11's development intents best (docs/benchmarks.md); cosine distances between stem n-gram
# vectors run higher than between sentence embeddings
CUT_HEIGHTS = {"ngram": 0.86, "embedding": 0.44}


def _check(ok: bool, name: str, value, want: str) -> None:
    if not ok:
        raise ParameterError(f"{name} must be {want}, not {value!r}")


@dataclass(frozen=True)
class SpeechClusteringParams:
    min_cluster_size: int = 5
    deep_split: int = 2
    max_mean_distance: float = 0.85  # a cluster whose members are farther apart on average is noise
    max_assign_distance: float = 0.6  # farther than this from every centroid: unclustered
    # chosen by benchmarks/sample_size.py (docs/compiler.md): past 8,000 utterances the clusters agree with
    # gold no better, and the clustering's time and memory grow with the square of the sample
    sample_size: int = 8_000
    seed: int = 0
    # how the average-linkage tree is cut: "dynamic", Dynamic Tree Cut (the thesis), or "height": every merge up to
    # cut_height kept, so each cluster's members are no farther from its parts, on average, than that cosine
    # distance; clusters under min_cluster_size go to the second pass like the dynamic cut's leftovers.  On real
    # customer-service utterances (DSTC11's development set) the height cut found the intents far better than the
    # dynamic one, for n-grams and sentence embeddings alike (docs/benchmarks.md: benchmarks/intent_clustering.py)
    cut: str = "dynamic"
    cut_height: float = CUT_HEIGHTS["ngram"]  # the compiler clusters stem n-grams; CUT_HEIGHTS has the embedding's

    def as_dict(self) -> dict:
        out = asdict(self)
        if self.cut == "dynamic":
            # written only when used: a compile without it is byte for byte what it was before it existed
            del out["cut"], out["cut_height"]
        return out

    def __post_init__(self):
        _check(
            isinstance(self.min_cluster_size, int) and self.min_cluster_size >= 2,
            "min_cluster_size",
            self.min_cluster_size,
            "an integer >= 2",
        )
        _check(self.deep_split in range(5), "deep_split", self.deep_split, "0, 1, 2, 3 or 4")
        _check(self.cut in CUTS, "cut", self.cut, " or ".join(map(repr, CUTS)))
        _check(0 < self.cut_height < 2, "cut_height", self.cut_height, "a cosine distance in (0, 2)")
        _check(0 < self.max_mean_distance <= 2, "max_mean_distance", self.max_mean_distance, "in (0, 2]")
        _check(0 < self.max_assign_distance <= 2, "max_assign_distance", self.max_assign_distance, "in (0, 2]")
        _check(
            isinstance(self.sample_size, int) and self.sample_size >= 10,
            "sample_size",
            self.sample_size,
            "an integer >= 10",
        )


@dataclass(frozen=True)
class TopicParams:
    theta1: float = 6 / THESIS_INTERACTIONS  # filter: support count per interaction
    theta2: float = 10 / THESIS_INTERACTIONS  # seed pairs: support count per interaction (thesis: 90)
    theta3: float = 0.4  # minimum Fit
    theta4: float = 2.0  # best Fit / second-best Fit (thesis: 3, "chosen arbitrarily")
    min_window: int = 2
    max_window: int = 5
    max_iterations: int = 300
    min_lift: float = 2.0  # cuecard's addition to seeding, see topics.seed_topics
    fit: str = "cosine"  # how support enters equation 4.5.2, see topics.fits
    # "modularity": Louvain on the whole filtered graph (topic_clustering.modularity_seeds); "communities": Louvain on
    # the pairs above theta2 (measured at resolution 0.4); "components": the thesis's connected components of them
    seeding: str = "modularity"
    resolution: float = 0.9  # Louvain resolution (see topic_clustering.modularity_seeds)
    pairs: str = "agent"  # which pairs of actions count as support, see topics.role_support ("all": the thesis)

    def __post_init__(self):
        for name in ("theta1", "theta2"):
            _check(getattr(self, name) >= 0, name, getattr(self, name), "a support count per interaction >= 0")
        _check(0 <= self.theta3 <= 1, "theta3", self.theta3, "a Fit between 0 and 1")
        _check(self.theta4 >= 1, "theta4", self.theta4, ">= 1 (times better than the second-best topic)")
        _check(
            isinstance(self.min_window, int)
            and isinstance(self.max_window, int)
            and 2 <= self.min_window <= self.max_window,
            "window",
            (self.min_window, self.max_window),
            "integers with 2 <= min_window <= max_window",
        )
        _check(self.fit in FITS, "fit", self.fit, " or ".join(map(repr, FITS)))
        _check(self.seeding in SEEDINGS, "seeding", self.seeding, " or ".join(map(repr, SEEDINGS)))
        _check(self.pairs in PAIRS, "pairs", self.pairs, " or ".join(map(repr, PAIRS)))
        _check(self.resolution > 0, "resolution", self.resolution, "> 0")
        _check(self.max_iterations >= 1, "max_iterations", self.max_iterations, ">= 1")


@dataclass(frozen=True)
class ActParams:
    """Which speech clusters become one act (:mod:`cuecard.compiler.interchangeable`, stages.acts).

    Two clusters are one act when they are alike where a rule sees them -- the same answers, the same topics --
    and no context of theirs tells them apart (a permutation test at level ``act_alpha``).
    """

    # whose clusters merge into acts: "both" roles, "agent" or "customer" only, or "none" (the thesis: every speech
    # cluster is an action, named by its typical utterance)
    acts: str = "both"
    # alike: the cosine of what two agent clusters answer (the customer's words before them) at least this, of the
    # acts that reply to two customer clusters at least act_replies ...
    act_answers: float = 0.5
    act_replies: float = 0.5
    # ... and the cosine of the topics they were said under at least this
    act_topics: float = 0.9
    act_alpha: float = 0.01  # a context that tells two clusters apart at this level keeps them two acts
    # an agent cluster the customer's words earlier in the interaction tell apart from the act it answers like, at
    # this level: a phrasing that speaks to what the customer said of themselves ("... which is good value on a
    # student budget", thesis chapter 2) ...
    act_earlier_alpha: float = 0.05
    # ... is "fold": part of that act, its utterances counted there, but not a phrasing the robot says in turn (it
    # cannot know whom it fits); "apart": an act of its own (for a memory plugin, which can tell: compile --plugin
    # memory); "merge": a phrasing like any other (the test is not made)
    act_earlier: str = "fold"
    act_permutations: int = 200  # of the permutation test
    # an act's phrasings (and examples) are those of its clusters holding at least this share of its utterances
    # (the largest always): a small cluster of an act is mostly recognition noise, which a robot must not say and
    # a reader need not read; its utterances still count for the act
    act_phrasing_share: float = 0.05

    def __post_init__(self):
        _check(self.acts in MERGES, "acts", self.acts, " or ".join(map(repr, MERGES)))
        _check(0 <= self.act_answers <= 1, "act_answers", self.act_answers, "a cosine in [0, 1]")
        _check(0 <= self.act_replies <= 1, "act_replies", self.act_replies, "a cosine in [0, 1]")
        _check(0 <= self.act_topics <= 1, "act_topics", self.act_topics, "a cosine in [0, 1]")
        _check(0 < self.act_alpha < 1, "act_alpha", self.act_alpha, "a level in (0, 1)")
        _check(0 < self.act_earlier_alpha < 1, "act_earlier_alpha", self.act_earlier_alpha, "a level in (0, 1)")
        _check(self.act_earlier in EARLIER, "act_earlier", self.act_earlier, " or ".join(map(repr, EARLIER)))
        _check(
            isinstance(self.act_permutations, int) and self.act_permutations >= 20,
            "act_permutations",
            self.act_permutations,
            "an integer >= 20",
        )
        _check(0 <= self.act_phrasing_share <= 1, "act_phrasing_share", self.act_phrasing_share, "a share in [0, 1]")


@dataclass(frozen=True)
class CompileParams:
    speech: SpeechClusteringParams = field(default_factory=SpeechClusteringParams)
    topics: TopicParams = field(default_factory=TopicParams)
    acts: ActParams = field(default_factory=ActParams)
    # the keyword block's weight beside the n-grams, in clustering and in the runtime's matcher alike
    keyword_weight: float = 0.5
    theta5: float = 0.6  # P_trans threshold for a topic trigger (agent actions, customer words)
    theta5_customer: float = 0.9  # P_trans threshold for a customer action (the thesis: theta5); see stages.triggers
    min_trigger_count: int = 5  # P_trans from fewer occurrences is chance: no trigger
    topic_words: bool = True  # P_trans for the customer's words too (see compiler.topic_words); False: the thesis
    # a topic word's turns move to its topic at these odds or more times the odds of any turn (compiler.topic_words;
    # chosen by measurement: docs/compiler.md); 0: no such test
    word_odds: float = 5.0
    # a topic also takes the actions outside every cluster whose P_trans names it; False: the thesis
    complete_topics: bool = True
    # a topic also takes the agent actions the replay says mostly in it (see stages.triggers.said_under)
    replayed_triggers: bool = True
    # an agent speech action said in two topics, each in its own words, is split in one per topic (stages.topic_actions)
    topic_actions: bool = True
    # how a (customer action, topic) rule is chosen: "argmax" of its counts (the thesis), or "smoothed" (reply_model)
    rules: str = "smoothed"
    # also a rule conditioned on the agent's previous action, where the replies after it differ (stages.rules); a
    # departure for human corpora, where what the agent asked last decides the answer to "yes"; False: the thesis
    after_rules: bool = False
    # how an after rule's answer is chosen: "counts", the replies seen after the pair (customer action, previous
    # action) alone, or "product", the customer action's and the previous action's replies combined and the pair's
    # own over them (compiler.after_choice): most pairs of a large human corpus are seen once or twice
    after_choice: str = "counts"
    # which customer action a training turn's reply counts under when the rules are counted: the speech cluster the
    # turn was put in ("clusters", the thesis), or the action the rule set's own matcher places it on ("heard"), as
    # the runtime will place a turn like it (stages.rules); on STAR's bank domain the two agree on 76% of the turns
    count_as: str = "clusters"
    # agent actions of one topic (or none) that are one template with other values ("it will be sunny ... in detroit",
    # "it will be raining ... in chicago": what a database said) count together when a rule is chosen
    # (compiler.answer_families), with at most this share of their words different; False: the thesis
    answer_families: bool = False
    family_distance: float = 0.3
    # a topic's rule is kept only where, replayed under the topic state the runtime estimates (not in hindsight),
    # its answer was the reply more often than the answer of the rule without the topic; False: the thesis
    topic_rule_check: bool = False
    # how the rule set's matcher reads utterances: "ngram" (stem n-grams and keywords), "embedding" (the sentence
    # embedding of cuecard[embeddings], declared in the file's matcher) or "ngram+embedding" (each half of the
    # similarity); the speech clustering stays on n-grams
    representation: str = "ngram"
    min_support: int = 2  # pairs seen once are pruned
    max_examples: int = 8  # example utterances kept per action (beside its phrasings)
    # which: the most "typical" (nearest the cluster's centroid), or "covering" it (farthest-point sampling)
    examples: str = "typical"
    max_alternatives: int = 3
    # an alternative listed in a rule is this probable; an answer a topic rule may choose has this share of the
    # evidence of the customer action's best-evidenced answer (compiler.reply_model)
    min_alternative: float = 0.1
    # for a scoring plugin to choose from (a memory-dependent answer is a rare sibling of the usual one): a rule
    # also lists up to this many of the answers its own action could have been, however improbable; 0: none
    plugin_alternatives: int = 0
    evidence: int = 3  # source turns named per rule
    # a rule on a topic or a previous action that decides no turn of the corpus replayed through the rule set is not
    # written (compiler.rule_use): counted in hindsight, it holds where the runtime's own state never goes
    drop_undecided: bool = True

    def __post_init__(self):
        _check(0 <= self.keyword_weight <= 10, "keyword_weight", self.keyword_weight, "between 0 and 10")
        _check(0 < self.theta5 <= 1, "theta5", self.theta5, "a probability in (0, 1]")
        _check(0 <= self.word_odds <= 1000, "word_odds", self.word_odds, "between 0 and 1000")
        _check(0 < self.theta5_customer <= 1, "theta5_customer", self.theta5_customer, "a probability in (0, 1]")
        _check(self.min_support >= 1, "min_support", self.min_support, ">= 1")
        _check(self.rules in RULES, "rules", self.rules, " or ".join(map(repr, RULES)))
        _check(
            self.representation in REPRESENTATIONS,
            "representation",
            self.representation,
            " or ".join(map(repr, REPRESENTATIONS)),
        )
        _check(
            self.after_choice in AFTER_CHOICES, "after_choice", self.after_choice, " or ".join(map(repr, AFTER_CHOICES))
        )
        _check(self.count_as in COUNT_AS, "count_as", self.count_as, " or ".join(map(repr, COUNT_AS)))
        _check(self.examples in EXAMPLES, "examples", self.examples, " or ".join(map(repr, EXAMPLES)))
        _check(0 < self.family_distance < 1, "family_distance", self.family_distance, "a share of words in (0, 1)")
        _check(self.max_examples >= 1, "max_examples", self.max_examples, ">= 1")
        _check(0 <= self.plugin_alternatives <= 50, "plugin_alternatives", self.plugin_alternatives, "in 0..50")

    def as_dict(self) -> dict:
        out = asdict(self)
        out["speech"] = self.speech.as_dict()
        if not self.plugin_alternatives:
            # written only when used: a compile without it is byte for byte what it was before it existed
            del out["plugin_alternatives"]
        if not self.word_odds:
            del out["word_odds"]
        if not self.after_rules:
            del out["after_rules"]
        if self.after_choice == "counts":
            del out["after_choice"]
        if self.count_as == "clusters":
            del out["count_as"]
        if not self.answer_families:
            del out["answer_families"], out["family_distance"]
        if not self.topic_rule_check:
            del out["topic_rule_check"]
        if self.representation == "ngram":
            del out["representation"]
        return out


# The departures measured on human corpora (docs/evaluation.md, "On real corpora"), as flat options: customer acts
# merged only where their replies are nearly one act's, a person's name or an
# account number is no topic word, long and varied human turns are placed farther from their cluster, "yes"
# answers what the agent asked last (chosen from what answers the customer action and what follows the agent's
# action, where the pair is seen too rarely to say), a reply carrying what a database said is one answer, and a
# topic found in the phases and names of human talk answers only where the runtime's own topic state bears it out.
# Not the defaults: the defaults are the thesis's, measured on the simulated shops, where product names carry topics.
HUMAN_CORPUS = {
    # two customer clusters are one act only where the acts replying to them are nearly the same: a human corpus's
    # replies, merged into few acts, are alike for many requests (CamRest676, STAR: docs/evaluation.md, "On real
    # corpora")
    "act_replies": 0.85,
    "topic_words": False,
    "max_assign_distance": 0.8,
    "after_rules": True,
    "after_choice": "product",
    "count_as": "heard",
    "answer_families": True,
    "topic_rule_check": True,
}
PRESETS = {"thesis": {}, "human": HUMAN_CORPUS}


def params_from_options(preset: str | None = None, **options) -> CompileParams:
    """The parameters for flat options, as a command line has them; an option that is None keeps its default.

    ``preset`` (a key of :data:`PRESETS`) sets its options first; an option given here wins over it.

    >>> params_from_options(theta2=20 / 192, min_cluster_size=8, max_examples=None).speech.min_cluster_size
    8
    >>> params = params_from_options("human", after_rules=False)
    >>> params.topic_words, params.speech.max_assign_distance, params.after_rules, params.answer_families
    (False, 0.8, False, True)
    """
    if preset is not None and preset not in PRESETS:
        raise ParameterError(f"preset must be {' or '.join(map(repr, PRESETS))}, not {preset!r}")
    given = {**PRESETS.get(preset or "thesis", {})}
    given.update({name: value for name, value in options.items() if value is not None})
    defaults = CompileParams()
    speech = {k: given.pop(k) for k in list(given) if k in SpeechClusteringParams.__dataclass_fields__}
    topics = {k: given.pop(k) for k in list(given) if k in TopicParams.__dataclass_fields__}
    acts = {k: given.pop(k) for k in list(given) if k in ActParams.__dataclass_fields__}
    if "cut_height" in speech and speech.get("cut", defaults.speech.cut) != "height":
        raise ParameterError("cut_height is the height cut's: give cut='height' with it (--cut height)")
    unknown = sorted(
        set(given) - set(CompileParams.__dataclass_fields__) | {k for k in given if k in ("speech", "topics", "acts")}
    )
    if unknown:
        raise ParameterError(f"unknown compile parameter(s): {', '.join(unknown)}")
    return replace(
        defaults,
        speech=replace(defaults.speech, **speech),
        topics=replace(defaults.topics, **topics),
        acts=replace(defaults.acts, **acts),
        **given,
    )
