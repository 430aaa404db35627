"""The topic recall: a reply that would be a third topic's is chosen under the topic the state was on before."""

import json

import pytest
from helpers import cuecard

from cuecard.runtime.errors import RuleSetError
from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.loader import loads
from cuecard.runtime.writer import dump

# the plain rule answers "how long" with London's nights (the corpus asked it most there); the desert has its own
# rule, antarctica none; booking moves the state to the closing
TRIPS = """
cuecard: 1
name: trips
topics:
  london: {words: [london], triggers: [london_intro, london_nights]}
  desert: {words: [sahara], triggers: [sahara_intro, sahara_nights]}
  antarctica: {words: [antarctica]}
  closing: {triggers: [booked]}
actions:
  about_london: {role: customer, says: what about london, examples: [what about london, tell me about london]}
  about_the_sahara: {role: customer, says: what about the sahara, examples: [what about the sahara, the sahara]}
  book_it: {role: customer, says: i will book it, examples: [i will book it, book it please]}
  how_long: {role: customer, says: how long is it, examples: [how long is it, how many nights is it]}
  london_intro: {role: agent, says: The London trip is a city break.}
  sahara_intro: {role: agent, says: The Sahara trip crosses the desert.}
  london_nights: {role: agent, says: Five nights.}
  sahara_nights: {role: agent, says: Fourteen nights.}
  booked: {role: agent, says: "Great choice, it is booked."}
rules:
  - IF customer about_london THEN say london_intro
  - IF customer about_the_sahara THEN say sahara_intro
  - IF customer book_it THEN say booked
  - IF customer how_long THEN say london_nights
  - IF customer how_long, topic desert THEN say sahara_nights
"""


def session(text=TRIPS):
    return Session(Interpreter(loads(text), scorers=[]))


def test_a_question_after_the_closing_is_answered_under_the_topic_before_it():
    chat = session()
    chat.say("what about the sahara")
    assert chat.say("i will book it").action == "booked" and chat.state.topic == "closing"
    decision = chat.say("how long is it")
    assert decision.action == "sahara_nights" and chat.state.topic == "desert"
    assert decision.trace.topic_moves == ("recall: closing -> desert (not london's london_nights)",)
    assert decision.trace.topic_for_reply == "desert"


def test_topic_recall_false_answers_as_the_rules_alone_do():
    off = loads(TRIPS.replace("name: trips", "name: trips\nmatcher: {topic_recall: false}"))
    assert not off.matcher.topic_recall and "topic_recall: false" in dump(off)
    assert "topic_recall" not in dump(loads(TRIPS))
    chat = session(dump(off))
    chat.say("what about the sahara")
    chat.say("i will book it")
    decision = chat.say("how long is it")
    assert decision.action == "london_nights" and chat.state.topic == "london"
    assert decision.trace.topic_moves == ("agent action london_nights: closing -> london",)
    with pytest.raises(RuleSetError, match=r"CC102 field .matcher.topic_recall. must be boolean, not an integer"):
        loads(TRIPS.replace("name: trips", "name: trips\nmatcher: {topic_recall: 1}"))


def test_the_rules_answer_stands_where_it_is_the_topic_before_or_has_no_other_topic():
    chat = session()
    chat.say("what about london")
    chat.say("i will book it")
    decision = chat.say("how long is it")  # London's nights were London's answer anyway: nothing to recall
    assert decision.action == "london_nights"
    assert decision.trace.topic_moves == ("agent action london_nights: closing -> london",)
    fresh = session()
    assert fresh.say("how long is it").action == "london_nights"  # no topic before


def test_a_topic_the_utterance_names_is_the_one_asked_about():
    chat = session()
    chat.say("what about the sahara")
    # antarctica has no answer of its own, and the customer said antarctica: not the desert's fourteen nights
    decision = chat.say("how long is it in antarctica")
    assert decision.action == "london_nights"
    assert decision.trace.topic_moves[0] == "word 'antarctica': desert -> antarctica"


def test_an_operators_override_keeps_the_topic_before_for_the_next_turn():
    chat = session()
    chat.say("what about the sahara")
    assert chat.say("how long is it").action == "sahara_nights"
    chat.agent_did("booked")  # the operator booked instead: the state is on the closing, the desert before it
    assert chat.state.topic == "closing" and chat.state.earlier_topic == "desert"
    assert chat.say("how long is it").action == "sahara_nights"
    chat.reset()
    assert chat.state.earlier_topic is None


def test_the_chat_says_what_it_recalled(tmp_path):
    path = tmp_path / "trips.yaml"
    path.write_text(TRIPS, encoding="utf-8")
    done = cuecard("chat", str(path), "--no-cache", "--json", stdin="the sahara\ni will book it\nhow long is it\n")
    assert done.returncode == 0, done.stderr
    *_, last = (json.loads(line) for line in done.stdout.splitlines() if line.startswith("{"))
    assert last["says"] == "Fourteen nights."
    assert last["topic_moves"] == ["recall: closing -> desert (not london's london_nights)"]
