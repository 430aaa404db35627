import pytest
from helpers import TRAVEL

from cuecard.runtime.errors import RuleSetError, RuntimeStateError
from cuecard.runtime.interpreter import Interpreter, Session, State, Turn
from cuecard.runtime.loader import load, loads
from cuecard.runtime.plugins import ConstantScorer
from cuecard.runtime.writer import dump


def run(interpreter, *lines):
    session = Session(interpreter)
    return [session.say(line) if line is not None else session.silence() for line in lines]


@pytest.mark.parametrize(
    "opener, price, duration",
    [
        ("tell me about london", "london_price", "london_duration"),
        ("can you tell me more about the sahara desert", "sahara_price", "sahara_duration"),
        ("what about the antarctic cruise", "antarctica_price", "antarctica_duration"),
    ],
)
def test_same_ambiguous_question_answered_per_topic(travel_interpreter, opener, price, duration):
    _, a, b = run(travel_interpreter, opener, "how much is it?", "and how long is that trip")
    assert (a.action, b.action) == (price, duration)
    assert a.trace.customer_action == "how_much_is_it"
    assert a.trace.rule.condition("topic") is not None


def test_without_topic_the_ambiguous_question_asks_which(travel_interpreter):
    (d,) = run(travel_interpreter, "how much is it")
    assert d.action == "which_package_do_you_mean"
    assert d.trace.rule.condition("topic") is None


def test_topic_moves_are_explained(travel_interpreter):
    first, second = run(travel_interpreter, "tell me about london", "how much is it")
    assert first.trace.topic_before is None and first.trace.topic_after == "london"
    assert any(m.startswith("estimator") or m.startswith("agent action") for m in first.trace.topic_moves)
    assert second.trace.topic_moves == ()  # an ambiguous question does not move the topic


def test_not_understood_is_explicit(travel_interpreter):
    (d,) = run(travel_interpreter, "qwerty zxcv blorp")
    assert d.trace.customer_action is None and not d.trace.understood
    assert d.action == "sorry_could_you_say_that_again"


def test_silence_and_location(travel_interpreter):
    session = Session(travel_interpreter)
    session.move_to("door")
    assert session.silence().action == "welcome_come_in"
    session.move_to("desk")
    assert session.silence().action == "anything_else"
    with pytest.raises(RuntimeStateError):
        session.move_to("moon")


def test_previous_agent_action_condition(travel_interpreter):
    a, b, c = run(travel_interpreter, "i'll take the london trip", "okay", "okay")
    assert a.action == "great_choice"
    assert b.action == "ring_you_up_at_the_desk"
    assert c.action == "anything_else"


def test_step_is_pure_and_deterministic(travel_interpreter):
    state = State()
    s1, d1 = travel_interpreter.step(state, Turn("tell me about london"))
    s2, d2 = travel_interpreter.step(state, Turn("tell me about london"))
    assert state == State()
    assert s1 == s2 and d1 == d2
    again = Interpreter(load(TRAVEL))
    assert again.step(state, Turn("tell me about london"))[1] == d1


def test_trace_and_near_misses(travel_interpreter):
    _, d = run(travel_interpreter, "tell me about london", "how much is it")
    misses = travel_interpreter.near_misses(d.trace)
    topics = {m.needed for m in misses if m.differs_on == "topic"}
    assert {"desert", "antarctica"} <= topics
    assert d.trace.runner_ups and all(s <= d.trace.similarity for _, s in d.trace.runner_ups)


TINY = """
cuecard: 1
name: tiny
actions:
  hello: {role: customer, says: hello, examples: [hi, hello there]}
  hi_there: {role: agent, says: Hi there!}
  howdy: {role: agent, says: Howdy!}
  london_intro: {role: agent, says: London!}
topics:
  london: {}
rules:
  - IF customer hello THEN topic london
  - rule: IF customer hello, topic london THEN say hi_there
    probability: 0.6
    alternatives: {howdy: 0.4}
  - IF otherwise THEN say london_intro
"""


def test_topic_rules_apply_before_the_reply():
    interp = Interpreter(loads(TINY), scorers=[])
    (d,) = run(interp, "hello")
    assert d.trace.topic_rule is not None and d.trace.topic_after == "london"
    assert d.action == "hi_there"


def test_plugins_rescore_candidates():
    rs = loads(TINY)
    scorer = ConstantScorer(scores={"hi_there": 0.1, "howdy": 0.9}).fit()
    plugin = type("P", (), {"kind": "constant", "weight": 1.0})()
    interp = Interpreter(rs, scorers=[(plugin, scorer)])
    (d,) = run(interp, "hello")
    assert d.action == "howdy"
    scores = {c.action: c.score for c in d.trace.candidates}
    assert scores["howdy"] == pytest.approx(0.36) and scores["hi_there"] == pytest.approx(0.06)
    assert dict(d.trace.candidates[0].plugin_scores) == {"constant": 0.9}


def test_default_rule_answers_what_nothing_else_does():
    interp = Interpreter(loads(TINY), scorers=[])
    (d,) = run(interp, "completely unrelated words")
    assert d.action == "london_intro"


def test_an_operators_override_moves_the_topic_like_a_chosen_action(travel_interpreter):
    session = Session(travel_interpreter)
    session.say("tell me about london")
    session.agent_did("sahara_overview")  # the operator talked about the desert instead
    assert session.state.topic == "desert" and session.state.previous_agent_action == "sahara_overview"
    assert session.say("how much is it?").action == "sahara_price"
    with pytest.raises(RuntimeStateError, match="unknown agent action 'tell_me_about_london'"):
        session.agent_did("tell_me_about_london")  # a customer action


def test_an_override_undoes_the_topic_move_of_the_reply_it_replaces():
    interp = Interpreter(
        loads("""
cuecard: 1
name: override
topics:
  london: {triggers: [london_intro]}
actions:
  hello: {role: customer, says: hello}
  london_intro: {role: agent, says: The London trip is a city break.}
  hi_there: {role: agent, says: Hi there!}
rules:
  - IF customer hello THEN say london_intro
"""),
        scorers=[],
    )
    session = Session(interp)
    assert session.say("hello").action == "london_intro" and session.state.topic == "london"
    session.agent_did("hi_there")  # what was said instead moves no topic: the London intro never happened
    assert session.state.topic is None and session.state.previous_agent_action == "hi_there"
    session.agent_did("london_intro")
    assert session.state.topic == "london"
    session.agent_did(None)  # the agent said something the rule set has no action for
    assert session.state.topic is None and session.state.previous_agent_action is None


WORDS = """
cuecard: 1
name: words
topics:
  london: {words: [london, city]}
  desert: {words: [sahara]}
actions:
  tell_me_about: {role: customer, says: tell me about it, examples: [tell me about london, tell me about the sahara]}
  how_much_is_it: {role: customer, says: how much is it, examples: [what does it cost]}
  london_price: {role: agent, says: That is $1200.}
  sahara_price: {role: agent, says: That is $3000.}
  which_one: {role: agent, says: Which trip do you mean?}
rules:
  - IF customer how_much_is_it, topic london THEN say london_price
  - IF customer how_much_is_it, topic desert THEN say sahara_price
  - IF customer how_much_is_it THEN say which_one
  - IF customer tell_me_about THEN say which_one
"""


def test_a_topic_word_moves_the_topic_and_the_next_rule_follows():
    session = Session(Interpreter(loads(WORDS), scorers=[]))
    decision = session.say("tell me about the Sahara")
    assert session.state.topic == "desert" and decision.trace.topic_moves == ("word 'sahara': none -> desert",)
    assert session.say("how much is it").action == "sahara_price"
    session.say("tell me about the cities")  # compared by stem: "cities" is a word of london ("city")
    assert session.state.topic == "london"
    assert session.say("how much is it").action == "london_price"


def test_words_of_two_topics_or_an_unknown_utterance_move_nothing():
    session = Session(Interpreter(loads(WORDS), scorers=[]))
    session.say("tell me about london or the sahara")
    assert session.state.topic is None
    session.say("zebra sahara quantum")  # like no example: recognition noise, no evidence of a topic
    assert session.state.topic is None and session.last.trace.customer_action is None


def test_a_topic_word_typed_with_one_slip_moves_the_topic():
    session = Session(Interpreter(loads(WORDS), scorers=[]))
    decision = session.say("tell me about the sahra")
    moves = decision.trace.topic_moves
    assert session.state.topic == "desert" and moves == ("word 'sahra' (a slip of 'sahara'): none -> desert",)
    session.say("tell me about lodon")  # a deletion
    assert session.state.topic == "london"
    session.say("tell me about the sahrae")  # two edits: no slip
    assert session.state.topic == "london"


def test_a_word_the_rule_set_uses_or_a_short_word_is_no_slip_and_word_typos_0_turns_slips_off():
    known = WORDS.replace("examples: [what does it cost]", "examples: [what does it cost, is the londen tour open]")
    session = Session(Interpreter(loads(known), scorers=[]))
    session.say("tell me about londen")  # one edit from london, but an example of this rule set says it
    assert session.state.topic is None
    session.say("tell me about the ciby")  # "city" is too short for one edit to tell a slip from another word
    assert session.state.topic is None
    strict = loads(WORDS.replace("name: words", "name: words\nmatcher: {word_typos: 0}"))
    assert strict.matcher.word_typos == 0
    session = Session(Interpreter(strict, scorers=[]))
    session.say("tell me about the sahra")
    assert session.state.topic is None
    assert "word_typos: 0" in dump(strict) and "word_typos" not in dump(loads(WORDS))
    with pytest.raises(RuleSetError, match=r":4:23: CC102 field .matcher.word_typos. must be at most 2"):
        loads(WORDS.replace("name: words", "name: words\nmatcher: {word_typos: 3}"))


def test_a_word_one_slip_from_the_words_of_two_topics_moves_nothing():
    two = WORDS.replace("desert: {words: [sahara]}", "desert: {words: [sahara, londen]}")
    session = Session(Interpreter(loads(two), scorers=[]))
    session.say("tell me about londn")  # one edit from london and from londen
    assert session.state.topic is None


NAMED = """
cuecard: 1
name: named
topics:
  london: {words: [london]}
  desert: {words: [sahara]}
actions:
  about_the_sahara:
    role: customer
    says: what about the sahara trip
    examples: [what about the sahara trip, so the sahara trip then, and the sahara trip]
  about_london: {role: customer, says: what about london, examples: [what about london, tell me about london]}
  tell_me_about: {role: customer, says: tell me about it, examples: [tell me about london, tell me about the sahara]}
  how_much_is_it: {role: customer, says: how much is it}
  london_intro: {role: agent, says: The London trip is a city break.}
  sahara_intro: {role: agent, says: The Sahara trip crosses the desert.}
  london_price: {role: agent, says: That is $1200.}
  sahara_price: {role: agent, says: That is $3000.}
rules:
  - IF customer about_london THEN say london_intro
  - IF customer about_the_sahara THEN say sahara_intro
  - IF customer tell_me_about THEN say london_intro
  - IF customer how_much_is_it, topic london THEN say london_price
  - IF customer how_much_is_it, topic desert THEN say sahara_price
"""


def test_an_utterance_placed_on_an_action_whose_examples_name_a_topic_is_about_that_topic():
    session = Session(Interpreter(loads(NAMED), scorers=[]))
    session.say("what about london")
    decision = session.say("so the desert trip then")  # names no topic word; placed on about_the_sahara
    assert decision.trace.customer_action == "about_the_sahara" and session.state.topic == "desert"
    assert decision.trace.topic_moves == ("about_the_sahara, whose examples say 'sahara': london -> desert",)
    assert session.say("how much is it").action == "sahara_price"
    session.say("what about london")  # the utterance's own word comes first
    assert session.state.topic == "london"
    session.say("tell me about the city")  # its examples name two topics: it names neither
    assert session.state.topic == "london"


@pytest.mark.parametrize("naming, named", [(9, True), (8, False)])
def test_an_action_names_a_topic_when_nine_in_ten_of_its_utterances_do(naming, named):
    # what it says ("tell me about it") and the examples that name nothing come first: counting stops once too
    # few are left to name a topic
    examples = [f"tell me more {k}" for k in range(9 - naming)] + [f"the sahara trip {k}" for k in range(naming)]
    listed = ", ".join(examples)
    text = NAMED.replace("examples: [tell me about london, tell me about the sahara]", f"examples: [{listed}]")
    interpreter = Interpreter(loads(text), scorers=[])
    assert interpreter.topic_named_by("tell_me_about") == (("desert", "sahara") if named else None)
    assert interpreter.topic_named_by("about_the_sahara") == ("desert", "sahara")
    assert interpreter.topic_named_by("how_much_is_it") is None  # no examples but what it says


def test_an_act_whose_phrasings_name_a_topic_names_it_with_one_example():
    """A compiled act shows its phrasings and few examples beside them: they count alike."""
    text = NAMED.replace(
        "says: what about the sahara trip\n    examples: [what about the sahara trip, so the sahara trip then, and "
        "the sahara trip]",
        "says: [what about the sahara trip, so the sahara trip then, and the sahara trip]\n"
        "    examples: [the sahara one]",
    )
    assert "examples: [the sahara one]" in text
    interpreter = Interpreter(loads(text), scorers=[])
    assert interpreter.topic_named_by("about_the_sahara") == ("desert", "sahara")


def test_topic_from_examples_false_leaves_the_topic_to_the_utterances_words():
    off = loads(NAMED.replace("name: named", "name: named\nmatcher: {topic_from_examples: false}"))
    assert not off.matcher.topic_from_examples and "topic_from_examples: false" in dump(off)
    assert "topic_from_examples" not in dump(loads(NAMED))
    session = Session(Interpreter(off, scorers=[]))
    session.say("what about london")
    session.say("so the desert trip then")
    assert session.state.topic == "london"
    refused = r":4:32: CC102 field .matcher.topic_from_examples. must be boolean, not an integer"
    with pytest.raises(RuleSetError, match=refused):
        loads(NAMED.replace("name: named", "name: named\nmatcher: {topic_from_examples: 1}"))


def test_a_fit_reuses_the_matcher_of_a_rule_set_with_the_same_customer_actions():
    """The compiler replays drafts that differ in their topics: the matcher is fit once, the estimator each time."""
    from dataclasses import replace

    import numpy as np

    from cuecard.runtime.fitting import fit_ruleset
    from cuecard.runtime.model import Topic

    ruleset = load(TRAVEL)
    first = fit_ruleset(ruleset, reusable=True)
    Interpreter(ruleset, scorers=[], fitted=first).estimate_topic("how much is the london trip")
    assert first.heard  # what the matcher made of the text is kept
    fewer_triggers = replace(
        ruleset, topics=tuple(Topic(t.id, t.actions, t.triggers[:1], t.description, t.words) for t in ruleset.topics)
    )
    again = fit_ruleset(fewer_triggers, like=first)
    assert again.matcher is first.matcher and again.vectorizer is first.vectorizer and again.heard is first.heard
    fresh = fit_ruleset(fewer_triggers)
    assert np.array_equal(again.topic_estimator.coef_, fresh.topic_estimator.coef_)
    reused, refit = Interpreter(fewer_triggers, scorers=[], fitted=again), Interpreter(fewer_triggers, scorers=[])
    for text in ("how much is the london trip", "and the sahara?", "what is included", "bye"):
        for topic in (None, *(t.id for t in ruleset.topics)):
            assert reused.estimate_topic(text, topic) == refit.estimate_topic(text, topic)
    customer = next(a for a in ruleset.actions if a.role == "customer")
    edited = replace(
        ruleset,
        actions=tuple(
            replace(a, examples=a.examples + ("an example added by hand",)) if a is customer else a
            for a in ruleset.actions
        ),
    )
    assert fit_ruleset(edited, like=first).matcher is not first.matcher  # other examples: fit afresh
    plain = fit_ruleset(ruleset)  # as a load fits: the example vectors are not kept, so nothing can reuse it
    assert plain.examples is None and fit_ruleset(fewer_triggers, like=plain).matcher is not plain.matcher


def test_runner_ups_tied_in_similarity_are_the_ones_earliest_in_the_file():
    """argpartition keeps an arbitrary few of many tied actions (it differs between numpy builds): not the matcher."""
    import numpy as np

    from cuecard.runtime.matcher import NearestCentroidMatcher
    from cuecard.runtime.vectorizer import UtteranceVectorizer

    # 300 actions: at that size numpy's argpartition kept the last tied ones here, not the first
    examples = {"price": ["how much is it"], **{f"other{k:03d}": [f"unrelated words number {k}"] for k in range(299)}}
    vectorizer = UtteranceVectorizer().fit([t for texts in examples.values() for t in texts])
    matcher = NearestCentroidMatcher().fit(vectorizer, examples)
    indices, weights = vectorizer.vector("how much")
    assert np.count_nonzero(matcher.similarities(indices, weights)) == 1  # every other action ties at 0
    ranked = matcher.match(indices, weights, k=4)
    assert [a for a, _ in ranked] == ["price", "other000", "other001", "other002"]
    reversed_order = NearestCentroidMatcher().fit(vectorizer, dict(reversed(list(examples.items()))))
    assert [a for a, _ in reversed_order.match(indices, weights, k=4)][1:] == ["other298", "other297", "other296"]
