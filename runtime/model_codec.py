"""A rule set as plain JSON data and back, exactly: for the load cache, never for people.

People read and write the YAML file (:mod:`.writer`, :mod:`.loader`); this
codec exists so that a rule set already validated once can be rebuilt
without composing, validating and parsing its YAML again, in a fraction of
the time.  It is exact: tuples stay tuples, spans keep their line and column
(the path is the file's path at load, so a copied file's traces point at the
copy), and only the model's own classes are built.

Each model object is a list of its fields in declaration order, each field
coded by its annotation (a span is ``[line, column]``, a tuple of rules a
list of coded rules, a tuple of strings -- examples, most of a rule set's
bytes -- a ``[start, count]`` slice of one string table kept beside the
data, which is read many times faster than as JSON); a field whose
annotation is none of those (a plugin's options, the compile parameters)
takes the slower tagged form that keeps tuples and dicts apart.  A field
added to the model is coded by its annotation with no change here; the
tests round-trip the committed rule sets to prove it.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

from .errors import Span
from .model import Action, Condition, Effect, MatcherSettings, Plugin, Rule, RuleSet, Topic

CLASSES = {cls.__name__: cls for cls in (Action, Condition, Effect, MatcherSettings, Plugin, Rule, RuleSet, Topic)}
SCALARS = {"str", "int", "float", "bool", "object"}
_TUPLE, _DICT = "()", "{}"


class CodecError(ValueError):
    """Data that is not a rule set this codec wrote."""


@dataclass
class _Context:
    path: str | None = None
    strings: list = field(default_factory=list)  # the string table


def encode(ruleset: RuleSet) -> tuple[list, list[str]]:
    """``ruleset`` as (JSON-serialisable data, the string table it refers to); spans without the path."""
    context = _Context()
    return _CODECS["RuleSet"][0](ruleset, context), context.strings


def decode(data, strings, path: str | None) -> RuleSet:
    """The rule set :func:`encode` gave (``data``, ``strings``) for, its spans and ``path`` naming ``path``."""
    try:
        ruleset = _CODECS["RuleSet"][1](data, _Context(path, strings))
    except (TypeError, ValueError, KeyError, IndexError) as exc:
        raise CodecError(f"not an encoded rule set: {exc}") from exc
    return dataclasses.replace(ruleset, path=path)


def _identity(value, context=None):
    return value


def _encode_span(span, context):
    return None if span is None else [span.line, span.column]


def _decode_span(value, context):
    return None if value is None else Span(context.path or "<cache>", int(value[0]), int(value[1]))


def _encode_strings(strings, context):
    start = len(context.strings)
    context.strings.extend(strings)
    return [start, len(strings)]


def _decode_strings(value, context):
    start, count = value
    if start < 0 or count < 0 or start + count > len(context.strings):
        raise CodecError("a string slice outside the table")
    return tuple(context.strings[start : start + count])


def _encode_any(value, context=None):
    if isinstance(value, tuple):
        return {_TUPLE: [_encode_any(v) for v in value]}
    if isinstance(value, list):
        return [_encode_any(v) for v in value]
    if isinstance(value, dict):
        return {_DICT: [[_encode_any(k), _encode_any(v)] for k, v in value.items()]}
    if value is None or isinstance(value, (str, int, float, bool)):
        return value
    raise CodecError(f"cannot encode a {type(value).__name__}")


def _decode_any(value, context=None):
    if isinstance(value, list):
        return [_decode_any(v) for v in value]
    if isinstance(value, dict):
        if _TUPLE in value:
            return tuple(_decode_any(v) for v in value[_TUPLE])
        if _DICT in value:
            return {_decode_any(k): _decode_any(v) for k, v in value[_DICT]}
        raise CodecError("an untagged mapping")
    return value


def _field_codec(annotation: str):
    """(encoder, decoder) for a field with this annotation."""
    bare = annotation.replace(" | None", "")
    if bare in SCALARS:
        return _identity, _identity
    if bare == "Span":
        return _encode_span, _decode_span
    if bare == "tuple[str, ...]":
        return _encode_strings, _decode_strings
    if bare == "tuple[tuple[str, float], ...]":
        return (lambda pairs, c: [list(p) for p in pairs]), (lambda value, c: tuple((s, p) for s, p in value))
    if bare in CLASSES:
        return (lambda obj, c: _CODECS[bare][0](obj, c)), (lambda value, c: _CODECS[bare][1](value, c))
    if bare.startswith("tuple[") and bare.endswith(", ...]") and bare[6:-6] in CLASSES:
        name = bare[6:-6]
        return (
            lambda objs, c: [_CODECS[name][0](o, c) for o in objs],
            lambda value, c: tuple(_CODECS[name][1](v, c) for v in value),
        )
    return _encode_any, _decode_any


def _class_codec(cls):
    fields = [f for f in dataclasses.fields(cls) if not (cls is RuleSet and f.name == "path")]
    names = [f.name for f in fields]
    coders = [_field_codec(f.type if isinstance(f.type, str) else f.type.__name__) for f in fields]
    encoders = [e for e, _ in coders]
    # only the fields that are not plain JSON values are converted: a rule set is tens of thousands of objects
    conversions = [(i, d) for i, (_, d) in enumerate(coders) if d is not _identity]
    n = len(fields)

    def encode_one(obj, context):
        return [e(getattr(obj, n), context) for e, n in zip(encoders, names)]

    def decode_one(value, context):
        if type(value) is not list or len(value) != n:
            raise CodecError(f"a {cls.__name__} has {n} fields")
        args = value.copy()
        for i, convert in conversions:
            args[i] = convert(args[i], context)
        return cls(*args)

    return encode_one, decode_one


_CODECS = {name: _class_codec(cls) for name, cls in CLASSES.items()}
