from cuecard.corpus.model import Interaction, Turn
from cuecard.corpus.turn_taking import normalise_turns


def speakers_and_texts(interaction):
    return [(t.speaker, t.text) for t in interaction.turns]


def test_merges_runs_and_makes_yields_explicit():
    raw = Interaction(
        "x",
        (
            Turn("customer", "hi", "door"),
            Turn("customer", "anyone here", "door"),
            Turn("agent", "hello"),
            Turn("agent", "how can i help"),
            Turn("agent", None, "counter"),
        ),
    )
    out = normalise_turns(raw)
    assert speakers_and_texts(out) == [("customer", "hi anyone here"), ("agent", "hello how can i help")]
    assert out.turns[1].location == "counter"


def test_agent_first_gets_a_customer_yield_and_ends_with_the_agent():
    out = normalise_turns(Interaction("x", (Turn("agent", "welcome"), Turn("customer", "thanks", "sony"))))
    assert speakers_and_texts(out) == [
        ("customer", None),
        ("agent", "welcome"),
        ("customer", "thanks"),
        ("agent", None),
    ]
    assert all(out.turns[i].speaker == ("customer", "agent")[i % 2] for i in range(len(out.turns)))


def test_gold_is_merged_too():
    out = normalise_turns(
        Interaction("x", (Turn("customer", "a", gold={"intent": "x"}), Turn("customer", "b", gold={"topic": "t"})))
    )
    assert out.turns[0].gold == {"intent": "x", "topic": "t"}
