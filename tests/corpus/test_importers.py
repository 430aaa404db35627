"""Importers: STAR, CamRest676 and table logs to cuecard corpora, their gold, and their errors."""

import json
import os

import pytest
from helpers import cuecard

from cuecard.corpus.readers import read_corpus

REAL_DATA = os.environ.get("CUECARD_REAL_DATA")


def _star_dialogue(ident=7, domains=("hotel",), events=None):
    events = events or [
        {"Agent": "UserGuide", "Action": "instruct", "Text": "Ask for a room."},
        {"Agent": "User", "Action": "utter", "Text": "Hi,  I need\ta room"},
        {"Agent": "Wizard", "Action": "request_suggestions", "Text": "What is your nam"},
        {"Agent": "Wizard", "Action": "pick_suggestion", "ActionLabel": "ask_name", "Text": "Could I get your name?"},
        {"Agent": "User", "Action": "utter", "Text": "Alexis"},
        {"Agent": "Wizard", "Action": "query", "APIName": "hotel_book", "Constraints": "[]"},
        {"Agent": "KnowledgeBase", "Action": "return_item", "Item": "{}"},
        {"Agent": "Wizard", "Action": "utter", "Text": "One moment."},
        {"Agent": "Wizard", "Action": "pick_suggestion", "ActionLabel": "hotel_inform", "Text": "Booked."},
        {"Agent": "User", "Action": "utter", "Text": "thanks"},
        {"Agent": "Wizard", "Action": "utter", "Text": "Bye!"},
    ]
    return {
        "DialogueID": ident,
        "CompletionLevel": "Complete",
        "Scenario": {"Domains": list(domains), "WizardCapabilities": [{"Domain": domains[0], "Task": "hotel_book"}]},
        "Events": events,
    }


def _write_star(folder, dialogues):
    os.makedirs(folder / "dialogues", exist_ok=True)
    for d in dialogues:
        (folder / "dialogues" / f"{d['DialogueID']}.json").write_text(json.dumps(d, indent=4))
    return folder


def test_star_turns_gold_and_dropped_events(tmp_path):
    src = _write_star(tmp_path / "star", [_star_dialogue(7), _star_dialogue(8, domains=("bank", "hotel"))])
    out = tmp_path / "star.jsonl"
    done = cuecard("corpus", "import", "star", str(src), "-o", str(out))
    assert done.returncode == 0, done.stderr
    assert "wrote 2 interactions" in done.stdout and "2 UserGuide instruct" in done.stdout
    first = next(read_corpus(str(out)))
    assert first.id == "star-7" and first.gold == {"task": "hotel_book", "domains": ["hotel"], "completion": "Complete"}
    said = [(t.speaker, t.text) for t in first.turns]
    assert said == [
        ("customer", "Hi, I need a room"),  # whitespace normalised; the wizard's draft never sent
        ("agent", "Could I get your name?"),
        ("customer", "Alexis"),
        ("agent", "One moment. Booked."),  # the free message and the pick form one turn
        ("customer", "thanks"),
        ("agent", "Bye!"),
    ]
    gold = [t.gold for t in first.turns]
    assert gold[0]["needs"] == {"acts": ["ask_name"]} and gold[1] == {"carries": {"act": "ask_name"}}
    assert gold[2]["needs"] == {"acts": ["hotel_inform"]} and gold[3] == {"carries": {"act": "hotel_inform"}}
    assert gold[4] is None and gold[5] is None  # answered with free text only: not judged
    only_hotel = tmp_path / "hotel.jsonl"
    assert cuecard("corpus", "import", "star", str(src), "-o", str(only_hotel), "--domains", "hotel").returncode == 0
    assert [i.id for i in read_corpus(str(only_hotel))] == ["star-7"]


def test_star_bad_event_names_file_line_and_field(tmp_path):
    bad = _star_dialogue(9)
    bad["Events"][4] = {"Agent": "Robot", "Action": "utter", "Text": "beep"}
    src = _write_star(tmp_path / "star", [_star_dialogue(7), bad])
    out = tmp_path / "out.jsonl"
    done = cuecard("corpus", "import", "star", str(src), "-o", str(out))
    path = src / "dialogues" / "9.json"
    text = path.read_text().splitlines()
    robot = next(i for i, t in enumerate(text, start=1) if '"Robot"' in t)
    assert done.returncode == 1 and not out.exists()
    assert (
        f"{path}:" in done.stderr
        and "field 'Events[4].Agent'" in done.stderr
        and "unknown agent 'Robot'" in done.stderr
    )
    reported = int(done.stderr.split(f"{path}:")[1].split(":")[0])
    assert reported <= robot <= reported + 3  # the line the event's object starts on
    skipped = cuecard("corpus", "import", "star", str(src), "-o", str(out), "--skip-bad")
    assert skipped.returncode == 0 and "skipped 1 bad record" in skipped.stdout
    assert [i.id for i in read_corpus(str(out))] == ["star-7"]


def test_star_malformed_json_names_its_line(tmp_path):
    src = _write_star(tmp_path / "star", [_star_dialogue(7)])
    path = src / "dialogues" / "7.json"
    path.write_text(path.read_text()[:300])  # cut short
    done = cuecard("corpus", "import", "star", str(src), "-o", str(tmp_path / "o.jsonl"))
    assert done.returncode == 1 and f"{path}:" in done.stderr and "not valid JSON" in done.stderr


def test_camrest676_act_labels(tmp_path):
    dialogue = {
        "dialogue_id": 3,
        "goal": {"info": {"area": "south"}, "reqt": ["address"], "text": "..."},
        "dial": [
            {
                "turn": 0,
                "usr": {"transcript": "a cheap place in the south", "dialog_act": {"inform": [["area", "south"]]}},
                "sys": {
                    "sent": "What food would you like?",
                    "dialog_act": {"request": [["food", "?"]], "inform": [["area", "south"], ["pricerange", "cheap"]]},
                },
            },
            {
                "turn": 1,
                "usr": {"transcript": "what is the address", "dialog_act": {"request": [["address", "?"]]}},
                "sys": {"sent": "It is on Regent Street.", "dialog_act": {"inform": [["address", "Regent Street"]]}},
            },
        ],
    }
    (tmp_path / "val.json").write_text(json.dumps([dialogue], indent=2))
    out = tmp_path / "c.jsonl"
    done = cuecard("corpus", "import", "camrest676", str(tmp_path), "-o", str(out))
    assert done.returncode == 0, done.stderr
    (interaction,) = read_corpus(str(out))
    assert interaction.id == "camrest-val-3" and interaction.gold["goal"] == {
        "info": {"area": "south"},
        "reqt": ["address"],
    }
    gold = [t.gold for t in interaction.turns]
    assert gold[1]["carries"]["act"] == "inform(area,pricerange)+request(food)"
    assert gold[0]["needs"]["acts"] == ["inform(area,pricerange)+request(food)"] and gold[0]["intent"] == "inform(area)"
    assert gold[2]["intent"] == "request(address)" and gold[3]["carries"]["act"] == "inform(address)"
    (tmp_path / "val.json").write_text(json.dumps([{"dial": [{"usr": {}, "sys": {}}]}]))
    bad = cuecard("corpus", "import", "camrest676", str(tmp_path), "-o", str(out))
    assert bad.returncode == 1 and "field '[0].dial[0]" in bad.stderr and "usr.transcript" in bad.stderr
    assert len(list(read_corpus(str(out)))) == 1  # the failed import left the old corpus as it was


LOG = """conv,who,utt,where,label
1,user,hello,door,
1,clerk,hi can i help,counter,greet
1,user,how much is it,counter,
1,clerk,it is 300 dollars,counter,price
2,user,"hello, again",door,
2,clerk,welcome back,counter,greet
"""


def test_table_csv_as_the_issue_writes_it(tmp_path):
    log = tmp_path / "log.csv"
    log.write_text(LOG)
    out = tmp_path / "c.jsonl"
    args = ["--dialogue", "conv", "--speaker", "who", "--text", "utt", "--customer", "user", "--agent", "clerk"]
    done = cuecard(
        "corpus", "import", "table", str(log), *args, "--location", "where", "--gold", "label", "-o", str(out)
    )
    assert done.returncode == 0, done.stderr
    # what to do next: recorded talk compiles with the human preset, and a corpus with gold can be evaluated
    assert f"next: cuecard compile {out} --preset human" in done.stderr and "cuecard eval" in done.stderr
    first, second = read_corpus(str(out))
    assert [(t.speaker, t.text, t.location) for t in first.turns][:2] == [
        ("customer", "hello", "door"),
        ("agent", "hi can i help", "counter"),
    ]
    assert first.turns[2].gold["needs"] == {"acts": ["price"]} and first.turns[3].gold["carries"]["act"] == "price"
    assert second.turns[0].text == "hello, again"


@pytest.mark.parametrize("separator", [";", "|", "\t"])
def test_table_csv_separated_otherwise_is_read_by_its_header(tmp_path, separator):
    # a spreadsheet in a language with a decimal comma exports with semicolons; the texts keep their commas
    rows = [["conv", "who", "utt"], ["1", "user", "is it 2,50 a day, then"], ["1", "clerk", "yes 2,50"]]
    log = tmp_path / "log.csv"
    log.write_text("".join(separator.join(row) + "\n" for row in rows))
    out = tmp_path / "c.jsonl"
    args = ["--dialogue", "conv", "--speaker", "who", "--text", "utt", "--customer", "user", "--agent", "clerk"]
    done = cuecard("corpus", "import", "table", str(log), *args, "-o", str(out))
    assert done.returncode == 0, done.stderr
    (interaction,) = read_corpus(str(out))
    assert [t.text for t in interaction.turns] == ["is it 2,50 a day, then", "yes 2,50"]


@pytest.mark.parametrize("suffix", [".json", ".jsonl"])
def test_table_json_and_jsonl(tmp_path, suffix):
    rows = [{"c": "a", "s": "U", "t": "hi"}, {"c": "a", "s": "A", "t": "hello", "g": "greet"}]
    log = tmp_path / f"log{suffix}"
    log.write_text(json.dumps(rows, indent=1) if suffix == ".json" else "\n".join(json.dumps(r) for r in rows) + "\n")
    out = tmp_path / "c.jsonl"
    args = ["--dialogue", "c", "--speaker", "s", "--text", "t", "--customer", "U", "--agent", "A", "--gold", "g"]
    done = cuecard("corpus", "import", "table", str(log), *args, "-o", str(out))
    assert done.returncode == 0, done.stderr
    (interaction,) = read_corpus(str(out))
    assert interaction.turns[0].gold["needs"] == {"acts": ["greet"]}


DIALOGUES = [
    {
        "dialogue_id": "taxi-1",
        "turns": [
            {"speaker": "USER", "utterance": "i need a taxi"},
            {"speaker": "SYSTEM", "utterance": "where to?", "act": "request_dest"},
        ],
    },
    {
        "dialogue_id": "hi-2",
        "turns": [{"speaker": "USER", "utterance": "hello"}, {"speaker": "SYSTEM", "utterance": "hi"}],
    },
]
NESTED = ["--turns", "turns", "--speaker", "speaker", "--text", "utterance", "--customer", "USER", "--agent", "SYSTEM"]


def test_table_json_of_dialogues_reads_each_dialogues_messages(tmp_path):
    log, out = tmp_path / "dialogues.json", tmp_path / "c.jsonl"
    log.write_text(json.dumps(DIALOGUES, indent=1))
    done = cuecard(
        "corpus", "import", "table", str(log), *NESTED, "--dialogue", "dialogue_id", "--gold", "act", "-o", str(out)
    )
    assert done.returncode == 0, done.stderr
    taxi, hello = read_corpus(str(out))
    assert (taxi.id, hello.id) == ("taxi-1", "hi-2")
    assert [t.text for t in taxi.turns] == ["i need a taxi", "where to?"]
    assert taxi.turns[0].gold["needs"] == {"acts": ["request_dest"]}


@pytest.mark.parametrize("shape", ["jsonl", "object"])
def test_table_dialogues_without_an_id_key_are_named_by_place_or_key(tmp_path, shape):
    if shape == "jsonl":
        log = tmp_path / "dialogues.jsonl"
        log.write_text("".join(json.dumps({"turns": d["turns"]}) + "\n" for d in DIALOGUES))
    else:
        log = tmp_path / "dialogues.json"
        log.write_text(json.dumps({d["dialogue_id"]: {"turns": d["turns"]} for d in DIALOGUES}))
    out = tmp_path / "c.jsonl"
    done = cuecard("corpus", "import", "table", str(log), *NESTED, "-o", str(out))
    assert done.returncode == 0, done.stderr
    ids = [i.id for i in read_corpus(str(out))]
    assert ids == (["1", "2"] if shape == "jsonl" else ["taxi-1", "hi-2"])


def test_table_dialogues_wrapped_in_an_object_are_read_from_its_list(tmp_path):
    # {"version": ..., "dialogues": [...]}: the one list of dialogues under a key, not a map of ids to dialogues
    log, out = tmp_path / "dialogues.json", tmp_path / "c.jsonl"
    log.write_text(json.dumps({"version": 2, "dialogues": DIALOGUES}, indent=1))
    done = cuecard("corpus", "import", "table", str(log), *NESTED, "--dialogue", "dialogue_id", "-o", str(out))
    assert done.returncode == 0, done.stderr
    assert [i.id for i in read_corpus(str(out))] == ["taxi-1", "hi-2"]
    broken = json.loads(json.dumps(DIALOGUES))
    del broken[1]["turns"][1]["utterance"]
    log.write_text(json.dumps({"version": 2, "dialogues": broken}, indent=1))
    done = cuecard("corpus", "import", "table", str(log), *NESTED, "-o", str(out))
    assert done.returncode == 1, done.stderr
    assert "dialogues.json:18: field 'dialogues[2].turns[1].utterance': missing" in done.stderr, done.stderr


def test_table_folder_of_one_dialogue_files_in_order_of_their_numbers(tmp_path):
    # one dialogue per file, as STAR ships; an event of neither side (a database's reply) carries no text
    folder = tmp_path / "dialogues"
    folder.mkdir()
    for number, dialogue in zip((10, 2), DIALOGUES):
        events = dialogue["turns"] + [{"speaker": "DATABASE", "result": []}]
        (folder / f"{number}.json").write_text(json.dumps({"turns": events}))
    out = tmp_path / "c.jsonl"
    done = cuecard("corpus", "import", "table", str(folder), *NESTED, "--other", "drop", "-o", str(out))
    assert done.returncode == 0, done.stderr
    assert "dropped: 2 speaker DATABASE" in done.stdout
    assert [(i.id, i.turns[0].text) for i in read_corpus(str(out))] == [("2", "hello"), ("10", "i need a taxi")]
    done = cuecard("corpus", "import", "table", str(folder), *NESTED, "-o", str(out))  # the event is an error now
    assert done.returncode == 1, done.stderr
    assert "2.json:1: field '2.turns[2].speaker': unknown speaker 'DATABASE'" in done.stderr


def test_table_dialogue_errors_name_file_line_and_the_messages_place(tmp_path):
    broken = json.loads(json.dumps(DIALOGUES))
    del broken[1]["turns"][1]["utterance"]
    log, out = tmp_path / "dialogues.json", tmp_path / "c.jsonl"
    log.write_text(json.dumps(broken, indent=1))
    done = cuecard("corpus", "import", "table", str(log), *NESTED, "-o", str(out))
    assert done.returncode == 1 and not out.exists(), done.stderr
    # the line where the dialogue begins, the field the message within it
    assert "dialogues.json:16: field '[2].turns[1].utterance': missing (the record has: speaker)" in done.stderr
    log.write_text(json.dumps([DIALOGUES[0], {"dialogue_id": "x", "turns": 3}]))
    done = cuecard("corpus", "import", "table", str(log), *NESTED, "--skip-bad", "-o", str(out))
    assert done.returncode == 0 and "field '[2].turns': not a list but int" in done.stdout, done.stderr
    assert [i.id for i in read_corpus(str(out))] == ["1"]
    done = cuecard("corpus", "import", "table", str(log), *NESTED[2:], "-o", str(out))
    assert (
        done.returncode == 1 and "needs --dialogue (for a JSON file of dialogues, --turns KEY instead)" in done.stderr
    )


def test_table_alternate_gives_messages_without_a_speaker_their_side_by_place(tmp_path):
    # the shapes of public corpora that name no speaker: a dialogue's list of texts, or of objects with a text
    texts, objects, out = tmp_path / "texts.jsonl", tmp_path / "objects.json", tmp_path / "c.jsonl"
    texts.write_text(json.dumps({"dialog": ["hi", "hello, how can I help?", "a room", "how many nights?"]}) + "\n")
    args = ["--turns", "dialog", "--alternate", "customer"]
    done = cuecard("corpus", "import", "table", str(texts), *args, "-o", str(out))
    assert done.returncode == 0, done.stderr
    (dialogue,) = read_corpus(str(out))
    assert [(t.speaker, t.text) for t in dialogue.turns] == [
        ("customer", "hi"),
        ("agent", "hello, how can I help?"),
        ("customer", "a room"),
        ("agent", "how many nights?"),
    ]
    log = {"SNG01.json": {"log": [{"text": "welcome", "metadata": {}}, {"text": "a taxi please", "metadata": {}}]}}
    objects.write_text(json.dumps(log))
    args = ["--turns", "log", "--text", "text", "--alternate", "agent"]
    done = cuecard("corpus", "import", "table", str(objects), *args, "-o", str(out))
    assert done.returncode == 0, done.stderr
    (dialogue,) = read_corpus(str(out))
    assert dialogue.id == "SNG01.json"
    assert [(t.speaker, t.text) for t in dialogue.turns] == [("agent", "welcome"), ("customer", "a taxi please")]
    # a table's rows take turns within their own dialogue, in file order
    rows = tmp_path / "log.csv"
    rows.write_text("conv,utt\n1,hi\n2,a taxi\n1,hello\n2,where to?\n1,a room\n")
    done = cuecard(
        "corpus", "import", "table", str(rows), "--dialogue", "conv", "--text", "utt", "--alternate", "customer",
        "-o", str(out),
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    first, second = read_corpus(str(out))
    assert [t.speaker for t in first.turns] == ["customer", "agent", "customer"]
    assert [(t.speaker, t.text) for t in second.turns] == [("customer", "a taxi"), ("agent", "where to?")]


@pytest.mark.parametrize(
    "args, expected",
    [
        (["--turns", "log"], "log.json:1: field 'a.log[0]': the message is an object: --text names the key of"),
        (["--turns", "log", "--text", "text", "--speaker", "s"], "log.json:1: --alternate gives each message its side"),
        (["--turns", "odd"], "log.json:1: field 'b.odd[1]': a message is a string or an object, not int"),
    ],
)
def test_table_alternate_errors(tmp_path, args, expected):
    log, out = tmp_path / "log.json", tmp_path / "c.jsonl"
    log.write_text(json.dumps({"a": {"log": [{"text": "hi"}], "odd": []}, "b": {"log": [], "odd": ["hi", 5]}}))
    done = cuecard("corpus", "import", "table", str(log), *args, "--alternate", "customer", "-o", str(out))
    assert done.returncode == 1 and expected in done.stderr and not out.exists(), done.stderr


@pytest.mark.parametrize(
    "text, expected",
    [
        ("conv,who,utt\n1,user,hi\n1,robot,beep\n", "log.csv:3: field 'who': unknown speaker 'robot'"),
        ("conv,who\n1,user\n", "log.csv:1: field 'utt': no such column (the header has: conv, who)"),
        ("conv;who\n1;user\n", "log.csv:1: field 'utt': no such column (the header has: conv, who)"),
        ('conv,who,utt\n1,user,hi\n1,clerk,"hello the\n', "log.csv:3: unreadable row"),  # cut inside a quote
        ("conv,who,utt\n1,user,hi\n1,clerk\n", "log.csv:3: row has 2 fields, the header 3"),
    ],
)
def test_table_errors_name_file_line_and_field(tmp_path, text, expected):
    log = tmp_path / "log.csv"
    log.write_text(text)
    out = tmp_path / "c.jsonl"
    out.write_text("old corpus\n")
    args = ["--dialogue", "conv", "--speaker", "who", "--text", "utt", "--customer", "user", "--agent", "clerk"]
    done = cuecard("corpus", "import", "table", str(log), *args, "-o", str(out))
    assert done.returncode == 1 and expected in done.stderr, done.stderr
    assert out.read_text() == "old corpus\n"  # nothing half-written


def test_table_jsonl_not_utf8_names_its_line(tmp_path):
    log, out = tmp_path / "log.jsonl", tmp_path / "c.jsonl"
    log.write_bytes(b'{"c": "a", "s": "U", "t": "hi"}\n{"c": "a", "s": "A", "t": "caf\xe9"}\n')  # latin-1
    args = ["--dialogue", "c", "--speaker", "s", "--text", "t", "--customer", "U", "--agent", "A"]
    done = cuecard("corpus", "import", "table", str(log), *args, "-o", str(out))
    assert done.returncode == 1 and "log.jsonl:2: file is not UTF-8" in done.stderr, done.stderr


def test_table_unknown_speakers_dropped_or_skipped(tmp_path):
    log = tmp_path / "log.csv"
    log.write_text("conv,who,utt\n1,user,hi\n1,system,<db call>\n1,clerk,hello\n")
    args = ["--dialogue", "conv", "--speaker", "who", "--text", "utt", "--customer", "user", "--agent", "clerk"]
    out = tmp_path / "c.jsonl"
    dropped = cuecard("corpus", "import", "table", str(log), *args, "--other", "drop", "-o", str(out))
    assert dropped.returncode == 0 and "dropped: 1 speaker system" in dropped.stdout
    skipped = cuecard("corpus", "import", "table", str(log), *args, "--skip-bad", "-o", str(out))
    assert skipped.returncode == 0 and "skipped 1 bad record" in skipped.stdout
    assert [t.text for t in next(read_corpus(str(out))).turns] == ["hi", "hello"]
    missing = cuecard("corpus", "import", "table", str(log), "--dialogue", "conv", "-o", str(out))
    assert missing.returncode == 1 and "needs --speaker, --text, --customer, --agent" in missing.stderr


def test_table_gold_that_is_a_list_or_an_object_of_acts_is_one_label(tmp_path):
    # JSON logs label a message with several acts, or with acts and their slots (values left out, as CamRest676's)
    messages = [
        {"conv": "a", "who": "user", "utt": "a cheap hotel", "acts": ["inform", "request"]},
        {"conv": "a", "who": "sys", "utt": "where?", "acts": {"Hotel-Request": [["Area", "?"]], "greet": []}},
        {"conv": "a", "who": "user", "utt": "north", "acts": []},
        {"conv": "a", "who": "sys", "utt": "the acorn", "acts": {"Hotel-Inform": [["Name", "acorn"], ["Price", "x"]]}},
    ]
    log, out = tmp_path / "log.jsonl", tmp_path / "c.jsonl"
    log.write_text("".join(json.dumps(m) + "\n" for m in messages))
    args = ["--dialogue", "conv", "--speaker", "who", "--text", "utt", "--customer", "user", "--agent", "sys"]
    done = cuecard("corpus", "import", "table", str(log), *args, "--gold", "acts", "-o", str(out))
    assert done.returncode == 0, done.stderr
    turns = next(read_corpus(str(out))).turns
    assert turns[0].gold["intent"] == "inform+request"
    assert turns[1].gold["carries"] == {"act": "Hotel-Request(Area)+greet"}
    assert turns[2].gold["needs"] == {"acts": ["Hotel-Inform(Name,Price)"]}
    log.write_text(json.dumps({**messages[0], "acts": [{"act": "inform"}]}) + "\n")
    done = cuecard("corpus", "import", "table", str(log), *args, "--gold", "acts", "-o", str(out))
    assert done.returncode == 1 and "log.jsonl:1: field 'acts': a label is a plain value" in done.stderr, done.stderr


def test_table_speaker_values_in_another_case_count_unless_that_is_ambiguous(tmp_path):
    log, out = tmp_path / "log.csv", tmp_path / "c.jsonl"
    log.write_text("conv,who,utt\n1,USER,hi\n1, Clerk ,hello\n")
    args = ["--dialogue", "conv", "--speaker", "who", "--text", "utt", "--customer", "user", "--agent", "clerk"]
    done = cuecard("corpus", "import", "table", str(log), *args, "-o", str(out))
    assert done.returncode == 0, done.stderr
    assert [t.speaker for t in next(read_corpus(str(out))).turns] == ["customer", "agent"]
    # "User" and "user" named for two sides: only the exact value says which
    args = ["--dialogue", "conv", "--speaker", "who", "--text", "utt", "--customer", "User", "--agent", "user,clerk"]
    done = cuecard("corpus", "import", "table", str(log), *args, "-o", str(out))
    assert done.returncode == 1 and "log.csv:2: field 'who': unknown speaker 'USER'" in done.stderr, done.stderr


def test_an_answer_that_depends_on_what_came_before_is_ambiguous(tmp_path):
    """'yes' after "want a room?" gets a booking, after "anything else?" a question: ambiguous; "bye" is not."""
    rows = ["conv,who,utt,label"]
    for d in range(8):
        question, label, reply, reply_label = [
            ("want a room", "offer_room", "booked", "book"),
            ("anything else", "anything_else", "what else", "ask_more"),
        ][d % 2]
        rows += [
            f"{d},user,hello,",
            f"{d},clerk,{question},{label}",
            f"{d},user,yes,",
            f"{d},clerk,{reply},{reply_label}",
        ]
        rows += [f"{d},user,bye,", f"{d},clerk,goodbye,goodbye"]
    log = tmp_path / "log.csv"
    log.write_text("\n".join(rows) + "\n")
    out = tmp_path / "c.jsonl"
    args = ["--dialogue", "conv", "--speaker", "who", "--text", "utt", "--customer", "user", "--agent", "clerk"]
    done = cuecard("corpus", "import", "table", str(log), *args, "--gold", "label", "-o", str(out))
    assert done.returncode == 0, done.stderr
    flags = {t.text: t.gold["ambiguous"] for i in read_corpus(str(out)) for t in i.turns if t.speaker == "customer"}
    assert flags == {"hello": False, "yes": True, "bye": False}


@pytest.mark.skipif(not REAL_DATA, reason="set CUECARD_REAL_DATA to a folder holding star/ and camrest676/")
def test_real_star_and_camrest676(tmp_path):
    star = os.path.join(REAL_DATA, "star", "dialogues")
    out = tmp_path / "star.jsonl"
    one = cuecard("corpus", "import", "star", os.path.join(star, "1.json"), "-o", str(out))
    assert one.returncode == 0, one.stderr
    (dialogue,) = read_corpus(str(out))
    labels = [t.gold["carries"]["act"] for t in dialogue.turns if t.speaker == "agent" and t.gold]
    assert "ask_name" in labels and dialogue.gold["task"] == "doctor_followup"
    # the generic importer on the same raw file: the same customer turns and as many agent turns (the wizard's
    # queries, which have no text, skipped; the star importer keeps the labelled part of a wizard's turn)
    table = tmp_path / "star_table.jsonl"
    args = ["--turns", "Events", "--speaker", "Agent", "--text", "Text", "--customer", "User", "--agent", "Wizard"]
    done = cuecard(
        "corpus",
        "import",
        "table",
        os.path.join(star, "1.json"),
        *args,
        "--other",
        "drop",
        "--skip-bad",
        "-o",
        str(table),
    )
    assert done.returncode == 0, done.stderr
    (generic,) = read_corpus(str(table))
    assert [t.speaker for t in generic.turns] == [t.speaker for t in dialogue.turns]
    said = [[t.text for t in d.turns if t.speaker == "customer"] for d in (generic, dialogue)]
    assert said[0] == said[1]
    val = os.path.join(REAL_DATA, "camrest676", "val.json")
    done = cuecard("corpus", "import", "camrest676", val, "-o", str(out))
    assert done.returncode == 0 and "wrote 135 interactions" in done.stdout, done.stderr
    acts = {t.gold["carries"]["act"] for i in read_corpus(str(out)) for t in i.turns if t.speaker == "agent" and t.gold}
    assert any(a.startswith("inform(") for a in acts) and any("request(" in a for a in acts)


@pytest.mark.skipif(not REAL_DATA, reason="set CUECARD_REAL_DATA to a folder holding camrest676/")
def test_real_camrest676_as_an_alternating_log_imports_as_its_own_importer_does(tmp_path):
    # the real dialogues reshaped as a log that names no speaker (each dialogue a list of messages, the user's
    # first, each with its acts): the generic importer must give the turns and gold the CamRest676 importer gives
    val = os.path.join(REAL_DATA, "camrest676", "val.json")
    with open(val, encoding="utf-8") as fh:
        dialogues = json.load(fh)
    log = {
        f"d{i}": {"log": [m for t in d["dial"] for m in (
            {"text": t["usr"]["transcript"], "dialog_act": t["usr"].get("dialog_act")},
            {"text": t["sys"]["sent"], "dialog_act": t["sys"].get("dialog_act")},
        )]}
        for i, d in enumerate(dialogues)
    }  # fmt: skip
    reshaped, table, own = tmp_path / "log.json", tmp_path / "table.jsonl", tmp_path / "own.jsonl"
    reshaped.write_text(json.dumps(log))
    args = ["--turns", "log", "--text", "text", "--gold", "dialog_act", "--alternate", "customer"]
    done = cuecard("corpus", "import", "table", str(reshaped), *args, "-o", str(table))
    assert done.returncode == 0, done.stderr
    done = cuecard("corpus", "import", "camrest676", val, "-o", str(own))
    assert done.returncode == 0, done.stderr
    generic, dedicated = list(read_corpus(str(table))), list(read_corpus(str(own)))
    assert len(generic) == len(dedicated) == 135
    turns = lambda corpus: [[(t.speaker, t.text, t.gold) for t in i.turns] for i in corpus]  # noqa: E731
    assert turns(generic) == turns(dedicated)
