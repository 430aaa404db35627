"""JSONL corpora: one interaction per line.

::

    {"id": "ta-0001",
     "turns": [{"speaker": "customer", "text": "hello", "location": "door"},
               {"speaker": "agent", "text": "hi there how can i help"}],
     "gold": {...}}
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator

from cuecard.runtime.errors import CorpusError

from .model import SPEAKERS, Interaction, Turn, interaction_to_record

NAME = "jsonl"
SUFFIXES = (".jsonl", ".ndjson", ".json")
MAX_LINE = 16 * 1024 * 1024
TOP_LEVEL = {"id", "turns", "gold", "meta"}


def read(path: str, fh) -> Iterator[Interaction | CorpusError]:
    """Yield interactions, and the error of each bad line in its place."""
    for number, line in enumerate(fh, start=1):
        if not line.strip():
            continue
        if len(line) > MAX_LINE:
            yield CorpusError(path, number, None, f"line is over {MAX_LINE} characters")
            continue
        try:
            yield interaction_from_record(json.loads(line), path, number)
        except json.JSONDecodeError as exc:
            yield CorpusError(path, number, None, f"not valid JSON: {exc.msg} at column {exc.colno}")
        except CorpusError as exc:
            yield exc


def write(interactions: Iterable[Interaction], fh, with_gold: bool) -> int:
    """Write one compact JSON line per interaction; returns how many."""
    count = 0
    for interaction in interactions:
        record = interaction_to_record(interaction, with_gold=with_gold)
        fh.write(json.dumps(record, ensure_ascii=False, separators=(",", ":")))
        fh.write("\n")
        count += 1
    return count


def interaction_from_record(record, path: str = "<record>", line: int = 1) -> Interaction:
    """Validate one JSON record and build the interaction."""
    if not isinstance(record, dict):
        raise CorpusError(path, line, None, f"an interaction is a JSON object, not {type(record).__name__}")
    for key in record:
        if key not in TOP_LEVEL:
            raise CorpusError(path, line, key, f"unknown field (known: {', '.join(sorted(TOP_LEVEL))})")
    ident = record.get("id")
    if isinstance(ident, bool) or not isinstance(ident, (str, int)) or ident == "":
        raise CorpusError(path, line, "id", "required: a non-empty string or integer")
    turns = record.get("turns")
    if not isinstance(turns, list):
        raise CorpusError(path, line, "turns", "required: a list of turns")
    gold = record.get("gold")
    if gold is not None and not isinstance(gold, dict):
        raise CorpusError(path, line, "gold", "must be an object")
    built = tuple(_turn(t, path, line, f"turns[{i}]") for i, t in enumerate(turns))
    return Interaction(str(ident), built, gold, (path, line))


def _turn(raw, path: str, line: int, where: str) -> Turn:
    if not isinstance(raw, dict):
        raise CorpusError(path, line, where, "a turn is a JSON object")
    speaker = raw.get("speaker")
    if speaker not in SPEAKERS:
        raise CorpusError(path, line, f"{where}.speaker", f"must be customer or agent, not {speaker!r}")
    text = raw.get("text")
    if text is not None and not isinstance(text, str):
        raise CorpusError(path, line, f"{where}.text", f"must be a string or null, not {type(text).__name__}")
    text = text or None  # "" and null both mean: nothing was said
    location = raw.get("location")
    if location is not None and not isinstance(location, str):
        raise CorpusError(path, line, f"{where}.location", "must be a string or null")
    gold = raw.get("gold")
    if gold is not None and not isinstance(gold, dict):
        raise CorpusError(path, line, f"{where}.gold", "must be an object")
    spatial = []
    for key, value in raw.items():
        if key in ("speaker", "text", "location", "gold"):
            continue
        if isinstance(value, (dict, list)):
            raise CorpusError(path, line, f"{where}.{key}", "spatial fields must be plain values")
        spatial.append((key, value))
    return Turn(speaker, text, location, tuple(spatial), gold)
