"""One exception tree under CuecardError."""

import pytest

from cuecard.runtime import errors
from cuecard.runtime.errors import (
    ConversationTestError,
    CuecardError,
    Diagnostic,
    FileError,
    ParameterError,
    RuleSetError,
    RuleSyntaxError,
    ScenarioError,
    Span,
)
from cuecard.runtime.rule_parser import parse_rule


def test_every_error_is_a_cuecard_error():
    raised = [getattr(errors, n) for n in dir(errors) if n.endswith("Error") and isinstance(getattr(errors, n), type)]
    assert len(raised) >= 10
    assert all(issubclass(e, CuecardError) for e in raised)


@pytest.mark.parametrize("kind", [RuleSetError, ConversationTestError, ScenarioError])
def test_file_errors_carry_diagnostics_and_are_not_each_other(kind):
    error = kind([Diagnostic(Span("f.yaml", 2, 3), "CC102", "bad")], "a: 1\nb: 2\n")
    assert isinstance(error, FileError) and error.diagnostics[0].span.line == 2
    assert "f.yaml:2:3: CC102 bad" in error.render() and "^" in error.render()
    others = {RuleSetError, ConversationTestError, ScenarioError} - {kind}
    assert not any(isinstance(error, other) for other in others)


def test_a_rule_syntax_error_is_in_the_tree():
    with pytest.raises(CuecardError) as info:
        parse_rule("IF customer hello say hi")
    assert isinstance(info.value, RuleSyntaxError) and info.value.error.column == 19


def test_parameter_errors_are_value_errors():
    assert issubclass(ParameterError, ValueError) and issubclass(ParameterError, CuecardError)
