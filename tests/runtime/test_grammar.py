import pytest

from cuecard.runtime.errors import RuleSyntaxError
from cuecard.runtime.rule_parser import SYNTAX_MISTAKES, format_rule, parse_rule


def kinds(line):
    conditions, effects = parse_rule(line)
    return [(c.kind, c.value) for c in conditions], [(e.kind, e.value) for e in effects]


@pytest.mark.parametrize(
    "line, conditions, effects",
    [
        ("IF customer hello THEN say hi", [("customer", "hello")], [("say", "hi")]),
        (
            "IF customer how_much, topic london THEN say p",
            [("customer", "how_much"), ("topic", "london")],
            [("say", "p")],
        ),
        ("IF customer a, topic none THEN say b", [("customer", "a"), ("topic", None)], [("say", "b")]),
        ("IF silence, at door THEN say welcome", [("silence", None), ("at", "door")], [("say", "welcome")]),
        (
            "IF customer okay, after great_choice THEN say ring",
            [("customer", "okay"), ("after", "great_choice")],
            [("say", "ring")],
        ),
        ("IF unknown THEN say sorry", [("unknown", None)], [("say", "sorry")]),
        ("IF otherwise THEN say how_can_i_help", [("otherwise", None)], [("say", "how_can_i_help")]),
        ("IF customer x THEN topic london", [("customer", "x")], [("topic", "london")]),
        ("IF customer x THEN say y, topic none", [("customer", "x")], [("say", "y"), ("topic", None)]),
        ("IF customer 2017 THEN say 3008", [("customer", "2017")], [("say", "3008")]),
        # ids may contain keywords as parts
        (
            "IF customer at_home, topic say-so THEN say topical",
            [("customer", "at_home"), ("topic", "say-so")],
            [("say", "topical")],
        ),
    ],
)
def test_parses(line, conditions, effects):
    assert kinds(line) == (conditions, effects)


@pytest.mark.parametrize(
    "messy, canonical",
    [
        ("IF   customer a ,topic b   THEN say c", "IF customer a, topic b THEN say c"),
        ("IF customer a THEN say c,topic none", "IF customer a THEN say c, topic none"),
    ],
)
def test_canonical_form(messy, canonical):
    assert format_rule(*parse_rule(messy)) == canonical
    assert format_rule(*parse_rule(canonical)) == canonical


@pytest.mark.parametrize("message, example", [(m, e) for m, examples in SYNTAX_MISTAKES for e in examples])
def test_every_mistake_in_the_table_gets_its_message(message, example):
    with pytest.raises(RuleSyntaxError) as info:
        parse_rule(example)
    assert info.value.error.message.startswith(message)


@pytest.mark.parametrize(
    "line, column, message",
    [
        ("IF customer hello say hi", 19, "expected THEN"),
        ("IF customer a THEN say b!", 25, "unexpected character '!'"),
        ("IF customer topic THEN say b", 13, "'topic' is a reserved word"),
        ("IF customer hello THEN", 23, "THEN needs effects"),
        ("customer hello THEN say hi", 1, "starts with IF"),
    ],
)
def test_error_columns(line, column, message):
    with pytest.raises(RuleSyntaxError) as info:
        parse_rule(line)
    assert info.value.error.column == column
    assert message in info.value.error.message


def test_keywords_are_reserved_as_ids():
    with pytest.raises(RuleSyntaxError):
        parse_rule("IF customer THEN say hi")  # THEN is not an action id


def test_grammar_is_package_data():
    from cuecard.runtime.rule_parser import parser

    assert parser().options.parser == "lalr"
