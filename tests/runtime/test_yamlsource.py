import glob
import os

import pytest
import yaml
from helpers import ROOT, fixture

from cuecard.runtime import yamlsource

# the committed rule sets too, but not the multi-MB ones: PyYAML's pure-Python composer takes seconds a MB
FILES = sorted(
    glob.glob(fixture("*", "*.yaml"))
    + glob.glob(f"{ROOT}/rules/*.yaml")
    + [p for p in glob.glob(f"{ROOT}/rules/*/*.yaml") if os.path.getsize(p) < 500_000]
)


def _marks(doc):
    def marks(node):
        style = getattr(node, "style", None) or None  # libyaml says "" for plain, PyYAML None
        return node.start_mark.index, node.start_mark.line, node.start_mark.column, style

    items = {path + (i,): node for path, nodes in doc.items.items() for i, node in enumerate(nodes) if node}
    return (
        {path: marks(node) for path, node in (doc.nodes | items).items()},
        {path: marks(node) for path, node in doc.key_nodes.items()},
    )


@pytest.mark.skipif(not yaml.__with_libyaml__, reason="PyYAML without libyaml: only the Python parser exists")
@pytest.mark.parametrize("path", FILES)
def test_libyaml_and_python_parsers_agree(path):
    """Data, diagnostics and positions must not depend on whether PyYAML was built with libyaml."""
    text = open(path, encoding="utf-8").read()
    fast, python = yamlsource.read_yaml(path, text), yamlsource.read_yaml(path, text, parser=yaml.SafeLoader)
    assert fast.data == python.data and fast.fatal == python.fatal
    where = [(d.span, d.code) for d in fast.diagnostics]
    assert where == [(d.span, d.code) for d in python.diagnostics]  # (the parsers word syntax errors their own way)
    assert _marks(fast) == _marks(python)


def test_non_ascii_positions_count_characters():
    doc = yamlsource.read_yaml("x.yaml", "name: café\nrules: [ü, 3]\n")
    assert doc.span(("rules", 1)).column == 12


def _paths(node, path, out):
    """Every path of PyYAML's node tree and its node (keys' nodes under ("key",) + path; a repeated key: the first)."""
    out[path] = node
    if isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            _paths(item, path + (i,), out)
    elif isinstance(node, yaml.MappingNode):
        for key, value in node.value:
            if ("key",) + path + (key.value,) in out:
                continue
            out[("key",) + path + (key.value,)] = key
            _paths(value, path + (key.value,), out)
    return out


@pytest.mark.parametrize("path", FILES)
def test_data_and_positions_are_pyyamls(path):
    """Read from the parser's events, every file gives PyYAML's data and, for every value and key, its node's marks."""
    text = open(path, encoding="utf-8").read()
    doc = yamlsource.read_yaml(path, text)
    if doc.fatal:
        return  # a syntax error, or an anchor PyYAML would accept
    if not doc.diagnostics:  # (with a duplicate key PyYAML keeps the last, cuecard the first and an error)
        assert doc.data == yaml.safe_load(text)
    root = yaml.compose(text, Loader=yaml.SafeLoader)
    for where, node in (_paths(root, (), {}) if root else {}).items():
        key = where[:1] == ("key",)
        span = doc.span(where[1:] if key else where, key=key)
        assert (span.line, span.column) == (node.start_mark.line + 1, node.start_mark.column + 1), where
        if isinstance(node, yaml.ScalarNode) and not key:
            assert doc.scalar(where) == (node.style or None, node.start_mark.index, node.end_mark.index)


def test_structure_errors_are_reported_where_written():
    text = (
        "a: 1\n"
        "a: 2\n"  # duplicate: the first is kept
        "? [x, y]\n"
        ": {skipped: [1, 2]}\n"  # a key that is not a string: it and its value are skipped
        "<<: {m: 1}\n"
        "b: !!python/name:os.system x\n"
        "c: [!!int 0x1f, !!float nope, ~, yes, '3']\n"
        "d: 2001-12-14\n"
    )
    doc = yamlsource.read_yaml("x.yaml", text)
    assert doc.data == {"a": 1, "b": None, "c": [31, None, None, True, "3"], "d": "2001-12-14"}
    found = {(d.span.line, d.span.column, d.code) for d in doc.diagnostics}
    assert found == {(2, 1, "CC105"), (3, 3, "CC101"), (5, 1, "CC101"), (6, 4, "CC101"), (7, 17, "CC101")}
    assert not doc.fatal


def test_nesting_past_the_limit_is_an_error_not_a_crash():
    deep = "[" * 100 + "]" * 100  # past MAX_DEPTH, within libyaml's own limit
    doc = yamlsource.read_yaml("x.yaml", f"a: {deep}\nb: ok\n")
    assert not doc.fatal and doc.data["b"] == "ok"
    assert [d.message for d in doc.diagnostics] == [f"YAML nesting is too deep (limit {yamlsource.MAX_DEPTH})"]


@pytest.mark.parametrize(
    "text, line",
    [
        ("a: &x [1]\nb: *x\n", 1),
        ("? [x]\n: {deep: &y 1}\n", 2),  # an anchor inside what is skipped is refused all the same
        ("a: '&*'\nb: *c\n", 2),
    ],
)
def test_anchors_and_aliases_are_refused(text, line):
    doc = yamlsource.read_yaml("x.yaml", text)
    assert doc.fatal and doc.data is None
    assert [(d.span.line, "anchors and aliases" in d.message) for d in doc.diagnostics] == [(line, True)]


def test_more_than_one_document_is_refused():
    doc = yamlsource.read_yaml("x.yaml", "a: 1\n---\nb: 2\n")
    assert doc.fatal and doc.diagnostics[0].span.line == 2 and "single document" in doc.diagnostics[0].message


# plain scalars YAML may resolve to something else than a string, and strings that only look like one
TRICKY_SCALARS = (
    "no|no way|yes please|On|on the left|off|null|null and void|Null|~|~ tilde|true|true story|12|1 2|-3.5|.inf|"
    ".5 of it|-3 days|0x1f|1_000|<< x|= sign|2001-12-14|2001-12-14 21:59:43.10 -5|n|'no'|\"yes\"|tell me more|"
).split("|")


class _DatesAsWritten(yaml.SafeLoader):
    """PyYAML's safe loader, but a timestamp stays the text that was written, as cuecard reads it."""


_DatesAsWritten.add_constructor("tag:yaml.org,2002:timestamp", lambda loader, node: node.value)


def test_scalars_resolve_as_pyyaml_resolves_them():
    """The shortcut for plain strings (no resolver for the first character, or a space no pattern allows) is exact."""
    items = "".join(f"  - {value}\n" for value in TRICKY_SCALARS if value)
    keys = "".join(f"  k{i}: {value}\n" for i, value in enumerate(TRICKY_SCALARS))
    text = f"seq:\n{items}map:\n{keys}"
    doc = yamlsource.read_yaml("x.yaml", text)
    assert doc.data == yaml.load(text, Loader=_DatesAsWritten) and not doc.diagnostics
    assert doc.data["map"]["k0"] is False and doc.data["map"]["k1"] == "no way"
