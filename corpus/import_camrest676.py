"""Import CamRest676 (Wen et al., *A Network-based End-to-End Trainable Task-oriented Dialogue System*, 2017).

The corpus is JSON lists of dialogues (``train.json``, ``val.json``,
``test.json`` as ConvLab-2 distributes them); a dialogue's ``dial`` lists
turns, each a user utterance (``usr.transcript``) and the system's reply
(``sys.sent``).  Gold, from the dialogue acts:

- the system turn carries its act types with their slot names, in a fixed
  order: ``inform(area,food,name)+request(food)``, the label of "Chiquito is
  a Mexican restaurant in the south; what food would you like?".  Slot
  *values* are left out: they come from the database, and an answer with
  another restaurant's name is the same act;
- the user turn's own label, the same way from ``usr.dialog_act``
  (``request(address)``), is kept as the turn's ``intent`` and decides which
  turns are ambiguous (:mod:`.dialogue_gold`).

The interaction's gold holds the split the file came from and the goal's
constraints (``info``) and requests (``reqt``).  ``SRC`` is one of the files
or the folder holding them (all three, in the order train, val, test).
"""

from __future__ import annotations

import os
from collections import Counter
from collections.abc import Iterator

from cuecard.runtime.errors import CorpusError

from .dialogue_gold import Message, SourceDialogue, acts_label
from .json_lines import array_item_lines, read_json

NAME = "camrest676"
HELP = "CamRest676 restaurant dialogues: train.json / val.json / test.json, or the folder holding them"
SPLITS = ("train", "val", "test")
MAX_FILE = 64 * 1024 * 1024


def add_arguments(parser) -> None:
    """CamRest676 has no options of its own."""


def files(src: str) -> list[str]:
    if os.path.isfile(src):
        return [src]
    if not os.path.isdir(src):
        raise CorpusError(src, 1, None, "no such file or folder")
    found = [os.path.join(src, f"{s}.json") for s in SPLITS if os.path.isfile(os.path.join(src, f"{s}.json"))]
    if not found:
        raise CorpusError(src, 1, None, "no train.json, val.json or test.json here")
    return found


def act_label(acts, path: str, line: int, field: str) -> str | None:
    """``{"inform": [["area", "south"], ...], ...}`` as ``inform(area,...)+...``; None for no acts."""
    if acts in (None, {}, []):
        return None
    if not isinstance(acts, dict):
        raise CorpusError(path, line, field, "dialogue acts are an object of act type -> [slot, value] pairs")
    for act, pairs in acts.items():
        if not isinstance(pairs, list) or not all(isinstance(p, list) and p and isinstance(p[0], str) for p in pairs):
            raise CorpusError(path, line, f"{field}.{act}", "each act holds a list of [slot, value] pairs")
    return acts_label(acts)


def read(src: str, options, dropped: Counter) -> Iterator[SourceDialogue | CorpusError]:
    for path in files(src):
        yield from read_file(path, dropped)


def read_file(path: str, dropped: Counter) -> Iterator[SourceDialogue | CorpusError]:
    try:
        text, records = read_json(path, MAX_FILE)
    except CorpusError as exc:
        yield exc
        return
    if not isinstance(records, list):
        yield CorpusError(path, 1, None, f"a CamRest676 file is a JSON list of dialogues, not {type(records).__name__}")
        return
    split = os.path.splitext(os.path.basename(path))[0]
    lines = array_item_lines(text)
    for index, record in enumerate(records):
        line = lines[index] if index < len(lines) else 1
        try:
            yield dialogue(record, path, line, index, split)
        except CorpusError as exc:
            yield exc


def dialogue(record, path: str, line: int, index: int, split: str) -> SourceDialogue:
    where = f"[{index}]"
    if not isinstance(record, dict):
        raise CorpusError(path, line, where, "a dialogue is a JSON object")
    turns = record.get("dial")
    if not isinstance(turns, list):
        raise CorpusError(path, line, f"{where}.dial", "required: the list of the dialogue's turns")
    messages = []
    for t, turn in enumerate(turns):
        field = f"{where}.dial[{t}]"
        if not isinstance(turn, dict) or not isinstance(turn.get("usr"), dict) or not isinstance(turn.get("sys"), dict):
            raise CorpusError(path, line, field, "a turn is an object with 'usr' and 'sys' objects")
        user, system = turn["usr"], turn["sys"]
        said, answer = user.get("transcript"), system.get("sent")
        if not isinstance(said, str):
            raise CorpusError(path, line, f"{field}.usr.transcript", "required: the user's utterance")
        if not isinstance(answer, str):
            raise CorpusError(path, line, f"{field}.sys.sent", "required: the system's reply")
        messages.append(Message("customer", said, act_label(user.get("dialog_act"), path, line, f"{field}.usr")))
        messages.append(Message("agent", answer, act_label(system.get("dialog_act"), path, line, f"{field}.sys")))
    ident = record.get("dialogue_id", index)
    goal = record.get("goal") if isinstance(record.get("goal"), dict) else {}
    gold = {"split": split, "goal": {k: goal[k] for k in ("info", "reqt") if k in goal}}
    return SourceDialogue(f"camrest-{split}-{ident}", messages, gold, (path, line))
