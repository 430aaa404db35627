"""Counting the rules under the customer action the matcher hears (``count_as="heard"``, compiler.replay)."""

import pytest

from cuecard.compiler.params import CompileParams, params_from_options
from cuecard.runtime.errors import ParameterError


def test_count_as_heard_counts_a_turn_under_the_action_the_matcher_places_it_on():
    from cuecard.compiler.replay import heard_sequences
    from cuecard.compiler.state import Exchange, Sequence
    from cuecard.runtime.interpreter import Interpreter
    from cuecard.runtime.loader import loads
    from cuecard.runtime.rule_index import UNKNOWN

    ruleset = loads(
        """cuecard: 1
name: desk
actions:
  my_pin_is: {role: customer, says: My PIN is 1234., examples: [my pin is 1234, the pin is 9876]}
  i_forgot_my_pin: {role: customer, says: I forgot my PIN., examples: [i forgot my pin, i can not remember my pin]}
  ask_date_of_birth: {role: agent, says: Your date of birth please.}
rules:
  - IF customer my_pin_is THEN say ask_date_of_birth
  - IF customer i_forgot_my_pin THEN say ask_date_of_birth
"""
    )
    # the clustering put "i really forgot the pin" with the PINs given; the matcher hears it as forgotten
    seq = Sequence(
        "d1",
        (
            Exchange("my_pin_is", "ask_date_of_birth", "i really forgot my pin", "your date of birth please", 0),
            Exchange("<silence>", None, None, None, 1),
            Exchange("my_pin_is", None, "zebra crossing", None, 2),
        ),
    )
    (heard,) = heard_sequences([seq], Interpreter(ruleset, scorers=[]), UNKNOWN)
    assert [ex.customer for ex in heard.exchanges] == ["i_forgot_my_pin", "<silence>", UNKNOWN]
    assert heard.exchanges[0].agent == "ask_date_of_birth" and heard.exchanges[0].text == seq.exchanges[0].text
    assert "count_as" not in CompileParams().as_dict()
    assert params_from_options("human").count_as == "heard"
    with pytest.raises(ParameterError, match="count_as"):
        CompileParams(count_as="guessed")
