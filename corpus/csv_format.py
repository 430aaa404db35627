"""CSV corpora: one turn per row, the rows of one interaction consecutive.

Columns: ``interaction`` and ``speaker`` are required; ``text``,
``location``, ``gold`` (JSON) and ``interaction_gold`` (JSON) are optional;
any other column is a spatial field of the turn (``turn`` is written, and
ignored on reading: the row order is the turn order).
"""

from __future__ import annotations

import csv
import json
from collections.abc import Iterable, Iterator

from cuecard.runtime.errors import CorpusError

from .model import SPEAKERS, Interaction, Turn

NAME = "csv"
SUFFIXES = (".csv",)
KNOWN_COLUMNS = {"interaction", "speaker", "text", "location", "gold", "interaction_gold", "turn"}


def read(path: str, fh) -> Iterator[Interaction | CorpusError]:
    """Yield interactions, and the error of each bad interaction in its place."""
    reader = csv.DictReader(fh)
    columns = reader.fieldnames or []
    for needed in ("interaction", "speaker"):
        if needed not in columns:
            raise CorpusError(path, 1, needed, f"missing column (the header has: {', '.join(columns) or 'nothing'})")
    current, rows, start, broken = None, [], 0, None
    for row in reader:
        number = reader.line_num
        if None in row:
            error = CorpusError(path, number, None, "row has more cells than the header")
        else:
            error = None
        ident = row.get("interaction") or ""
        if ident != current:
            if current is not None:
                yield broken or _built(path, current, rows, start)
            current, rows, start, broken = ident, [], number, None
        if error is not None and broken is None:
            broken = error
        rows.append((number, row))
    if current is not None:
        yield broken or _built(path, current, rows, start)


def write(interactions: Iterable[Interaction], fh, with_gold: bool) -> int:
    """Write a header and one row per turn; returns how many interactions.

    The header needs every spatial column, so the interactions are held in
    memory: CSV output is for corpora that fit (JSONL streams).
    """
    buffered = []
    spatial_keys: dict[str, None] = {}
    for interaction in interactions:
        buffered.append(interaction)
        for turn in interaction.turns:
            spatial_keys.update(dict.fromkeys(k for k, _ in turn.spatial))
    columns = ["interaction", "turn", "speaker", "text", "location", *spatial_keys]
    if with_gold:
        columns += ["gold", "interaction_gold"]
    writer = csv.DictWriter(fh, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    for interaction in buffered:
        for index, turn in enumerate(interaction.turns):
            row = {
                "interaction": interaction.id,
                "turn": index,
                "speaker": turn.speaker,
                "text": turn.text or "",
                "location": turn.location or "",
            }
            row.update({k: _cell_text(v) for k, v in turn.spatial})
            if with_gold:
                row["gold"] = json.dumps(turn.gold, ensure_ascii=False, sort_keys=True) if turn.gold is not None else ""
                row["interaction_gold"] = (
                    json.dumps(interaction.gold, ensure_ascii=False, sort_keys=True)
                    if interaction.gold is not None and index == 0
                    else ""
                )
            writer.writerow(row)
    return len(buffered)


def _built(path, ident, rows, start):
    try:
        return _interaction_from_rows(path, ident, rows, start)
    except CorpusError as exc:
        return exc


def _json_cell(path, number, column, text):
    if not text:
        return None
    try:
        value = json.loads(text)
    except json.JSONDecodeError as exc:
        raise CorpusError(path, number, column, f"not valid JSON: {exc.msg}") from None
    if not isinstance(value, dict):
        raise CorpusError(path, number, column, "must be a JSON object")
    return value


def _interaction_from_rows(path, ident, rows, start) -> Interaction:
    if not ident:
        raise CorpusError(path, start, "interaction", "required: the interaction id")
    turns, gold = [], None
    for number, row in rows:
        speaker = row.get("speaker")
        if speaker not in SPEAKERS:
            raise CorpusError(path, number, "speaker", f"must be customer or agent, not {speaker!r}")
        turn_gold = _json_cell(path, number, "gold", row.get("gold"))
        gold = gold or _json_cell(path, number, "interaction_gold", row.get("interaction_gold"))
        spatial = tuple((k, _cell_value(v)) for k, v in row.items() if k not in KNOWN_COLUMNS and v not in (None, ""))
        text = row.get("text")
        turns.append(
            Turn(speaker, text if text not in (None, "") else None, row.get("location") or None, spatial, turn_gold)
        )
    return Interaction(ident, tuple(turns), gold, (path, start))


def _cell_value(text: str):
    """CSV cells are text; numbers written by the JSONL side come back as numbers."""
    try:
        return json.loads(text) if text[:1] in '-0123456789"' or text in ("true", "false") else text
    except json.JSONDecodeError:
        return text


def _cell_text(value) -> str:
    if isinstance(value, str) and _cell_value(value) == value:
        return value
    return json.dumps(value, ensure_ascii=False)
