"""An act's phrasings: the file's `says` list, the runtime's rotation, the matcher's centroid per phrasing, the
conversation tests and lint on the new form."""

import json

import pytest
from helpers import cuecard

from cuecard.runtime.conversation_tests import load_tests_text, run_tests
from cuecard.runtime.errors import RuleSetError
from cuecard.runtime.explain import explain, trace_dict
from cuecard.runtime.interpreter import Interpreter, Session, phrasing_of
from cuecard.runtime.lint import lint_result
from cuecard.runtime.loader import check_text, loads
from cuecard.runtime.writer import dump

ACTS = """\
cuecard: 1
name: acts
actions:
  hello: {role: customer, says: [hello, good morning], examples: [hello there, good morning to you]}
  bye: {role: customer, says: bye, examples: [bye bye]}
  how_can_i_help:
    role: agent
    says: [hi how can i help, hello welcome how can i help, good morning what can i do for you]
  have_a_nice_day: {role: agent, says: bye have a nice day}
rules:
  - IF customer hello THEN say how_can_i_help
  - IF customer bye THEN say have_a_nice_day
"""


def test_phrasings_round_trip_load_dump_load():
    ruleset = loads(ACTS)
    act = ruleset.action("how_can_i_help")
    assert act.says == "hi how can i help" and len(act.phrasings) == 3
    assert act.utterances[:3] == act.phrasings
    text = dump(ruleset)
    assert loads(text) == ruleset and dump(loads(text)) == text
    assert "    says:\n      - hi how can i help\n" in text  # a list for several phrasings ...
    assert "    says: bye have a nice day\n" in text  # ... and the plain string for one


def test_a_single_string_says_still_loads_as_one_phrasing():
    goodbye = loads(ACTS).action("have_a_nice_day")
    assert goodbye.phrasings == ("bye have a nice day",) and goodbye.also_says == ()


@pytest.mark.parametrize(
    "says, message",
    [("[]", "field 'says' must not be empty"), ("[hi, 3]", "'says.1' must be string"), ("{a: 1}", "'says' must be")],
)
def test_a_bad_says_is_an_error_at_its_line_and_field(says, message):
    text = ACTS.replace("says: bye have a nice day}", f"says: {says}}}")
    with pytest.raises(RuleSetError) as raised:
        loads(text, "acts.yaml")
    (diagnostic,) = [d for d in raised.value.diagnostics if "says" in d.message]
    assert message in diagnostic.message and diagnostic.span.line == 9 and diagnostic.code == "CC102"


def test_the_rotation_says_each_phrasing_in_turn_and_is_the_same_for_a_seed():
    interpreter = Interpreter(loads(ACTS))
    said = [Session(interpreter).say("hello").says]
    session = Session(interpreter)
    said = [session.say("hello").says for _ in range(4)]
    phrasings = list(interpreter.ruleset.action("how_can_i_help").phrasings)
    assert said == phrasings + phrasings[:1]  # the typical one first, then the next, round and round
    for seed in (1, 2, 3):
        first = [Session(interpreter, seed=seed).say("hello").says for _ in range(2)]
        assert first[0] == first[1]  # deterministic: a new session with the seed starts where the last one did
    starts = {Session(interpreter, seed=seed).say("hello").says for seed in range(12)}
    assert len(starts) > 1  # seeds start the rotation at different phrasings
    assert [phrasing_of("a", 3, n, seed=5) for n in range(3)] == [phrasing_of("a", 3, n, seed=5) for n in range(3)]


def test_a_reset_starts_the_rotation_again_and_an_override_counts_as_said():
    session = Session(Interpreter(loads(ACTS)))
    first = session.say("hello").says
    session.reset()
    assert session.say("hello").says == first
    session.agent_did("how_can_i_help")  # the operator said it again instead: the rotation moves on past it
    assert dict(session.state.said)["how_can_i_help"] == 1
    assert session.say("hello").says == loads(ACTS).action("how_can_i_help").phrasings[1]


def test_the_trace_and_why_say_which_phrasing():
    interpreter = Interpreter(loads(ACTS))
    session = Session(interpreter)
    session.say("hello")
    decision = session.say("good morning")
    assert decision.trace.phrasing == 1 and decision.trace.phrasings == 3
    assert "(phrasing 2 of 3, in turn)" in explain(interpreter, decision.trace)
    assert trace_dict(interpreter, decision.trace)["phrasing"] == 1


def test_the_matcher_fits_a_centroid_per_phrasing():
    """'good morning' alone would sit far from a centroid of 'hello' and 'good morning' together."""
    interpreter = Interpreter(loads(ACTS))
    ranked = interpreter.matcher.match(*interpreter.vectorizer.vector("good morning"))
    assert ranked[0][0] == "hello" and ranked[0][1] > 0.85
    state, arrays = interpreter.matcher.fitted_state()
    assert list(arrays["row_actions"]) == [0, 0, 1]  # two centroids for hello, one for bye


def test_a_conversation_test_expects_words_of_the_act_whichever_phrasing_is_said():
    interpreter = Interpreter(loads(ACTS))
    tests = load_tests_text(
        """\
cuecard-tests: 1
dialogues:
  - name: greeted
    turns:
      - {customer: hello, expect: {says: what can i do for you}}
  - name: never the goodbye
    turns:
      - {customer: hello, expect: {says: how can i help, not: [nice day]}}
  - name: not one of its phrasings
    turns:
      - {customer: hello, expect: {says: how can i help, not: [good morning]}}
""",
        "acts.tests.yaml",
    )
    report = run_tests(interpreter, tests)
    assert [f.dialogue.name for f in report.failures] == ["not one of its phrasings"]
    assert "hi how can i help' / 'hello welcome" in report.failures[0].summary()


COMPILED_HEAD = "cuecard: 1\nname: acts\ncompiled: {corpus: c.jsonl}\n"


def test_lint_warns_on_a_name_its_utterances_do_not_say_in_a_compiled_rule_set():
    renamed = ACTS.replace("have_a_nice_day", "five_nights")
    compiled = COMPILED_HEAD + renamed.split("\n", 2)[2]
    findings = [d for d in lint_result(check_text(compiled, "c.yaml")) if d.code == "CC403"]
    assert [d.span.line for d in findings] == [10]
    assert "'five_nights'" in findings[0].message and "(five, night)" in findings[0].message
    assert not [d for d in lint_result(check_text(COMPILED_HEAD + ACTS.split("\n", 2)[2])) if d.code == "CC403"]
    # a rule set written by hand names its acts as its author means them
    assert not [d for d in lint_result(check_text(renamed, "hand.yaml")) if d.code == "CC403"]


def test_cuecard_show_prints_the_rules_and_one_act(tmp_path):
    path = tmp_path / "acts.yaml"
    path.write_text(ACTS)
    table = cuecard("show", str(path), "--width", "100")
    assert table.returncode == 0, table.stderr
    assert 'hello "hello"' in table.stdout and 'say how_can_i_help "hi how can i' in table.stdout
    page = cuecard("show", str(path), "--action", "how_can_i_help")
    assert "  1. hi how can i help\n  2. hello welcome how can i help" in page.stdout.replace("    ", "  ")
    assert "IF customer hello THEN say how_can_i_help" in page.stdout
    wrong = cuecard("show", str(path), "--action", "how_can_i_hep")
    assert wrong.returncode == 1 and "unknown action 'how_can_i_hep'; did you mean 'how_can_i_help'?" in wrong.stderr


def test_the_chat_says_the_act_in_turn_and_takes_a_seed(tmp_path):
    path = tmp_path / "acts.yaml"
    path.write_text(ACTS)
    lines = "hello\nhello\n:why\n"
    out = cuecard("chat", str(path), stdin=lines).stdout.splitlines()
    assert out[:2] == ["hi how can i help", "hello welcome how can i help"]
    assert any("(phrasing 2 of 3, in turn)" in line for line in out)
    seeded = [cuecard("chat", str(path), "--seed", "7", stdin="hello\n").stdout for _ in range(2)]
    assert seeded[0] == seeded[1]
    turns = [json.loads(line) for line in cuecard("chat", "--json", str(path), stdin="hello\n").stdout.splitlines()]
    assert turns[0]["phrasings"] == 3
