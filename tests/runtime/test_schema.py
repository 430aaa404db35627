import glob
import os

import jsonschema
import yaml
from helpers import ROOT, fixture

from cuecard.runtime.schema import ruleset_schema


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
