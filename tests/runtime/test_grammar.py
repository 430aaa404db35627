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


# -- the fast reader of well-formed lines against the grammar ---------------------------------------------

import glob  # noqa: E402
import os  # noqa: E402
import re  # noqa: E402

from helpers import ROOT  # noqa: E402
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from cuecard.runtime.rule_parser import parse_with_grammar  # noqa: E402


def _both(line):
    """(what parse_rule gives, what the grammar alone gives); an error as its message."""
    out = []
    for parse in (parse_rule, parse_with_grammar):
        try:
            conditions, effects = parse(line, locate=lambda column: column)
            out.append(([(c.kind, c.value, c.span) for c in conditions], [(e.kind, e.value, e.span) for e in effects]))
        except RuleSyntaxError as exc:
            out.append(str(exc))
    return out


def _committed_lines():
    """Every rule line of the committed rule sets and fixtures, as written (bad ones included)."""
    pattern = re.compile(r"^\s*-\s+(?:rule:\s+)?(['\"]?)(IF\b.*?)\1\s*$")
    lines = []
    for path in glob.glob(os.path.join(ROOT, "rules", "**", "*.yaml"), recursive=True) + glob.glob(
        os.path.join(ROOT, "tests", "fixtures", "**", "*.yaml"), recursive=True
    ):
        with open(path, encoding="utf-8") as fh:
            lines += [m.group(2) for m in map(pattern.match, fh) if m]
    return lines


COMMITTED = _committed_lines()


def test_every_committed_rule_line_reads_as_the_grammar_reads_it():
    assert len(COMMITTED) > 4000  # the committed rule sets over acts hold some 5,400 rule lines
    for line in COMMITTED:
        fast, grammar = _both(line)
        assert fast == grammar, line


WORDS = ["IF", "THEN", "customer", "silence", "unknown", "topic", "at", "after", "otherwise", "say", "none"]
WORDS += ["a", "hello_there", "x-1", "-x", "9lives", "IFx", "sayy", "Customer", "if"]
PIECES = st.lists(
    st.one_of(st.sampled_from(WORDS), st.sampled_from([",", " ", "\t", "  ", "!", "é", "\n", ", "])), max_size=14
)


@settings(max_examples=600, deadline=None)
@given(PIECES, st.booleans())
def test_any_line_reads_as_the_grammar_reads_it(pieces, spaced):
    line = (" " if spaced else "").join(pieces)
    fast, grammar = _both(line)
    assert fast == grammar


@settings(max_examples=300, deadline=None)
@given(
    st.lists(st.sampled_from(["customer a", "silence", "topic none", "at b", "after c", "otherwise"]), min_size=1),
    st.lists(st.sampled_from(["say d", "topic e", "topic none"]), min_size=1),
    st.sampled_from([", ", ",", " , ", "\t,\t"]),
)
def test_well_formed_lines_take_the_fast_reader(conditions, effects, comma):
    line = f"IF {comma.join(conditions)} THEN {comma.join(effects)}"
    fast, grammar = _both(line)
    assert fast == grammar
    from cuecard.runtime import rule_parser

    assert rule_parser._parse_plain(line, lambda column: column) is not None
