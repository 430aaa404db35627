import json
import os
import pty
import re
import select
import subprocess
import sys
import time

import pytest
from helpers import ROOT, TRAVEL, cuecard


def test_scripted_chat_one_reply_per_line():
    script = "hello\ntell me about london\nhow much is it\n# a comment\n\n:silence\n"
    result = cuecard("chat", TRAVEL, stdin=script)
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines() == [
        "Hi there, how can I help you today?",
        "The London trip is a city break with museums and the theatre.",
        "That is $1200.",
        "Is there anything else you would like to know?",
    ]


def test_bundled_chat_script_runs():
    with open(os.path.join(ROOT, "examples", "travel_agent", "chat_script.txt"), encoding="utf-8") as fh:
        result = cuecard("chat", TRAVEL, stdin=fh.read())
    assert result.returncode == 0 and "Traceback" not in result.stderr
    assert "That is $3000." in result.stdout


def test_json_mode_prints_full_trace_per_turn():
    result = cuecard("chat", "--json", TRAVEL, stdin="tell me about the sahara\nhow long is that trip\n")
    first, second = (json.loads(line) for line in result.stdout.splitlines())
    assert first["customer_action"] == "tell_me_about_the_sahara"
    assert second["action"] == "sahara_duration" and second["topic_for_reply"] == "desert"
    assert second["rule"]["line"] == "IF customer how_long_is_that_trip, topic desert THEN say sahara_duration"
    assert {"runner_ups", "topic_moves", "candidates", "near_misses", "similarity"} <= set(second)


def test_meta_commands():
    script = (
        ":help\ntell me about london\n:topic\n:why\n:at door\n:silence\n:history\n:reset\n:topic\n:nope\n:quit\nhello\n"
    )
    result = cuecard("chat", TRAVEL, stdin=script)
    out = result.stdout
    assert ":why" in out and "topic: london" in out
    assert "matched     tell_me_about_london" in out and "near misses" in out
    assert "Welcome! Come in, have a seat." in out
    assert "  1 customer: tell me about london" in out
    assert out.rstrip().endswith("topic: none")  # after :reset; :quit stops before 'hello'
    assert "unknown command ':nope'" in result.stderr


def test_unknown_location_is_an_error_not_a_crash():
    result = cuecard("chat", TRAVEL, stdin=":at moon\nhello\n")
    assert "Error: unknown location 'moon'" in result.stderr
    assert result.stdout.strip() == "Hi there, how can I help you today?"


def _read_until(fd, needle: bytes, timeout=60.0) -> bytes:
    buf = b""
    end = time.monotonic() + timeout
    while needle not in buf and time.monotonic() < end:
        ready, _, _ = select.select([fd], [], [], 0.5)
        if ready:
            try:
                buf += os.read(fd, 4096)
            except OSError:
                break
    return buf


@pytest.mark.skipif(sys.platform == "win32", reason="needs a pseudo-terminal")
def test_interactive_terminal_session(tmp_path):
    main, sub = pty.openpty()
    env = dict(os.environ, HOME=str(tmp_path), TERM="dumb")
    proc = subprocess.Popen(
        [sys.executable, "-m", "cuecard", "chat", TRAVEL], stdin=sub, stdout=sub, stderr=sub, cwd=ROOT, env=env
    )
    os.close(sub)
    try:
        assert b"customer> " in _read_until(main, b"customer> ")
        os.write(main, b"tell me about london\r")
        assert b"agent> The London trip" in _read_until(main, b"agent> The London trip")
        os.write(main, b"how much is it\r")
        assert b"agent> That is $1200." in _read_until(main, b"$1200.")
        os.write(main, b":quit\r")
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
        os.close(main)
    assert proc.returncode == 0
    assert (tmp_path / ".cuecard_history").exists()


def _committed_chat(rules: str, example: str, script: str, transcript: str) -> str:
    """What ``cuecard chat --transcript RULES < examples/EXAMPLE/SCRIPT`` prints, checked against TRANSCRIPT."""
    folder = os.path.join(ROOT, "examples", example)
    with open(os.path.join(folder, script), encoding="utf-8") as fh:
        result = cuecard("chat", "--transcript", rules, stdin=fh.read())
    with open(os.path.join(folder, transcript), encoding="utf-8") as fh:
        assert result.stdout == fh.read(), (
            f"regenerate: cuecard chat --transcript {os.path.relpath(rules, ROOT)} "
            f"< examples/{example}/{script} > examples/{example}/{transcript}"
        )
    return result.stdout


def test_committed_transcript_is_what_the_chat_says_today():
    _committed_chat(TRAVEL, "travel_agent", "chat_script.txt", "transcript.txt")


CAMERA_MEMORY = os.path.join(ROOT, "rules", "compiled", "camera_shop_memory.yaml")


def test_the_camera_shop_answers_from_what_the_customer_said_turns_earlier():
    """The committed camera shop with its memory plugin: the scripted chat, and what the plugin changes in it."""
    from cuecard.runtime.interpreter import Interpreter, Session
    from cuecard.runtime.loader import load

    said = _committed_chat(CAMERA_MEMORY, "camera_shop", "memory_chat.txt", "memory_transcript.txt")
    conversations = said.split("(new conversation)")
    # the one question, answered after what each customer said (which answers are right changes with each
    # retraining: docs/memory-plugin.md): the travelling customer hears the travel phrase, one who said nothing of
    # themselves another answer, and the hiker a type's phrase to the long exposures
    point_and_shoot = re.compile(r"customer> is it a point and shoot\nagent> (.*)\n")
    answers = [point_and_shoot.search(c).group(1) for c in conversations if point_and_shoot.search(c)]
    assert answers[0] == "yes it is a point and shoot camera which makes it suitable for travel"
    assert answers[1] != answers[0]
    assert "agent> yes it is able to do long exposures which makes it" in conversations[2]
    # the rules alone answer the first customer as the second: the memory is the plugin's
    session = Session(Interpreter(load(CAMERA_MEMORY), scorers=[]))
    session.say("hello")
    session.say("i travel a lot for work")
    session.say("tell me about the nikon", "nikon")
    assert "which makes it" not in session.say("is it a point and shoot", "nikon").says


CAMERA_CURIOSITY = os.path.join(ROOT, "rules", "compiled", "camera_shop_curiosity.yaml")


def test_the_curious_camera_shop_answers_the_same_okay_differently_once_it_learned_the_reply():
    """The committed camera shop with its curiosity plugin: the scripted chat of docs/curiosity-plugin.md."""
    from cuecard.runtime.interpreter import Interpreter, Session
    from cuecard.runtime.loader import load

    said = _committed_chat(CAMERA_CURIOSITY, "camera_shop", "curiosity_chat.txt", "curiosity_transcript.txt")
    first, new_customer = said.split("(new conversation)")

    def replies_to_okay(text):
        lines = text.splitlines()
        return [lines[i + 1] for i, line in enumerate(lines[:-1]) if line == "customer> okay"]

    okays = replies_to_okay(first)
    assert len(okays) == 3 and okays[0] != okays[1]  # the same "okay", another answer once the reaction was learned
    assert replies_to_okay(new_customer) == okays[:1]  # a new customer: learned nothing yet
    assert "curiosity-mlp 0." in first and "the customer did '" in first  # :why and :curiosity
    # the rules alone say the rule's own act to every "okay" (in its phrasings, in turn); the curious robot,
    # once it has learned this customer's reply to it, asks something else
    session = Session(Interpreter(load(CAMERA_CURIOSITY), scorers=[]))
    session.say("hello")
    session.say("tell me about the nikon", "nikon")
    plain = [session.say("okay", "nikon") for _ in range(3)]
    assert len({d.action for d in plain}) == 1
    said_by_the_rule = set(load(CAMERA_CURIOSITY).action(plain[0].action).phrasings)
    assert any(reply.removeprefix("agent> ") not in said_by_the_rule for reply in okays[1:])
