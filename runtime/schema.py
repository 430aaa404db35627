"""Validate a rule-set document against the shipped JSON Schema.

The schema (``grammars/ruleset.schema.json``) is the one an editor uses while a
person types, so the loader validates with the very same file: there is one
description of the format.  jsonschema reports paths; we turn them into spans
of the YAML file and into messages that name the field.
"""

from __future__ import annotations

import difflib
import json
from functools import lru_cache
from importlib import resources

import jsonschema

from .errors import Diagnostic
from .yamlsource import YamlDocument

SCHEMA_FILE = "ruleset.schema.json"


@lru_cache(maxsize=4)
def shipped_schema(name: str) -> dict:
    """A JSON Schema shipped in ``cuecard.grammars``."""
    text = resources.files("cuecard.grammars").joinpath(name).read_text(encoding="utf-8")
    return json.loads(text)


def ruleset_schema() -> dict:
    """The JSON Schema of rule-set files."""
    return shipped_schema(SCHEMA_FILE)


def ruleset_schema_text() -> str:
    """The JSON Schema of rule-set files as a JSON document (what ``cuecard schema`` prints)."""
    return json.dumps(ruleset_schema(), indent=2) + "\n"


@lru_cache(maxsize=4)
def _validator(name: str):
    schema = shipped_schema(name)
    cls = jsonschema.validators.validator_for(schema)
    return cls(schema)


def validate(doc: YamlDocument, schema: str = SCHEMA_FILE) -> list[Diagnostic]:
    """Every violation of a shipped schema in ``doc``, each at the place it occurs."""
    out: list[Diagnostic] = []
    data = _without_plain_examples(doc.data) if schema == SCHEMA_FILE else doc.data
    for error in _validator(schema).iter_errors(data):
        out.extend(_diagnostics(doc, error))
    out.sort(key=lambda d: (d.span.line, d.span.column))
    return out


def _without_plain_examples(data):
    """``data`` with every all-string ``examples`` list emptied.

    Example utterances are most of a compiled file's nodes and jsonschema
    checks them one by one, slowly; a list of strings is valid, so we check
    that ourselves and hand jsonschema the rest.  A list with a non-string
    stays, so its error is reported exactly as before.
    """
    actions = data.get("actions") if isinstance(data, dict) else None
    if not isinstance(actions, dict):
        return data
    slim = {}
    for key, action in actions.items():
        examples = action.get("examples") if isinstance(action, dict) else None
        if isinstance(examples, list) and all(type(x) is str for x in examples):
            action = dict(action, examples=[])
        slim[key] = action
    return dict(data, actions=slim)


def _where(path) -> str:
    parts = [str(p) for p in path]
    if not parts:
        return "the file"
    if parts[0] in ("actions", "topics") and len(parts) >= 2:
        kind = "action" if parts[0] == "actions" else "topic"
        rest = ".".join(parts[2:])
        return f"{kind} {parts[1]!r}" + (f" field {rest!r}" if rest else "")
    if parts[0] in ("rules", "plugins") and len(parts) >= 2:
        kind = "rule" if parts[0] == "rules" else "plugin"
        rest = ".".join(parts[2:])
        return f"{kind} #{int(parts[1]) + 1}" + (f" field {rest!r}" if rest else "")
    return f"field {'.'.join(parts)!r}"


def _type_name(value) -> str:
    return {
        dict: "a mapping",
        list: "a list",
        str: "a string",
        bool: "a boolean",
        int: "an integer",
        float: "a number",
        type(None): "empty",
    }.get(type(value), type(value).__name__)


def _diagnostics(doc: YamlDocument, error) -> list[Diagnostic]:
    path = tuple(error.absolute_path)
    where = _where(path)
    validator = error.validator
    code = "CC106" if path == ("cuecard",) or (validator == "required" and "'cuecard'" in error.message) else "CC102"

    if "propertyNames" in error.absolute_schema_path:
        key = error.instance
        message = f"{where}: {key!r} is not a valid id (letters, digits, '_' and '-', at most 80 characters)"
        return [Diagnostic(doc.span(path + (key,), key=True), code, message)]
    if validator == "additionalProperties" and isinstance(error.instance, dict):
        allowed = sorted(error.schema.get("properties", {}))
        out = []
        for key in error.instance:
            if key in allowed or not allowed:
                continue
            hint = difflib.get_close_matches(key, allowed, n=1)
            suggestion = f"; did you mean {hint[0]!r}?" if hint else f" (known: {', '.join(allowed)})"
            out.append(
                Diagnostic(doc.span(path + (key,), key=True), code, f"unknown field {key!r} in {where}{suggestion}")
            )
        return out
    if validator == "required":
        missing = error.message.split("'")[1] if "'" in error.message else error.message
        if path == ():
            message = f"missing required top-level field {missing!r}"
            if missing == "cuecard":
                message += " (the format version: `cuecard: 1`)"
        else:
            message = f"{where} is missing the required field {missing!r}"
        return [Diagnostic(doc.span(path, key=True), code, message)]
    if validator == "type":
        expected = error.validator_value
        expected = " or ".join(expected) if isinstance(expected, list) else expected
        message = f"{where} must be {expected}, not {_type_name(error.instance)}"
    elif validator == "enum":
        message = f"{where} must be one of {', '.join(map(str, error.validator_value))}, not {error.instance!r}"
    elif validator == "const":
        message = f"unsupported format version {error.instance!r}; this cuecard reads version {error.validator_value}"
    elif validator == "pattern":
        message = f"{where}: {error.instance!r} is not a valid id (letters, digits, '_' and '-', not starting with '-')"
        if error.validator_value.startswith("^[0-9a-f]{64}"):
            message = f"{where} must be 64 lowercase hex digits"
        elif error.validator_value.startswith("^[a-z0-9]+"):
            message = (
                f"{where}: {error.instance!r} is not one lowercase word "
                '(letters and digits, an apostrophe inside: "don\'t")'
            )
    elif validator in ("minimum", "maximum"):
        bound = "at least" if validator == "minimum" else "at most"
        message = f"{where} must be {bound} {error.validator_value}, not {error.instance!r}"
    elif validator == "minLength":
        message = f"{where} must not be empty"
    else:
        message = f"{where}: {error.message}"
    return [Diagnostic(doc.span(path, key=validator == "required"), code, message)]
