"""Import a log that is a table: one row (a CSV line, a JSON object) per message.

Most users' logs are a CSV file, a JSON list or a JSONL file of messages,
each with a dialogue id, a speaker and a text.  The columns (or keys) are
named on the command line, and which speaker values are the customer and
which the agent::

    cuecard corpus import table LOG.csv --dialogue conv --speaker who --text utt \\
        --customer user --agent clerk,bot -o CORPUS.jsonl

Rows keep their file order within a dialogue; dialogues are written in the
order their first row appears.  A JSON or JSONL file of dialogues rather
than messages (each dialogue an object holding its list of messages, as many
public corpora are) is read with ``--turns KEY``, the key of that list:
``--speaker`` and ``--text`` then name keys of a message, ``--dialogue`` a
key of the dialogue (optional: else a JSON object's own key, or the
dialogue's place in the file; an object whose one list holds the dialogues
is read from that list); the source may be a folder of such files,
read in the order of their names::

    cuecard corpus import table DIALOGUES.json --turns turns --dialogue dialogue_id \\
        --speaker speaker --text utterance --customer USER --agent SYSTEM -o CORPUS.jsonl

A log whose messages name no speaker, each side's turn following the
other's (as many public corpora ship a dialogue: a list of texts, or of
objects with a text), is read with ``--alternate customer`` (the first
message is the customer's) or ``--alternate agent``, in place of
``--speaker``, ``--customer`` and ``--agent``; with ``--turns`` a message
may then be a plain string, and ``--text`` names the key of one that is an
object::

    cuecard corpus import table DIALOGUES.json --turns log --text text --alternate customer -o CORPUS.jsonl

``--location`` names a column with where the speaker was; ``--gold`` a
column with a label: on agent rows the act the message carries, on customer
rows the customer's intent (both optional, mapped as :mod:`.dialogue_gold`
describes; a JSON label that is a list or an object of acts is made one label
by :func:`.dialogue_gold.label_of`).  Speaker values are matched
in any case where no two of those named differ only in case.  A speaker value that is
neither side's is an error, unless ``--other drop`` drops such rows (system
events, say) and counts them.  The format is the file name's: ``.csv``,
``.tsv``, ``.json`` (a list of objects), ``.jsonl`` / ``.ndjson``.  A
``.csv`` file's separator is the first of ``,`` ``;`` tab ``|`` whose
header names the most of the columns asked for: spreadsheets set to a
language that writes a decimal comma export with semicolons.
"""

from __future__ import annotations

import csv
import json
import os
import re
from collections import Counter
from collections.abc import Iterator

from cuecard.runtime.errors import CorpusError

from .dialogue_gold import Message, SourceDialogue, label_of
from .json_lines import array_item_lines, read_json

NAME = "table"
HELP = "a CSV / TSV / JSON / JSONL log, one message per row, its columns named by the options"
MAX_FILE = 1024 * 1024 * 1024
MAX_FIELD = 1024 * 1024


def add_arguments(parser) -> None:
    parser.add_argument("--dialogue", metavar="COLUMN", help="the column holding the dialogue id (required)")
    parser.add_argument(
        "--speaker", metavar="COLUMN", help="the column holding who spoke (required, unless --alternate)"
    )
    parser.add_argument("--text", metavar="COLUMN", help="the column holding what was said (required)")
    parser.add_argument(
        "--customer",
        metavar="VALUES",
        help="comma-separated speaker values of the customer (required, unless --alternate)",
    )
    parser.add_argument(
        "--agent",
        metavar="VALUES",
        help="comma-separated speaker values of the agent (required, unless --alternate)",
    )
    parser.add_argument("--location", metavar="COLUMN", help="a column with where the speaker was (optional)")
    parser.add_argument(
        "--gold", metavar="COLUMN", help="a column with labels: the agent's act, the customer's intent (optional)"
    )
    parser.add_argument(
        "--turns",
        metavar="KEY",
        help="a JSON/JSONL file of dialogues: the key of each dialogue's list of messages (the other options then "
        "name keys of a message; --dialogue, optional, a key of the dialogue)",
    )
    parser.add_argument(
        "--alternate",
        choices=("customer", "agent"),
        help="the messages name no speaker: they alternate, the first being this side's (instead of --speaker, "
        "--customer and --agent)",
    )
    parser.add_argument(
        "--other",
        choices=("error", "drop"),
        default="error",
        help="a speaker value that is neither side's: an error (default), or drop the row and count it",
    )


def _values(text: str | None) -> set[str]:
    return {v.strip() for v in (text or "").split(",") if v.strip()}


ALTERNATE_SIDES = {"customer": "customer", "agent": "agent"}  # the speaker values --alternate gives messages


def _check_options(options, src: str) -> dict:
    turns, alternate = getattr(options, "turns", None), getattr(options, "alternate", None)
    if alternate:
        given = [f"--{name}" for name in ("speaker", "customer", "agent") if getattr(options, name)]
        if given:
            raise CorpusError(
                src, 1, None, f"--alternate gives each message its side by its place: leave out {', '.join(given)}"
            )
        # with --turns a message may be a plain string, so its text needs no key
        needed = () if turns else ("dialogue", "text")
    else:
        needed = ("speaker", "text", "customer", "agent")  # and a dialogue column, but where --turns reads dialogues
        if not turns:
            needed = ("dialogue", *needed)
    missing = [f"--{name}" for name in needed if not getattr(options, name)]
    if missing:
        dialogues = " (for a JSON file of dialogues, --turns KEY instead)" if "--dialogue" in missing else ""
        raise CorpusError(src, 1, None, f"the table importer needs {', '.join(missing)}{dialogues}")
    if alternate:
        return ALTERNATE_SIDES
    customer, agent = _values(options.customer), _values(options.agent)
    both = customer & agent
    if both:
        raise CorpusError(src, 1, None, f"speaker values both customer and agent: {', '.join(sorted(both))}")
    return {**{v: "customer" for v in customer}, **{v: "agent" for v in agent}}


def read(src: str, options, dropped: Counter) -> Iterator[SourceDialogue | CorpusError]:
    sides = _check_options(options, src)
    side_of = _side_lookup(sides)
    turns = getattr(options, "turns", None)
    files = _dialogue_files(src) if turns and os.path.isdir(src) else [src]
    for path in files:
        if not os.path.isfile(path):
            raise CorpusError(path, 1, None, "no such file")
        if os.path.getsize(path) > MAX_FILE:
            raise CorpusError(path, 1, None, f"file is over {MAX_FILE} bytes")
    dialogue = DIALOGUE_PLACE if turns else options.dialogue  # read from the dialogue, not a message, with --turns
    alternate = getattr(options, "alternate", None)
    speaker = SPEAKER_PLACE if alternate else options.speaker
    columns = {"dialogue": dialogue, "speaker": speaker, "text": options.text or TEXT_PLACE}
    optional = {"location": options.location, "gold": options.gold}
    dialogues: dict[str, SourceDialogue] = {}
    if turns:
        # a message of neither side needs no text (an event: a database's reply): it is dropped or named as such
        neither = lambda m: side_of(m.get(speaker)) is None  # noqa: E731
        needed = [speaker, columns["text"]]
        rows = (
            row for path in files for row in _dialogue_rows(path, turns, options.dialogue, needed, neither, alternate)
        )
    else:
        asked = [c for c in columns.values() if c != SPEAKER_PLACE]
        rows = _rows(src, asked, [c for c in optional.values() if c])
        if alternate:
            rows = _alternating(rows, columns["dialogue"], alternate)
    for item in rows:
        if isinstance(item, CorpusError):
            yield item
            continue
        line, row = item
        path, place = row.get(MESSAGE_AT, (src, None))  # a dialogue's message: its file and its place there
        ident, who = row[columns["dialogue"]], row[columns["speaker"]]
        said = row.get(columns["text"])  # absent only from a message of neither side that --other drop drops
        if ident in (None, ""):
            yield CorpusError(path, line, columns["dialogue"], "empty dialogue id")
            continue
        side = side_of(who)
        if side is None:
            if options.other == "drop":
                dropped[f"speaker {who}"] += 1
                continue
            known = ", ".join(f"{v} ({s})" for v, s in sorted(sides.items()))
            field = f"{place}.{columns['speaker']}" if place else columns["speaker"]
            yield CorpusError(path, line, field, f"unknown speaker {who!r} (known: {known}; or --other drop)")
            continue
        if said is not None and not isinstance(said, str):
            said = str(said)
        location, label = (row.get(optional[k]) if optional[k] else None for k in ("location", "gold"))
        try:
            label = label_of(label)
        except ValueError as exc:
            yield CorpusError(path, line, f"{place}.{options.gold}" if place else options.gold, str(exc))
            continue
        ident = str(ident)
        if ident not in dialogues:
            dialogues[ident] = SourceDialogue(ident, [], {}, (path, line))
        dialogues[ident].messages.append(Message(side, said, label, location or None))
    yield from dialogues.values()


def _side_lookup(sides: dict):
    """The side of a speaker value: as named, else in another case ("USER" for --customer user).

    Exports spell a role "User" in one file and "user" in the next; a value is read in another case only where
    no two values the options name differ only in case.
    """
    folded: dict = {}
    for value, side in sides.items():
        folded.setdefault(value.casefold(), set()).add(side)
    unique = {value: next(iter(found)) for value, found in folded.items() if len(found) == 1}

    def side_of(who) -> str | None:
        value = str(who).strip()
        return sides.get(value) or unique.get(value.casefold())

    return side_of


def _rows(src: str, needed: list[str], optional: list[str]) -> Iterator[tuple[int, dict] | CorpusError]:
    """(line, row) per message of the file; a row missing a needed column is an error in its place.

    A table's header must name the optional columns asked for too; a JSON record may leave them out.
    """
    name = src.lower()
    if name.endswith(".tsv"):
        yield from _csv_rows(src, needed + optional, "\t")
    elif name.endswith(".csv"):
        yield from _csv_rows(src, needed + optional, _separator(src, needed + optional))
    elif name.endswith((".jsonl", ".ndjson")):
        yield from _jsonl_rows(src, needed)
    elif name.endswith(".json"):
        yield from _json_rows(src, needed)
    else:
        raise CorpusError(src, 1, None, "unknown table format: name it .csv, .tsv, .json, .jsonl or .ndjson")


SEPARATORS = (",", ";", "\t", "|")


def _separator(src: str, needed: list[str]) -> str:
    """The first of :data:`SEPARATORS` that splits the header into the most of the columns asked for.

    Where none finds them all, the error then names a column the header lacks under the likeliest one.
    """
    try:
        with open(src, encoding="utf-8-sig", newline="") as fh:
            header = fh.readline(MAX_FIELD)
    except UnicodeDecodeError:
        return ","  # the reader says what is wrong with the file, and where
    found = {}
    for separator in SEPARATORS:
        try:
            names = {name.strip() for name in next(csv.reader([header], delimiter=separator), [])}
        except csv.Error:
            continue
        found[separator] = sum(column in names for column in needed)
    return max(found, key=found.__getitem__) if found and max(found.values()) else ","


def _csv_rows(src: str, needed: list[str], delimiter: str):
    csv.field_size_limit(MAX_FIELD)
    with open(src, encoding="utf-8-sig", newline="") as fh:
        reader = csv.reader(fh, delimiter=delimiter, strict=True)  # strict: a quote never closed is an error
        try:
            header = next(reader)
        except StopIteration:
            raise CorpusError(src, 1, None, "the file is empty: a header row naming the columns is needed") from None
        except (csv.Error, UnicodeDecodeError) as exc:
            raise CorpusError(src, 1, None, f"unreadable header: {exc}") from None
        header = [h.strip() for h in header]
        absent = [c for c in needed if c not in header]
        if absent:
            raise CorpusError(src, 1, absent[0], f"no such column (the header has: {', '.join(header)})")
        line = reader.line_num
        while True:
            try:
                values = next(reader)
            except StopIteration:
                return
            except UnicodeDecodeError as exc:
                raise CorpusError(src, reader.line_num + 1, None, f"file is not UTF-8: {exc.reason}") from None
            except csv.Error as exc:  # e.g. a quote never closed: the file is cut short
                yield CorpusError(src, line + 1, None, f"unreadable row: {exc}")
                return
            start, line = line + 1, reader.line_num
            if not values or values == [""]:
                continue
            if len(values) != len(header):
                yield CorpusError(src, start, None, f"row has {len(values)} fields, the header {len(header)}")
                continue
            yield start, dict(zip(header, values))


DIALOGUE_PLACE = "(dialogue)"  # the row key of a message's dialogue id where --turns reads dialogues
SPEAKER_PLACE = "(speaker)"  # the row key of the side --alternate gives a message
TEXT_PLACE = "(text)"  # the row key of a message that is a plain string, read with --turns and --alternate


def _side_at(place: int, first: str) -> str:
    """The side of a dialogue's message at ``place`` (0: the first), the sides taking turns from ``first``."""
    return first if place % 2 == 0 else ("agent" if first == "customer" else "customer")


def _alternating(rows, dialogue: str, first: str):
    """Table rows, each given its side by its place among its dialogue's rows so far."""
    seen: Counter = Counter()
    for item in rows:
        if not isinstance(item, CorpusError):
            line, row = item
            ident = row.get(dialogue)
            item = line, {**row, SPEAKER_PLACE: _side_at(seen[ident], first)}
            seen[ident] += 1
        yield item


MESSAGE_AT = "(at)"  # the row key of (file, place in it) of a message --turns read from a dialogue


def _dialogue_files(folder: str) -> list[str]:
    """The JSON and JSONL files of a folder of dialogues, in the order of their names, numbers by value."""
    names = [n for n in os.listdir(folder) if n.lower().endswith((".json", ".jsonl", ".ndjson"))]
    if not names:
        raise CorpusError(folder, 1, None, "the folder holds no .json, .jsonl or .ndjson file")
    return [os.path.join(folder, n) for n in sorted(names, key=_by_value)]


def _by_value(name: str) -> list:
    """A sort key that puts "2.json" before "10.json": runs of digits compare as numbers."""
    return [(0, int(part), "") if part.isdigit() else (1, 0, part) for part in re.split(r"(\d+)", name)]


def _dialogue_rows(src: str, turns: str, dialogue: str | None, needed: list[str], neither=None, alternate=None):
    """(line, row) per message of a JSON/JSONL file of dialogues, each row naming its dialogue's id.

    ``neither(message)``: the message is of neither side, so only its speaker is needed (the rest is not read).
    ``alternate`` ("customer" or "agent"): the messages name no speaker; the first is this side's, the next the
    other's, and so on, and a message may be a plain string (its text).
    """
    name = src.lower()
    if name.endswith((".jsonl", ".ndjson")):
        records = _jsonl_dialogues(src)
    elif name.endswith(".json"):
        records = _json_dialogues(src, turns)
    else:
        raise CorpusError(src, 1, None, "--turns reads dialogues from .json, .jsonl or .ndjson files")
    for item in records:
        if isinstance(item, CorpusError):
            yield item
            continue
        line, place, record = item
        if not isinstance(record, dict):
            yield CorpusError(src, line, place, f"a dialogue is a JSON object, not {type(record).__name__}")
            continue
        if dialogue is not None and dialogue not in record:
            yield CorpusError(src, line, f"{place}.{dialogue}", f"missing (the dialogue has: {', '.join(record)})")
            continue
        ident = record[dialogue] if dialogue is not None else _place_id(place)
        if ident in (None, "") or isinstance(ident, (dict, list)):
            field = f"{place}.{dialogue}" if dialogue is not None else place  # else the id is the object's own key
            yield CorpusError(src, line, field, "the dialogue id must be a plain, non-empty value")
            continue
        messages = record.get(turns)
        if not isinstance(messages, list):
            found = "missing" if turns not in record else f"not a list but {type(messages).__name__}"
            yield CorpusError(src, line, f"{place}.{turns}", f"{found}: --turns names the dialogue's list of messages")
            continue
        for j, message in enumerate(messages):
            at = f"{place}.{turns}[{j}]"
            if alternate:
                message = _taking_turns(message, j, alternate, needed[1])
                if isinstance(message, str):
                    yield CorpusError(src, line, at, message)
                    continue
            asked = needed[:1] if neither is not None and isinstance(message, dict) and neither(message) else needed
            checked = _record(src, line, message, asked, at, nested=True)
            if isinstance(checked, CorpusError):
                yield checked
            else:
                yield line, {**message, DIALOGUE_PLACE: ident, MESSAGE_AT: (src, at)}


def _wrapper_key(records: dict, turns: str) -> str | None:
    """The key of an object's one list of dialogues (each an object holding ``turns``), where the object is such a
    wrapper and not a map of dialogue ids to dialogues; else None."""
    if any(isinstance(value, dict) and turns in value for value in records.values()):
        return None
    lists = [
        key
        for key, value in records.items()
        if isinstance(value, list) and value and all(isinstance(d, dict) and turns in d for d in value)
    ]
    return lists[0] if len(lists) == 1 else None


def _place_id(place: str) -> str:
    """A dialogue's id from its place in the file: its number in a list (``[3]``, ``dialogues[3]``), else its key."""
    numbered = re.fullmatch(r".*\[(\d+)\]", place)
    return numbered.group(1) if numbered else place


def _taking_turns(message, place: int, first: str, text: str) -> dict | str:
    """A message read with ``--alternate``, given its side by its ``place``; a plain string is its ``text``.

    Returns the message as a row, or what is wrong with it.
    """
    if isinstance(message, str):
        message = {text: message}
    if not isinstance(message, dict):
        return f"a message is a string or an object, not {type(message).__name__}"
    if text == TEXT_PLACE and TEXT_PLACE not in message:
        return "the message is an object: --text names the key of its text"
    return {**message, SPEAKER_PLACE: _side_at(place, first)}


def _jsonl_dialogues(src: str):
    for item in _jsonl_records(src):
        yield item if isinstance(item, CorpusError) else (item[0], f"[{item[0]}]", item[1])


def _json_dialogues(src: str, turns: str):
    text, records = read_json(src, MAX_FILE)
    if isinstance(records, dict) and isinstance(records.get(turns), list):  # one dialogue: named by its file
        yield 1, os.path.splitext(os.path.basename(src))[0], records
        return
    wrapper = _wrapper_key(records, turns) if isinstance(records, dict) else None
    if wrapper is not None:  # {"dialogues": [dialogue, ...]}: the list under its one key
        lines = array_item_lines(text, wrapper)
        for i, record in enumerate(records[wrapper]):
            yield (lines[i] if i < len(lines) else 1), f"{wrapper}[{i + 1}]", record
        return
    if isinstance(records, dict):  # {"id": dialogue, ...}: its keys are the ids
        yield from ((1, str(key), record) for key, record in records.items())
        return
    if not isinstance(records, list):
        raise CorpusError(
            src, 1, None, f"a JSON file of dialogues is a list or an object, not {type(records).__name__}"
        )
    lines = array_item_lines(text)
    for i, record in enumerate(records):
        yield (lines[i] if i < len(lines) else 1), f"[{i + 1}]", record


def _record(src: str, line: int, record, needed: list[str], where: str = "", nested: bool = False):
    """(line, record), or the error of a record that is no message; ``nested``: fields are named under ``where``."""
    if not isinstance(record, dict):
        return CorpusError(src, line, where or None, f"a message is a JSON object, not {type(record).__name__}")
    for column in needed:
        field = f"{where}.{column}" if nested else column
        if column not in record:
            return CorpusError(src, line, field, f"missing (the record has: {', '.join(map(str, record))})")
        if isinstance(record[column], (dict, list)):
            return CorpusError(src, line, field, "must be a plain value, not an object or a list")
    return line, record


def _jsonl_records(src: str):
    """(line, parsed value) per non-blank line of a JSONL file; a line that is no JSON is an error in its place."""
    with open(src, "rb") as fh:  # decoded line by line, so that a byte that is no UTF-8 is named by its line
        for line, raw in enumerate(fh, start=1):
            try:
                text = raw.decode("utf-8-sig" if line == 1 else "utf-8")
            except UnicodeDecodeError as exc:
                raise CorpusError(src, line, None, f"file is not UTF-8: {exc.reason}") from None
            if text.strip():
                try:
                    yield line, json.loads(text)
                except json.JSONDecodeError as exc:
                    yield CorpusError(src, line, None, f"not valid JSON: {exc.msg} at column {exc.colno}")


def _jsonl_rows(src: str, needed: list[str]):
    for item in _jsonl_records(src):
        yield item if isinstance(item, CorpusError) else _record(src, *item, needed)


def _json_rows(src: str, needed: list[str]):
    text, records = read_json(src, MAX_FILE)
    if not isinstance(records, list):
        raise CorpusError(src, 1, None, f"a JSON table is a list of message objects, not {type(records).__name__}")
    lines = array_item_lines(text)
    for i, record in enumerate(records):
        yield _record(src, lines[i] if i < len(lines) else 1, record, needed, f"[{i}]")
