"""The load cache: derived from the rule set's exact bytes, never a second source of truth."""

import glob
import os
import shutil

import numpy as np
import pytest
from helpers import ROOT, TRAVEL, cuecard

from cuecard.runtime import fitting, load_cache, model_codec
from cuecard.runtime.errors import RuleSetError
from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.loader import load

COMPILED = sorted(glob.glob(os.path.join(ROOT, "rules", "compiled", "*.yaml")))
RULE_SETS = [TRAVEL, *(p for p in COMPILED if not p.endswith((".memory.yaml", ".curiosity.yaml", ".tests.yaml")))]
CAMERA = os.path.join(ROOT, "rules", "compiled", "camera_shop.yaml")
LINES = [
    "hello",
    "i'm looking for a camera",
    "tell me about the sony",
    "is it light",
    None,
    "how much is it",
    "something no corpus ever held",
    "what about the canon",
    "does it come in red",
    "thanks bye",
]


def _spans(ruleset):
    return (
        [a.span for a in ruleset.actions]
        + [t.span for t in ruleset.topics]
        + [r.span for r in ruleset.rules]
        + [c.span for r in ruleset.rules for c in (*r.conditions, *r.effects)]
        + [p.span for p in ruleset.plugins]
    )


@pytest.mark.parametrize("path", RULE_SETS, ids=os.path.basename)
def test_the_codec_rebuilds_every_committed_rule_set_exactly(path):
    ruleset = load(path)
    back = model_codec.decode(*model_codec.encode(ruleset), ruleset.path)
    assert back == ruleset
    assert _spans(back) == _spans(ruleset)  # spans are left out of ==; traces and errors point with them
    assert back.path == ruleset.path


def _conversation(interpreter, lines=LINES):
    session = Session(interpreter)
    out = []
    for text in lines:
        decision = session.say(text) if text else session.silence()
        out.append((decision.action, decision.says, decision.trace))
    return out


@pytest.mark.parametrize("path", [TRAVEL, CAMERA], ids=os.path.basename)
def test_a_cached_load_behaves_as_an_uncached_one(tmp_path, path, monkeypatch):
    monkeypatch.setenv(load_cache.ENVIRONMENT, str(tmp_path))
    fresh = Interpreter.from_file(path, cache=False)
    assert os.listdir(tmp_path) == []  # cache=False writes nothing
    Interpreter.from_file(path)  # a miss: fits and writes the entry
    assert len(os.listdir(tmp_path)) == 1
    monkeypatch.setattr(fitting, "fit_ruleset", _never)
    monkeypatch.setattr(load_cache, "fit_ruleset", _never)
    cached = Interpreter.from_file(path)  # a hit: nothing is fit
    assert cached.ruleset == fresh.ruleset and _spans(cached.ruleset) == _spans(fresh.ruleset)
    assert cached.matcher.action_ids_ == fresh.matcher.action_ids_
    assert (cached.matcher.centroids_ != fresh.matcher.centroids_).nnz == 0
    assert np.array_equal(cached.topic_estimator.coef_, fresh.topic_estimator.coef_)
    assert cached.vectorizer.vocabulary_ == fresh.vectorizer.vocabulary_
    assert _conversation(cached) == _conversation(fresh)


def _never(*args, **kwargs):
    raise AssertionError("fit although the cache holds the rule set")


def _copy(tmp_path, name="rules.yaml"):
    target = tmp_path / name
    shutil.copy(TRAVEL, target)
    return target


def test_an_edit_to_the_file_is_seen_at_the_next_load(tmp_path, monkeypatch):
    cache = tmp_path / "cache"
    monkeypatch.setenv(load_cache.ENVIRONMENT, str(cache))
    rules = _copy(tmp_path)
    before = Interpreter.from_file(rules)
    text = rules.read_text(encoding="utf-8")
    said = before.ruleset.action(Session(before).say("hello").action).says
    assert f'says: "{said}"' in text
    rules.write_text(text.replace(f'says: "{said}"', 'says: "Good day to you."', 1), encoding="utf-8")
    after = Interpreter.from_file(rules)
    assert Session(after).say("hello").says == "Good day to you."
    assert len(os.listdir(cache)) == 2  # a new key; the old entry is never read for the new bytes


@pytest.mark.parametrize(
    "spoil",
    [
        lambda p: p.write_bytes(b"not an npz at all"),
        lambda p: p.write_bytes(p.read_bytes()[: len(p.read_bytes()) // 2]),  # truncated
        lambda p: np.savez(p.open("wb"), plain=np.array([{"format": 1}], dtype=object)),  # a pickled object
        lambda p: np.savez(p.open("wb"), plain=np.frombuffer(b'{"format": 1, "key": "other"}', dtype=np.uint8)),
    ],
    ids=["garbage", "truncated", "pickle", "other key"],
)
def test_a_spoilt_entry_is_ignored_and_rebuilt(tmp_path, monkeypatch, spoil):
    cache = tmp_path / "cache"
    monkeypatch.setenv(load_cache.ENVIRONMENT, str(cache))
    rules = _copy(tmp_path)
    expected = _conversation(Interpreter.from_file(rules, cache=False))
    Interpreter.from_file(rules)
    (entry,) = cache.iterdir()
    spoil(entry)
    assert _conversation(Interpreter.from_file(rules)) == expected
    key = load_cache.entry_key(rules.read_bytes())
    assert load_cache.read_entry(str(entry), key, str(rules)) is not None  # rewritten whole


def test_a_rule_set_with_errors_is_never_cached(tmp_path, monkeypatch):
    cache = tmp_path / "cache"
    monkeypatch.setenv(load_cache.ENVIRONMENT, str(cache))
    rules = tmp_path / "bad.yaml"
    rules.write_text("cuecard: 1\nname: bad\nactions: {}\nrules:\n  - IF customer nobody THEN say nothing\n")
    for _ in range(2):
        with pytest.raises(RuleSetError) as err:
            Interpreter.from_file(rules)
        assert "bad.yaml:5" in str(err.value)
    assert not cache.exists() or not os.listdir(cache)


def test_a_folder_that_cannot_be_written_means_no_cache(tmp_path, monkeypatch):
    blocker = tmp_path / "a-file"
    blocker.write_text("in the way")
    monkeypatch.setenv(load_cache.ENVIRONMENT, str(blocker / "cache"))
    rules = _copy(tmp_path)
    assert Session(Interpreter.from_file(rules)).say("hello").says


def test_only_the_most_recently_used_entries_are_kept(tmp_path):
    for i in range(5):
        path = tmp_path / f"{i}.npz"
        path.write_bytes(b"x")
        os.utime(path, (1000 + i, 1000 + i))
    load_cache.prune(str(tmp_path), keep=2)
    assert sorted(os.listdir(tmp_path)) == ["3.npz", "4.npz"]


def test_a_copied_file_points_its_traces_at_the_copy(tmp_path, monkeypatch):
    monkeypatch.setenv(load_cache.ENVIRONMENT, str(tmp_path / "cache"))
    Interpreter.from_file(TRAVEL)
    copy = _copy(tmp_path, "copy.yaml")
    cached = Interpreter.from_file(copy)  # same bytes: the same entry
    assert len(os.listdir(tmp_path / "cache")) == 1
    assert cached.ruleset.path == str(copy)
    assert {r.span.path for r in cached.ruleset.rules} == {str(copy)}


def test_chat_reads_and_writes_the_cache_and_no_cache_does_neither(tmp_path):
    env_dir = tmp_path / "cache"
    rules = _copy(tmp_path)
    import subprocess
    import sys

    def chat(*flags):
        return subprocess.run(
            [sys.executable, "-m", "cuecard", "chat", str(rules), *flags],
            input="hello\n",
            capture_output=True,
            text=True,
            env={**os.environ, load_cache.ENVIRONMENT: str(env_dir)},
            timeout=120,
        )

    plain = chat("--no-cache")
    assert plain.returncode == 0, plain.stderr
    assert not env_dir.exists()
    first, second = chat(), chat()
    assert first.stdout == second.stdout == plain.stdout
    assert len(os.listdir(env_dir)) == 1
    assert "--no-cache" in cuecard("chat", "--help").stdout
