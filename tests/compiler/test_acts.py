"""The acts stage: speech clusters the corpus uses interchangeably become one act with its phrasings, named by
what its utterances say.  The simulator's gold judges the merges here; the compiler never reads it."""

import re
from collections import Counter
from dataclasses import replace

import numpy as np
import pytest
from helpers import cuecard
from scipy import sparse

from cuecard.compiler.action_names import ActWords, act_names, name_act
from cuecard.compiler.interchangeable import Occurrences, interchangeable
from cuecard.compiler.params import params_from_options
from cuecard.compiler.pipeline import STAGES, compile_corpus
from cuecard.compiler.state import CompileState
from cuecard.corpus.turn_taking import normalise_turns
from cuecard.runtime.loader import load
from cuecard.runtime.names import name_support
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate


def _before_and_after_acts(seed: int, **options):
    corpus = list(simulate(load_scenario("travel-agent"), 192, seed=seed))
    state = CompileState.start(corpus, params_from_options(**options), "travel-agent")
    for stage in STAGES:
        if stage.name == "acts":
            return corpus, state, stage.run(state)
        state = stage.run(state)
    raise AssertionError("no acts stage")


def _gold_of(corpus, role):
    """(interaction, turn) -> what the simulator says the turn was: the agent's act, product and attribute (the
    evaluation's judge compares these), the customer's intent."""
    normal = [normalise_turns(i) for i in corpus]

    def of(u):
        gold = normal[u.interaction].turns[u.turn].gold
        if role == "agent":
            carries = gold.get("carries") or {}
            return carries.get("act"), carries.get("product"), carries.get("attribute")
        return gold.get("intent")

    return of


@pytest.fixture(scope="module", params=[0, 1])
def merged(request):
    return _before_and_after_acts(request.param)


def _impurity(state, corpus, role) -> float:
    """The share of a role's clustered utterances whose gold is not their action's majority gold."""
    gold = _gold_of(corpus, role)
    said: dict = {}
    for u, label in zip(state.utterances[role], state.actions[role].labels):
        if label >= 0:
            said.setdefault(int(label), Counter())[gold(u)] += 1
    total = sum(sum(c.values()) for c in said.values())
    return sum(sum(c.values()) - c.most_common(1)[0][1] for c in said.values()) / total


@pytest.mark.parametrize("seed", [0, 1])
def test_no_act_joins_what_the_gold_tells_apart(seed):
    """Merging two acts the gold tells apart (the london and the desert price, each 2% of the utterances) would
    raise the share of utterances off their act's gold by as much; the speech clusters' own mixing is the floor."""
    corpus = list(simulate(load_scenario("travel-agent"), 192, seed=seed))
    _, clusters = compile_corpus(corpus, params_from_options(acts="none"))
    _, acts = compile_corpus(corpus)
    for role in ("agent", "customer"):
        assert _impurity(acts.state, corpus, role) <= _impurity(clusters.state, corpus, role) + 0.005, role
        assert len(acts.state.actions[role].ids) < 0.6 * len(clusters.state.actions[role].ids)  # phrasings merged


def test_three_goodbyes_are_one_act_with_their_phrasings(merged):
    _, _, after = merged
    agent = after.actions["agent"]
    goodbyes = [
        k
        for k, says in enumerate(agent.says)
        if {says, *agent.also_says[k]} & {"bye have a nice day", "thanks for stopping by"}
    ]
    assert len(goodbyes) == 1
    phrasings = {agent.says[goodbyes[0]], *agent.also_says[goodbyes[0]]}
    assert {"bye have a nice day", "thanks for stopping by", "thank you for coming have a great day"} <= phrasings


def test_memory_dependent_phrasings_are_not_said_in_turn_unless_kept_apart():
    """ "... which is good value on a student budget" is said only after the customer said they are a student:
    folded into the plain act (not one of its phrasings), or, for a memory plugin, an act of its own."""
    _, _, folded = _before_and_after_acts(0)
    _, _, apart = _before_and_after_acts(0, act_earlier="apart")

    def phrasings(state):
        agent = state.actions["agent"]
        return [{says, *agent.also_says[k]} for k, says in enumerate(agent.says)]

    budget = "budget"
    for acts in phrasings(folded):
        assert all(budget not in p for p in acts) or all(budget in p for p in acts)
    with_memory = [acts for acts in phrasings(apart) if any(budget in p for p in acts)]
    assert with_memory and all(all(budget in p for p in acts) for acts in with_memory)
    assert len(apart.actions["agent"].ids) > len(folded.actions["agent"].ids)


def test_compiled_names_are_said_by_their_acts_utterances():
    corpus = list(simulate(load_scenario("travel-agent"), 192, seed=0))
    ruleset, _ = compile_corpus(corpus)
    judged = [s for s in map(name_support, ruleset.actions) if s is not None]
    assert sum(s >= 0.5 for s in judged) >= 0.9 * len(judged)
    assert len(set(a.id for a in ruleset.actions)) == len(ruleset.actions)


def test_without_acts_the_actions_are_the_speech_clusters():
    corpus = list(simulate(load_scenario("travel-agent"), 192, seed=0))
    clusters, _ = compile_corpus(corpus, params_from_options(acts="none"))
    acts, _ = compile_corpus(corpus)
    assert all(not a.also_says for a in clusters.actions)
    assert any(a.also_says for a in acts.actions)
    assert len(acts.actions) < len(clusters.actions) and len(acts.rules) < len(clusters.rules)


def test_the_same_corpus_gives_the_same_acts():
    corpus = list(simulate(load_scenario("travel-agent"), 192, seed=2))
    first, _ = compile_corpus(corpus)
    second, _ = compile_corpus(corpus)
    assert first == second


def test_interchangeable_merges_clusters_said_alike_and_keeps_apart_what_a_context_tells():
    rng = np.random.default_rng(0)
    labels = np.repeat([0, 1, 2, 3], 40)
    # 0 and 1: one act in two phrasings (same contexts); 2: answered in the same place, followed by another
    # context; 3: said somewhere else
    before = np.r_[np.zeros(120), np.ones(40)]
    after = np.r_[rng.random(80) < 0.5, np.ones(40), rng.random(40) < 0.5].astype(float)
    features = sparse.csr_matrix(np.c_[1 - before, before, after, 1 - after])
    found = Occurrences(labels, features, ("before",) * 2 + ("after",) * 2, {"answers": np.c_[1 - before, before]})
    groups = interchangeable(found, 4, {"answers": 0.5}, alpha=0.01, permutations=200, seed=0)
    assert groups == [[0, 1], [2], [3]]


def test_names_come_from_the_words_most_utterances_share():
    assert name_act(["that is ten days"], ["that is ten days", "ten days", "it lasts ten days"]) == "ten_days"
    assert name_act(["tell me about london"], ["tell me about london", "tell me about the london trip"]) == (
        "tell_me_about_london"
    )
    # two acts that would get one name: the later one adds the word that tells it apart
    plain = ActWords.of(["three thousand dollars"], ["three thousand dollars", "that is three thousand dollars"])
    said = ["three thousand dollars"] * 2 + [
        "three thousand dollars on a budget",
        "three thousand dollars within budget",
    ]
    budget = ActWords.of(["three thousand dollars"], said)
    assert act_names([plain, budget], {"wait"}) == ["three_thousand_dollars", "three_thousand_dollars_budget"]


def test_a_merged_act_renamed_and_given_a_phrasing_by_hand_survives_a_recompile(tmp_path):
    """docs/hand-editing.md, through the real CLI on real files."""
    corpus = tmp_path / "travel.jsonl"
    assert cuecard("simulate", "travel-agent", "-o", str(corpus), "--no-progress").returncode == 0
    rules = tmp_path / "rules.yaml"
    assert cuecard("compile", str(corpus), "-o", str(rules), "--no-progress", "--no-cache").returncode == 0
    ruleset = load(str(rules))
    rule = next(r for r in ruleset.rules if r.says and len(ruleset.action(r.says).phrasings) > 1)
    act = ruleset.action(rule.says)
    text = rules.read_text()
    # rename the act everywhere, add a phrasing, mark the rule as the person's
    text = re.sub(rf"\b{re.escape(act.id)}\b", "my_act", text)
    text = text.replace(f"      - {act.says}\n", f"      - {act.says}\n      - one more way to say it\n", 1)
    line = rule.line.replace(act.id, "my_act")
    at = text.index(f"  - rule: {line}\n")
    own = text.index("    source: compiled\n", at)
    text = text[:own] + "    source: hand\n" + text[own + len("    source: compiled\n") :]
    rules.write_text(text)
    edited = load(str(rules))
    assert edited.action("my_act").phrasings[1] == "one more way to say it"
    again = cuecard("compile", str(corpus), "-o", str(rules), "--no-progress", "--no-cache")
    assert again.returncode == 0 and "1 kept (hand-written or locked)" in again.stdout
    recompiled = load(str(rules))
    assert recompiled.action("my_act") == replace(edited.action("my_act"), span=None)
    assert any(r.line == line and r.source == "hand" for r in recompiled.rules)
    assert (tmp_path / "rules.yaml.bak").exists()


@pytest.mark.parametrize("seed", [1, 3])
def test_every_phrasing_of_an_act_is_said_by_its_own_utterances(seed):
    """A phrasing is a typical utterance of the act's own members: a customer cluster the regrouping gave most of
    its members away from is told again from those it kept (seed 3: "so where is the boat cruise to antarctica"
    was the typical utterance of a cluster whose "where is" members moved, and stayed a "tell me about" phrasing)."""
    _, _, after = _before_and_after_acts(seed)
    for role in ("customer", "agent"):
        found = after.actions[role]
        said: dict = {}
        for u, label in zip(after.utterances[role], found.labels):
            if label >= 0:
                said.setdefault(int(label), set()).add(u.text)
        also = found.also_says or ((),) * len(found.ids)
        for k, (says, more) in enumerate(zip(found.says, also)):
            if found.sizes[k]:
                assert {says, *more} <= said[k], (role, found.ids[k], {says, *more} - said[k])


def test_an_example_repeating_a_phrasings_words_is_not_shown():
    from cuecard.compiler.example_cleaning import clean_examples
    from cuecard.runtime.model import Action

    goodbye = Action(
        "goodbye",
        "agent",
        "Thank you, goodbye.",
        examples=("Thank you goodbye.", "thanks, bye", "Have a nice day!", "have a nice day"),
        also_says=("Have a nice day.",),
    )
    (cleaned,) = clean_examples([goodbye], settings=None)
    assert cleaned.examples == ("thanks, bye",)  # the others say a phrasing's words (or another example's)


def test_examples_are_distinct_wordings_heard_again_the_most_said_first():
    """At scale the members most like the typical utterance are its own copies: the examples are distinct wordings,
    the most said first.  A wording said once is one only where each pair of its neighbouring words was said
    elsewhere too: a recognition error puts words side by side that nobody said."""
    from cuecard.compiler.typical_utterances import HeardPairs, most_typical
    from cuecard.runtime.vectorizer import UtteranceVectorizer

    texts = (
        ["how much is the desert trip"] * 20
        + ["so how much is the desert trip"] * 3
        + ["how much is the desert trip again"] * 5
        + ["how much is the desert trip now"]  # said once, its pair "trip now" by nobody else
        + ["so how much is the desert trip again"]  # said once, every pair of it said elsewhere
    )
    vectors = UtteranceVectorizer().fit_transform(texts)
    members = np.arange(len(texts))
    picked = [texts[i] for i in most_typical(texts, vectors, members, 0, 8)]
    assert picked == [
        "how much is the desert trip",
        "how much is the desert trip again",
        "so how much is the desert trip",
    ]
    heard = HeardPairs(texts)
    assert heard.heard_elsewhere("so how much is the desert trip again")
    assert not heard.heard_elsewhere("how much is the desert trip now")
    picked = [texts[i] for i in most_typical(texts, vectors, members, 0, 8, heard)]
    assert picked[:3] == [
        "how much is the desert trip",
        "how much is the desert trip again",
        "so how much is the desert trip",
    ]
    assert picked[3:] == ["so how much is the desert trip again"]


def test_a_customer_act_shows_no_wording_its_replies_deny():
    """No "tell me about" act shows a booking: every phrasing and example of a compiled customer act was answered,
    somewhere in the corpus, as the act usually is (the simulator's gold judges the result: seed 4 had "i'd like to
    book the city break in london" as a phrasing of the "tell me about london" its cluster joined for the name they
    share, answered "great choice")."""
    corpus = list(simulate(load_scenario("travel-agent"), 192, seed=4))
    ruleset, _ = compile_corpus(corpus)
    normal = [normalise_turns(i) for i in corpus]
    intent: dict = {}
    for interaction in normal:
        for turn in interaction.turns:
            if turn.speaker == "customer" and turn.text:
                intent.setdefault(turn.text, Counter())[(turn.gold or {}).get("intent")] += 1
    shown = []
    for action in ruleset.actions_of("customer"):
        gold = Counter(intent[t].most_common(1)[0][0] for t in action.utterances if t in intent)
        if gold and gold.most_common(1)[0][0] == "tell_me_about":
            shown += [t for t in action.utterances if t in intent and intent[t].most_common(1)[0][0] == "decide"]
    assert not shown, shown
