"""The stage runner: each stage fills in its own field of the state; memory profiling is opt-in."""

import os
from collections import Counter
from dataclasses import fields

import pytest
from helpers import ROOT

from cuecard.compiler.answer_families import answer_families
from cuecard.compiler.params import ActParams, CompileParams, params_from_options
from cuecard.compiler.pipeline import STAGES, compile_corpus
from cuecard.compiler.replay import EstimatorTracker, count_replies, decide, replay
from cuecard.compiler.reply_model import ReplyModel
from cuecard.compiler.stages.rules import topic_rule_for_plugin
from cuecard.compiler.stages.triggers import said_under
from cuecard.compiler.state import CompileState, Exchange, Sequence, located_id, speech_id
from cuecard.corpus.readers import read_corpus
from cuecard.runtime.errors import CuecardError, ParameterError
from cuecard.runtime.interpreter import Interpreter
from cuecard.runtime.loader import loads
from cuecard.runtime.model import Action, RuleSet, Topic
from cuecard.runtime.writer import dump
from cuecard.simulation.scenario import load_scenario
from cuecard.simulation.simulator import simulate

SAMPLE = os.path.join(ROOT, "examples", "travel_agent", "corpus.jsonl")


@pytest.fixture(scope="module")
def interactions():
    return list(read_corpus(SAMPLE))


def test_each_stage_fills_in_only_its_own_fields(interactions):
    state = CompileState.start(interactions[:30], CompileParams(), "stages")
    assert all(not t.gold for i in state.interactions for t in i.turns)  # gold is gone before the first stage
    for stage in STAGES:
        before = {f.name: getattr(state, f.name) for f in fields(state)}
        state = stage.run(state)
        changed = {name for name, value in before.items() if getattr(state, name) is not value}
        assert changed or stage.name == "topic actions", stage.name  # it splits what is mixed; 30 interactions mix none
        assert changed <= {
            "turns",
            "utterances",
            "vectors",
            "actions",
            "sequences",
            "catalogue",
            "topics",
            "draft",
            "fitted",
            "ruleset",
        }, (stage.name, changed)
        assert stage.summary(state)
    assert state.ruleset.rules and state.draft.topics is not None


def test_memory_is_profiled_only_when_asked(interactions):
    _, plain = compile_corpus(interactions[:20])
    _, profiled = compile_corpus(interactions[:20], profile_memory=True)
    assert all(s.peak_mib is None for s in plain.stages)
    assert all(s.peak_mib is not None and s.peak_mib >= 0 for s in profiled.stages)
    assert [s.summary for s in plain.stages] == [s.summary for s in profiled.stages]


def _replayed(report):
    state = report.state
    members = {a: t.id for t in state.draft.topics for a in t.actions}
    return count_replies(replay(state.sequences, EstimatorTracker(Interpreter(state.draft, scorers=[]), members)))


def test_replay_counts_what_the_argmax_rules_counted(interactions):
    ruleset, report = compile_corpus(interactions, CompileParams(rules="argmax"))
    counts = _replayed(report)
    for rule in ruleset.rules:
        customer, topic = rule.condition("customer"), rule.condition("topic")
        if customer is None:
            continue
        seen = counts.by_topic[(customer.value, topic.value)] if topic else counts.overall[customer.value]
        assert seen[rule.says] == rule.support


def test_smoothed_topic_rules_say_what_was_said_in_their_topic(interactions):
    params = CompileParams()
    assert params.rules == "smoothed"
    ruleset, report = compile_corpus(interactions, params)
    counts = _replayed(report)
    topic_rules = [r for r in ruleset.rules if r.condition("customer") and r.condition("topic")]
    assert topic_rules
    for rule in topic_rules:
        topic = rule.condition("topic").value
        said_in_topic = sum(seen[rule.says] for (_, t), seen in counts.by_topic.items() if t == topic)
        assert said_in_topic >= params.min_support and rule.support >= params.min_support, rule


def test_located_ids_round_trip():
    assert speech_id(located_id("hello_there", "door")) == "hello_there"
    assert speech_id("wait") == "wait"


def test_params_from_options_routes_each_option_to_its_stage():
    params = params_from_options(min_cluster_size=8, theta2=20 / 192, pairs="all", theta5=0.7, max_examples=None)
    assert params.speech.min_cluster_size == 8 and params.topics.theta2 == 20 / 192 and params.topics.pairs == "all"
    assert params.theta5 == 0.7 and params.max_examples == CompileParams().max_examples
    with pytest.raises(ParameterError, match="unknown compile parameter"):
        params_from_options(theta9=1)
    with pytest.raises(ValueError, match="theta3"):  # a ParameterError is a ValueError, as in scikit-learn ...
        params_from_options(theta3=1.5)
    with pytest.raises(CuecardError):  # ... and a CuecardError, so the CLI reports it cleanly
        params_from_options(deep_split=9)
    with pytest.raises(ParameterError, match="word_odds"):
        params_from_options(word_odds=-1)
    # recorded where used: a compile without the test writes what it wrote before the test existed
    assert "word_odds" not in params_from_options(word_odds=0).as_dict()
    assert params_from_options().as_dict()["word_odds"] == CompileParams().word_odds > 0
    assert "after_rules" not in CompileParams().as_dict()
    assert params_from_options(after_rules=True).as_dict()["after_rules"] is True


PRICES = ("twelve hundred", "three thousand", "eight thousand")


def _prices_per_action(ruleset):
    return [
        {p for p in PRICES for e in a.examples if p in e} for a in ruleset.actions if a.role == "agent" and a.examples
    ]


def test_topic_actions_split_the_answers_two_packages_share_a_phrase_in():
    """ "That is three / eight thousand dollars which is good value on a student budget" cluster together by their
    long shared phrase; the topic actions stage gives each package its own action (the simulated travel agent)."""
    corpus = list(simulate(load_scenario("travel-agent"), 192, seed=0))
    clusters = ActParams(acts="none")  # the speech clusters themselves, before they are merged into acts
    split, _ = compile_corpus(corpus, CompileParams(acts=clusters))
    mixed, _ = compile_corpus(corpus, CompileParams(topic_actions=False, acts=clusters))
    two_prices = [sum(len(prices) > 1 for prices in _prices_per_action(r)) for r in (mixed, split)]
    assert two_prices[0] >= 2 and two_prices[1] < two_prices[0], two_prices  # (a small three-way cluster stays mixed)
    # the question asked after every package ("is there anything else ...") is not split
    assert sum(a.id.startswith("is_there_anything_else") for a in split.actions) == sum(
        a.id.startswith("is_there_anything_else") for a in mixed.actions
    )
    # a part that kept the cluster's id is its own topic's alone, listed once (seed 0 listed two parts twice, and a
    # seed-4 compile under the embedding made one the trigger of two topics, a file that did not load)
    for topic in split.topics:
        assert len(set(topic.actions)) == len(topic.actions) and len(set(topic.triggers)) == len(topic.triggers)
    triggered = Counter(a for topic in split.topics for a in topic.triggers)
    assert max(triggered.values()) == 1
    assert loads(dump(split)) is not None  # loads: no trigger of two topics


def test_plugin_alternatives_list_the_rarer_replies_too():
    seen = Counter(plain=40, with_memory=3, other_memory=2, once=1)
    assert decide(seen, CompileParams()).alternatives == ()  # below min_alternative: a plugin could not choose them
    wide = decide(seen, CompileParams(plugin_alternatives=5))
    assert wide.action == "plain" and wide.probability == decide(seen, CompileParams()).probability
    assert [a for a, _ in wide.alternatives] == ["with_memory", "other_memory"]  # seen once: still pruned


def test_for_a_plugin_a_topic_gets_its_own_rule_where_it_has_answers_the_rule_without_topic_does_not_list():
    # silence is answered by waiting in both cameras' topics; the nikon's introductions are said only there
    by_topic = {
        ("<silence>", "nikon"): Counter(wait=30, intro_nikon=4, intro_nikon_for_travel=2),
        ("<silence>", "sony"): Counter(wait=30, intro_sony=4),
    }
    members = {"intro_nikon": "nikon", "intro_nikon_for_travel": "nikon", "intro_sony": "sony"}
    model = ReplyModel.fit(by_topic, member_of=members)
    params = CompileParams(plugin_alternatives=2)
    overall = Counter(wait=60, intro_nikon=4, intro_sony=4, intro_nikon_for_travel=2)
    base = decide(overall, params)
    assert [a for a, _ in base.alternatives] == ["intro_nikon", "intro_sony"]  # the rarest nikon answer is left out
    nikon = topic_rule_for_plugin(model, "<silence>", "nikon", None, base, params)
    assert nikon.action == "wait" and nikon.probability <= base.probability  # shared with the added answers
    assert {a for a, _ in nikon.alternatives} == {"intro_nikon", "intro_nikon_for_travel"}  # not the sony's
    assert nikon.probability + sum(p for _, p in nikon.alternatives) <= 1.0
    # nothing the rule without topic lacks: no rule
    assert topic_rule_for_plugin(model, "<silence>", "sony", None, base, params) is None


def test_the_closings_own_actions_stay_in_the_closing_though_said_under_a_product():
    """A customer who says "i'll think it over" at the canon is still talking about the canon when the agent says
    goodbye there: the replay says the goodbye under the canon, and unless it stays it would leave the closing
    for the canon's topic (at 5,000 camera-shop interactions the cameras' topics took every closing and then one
    another)."""
    actions = (
        Action("tell_me_about_the_canon", "customer", "tell me about the canon"),
        Action("think_it_over", "customer", "i'll think it over"),
        Action("canon_answer", "agent", "the canon is our most popular"),
        Action("thanks_for_stopping", "agent", "thanks for stopping by"),
    )
    draft = RuleSet(
        name="shop",
        actions=actions,
        topics=(
            Topic("canon", ("canon_answer",), ("canon_answer",), words=("canon",)),
            Topic("closing", ("thanks_for_stopping",), ()),
        ),
    )
    visit = (
        Exchange("tell_me_about_the_canon", "canon_answer", "tell me about the canon", "the canon is ...", 0),
        Exchange("think_it_over", "thanks_for_stopping", "i'll think it over", "thanks for stopping by", 1),
    )
    sequences = [Sequence(f"visit{k}", visit) for k in range(8)]
    params = CompileParams()
    assert said_under(draft, sequences, params) == {"canon": ["thanks_for_stopping"]}
    assert said_under(draft, sequences, params, stay=frozenset({"thanks_for_stopping"})) == {}


def test_replay_hears_each_utterance_once_and_tracks_topics_as_the_runtime_does(interactions):
    """The tracker keeps the hearing of every distinct utterance; its topics are still estimate_topic's, per turn."""
    from cuecard.runtime.loader import load

    interpreter = Interpreter(load(os.path.join(ROOT, "rules", "travel_agent.yaml")), scorers=[])
    state = CompileState.start(interactions, CompileParams(), "replay")
    for stage in STAGES[:5]:  # through the sequences
        state = stage.run(state)
    calls = Counter()
    hearing = interpreter.hearing
    interpreter.hearing = lambda text: calls.update([text]) or hearing(text)
    tracker = EstimatorTracker(interpreter)
    topics = [(exchange, topic) for _, exchange, topic in replay(state.sequences, tracker)]
    assert calls and max(calls.values()) == 1
    said = [ex.text for ex, _ in topics if ex.text]
    assert len(said) > len(calls)  # the corpus says some things more than once
    expected = []
    for seq in state.sequences:
        topic = None
        for exchange in seq.exchanges:
            if exchange.text:
                topic = interpreter.estimate_topic(exchange.text, topic) or topic
            expected.append(topic)
            topic = interpreter.agent_topic.get(exchange.agent, topic)
    assert [topic for _, topic in topics] == expected
    assert len({t for t in expected if t}) >= 3


def _hotel_desk(path):
    """A desk where "yes please" is answered by what the clerk asked last: booked, or what else is needed."""
    import random

    rng = random.Random(0)
    yes = ["yes please", "yes please do", "yeah yes please", "oh yes please"]
    with open(path, "w", encoding="utf-8") as fh:
        for i in range(40):
            said = [
                (rng.choice(["hello there", "hi there", "hello"]), "hi how can i help you today"),
                (rng.choice(["i want a room for tonight", "a room for tonight"]), "would you like to book the room"),
                (rng.choice(yes), "great the room is booked for you"),
                (rng.choice(["thank you", "thanks a lot"]), "is there anything else i can do"),
            ]
            if i % 3 == 0:
                said += [(rng.choice(yes), "sure what else do you need"), ("a taxi to the station", "it will wait")]
            said.append((rng.choice(["no thanks goodbye", "goodbye"]), "goodbye and enjoy your stay"))
            _write_exchanges(fh, f"desk-{i}", said)
    return list(read_corpus(path))


def _write_exchanges(fh, interaction: str, said) -> None:
    """One interaction, its (customer, agent) utterance pairs as turns, as a line of a JSONL corpus."""
    import json

    turns = [{"speaker": s, "text": t} for pair in said for s, t in zip(("customer", "agent"), pair)]
    fh.write(json.dumps({"id": interaction, "turns": turns}) + "\n")


def test_after_rules_answer_by_what_the_agent_said_last(tmp_path):
    from cuecard.runtime.interpreter import Session
    from cuecard.runtime.lint import lint_result
    from cuecard.runtime.loader import check_text
    from cuecard.runtime.writer import dump

    corpus = _hotel_desk(tmp_path / "desk.jsonl")
    plain, _ = compile_corpus(corpus, CompileParams())
    assert not any(r.condition("after") for r in plain.rules)  # the thesis's rules: not unless asked for
    ruleset, _ = compile_corpus(corpus, CompileParams(after_rules=True))
    after = [r for r in ruleset.rules if r.condition("after")]
    assert after and all(r.condition("customer") and r.support >= 2 for r in after)
    said = {r.says for r in ruleset.rules if not r.condition("after")}
    assert all(r.condition("after").value in said for r in after)  # after an action the robot can say
    for rule in after:
        base = next(r for r in ruleset.rules if r.conditions == rule.conditions[:1])
        assert rule.says != base.says  # written only where the replies after it differ
        assert ruleset.rules.index(base) < ruleset.rules.index(rule)
    assert not [d for d in lint_result(check_text(dump(ruleset))) if d.severity == "error"]

    rule = after[0]
    yes = next(a for a in ruleset.actions if a.id == rule.condition("customer").value).utterances[0]
    session = Session(Interpreter(ruleset, scorers=[]))
    replies = [session.say(text) for text in ("hello", "a room for tonight", yes, "thank you", yes)]
    anything_else, what_else = replies[3:]
    assert "anything else" in anything_else.says and "what else" in what_else.says
    assert what_else.trace.rule == rule and anything_else.action == rule.condition("after").value


FORECASTS = [
    Action(
        "sunny_tuesday_detroit",
        "agent",
        "It will be Sunny all day on Tuesday in Detroit, with temperatures of around 30 degrees.",
    ),
    Action(
        "raining_sunday_chicago",
        "agent",
        "It will be Raining all day on Sunday in Chicago, with temperatures of around 28 degrees.",
    ),
    Action(
        "cloudy_monday_boston",
        "agent",
        "It will be Cloudy all day on Monday in Boston, with temperatures of around 12 degrees.",
    ),
]
ASK_CITY = Action("for_what_city", "agent", "For what city would you like the weather?")


def test_answer_families_are_one_template_with_other_values_within_one_topic():
    open_, closed = Action("it_is_open", "agent", "it is open"), Action("it_is_closed", "agent", "it is closed")
    families = answer_families([*FORECASTS, ASK_CITY, open_, closed], {}, 0.3)
    assert {families[a.id] for a in FORECASTS} == {"sunny_tuesday_detroit"}
    assert ASK_CITY.id not in families  # another template
    assert open_.id not in families and closed.id not in families  # too short to tell values from meaning
    # a topic's answers differ because the topics do: never one family across topics
    apart = answer_families(FORECASTS, {"sunny_tuesday_detroit": "detroit", "raining_sunday_chicago": "chicago"}, 0.3)
    assert apart == {}
    at_door = Action("cloudy_monday_boston@door", "agent", FORECASTS[2].says, location="door")
    assert at_door.id not in answer_families([*FORECASTS, at_door], {}, 0.3)
    assert answer_families(FORECASTS, {}, 0.1) == {}  # four of sixteen words differ


def test_decide_counts_a_family_together_and_says_its_member_said_most():
    seen = Counter(
        {"for_what_city": 4, "sunny_tuesday_detroit": 3, "raining_sunday_chicago": 2, "cloudy_monday_boston": 1}
    )
    assert decide(seen, CompileParams()).action == "for_what_city"  # each forecast alone is rarer than the question
    families = answer_families([*FORECASTS, ASK_CITY], {}, 0.3)
    choice = decide(seen, CompileParams(), families)
    assert choice.action == "sunny_tuesday_detroit" and choice.support == 6  # one seen once counts in its family
    assert choice.probability == 0.6 and choice.alternatives == (("for_what_city", 0.4),)
    assert decide(Counter({"cloudy_monday_boston": 1}), CompileParams(), families) is None  # min_support holds


def _weather_desk(path):
    """A weather desk: the question is asked where the agent does not know the city, else answered with what
    the forecast database said (a different forecast each time: one template, other values)."""
    import random

    rng = random.Random(0)
    skies, cities = ["sunny", "raining", "cloudy", "snowing", "windy"], ["detroit", "chicago", "boston", "denver"]
    days = ["monday", "tuesday", "wednesday", "thursday", "friday"]
    with open(path, "w", encoding="utf-8") as fh:
        for i in range(60):
            city, day = rng.choice(cities), rng.choice(days)
            forecast = (
                f"it will be {rng.choice(skies)} all day on {day} in {city} "
                f"with temperatures of around {rng.randint(10, 35)} degrees"
            )
            question = rng.choice(["what is the weather like", "what will the weather be like", "how is the weather"])
            said = [(rng.choice(["hello there", "hi there", "hello"]), "hello how can i help you")]
            said += [(question, "for what city would you like the weather"), (city, forecast)] if i % 3 == 0 else []
            said += [(question, forecast)] if i % 3 else []
            said.append((rng.choice(["thank you goodbye", "thanks bye"]), "goodbye and have a nice day"))
            _write_exchanges(fh, f"weather-{i}", said)
    return list(read_corpus(path))


def test_answer_families_answer_the_question_with_what_the_database_said(tmp_path):
    corpus = _weather_desk(tmp_path / "weather.jsonl")
    answers = {}
    for families in (False, True):
        # the speech clusters, not merged into acts (which count the forecasts together too: see tests/compiler/acts)
        ruleset, _ = compile_corpus(corpus, CompileParams(answer_families=families, acts=ActParams(acts="none")))
        says = {a.id: a.says for a in ruleset.actions}
        asked = {a.id for a in ruleset.actions if a.role == "customer" and "weather" in a.says}
        # every rule for the question, with a topic or without: a topic's rule answers it in that topic
        answers[families] = [
            says[r.says] for r in ruleset.rules if r.condition("customer") and r.condition("customer").value in asked
        ]
    # two in three were answered with a forecast, each forecast another action: the question outnumbers each one
    assert answers[False] and all(a == "for what city would you like the weather" for a in answers[False])
    assert answers[True] and all(a.startswith("it will be") for a in answers[True])
    assert "answer_families" not in CompileParams().as_dict()
    assert CompileParams(answer_families=True).as_dict()["family_distance"] == 0.3
    with pytest.raises(ParameterError, match="family_distance"):
        params_from_options(family_distance=1.5)


def test_topic_rule_check_keeps_the_topic_rules_the_runtimes_own_state_bears_out(interactions):
    from cuecard.runtime.fitting import fit_ruleset
    from cuecard.runtime.rule_index import customer_key

    plain, _ = compile_corpus(interactions, CompileParams())
    checked, report = compile_corpus(interactions, CompileParams(topic_rule_check=True))
    topic_rules = {(r.conditions, r.says) for r in plain.rules if r.condition("topic")}
    kept = [r for r in checked.rules if r.condition("topic")]
    assert 0 < len(kept) < len(topic_rules)
    assert {(r.conditions, r.says) for r in kept} <= topic_rules  # only ever fewer: none is chosen otherwise
    # each one kept was said more often than the rule without the topic, replayed as the runtime tracks the topic
    state = report.state
    interpreter = Interpreter(state.draft, scorers=[], fitted=fit_ruleset(state.draft))
    heard = count_replies(replay(state.sequences, EstimatorTracker(interpreter))).by_topic
    base = {customer_key(r): r.says for r in checked.rules if len(r.conditions) == 1}
    for rule in kept:
        seen = heard[(customer_key(rule), rule.condition("topic").value)]
        if customer_key(rule) in base:
            assert seen[rule.says] > seen[base[customer_key(rule)]], rule
    assert CompileParams(topic_rule_check=True).as_dict()["topic_rule_check"] is True
    assert "topic_rule_check" not in CompileParams().as_dict()
