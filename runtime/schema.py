"""Validate a rule-set document against the shipped JSON Schema.

The schema (``grammars/ruleset.schema.json``) is the one an editor uses while a
person types, so the loader validates with the very same file: there is one
description of the format.  jsonschema reports paths; we turn them into spans
of the YAML file and into messages that name the field.
"""

from __future__ import annotations

import difflib
import json
import re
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
    data = _without_valid_entries(doc.data) if schema == SCHEMA_FILE else doc.data
    for error in _validator(schema).iter_errors(data):
        out.extend(diagnostics_of(doc, error))
    out.sort(key=lambda d: (d.span.line, d.span.column))
    return out


def _without_valid_entries(data):
    """``data`` without the actions and rules that :func:`acceptor` finds valid.

    Actions and rules are most of a compiled file's nodes and jsonschema checks
    them one by one, slowly (seconds for 10,000 rules); most are plainly valid,
    which a direct check of the same schema tells at a fraction of the cost.
    What it does not accept stays for jsonschema, so every error is reported
    exactly as before.  Among rules that stay, an accepted one becomes an empty
    line rather than leaving, so the others keep their places in the list
    (their errors name them by it).
    """
    if not isinstance(data, dict):
        return data
    root = ruleset_schema()
    slim = dict(data)
    actions = data.get("actions")
    if isinstance(actions, dict):
        key_ok = acceptor(root, root["properties"]["actions"]["propertyNames"])
        entry_ok = acceptor(root, root["$defs"]["action"])
        slim["actions"] = {key: entry for key, entry in actions.items() if not (key_ok(key) and entry_ok(entry))}
    rules = data.get("rules")
    if isinstance(rules, list):
        rule_ok = acceptor(root, root["$defs"]["rule"])
        kept = [rule_ok(rule) for rule in rules]
        slim["rules"] = [] if all(kept) else ["" if ok else rule for ok, rule in zip(kept, rules)]
    return slim


_KNOWN = frozenset(
    "type enum pattern maxLength minLength minimum maximum minItems required additionalProperties properties items "
    "propertyNames $ref description".split()
)
_TYPES = {
    "string": (str,),
    "object": (dict,),
    "array": (list,),
    "boolean": (bool,),
    "integer": (int,),
    "number": (int, float),
}


def acceptor(root: dict, node: dict):
    """A function telling whether a value is certainly valid against the schema ``node`` (``$ref``s into ``root``).

    Sound, not complete: a keyword it does not know, an integer written as
    ``1.0``, a non-string ``enum`` make it answer False, and jsonschema then
    has the last word.  It knows the keywords the shipped schemas use.

    >>> ok = acceptor({}, {"type": "array", "items": {"type": "string", "maxLength": 3}})
    >>> ok(["yes", "no"]), ok(["maybe"]), ok("yes")
    (True, False, False)
    """
    return _acceptor(root, node, {})


def _acceptor(root: dict, node: dict, made: dict):
    if id(node) in made:  # a recursive schema refers back to a node being built
        return lambda value: made[id(node)](value)
    if not isinstance(node, dict) or not _KNOWN.issuperset(node):
        return _never
    if "$ref" in node:
        ref = node["$ref"]
        name = ref[len("#/$defs/") :]
        if not ref.startswith("#/$defs/") or set(node) - {"$ref", "description"} or name not in root.get("$defs", {}):
            return _never
        made[id(node)] = _never
        made[id(node)] = check = _acceptor(root, root["$defs"][name], made)
        return check
    checks = []
    kinds = node.get("type")
    if kinds is not None:
        kinds = [kinds] if isinstance(kinds, str) else kinds
        if not all(k in _TYPES for k in kinds):
            return _never
        allowed = tuple(t for k in kinds for t in _TYPES[k])
        checks.append(lambda v: type(v) in allowed)
    if "enum" in node:
        choices = node["enum"]
        if not all(type(e) is str for e in choices):
            return _never
        choices = frozenset(choices)
        checks.append(lambda v: type(v) is str and v in choices)
    low, high = node.get("minLength"), node.get("maxLength")
    pattern = re.compile(node["pattern"]) if "pattern" in node else None
    if low is not None or high is not None or pattern is not None:

        def text(v, low=low, high=high, pattern=pattern):
            if type(v) is not str:
                return True
            if (low is not None and len(v) < low) or (high is not None and len(v) > high):
                return False
            return pattern is None or pattern.search(v) is not None

        checks.append(text)
    smallest, largest = node.get("minimum"), node.get("maximum")
    if smallest is not None or largest is not None:

        def number(v, smallest=smallest, largest=largest):
            if type(v) not in (int, float):
                return True
            return (smallest is None or v >= smallest) and (largest is None or v <= largest)

        checks.append(number)
    if "minItems" in node:
        least = node["minItems"]
        checks.append(lambda v, least=least: type(v) is not list or len(v) >= least)
    if "items" in node:
        items = node["items"]
        if set(items) - {"type", "description"} == set() and items.get("type") == "string":
            checks.append(lambda v: type(v) is not list or all(type(x) is str for x in v))
        else:
            item_ok = _acceptor(root, items, made)
            checks.append(lambda v: type(v) is not list or all(item_ok(x) for x in v))
    if {"properties", "required", "additionalProperties", "propertyNames"} & set(node):
        checks.append(_mapping_acceptor(root, node, made))
    return lambda v: all(check(v) for check in checks)


def _mapping_acceptor(root: dict, node: dict, made: dict):
    properties = {k: _acceptor(root, v, made) for k, v in node.get("properties", {}).items()}
    required = tuple(node.get("required", ()))
    extra = node.get("additionalProperties", True)
    if isinstance(extra, dict):
        extra = _acceptor(root, extra, made)
    elif not isinstance(extra, bool):
        return _never
    names = _acceptor(root, node["propertyNames"], made) if "propertyNames" in node else None

    def mapping(v):
        if type(v) is not dict:
            return True
        for key in required:
            if key not in v:
                return False
        for key, item in v.items():
            if names is not None and not names(key):
                return False
            check = properties.get(key)
            if check is not None:
                if not check(item):
                    return False
            elif extra is False or (extra is not True and not extra(item)):
                return False
        return True

    return mapping


def _never(value) -> bool:
    return False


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


def diagnostics_of(doc: YamlDocument, error) -> list[Diagnostic]:
    """The diagnostics of one jsonschema error in ``doc``: at its place, in words that name the field."""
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
    elif validator in ("minLength", "minItems"):
        message = f"{where} must not be empty"
    else:
        message = f"{where}: {error.message}"
    return [Diagnostic(doc.span(path, key=validator == "required"), code, message)]
