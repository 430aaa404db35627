import glob
import os

import jsonschema
import yaml
from helpers import ROOT, fixture
from hypothesis import given, settings
from hypothesis import strategies as st

from cuecard.runtime.schema import acceptor, diagnostics_of, ruleset_schema, validate
from cuecard.runtime.yamlsource import read_yaml


def test_shipped_rule_sets_validate_against_the_shipped_schema():
    schema = ruleset_schema()
    jsonschema.validators.validator_for(schema).check_schema(schema)
    for path in glob.glob(os.path.join(ROOT, "rules", "*.yaml")) + [fixture("lint", "good.yaml")]:
        if path.endswith(".tests.yaml"):
            continue
        with open(path, encoding="utf-8") as fh:
            jsonschema.validate(yaml.safe_load(fh), schema)


def test_schema_rejects_a_bad_role():
    bad = {"cuecard": 1, "name": "x", "actions": {"a": {"role": "agnt", "says": "x"}}}
    errors = list(jsonschema.validators.validator_for(ruleset_schema())(ruleset_schema()).iter_errors(bad))
    assert [tuple(e.absolute_path) for e in errors] == [("actions", "a", "role")]


# -- the direct check that spares jsonschema the plainly valid entries ------------------------------------------

SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-3, 3),
    st.floats(),
    st.sampled_from(["", "customer", "agent", "hand", "compiled", "ok_id", "-bad", "x" * 81, "IF a THEN say b"]),
)
FIELDS = st.sampled_from(
    ["role", "says", "examples", "size", "motion", "location", "rule", "support", "probability", "alternatives"]
    + ["source", "locked", "evidence", "other"]
)
VALUES = st.recursive(
    SCALARS,
    lambda inner: st.one_of(
        st.lists(inner, max_size=3), st.dictionaries(st.one_of(FIELDS, SCALARS), inner, max_size=4)
    ),
    max_leaves=8,
)


@settings(max_examples=400, deadline=None)
@given(entry=st.dictionaries(FIELDS, VALUES, max_size=6), key=SCALARS)
def test_what_the_direct_check_accepts_jsonschema_finds_valid(entry, key):
    root = ruleset_schema()
    validator = jsonschema.validators.validator_for(root)(root)
    for name, value in (("action", entry), ("rule", entry), ("rule", key), ("id", key)):
        node = {"$ref": f"#/$defs/{name}"}
        if acceptor(root, node)(value):
            document = {"$defs": root["$defs"], **node}
            assert not list(validator.evolve(schema=document).iter_errors(value)), (name, value)


def test_the_direct_check_accepts_every_committed_action_and_rule():
    """So that a compiled file's load is spared jsonschema's work on them."""
    root = ruleset_schema()
    action, rule = acceptor(root, root["$defs"]["action"]), acceptor(root, root["$defs"]["rule"])
    for path in glob.glob(os.path.join(ROOT, "rules", "**", "*.yaml"), recursive=True):
        with open(path, encoding="utf-8") as fh:
            data = read_yaml(path, fh.read()).data
        if not isinstance(data.get("actions"), dict):
            continue  # a plugin's manifest, a conversation test file
        assert all(action(a) for a in data["actions"].values()), path
        assert all(rule(r) for r in data.get("rules") or ()), path


def test_the_loader_reports_what_jsonschema_alone_reports():
    """Sparing jsonschema the valid entries changes no diagnostic, on every fixture and rule set."""
    validator = jsonschema.validators.validator_for(ruleset_schema())(ruleset_schema())
    paths = glob.glob(os.path.join(ROOT, "tests", "fixtures", "**", "*.yaml"), recursive=True)
    paths += [
        os.path.join(ROOT, "rules", "travel_agent.yaml"),
        os.path.join(ROOT, "rules", "compiled", "travel_agent.yaml"),
    ]
    compared = 0
    for path in sorted(paths):
        with open(path, encoding="utf-8") as fh:
            doc = read_yaml(path, fh.read())
        if doc.fatal or not isinstance(doc.data, dict) or "actions" not in doc.data:
            continue
        alone = sorted(
            (d for e in validator.iter_errors(doc.data) for d in diagnostics_of(doc, e)),
            key=lambda d: (d.span.line, d.span.column),
        )
        assert validate(doc) == alone, path
        compared += 1
    assert compared > 10
