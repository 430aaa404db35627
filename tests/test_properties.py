"""Arbitrary bytes and arbitrary YAML never crash the loader or the linter."""

import yaml
from helpers import cuecard
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cuecard.runtime.errors import RuleSetError
from cuecard.runtime.lint import lint_result
from cuecard.runtime.loader import check_file, check_text, loads

KEYS = st.sampled_from(
    [
        "cuecard",
        "name",
        "actions",
        "topics",
        "rules",
        "plugins",
        "role",
        "says",
        "examples",
        "triggers",
        "rule",
        "support",
        "probability",
        "alternatives",
        "source",
        "kind",
        "path",
        "hello",
        "hi",
        "london",
        "customer",
        "agent",
        "x",
    ]
)
SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-5, 5),
    st.floats(allow_nan=False, allow_infinity=False),
    st.sampled_from(
        ["customer", "agent", "hello", "hi", "IF customer hello THEN say hi", "IF x", "compiled", "hand", 1]
    ),
    st.text(max_size=20),
)
DOCS = st.recursive(
    SCALARS,
    lambda inner: st.one_of(st.lists(inner, max_size=4), st.dictionaries(KEYS, inner, max_size=5)),
    max_leaves=25,
)


def _never_crashes(result):
    for d in result.diagnostics:
        assert d.span.line >= 1 and d.span.column >= 1 and d.code.startswith("CC")
    lint_result(result)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.binary(max_size=400))
def test_arbitrary_bytes(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("b") / "x.yaml"
    path.write_bytes(data)
    _never_crashes(check_file(path))


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(DOCS)
def test_arbitrary_yaml(doc):
    text = yaml.safe_dump(doc)
    result = check_text(text, "x.yaml")
    _never_crashes(result)
    try:
        loads(text)
    except RuleSetError as exc:
        assert exc.diagnostics


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.text(max_size=200))
def test_arbitrary_text(text):
    _never_crashes(check_text(text, "x.yaml"))


@settings(
    max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture]
)
@given(st.one_of(st.binary(max_size=200), DOCS.map(lambda d: yaml.safe_dump(d).encode())))
def test_cli_lint_never_prints_a_traceback(tmp_path, data):
    path = tmp_path / "x.yaml"
    path.write_bytes(data)
    result = cuecard("lint", str(path))
    assert result.returncode in (0, 1)
    assert "Traceback" not in result.stderr + result.stdout


@settings(
    max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture]
)
@given(st.binary(max_size=300), st.sampled_from(["c.jsonl", "c.csv"]))
def test_corpus_readers_give_clean_errors(tmp_path, data, name):
    from cuecard.corpus.readers import CorpusReader
    from cuecard.runtime.errors import CorpusError

    path = tmp_path / name
    path.write_bytes(data)
    for skip in (False, True):
        try:
            list(CorpusReader(path, skip_bad=skip))
        except CorpusError as exc:
            assert str(exc).startswith(str(path))
