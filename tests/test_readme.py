"""The README's examples stay true."""

import os
import re

from helpers import ROOT, cuecard

from cuecard.runtime.interpreter import Interpreter, Session
from cuecard.runtime.lint import lint_result
from cuecard.runtime.loader import check_text, loads

README = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()


def test_readme_rule_set_loads_and_has_no_lint_errors():
    (block,) = [b for b in re.findall(r"```yaml\n(.*?)```", README, re.S) if "cuecard: 1" in b]
    rules = loads(block, "README.md")
    assert not [d for d in lint_result(check_text(block, "README.md")) if d.severity == "error"]
    session = Session(Interpreter(rules))
    session.say("tell me about london")
    assert session.say("how much is it").says == "That is $1200."


def test_readme_starts_with_the_two_commands():
    blocks = re.findall(r"```sh\n(.*?)```", README, re.S)
    assert all(f"cuecard {c}" in blocks[0] for c in ("simulate", "compile", "chat")) and "pytest" in blocks[1]
    ci = open(os.path.join(ROOT, ".ci", "run"), encoding="utf-8").read()
    assert "python -m pytest -q" in ci


def test_readme_first_command_runs_and_rebuilds_the_committed_rules(tmp_path):
    """The main job, as the README runs it (minus the set-up), from a folder with no build/ yet.

    Its rule set must be the one committed as rules/compiled/travel_agent.yaml: after a compiler
    change, rerun the README's command and copy build/travel_agent.yaml there.
    """
    first = re.findall(r"```sh\n(.*?)```", README, re.S)[0]
    steps = [s.strip() for s in first.split("&&") if "cuecard " in s]
    os.symlink(os.path.join(ROOT, "examples"), tmp_path / "examples")
    for step in steps:
        command, _, script = step.partition("<")
        words = command.split()[1:]  # drop .venv/bin/cuecard: the CLI under test runs as python -m cuecard
        stdin = open(os.path.join(ROOT, script.strip()), encoding="utf-8").read() if script else None
        result = cuecard(*words, stdin=stdin, cwd=tmp_path, timeout=600)
        assert result.returncode == 0, (step, result.stderr)
    greeting = re.search(r"customer> (?:hello|hi)\nagent> (.*)", result.stdout).group(1)
    assert "how can i help" in greeting or "what can i do for you" in greeting
    committed = open(os.path.join(ROOT, "rules", "compiled", "travel_agent.yaml"), encoding="utf-8").read()
    assert (tmp_path / "build" / "travel_agent.yaml").read_text(encoding="utf-8") == committed
    # the chat, as the README shows it: committed, and answering each package's questions with that package's values
    transcript = open(
        os.path.join(ROOT, "examples", "travel_agent", "compiled_transcript.txt"), encoding="utf-8"
    ).read()
    assert result.stdout == transcript
    replies = dict(re.findall(r"customer> (.*)\nagent> (.*)", transcript))
    asked = re.findall(r"customer> (.*)\nagent> (.*)", transcript)
    price = [reply for line, reply in asked if line == "how much is it"]
    assert "twelve hundred" in price[0] and "three thousand" in price[1], price
    assert "five nights" in replies["how long is it"]
    assert "desert" in replies["who else is going"]
    assert "ten days" in replies["how long is that trip"]
    assert "antarctic" in replies["where does it go"]
