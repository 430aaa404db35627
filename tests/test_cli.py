import json
import os

import pytest
from helpers import ROOT, TRAVEL, cuecard, fixture


@pytest.mark.parametrize("command", ["chat", "lint", "test", "fmt", "schema"])
def test_every_subcommand_has_help(command):
    result = cuecard(command, "--help")
    assert result.returncode == 0
    assert "usage: cuecard " + command in result.stdout


def test_no_command_prints_help():
    result = cuecard()
    assert result.returncode == 2 and "COMMAND" in result.stdout


def test_lint_clean_file_exits_0():
    result = cuecard("lint", "rules")
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout == ""


def test_lint_errors_exit_1_with_positions():
    result = cuecard("lint", fixture("broken", "rule_lines.yaml"))
    assert result.returncode == 1
    first = result.stdout.splitlines()[0]
    assert first.endswith("rule_lines.yaml:15:17: CC104 undefined customer action 'helo'; did you mean 'hello'?")
    assert "6 error(s)" in result.stderr


def test_lint_warnings_exit_0_unless_strict():
    path = fixture("lint", "CC302.yaml")
    assert cuecard("lint", path).returncode == 0
    assert cuecard("lint", "--strict", path).returncode == 1


def test_lint_json_and_select():
    result = cuecard("lint", "--format", "json", "--select", "CC3", fixture("lint", "CC204.yaml"))
    data = json.loads(result.stdout)
    assert [d["code"] for d in data] == ["CC304", "CC303"]
    assert set(data[0]) == {"path", "line", "column", "code", "severity", "message"}


def test_lint_full_format_shows_caret():
    result = cuecard("lint", "--format", "full", fixture("lint", "CC201.yaml"))
    lines = result.stdout.splitlines()
    assert "CC201" in lines[0] and lines[2].strip() == "^"


def test_lint_explain():
    result = cuecard("lint", "--explain", "cc201")
    assert result.returncode == 0 and "conflicting-rules" in result.stdout
    bad = cuecard("lint", "--explain", "CC999")
    assert bad.returncode == 1 and bad.stderr.startswith("Error: unknown lint code")


def test_lint_missing_path_is_a_clean_error():
    result = cuecard("lint", "no/such/file.yaml")
    assert result.returncode == 1 and result.stderr.startswith("Error: no such file")


def test_chat_on_broken_rules_reports_every_error():
    result = cuecard("chat", fixture("broken", "rule_lines.yaml"), stdin="hello\n")
    assert result.returncode == 1
    assert result.stderr.count("CC10") == 6 and "Traceback" not in result.stderr


def test_test_command_passes_on_shipped_rules():
    result = cuecard("test", TRAVEL)
    assert result.returncode == 0, result.stdout
    assert "7 passed, 0 failed" in result.stdout


def test_test_command_fails_with_trace(tmp_path):
    tests = tmp_path / "t.tests.yaml"
    tests.write_text(
        "dialogues:\n  - name: wrong on purpose\n    turns:\n"
        "      - {customer: tell me about london, expect: london_overview}\n"
        "      - {customer: how much is it, expect: sahara_price}\n"
    )
    result = cuecard("test", TRAVEL, str(tests))
    assert result.returncode == 1
    assert (
        "t.tests.yaml:5:9: dialogue 'wrong on purpose' turn 2: expected sahara_price, got london_price" in result.stdout
    )
    assert "rule        line" in result.stdout and "near misses" in result.stdout
    assert "0 passed, 1 failed" in result.stdout


def test_an_expected_reply_by_its_words_needs_no_list_of_what_it_must_not_say(tmp_path):
    tests = tmp_path / "t.tests.yaml"
    tests.write_text(
        "dialogues:\n  - name: by words\n    turns:\n"
        "      - {customer: hello, expect: {says: how can i help}}\n"
        "      - {customer: tell me about london, expect: {says: how can i help}}\n"
    )
    result = cuecard("test", TRAVEL, str(tests))
    assert result.returncode == 1 and "0 passed, 1 failed" in result.stdout, result.stdout + result.stderr
    assert "turn 2: expected a reply saying 'how can i help', got london_overview" in result.stdout


def test_test_file_errors_have_positions(tmp_path):
    tests = tmp_path / "t.tests.yaml"
    tests.write_text(
        "dialogues:\n  - turns:\n      - {customer: hi, expect: hi_how_can_i_hlp}\n      - {custmer: hi, expect: x}\n"
    )
    result = cuecard("test", TRAVEL, str(tests))
    assert result.returncode == 1
    assert "t.tests.yaml:4:10: CC102 unknown field 'custmer'" in result.stderr


def test_fmt_rewrites_in_place_with_backup(tmp_path):
    path = tmp_path / "r.yaml"
    text = open(TRAVEL, encoding="utf-8").read()
    path.write_text(text.replace("IF customer hello THEN say", "IF  customer hello  THEN say"))
    assert cuecard("fmt", "--check", str(path)).returncode == 1
    result = cuecard("fmt", str(path))
    assert result.returncode == 0 and "old file kept" in result.stdout
    assert path.read_text() == text
    assert (tmp_path / "r.yaml.bak").exists()
    assert cuecard("fmt", "--check", str(path)).returncode == 0


def test_schema_command_prints_the_shipped_schema():
    result = cuecard("schema")
    with open(os.path.join(ROOT, "grammars", "ruleset.schema.json"), encoding="utf-8") as fh:
        assert json.loads(result.stdout) == json.load(fh)


def test_version():
    result = cuecard("--version")
    assert result.stdout.startswith("cuecard ")


@pytest.mark.parametrize("command", [("simulate",), ("corpus", "stats")])
def test_corpus_commands_have_help(command):
    result = cuecard(*command, "--help")
    assert result.returncode == 0 and "usage: cuecard " + " ".join(command) in result.stdout


def test_simulate_then_stats(tmp_path):
    out = tmp_path / "ta.jsonl"
    result = cuecard("simulate", "travel-agent", "-n", "40", "--seed", "3", "-o", str(out))
    assert result.returncode == 0, result.stderr
    assert "40/40" in result.stderr  # the progress bar finished
    assert "wrote 40 interactions of travel-agent (seed 3)" in result.stderr
    stats = cuecard("corpus", "stats", "--json", str(out))
    data = json.loads(stats.stdout)
    assert data["interactions"] == 40 and data["vocabulary"]["customer"] > 50
    assert 0.18 < data["word_error_rate"] < 0.28
    again = tmp_path / "again.csv"
    cuecard("simulate", "travel-agent", "-n", "40", "--seed", "3", "-o", str(again), "--no-progress")
    assert json.loads(cuecard("corpus", "stats", "--json", str(again)).stdout) == data


def test_stats_skip_bad(tmp_path):
    path = tmp_path / "c.jsonl"
    path.write_text(
        '{"id": "a", "turns": [{"speaker": "customer", "text": "hi"}]}\n{"id": 5, "turns": [{"speaker": "x"}]}\n'
    )
    failed = cuecard("corpus", "stats", str(path))
    assert failed.returncode == 1 and "c.jsonl:2: field 'turns[0].speaker'" in failed.stderr
    skipped = cuecard("corpus", "stats", "--skip-bad", str(path))
    assert skipped.returncode == 0
    assert "skipped: " in skipped.stderr and "skipped records        1" in skipped.stdout


def test_simulate_bad_scenario_is_a_clean_error(tmp_path):
    bad = tmp_path / "s.yaml"
    bad.write_text("scenario: 1\nname: x\nproducts: {}\n")
    result = cuecard("simulate", str(bad), "-o", str(tmp_path / "o.jsonl"))
    assert result.returncode == 1 and "Traceback" not in result.stderr
    assert "s.yaml:" in result.stderr and not (tmp_path / "o.jsonl").exists()


def test_compile_help_shows_the_real_defaults():
    from cuecard.compiler.params import CompileParams

    defaults = CompileParams()
    text = " ".join(cuecard("compile", "--help").stdout.split())
    assert f"(default {defaults.topics.theta2 * 192:g}/192)" in text
    assert f"best Fit over second best (default {defaults.topics.theta4:g})" in text
    assert f"(default {defaults.topics.pairs};" in text
    assert f"minimum cluster size (default {defaults.speech.min_cluster_size})" in text


def test_compile_with_a_bad_parameter_is_a_clean_error(tmp_path):
    sample = os.path.join(ROOT, "examples", "travel_agent", "corpus.jsonl")
    result = cuecard("compile", sample, "-o", str(tmp_path / "r.yaml"), "--theta3", "1.5")
    assert result.returncode == 1 and "Traceback" not in result.stderr
    assert (
        result.stderr.startswith("Error: theta3 must be a Fit between 0 and 1") and not (tmp_path / "r.yaml").exists()
    )


def test_compile_profiles_memory_when_asked(tmp_path):
    sample = os.path.join(ROOT, "examples", "travel_agent", "corpus.jsonl")
    result = cuecard("compile", sample, "-o", str(tmp_path / "r.yaml"), "--profile-memory", "--dry-run")
    assert result.returncode == 0, result.stderr
    assert " MiB " in result.stderr and "actions (customer)" in result.stderr


def test_compile_preset_human_writes_the_departures_for_human_corpora(tmp_path):
    from cuecard.compiler.params import HUMAN_CORPUS
    from cuecard.runtime.loader import load

    sample = os.path.join(ROOT, "examples", "travel_agent", "corpus.jsonl")
    out = tmp_path / "r.yaml"
    result = cuecard("compile", sample, "-o", str(out), "--preset", "human", "--max-assign-distance", "0.7")
    assert result.returncode == 0, result.stderr
    params = dict(load(str(out)).compiled)["params"]
    assert params["topic_words"] is False and params["after_rules"] is True and params["answer_families"] is True
    assert params["after_choice"] == "product" and params["count_as"] == "heard"
    assert params["speech"]["max_assign_distance"] == 0.7 != HUMAN_CORPUS["max_assign_distance"]  # given: it wins
    assert any(r.condition("after") for r in load(str(out)).rules)
    bad = cuecard("compile", sample, "-o", str(tmp_path / "b.yaml"), "--preset", "people")
    assert bad.returncode == 2 and "invalid choice: 'people'" in bad.stderr


def test_compile_resolution_sets_the_topic_seeds_louvain_resolution_and_is_checked(tmp_path):
    from cuecard.runtime.loader import load

    sample = os.path.join(ROOT, "examples", "travel_agent", "corpus.jsonl")
    out = tmp_path / "r.yaml"
    result = cuecard("compile", sample, "-o", str(out), "--no-cache", "--resolution", "1.4")
    assert result.returncode == 0, result.stderr
    assert dict(load(str(out)).compiled)["params"]["topics"]["resolution"] == 1.4
    bad = cuecard("compile", sample, "-o", str(tmp_path / "b.yaml"), "--resolution", "0")
    assert bad.returncode == 1 and "resolution must be > 0, not 0.0" in bad.stderr, bad.stderr


def test_compile_cut_height_clusters_at_one_height_and_says_so_in_the_file(tmp_path):
    from cuecard.runtime.loader import load

    sample = os.path.join(ROOT, "examples", "travel_agent", "corpus.jsonl")
    dynamic, height = tmp_path / "dynamic.yaml", tmp_path / "height.yaml"
    assert cuecard("compile", sample, "-o", str(dynamic), "--no-cache").returncode == 0
    result = cuecard("compile", sample, "-o", str(height), "--no-cache", "--cut", "height", "--cut-height", "0.5")
    assert result.returncode == 0, result.stderr
    speech = dict(load(str(height)).compiled)["params"]["speech"]
    assert speech["cut"] == "height" and speech["cut_height"] == 0.5
    assert "cut" not in dict(load(str(dynamic)).compiled)["params"]["speech"]  # the default writes what it wrote before
    assert height.read_text() != dynamic.read_text()
    alone = cuecard("compile", sample, "-o", str(tmp_path / "alone.yaml"), "--cut-height", "0.5")
    assert alone.returncode == 1 and "Traceback" not in alone.stderr
    assert "cut_height is the height cut's" in alone.stderr and not (tmp_path / "alone.yaml").exists()


@pytest.mark.parametrize("name", ["camrest676", "star_bank", "star_hotel", "star_weather"])
def test_the_rule_sets_compiled_from_real_corpora_pass_their_conversation_tests(name):
    result = cuecard("test", os.path.join(ROOT, "rules", "compiled", f"{name}.yaml"), "-q")
    assert result.returncode == 0, result.stdout + result.stderr
    assert " passed, 0 failed" in result.stdout


def test_compile_fits_what_it_wrote_into_the_load_cache(tmp_path, monkeypatch):
    """The next chat with a freshly compiled file starts from the cache, unless --no-cache."""
    from cuecard.runtime.load_cache import entry_key

    corpus = os.path.join(ROOT, "examples", "travel_agent", "corpus.jsonl")
    for flag, cached in (("--no-cache", False), (None, True)):
        folder, out = tmp_path / f"cache-{cached}", tmp_path / f"shop-{cached}.yaml"
        monkeypatch.setenv("CUECARD_CACHE_DIR", str(folder))
        result = cuecard("compile", corpus, "-o", str(out), "--no-progress", *([flag] if flag else []))
        assert result.returncode == 0, result.stderr
        entry = folder / (entry_key(out.read_bytes()) + ".npz")
        assert entry.exists() is cached and ("into the load cache" in result.stderr) is cached
        if cached:
            before = entry.stat().st_ino
            chat = cuecard("chat", str(out), stdin="hello\n")
            assert chat.returncode == 0 and entry.stat().st_ino == before  # read, not written again (atomically)
