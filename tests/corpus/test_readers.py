import json
import os

import pytest
from helpers import ROOT

from cuecard.corpus.model import Interaction, Turn, strip_gold
from cuecard.corpus.readers import CorpusReader, read_corpus, write_corpus
from cuecard.runtime.errors import CorpusError

SAMPLE = os.path.join(ROOT, "examples", "travel_agent", "corpus.jsonl")
GOOD = {"id": "a", "turns": [{"speaker": "customer", "text": "hi"}, {"speaker": "agent", "text": "hello"}]}


def write_lines(tmp_path, *records, name="c.jsonl"):
    path = tmp_path / name
    path.write_text("\n".join(r if isinstance(r, str) else json.dumps(r) for r in records) + "\n")
    return path


@pytest.mark.parametrize(
    "bad, field, fragment",
    [
        ("{not json", None, "not valid JSON"),
        ([1, 2], None, "an interaction is a JSON object"),
        ({"turns": []}, "id", "required"),
        ({"id": "x"}, "turns", "required"),
        ({"id": "x", "turns": [{"speaker": "robot", "text": "hi"}]}, "turns[0].speaker", "must be customer or agent"),
        ({"id": "x", "turns": [{"speaker": "agent", "text": 3}]}, "turns[0].text", "must be a string"),
        (
            {"id": "x", "turns": [{"speaker": "agent"}, {"speaker": "agent", "gold": []}]},
            "turns[1].gold",
            "must be an object",
        ),
        ({"id": "x", "turns": [], "extra": 1}, "extra", "unknown field"),
        ({"id": "x", "turns": [{"speaker": "agent", "pose": {"x": 1}}]}, "turns[0].pose", "plain values"),
    ],
)
def test_jsonl_errors_name_line_and_field(tmp_path, bad, field, fragment):
    path = write_lines(tmp_path, GOOD, bad)
    with pytest.raises(CorpusError) as info:
        list(read_corpus(path))
    assert (info.value.line, info.value.field) == (2, field)
    assert fragment in str(info.value) and str(info.value).startswith(f"{path}:2:")


def test_duplicate_ids(tmp_path):
    path = write_lines(tmp_path, GOOD, GOOD)
    with pytest.raises(CorpusError, match="duplicate interaction id 'a'") as info:
        list(read_corpus(path))
    assert info.value.line == 2


def test_skip_bad_reports_and_counts(tmp_path):
    path = write_lines(tmp_path, GOOD, "{oops", {**GOOD, "id": "b"}, {"id": "c"}, {**GOOD, "id": "d"})
    reader = CorpusReader(path, skip_bad=True)
    assert [i.id for i in reader] == ["a", "b", "d"]
    assert [(e.line, e.field) for e in reader.skipped] == [(2, None), (4, "turns")]


def test_reading_is_lazy(tmp_path):
    path = write_lines(tmp_path, GOOD, "{broken")
    first = next(iter(read_corpus(path)))  # the broken line is not read yet
    assert first.id == "a"


CSV_HEADER = "interaction,speaker,text,location,gold\n"


@pytest.mark.parametrize(
    "rows, line, field",
    [
        ("a,customer,hi,,\na,robot,hello,,\n", 3, "speaker"),
        ("a,customer,hi,,{bad\n", 2, "gold"),
        (",customer,hi,,\n", 2, "interaction"),
    ],
)
def test_csv_errors_name_line_and_column(tmp_path, rows, line, field):
    path = tmp_path / "c.csv"
    path.write_text(CSV_HEADER + rows)
    with pytest.raises(CorpusError) as info:
        list(read_corpus(path))
    assert (info.value.line, info.value.field) == (line, field)


def test_csv_missing_column(tmp_path):
    path = tmp_path / "c.csv"
    path.write_text("id,text\n1,hi\n")
    with pytest.raises(CorpusError, match="missing column") as info:
        list(read_corpus(path))
    assert info.value.field == "interaction"


def test_csv_and_jsonl_of_the_same_corpus_load_the_same(tmp_path):
    interactions = list(read_corpus(SAMPLE))
    extra = Interaction(
        "spatial",
        (Turn("customer", None, "door", (("motion", "walk"), ("x", 1.5), ("tag", "007"))), Turn("agent", "hi")),
    )
    interactions.append(extra)
    csv_path, jsonl_path = tmp_path / "c.csv", tmp_path / "c.jsonl"
    write_corpus(interactions, csv_path)
    write_corpus(interactions, jsonl_path)
    from_csv, from_jsonl = list(read_corpus(csv_path)), list(read_corpus(jsonl_path))
    assert from_csv == from_jsonl == interactions


def test_strip_gold_removes_every_gold_field(tmp_path):
    interactions = [strip_gold(i) for i in read_corpus(SAMPLE)]
    path = tmp_path / "nogold.jsonl"
    write_corpus(interactions, path)
    assert '"gold"' not in path.read_text()


def test_writes_are_atomic(tmp_path):
    path = tmp_path / "c.jsonl"
    path.write_text("old\n")

    def broken():
        yield Interaction("a", (Turn("customer", "hi"),))
        raise RuntimeError("simulator crashed")

    with pytest.raises(RuntimeError):
        write_corpus(broken(), path)
    assert path.read_text() == "old\n"
    assert os.listdir(tmp_path) == ["c.jsonl"]


def test_writes_make_the_output_folder(tmp_path):
    path = tmp_path / "build" / "deeper" / "c.jsonl"
    write_corpus([Interaction("a", (Turn("customer", "hi"),))], path)
    assert path.exists() and os.listdir(path.parent) == ["c.jsonl"]
