"""A topic word said in other words moves the topic state, under a sentence embedding only, and only where the
rule set's agent says the word in that topic."""

import json
import subprocess
import sys

import numpy as np
import pytest

from cuecard.runtime import embeddings, representation
from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.loader import loads
from cuecard.runtime.model import MatcherSettings
from cuecard.runtime.word_meanings import TopicWordMeanings
from cuecard.runtime.writer import dump

needs_model = pytest.mark.skipif(
    not embeddings.available(), reason=f"the embeddings extra is not installed ({embeddings.EXTRA})"
)


class Meanings:
    """A stand-in embedder: each word's row is given; counts what it was asked to encode."""

    def __init__(self, table):
        self.table = {w: np.asarray(v, dtype=np.float32) / np.linalg.norm(v) for w, v in table.items()}
        self.asked = []

    def encode(self, words):
        self.asked.extend(words)
        return np.stack([self.table[w] for w in words])


WORDS = {"london": ("london", "london"), "sahara": ("desert", "sahara")}
AGENTS = {"london": ["central london in england"], "desert": ["camel treks across the sahara", "the south"]}
TABLE = {
    "london": [1, 0],
    "sahara": [0, 1],
    "england": [0.9, 0.2],
    "camel": [0.3, 0.8],
    "south": [0.7, 0.7],
    "across": [0.2, 0.1],
}


def reader(customers=("hello there",), threshold=0.45, table=TABLE):
    return TopicWordMeanings(WORDS, lambda: list(customers), lambda: AGENTS, Meanings(table), threshold=threshold)


def test_a_word_the_topics_agent_says_and_means_counts_as_its_topic_word():
    assert reader(customers=["the one"]).find(["the", "england", "one"]) == {"england": ("london", "london")}
    assert reader().find(["camel"]) == {"camel": ("desert", "sahara")}


def test_no_clear_topic_too_unlike_a_customers_own_word_or_no_agents_word_is_no_topic_word():
    assert reader().find(["south"]) == {}  # as like london as the sahara
    assert reader().find(["across"]) == {}  # said by the desert's agent, but means neither
    assert reader(customers=["i loved england"]).find(["england"]) == {}  # the compiler judged it
    unheard = reader(table={**TABLE, "britain": [1, 0.1]})
    assert unheard.find(["britain"]) == {}  # means london, but no agent of the rule set says it
    assert "britain" not in unheard.embedder.asked  # and is not even encoded
    assert not reader(threshold=0)  # off


def test_each_word_is_encoded_once():
    meanings = reader()
    for _ in range(3):
        meanings.find(["england", "camel", "england"])
    assert sorted(meanings.embedder.asked) == sorted(["london", "sahara", "england", "camel"])


TRAVEL = """cuecard: 1
name: two-trips
matcher:
  threshold: 0.3
  representation:
    name: all-MiniLM-L6-v2
    sha256: {sha256}
{meaning}actions:
  about_london:
    role: customer
    says: tell me about the london trip
    examples: [tell me about the london trip, what about london, the london break please]
  about_sahara:
    role: customer
    says: tell me about the sahara trip
    examples: [tell me about the sahara trip, what about the sahara, the desert trip please]
  where_is_it:
    role: customer
    says: where does it go
    examples: [where does it go, where is it, where would we be]
  london_is:
    role: agent
    says: central london in england
  sahara_is:
    role: agent
    says: the sahara desert in morocco
  which_trip:
    role: agent
    says: which trip would you like to hear about
topics:
  london:
    actions: [about_london, london_is]
    words: [london]
  desert:
    actions: [about_sahara, sahara_is]
    words: [sahara, desert]
rules:
  - IF customer where_is_it, topic london THEN say london_is
  - IF customer where_is_it, topic desert THEN say sahara_is
  - IF customer where_is_it THEN say which_trip
  - IF customer about_london THEN say london_is
  - IF customer about_sahara THEN say sahara_is
"""


def _travel(meaning=None):
    line = f"    word_meaning: {meaning}\n" if meaning is not None else ""
    return TRAVEL.format(sha256=representation.installed_checksum(), meaning=line)


@needs_model
def test_the_england_one_moves_the_state_to_london_and_morocco_to_the_desert():
    ruleset = loads(_travel())
    assert ruleset.matcher.word_meaning == MatcherSettings.word_meaning
    for opening, answer in (("the england one caught my eye", "london_is"), ("morocco looks fun", "sahara_is")):
        session = Session(Interpreter(ruleset, scorers=[]))
        first = session.say(opening)
        assert first.trace.topic_after == ("london" if answer == "london_is" else "desert")
        assert session.say("where would we be").action == answer
    said = "the england one caught my eye"
    assert Interpreter(ruleset, scorers=[]).hearing(said).topic_words == (("london", "london"),)
    off = loads(_travel(0))
    assert off.matcher.word_meaning == 0
    assert loads(dump(off)) == off  # written back as it was read
    assert Interpreter(off, scorers=[]).hearing(said).topic_words == ()
    # matched by stem n-grams, the rule set has no model of meaning to read a word by
    stems_only = _travel().replace("  representation:\n    name: all-MiniLM-L6-v2\n", "").replace("    sha256:", "#")
    by_stems = loads(stems_only)
    assert by_stems.matcher.representation is None
    assert Interpreter(by_stems, scorers=[]).hearing(said).topic_words == ()


@needs_model
def test_the_chat_follows_a_topic_word_said_otherwise(tmp_path):
    path = tmp_path / "trips.yaml"
    path.write_text(_travel(), encoding="utf-8")
    done = subprocess.run(
        [sys.executable, "-m", "cuecard", "chat", str(path), "--no-cache", "--json"],
        input="the england one caught my eye\nwhere would we be\n",
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    first, second = (json.loads(line) for line in done.stdout.splitlines() if line.startswith("{"))
    # the word, not the estimator or the examples, and the trace says which word it heard
    assert first["topic_moves"] == ["word 'england' (meaning 'london'): none -> london"]
    assert second["says"] == "central london in england"
