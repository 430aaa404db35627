"""The chat REPL around a :class:`~cuecard.runtime.interpreter.Session`.

On a terminal it offers line editing and a history file (stdlib ``readline``).
With stdin not a terminal it reads one customer line per input line and
prints one reply per line (``--json``: the full trace of each turn as one JSON
object per line), so scripts and tests can drive it.  Blank lines and lines
starting with ``#`` are skipped in scripts.
"""

from __future__ import annotations

import json
import os
import sys

from cuecard.runtime.errors import CuecardError
from cuecard.runtime.explain import explain, trace_dict
from cuecard.runtime.interpreter import Decision, Interpreter, Session

HELP = """\
Type what the customer says; the agent replies.  Commands:
  :why            why the agent said what it said on the last turn (and near misses)
  :topic          the current topic state
  :silence        the customer says nothing this turn (a yield turn)
  :at LOCATION    the customer is now at LOCATION
  :history        the conversation so far
  :memory         what the scoring plugins remember of this conversation
  :curiosity      what the curiosity plugin has learned about this customer
  :reset          start a new conversation (the plugins forget it too)
  :help           this text
  :quit           leave (also Ctrl-D)"""

CURIOSITY = "curiosity-mlp"
NO_REPLY = "(no reply)"
WAITS = "(waits)"  # an agent action that says nothing: the compiled 'wait'


def _said(decision) -> str:
    if decision.says is None:
        return NO_REPLY
    return decision.says or WAITS


HISTORY_FILE = os.path.join(os.path.expanduser("~"), ".cuecard_history")


class Chat:
    """Reads customer lines and commands, writes replies."""

    def __init__(
        self,
        interpreter: Interpreter,
        out=sys.stdout,
        err=sys.stderr,
        *,
        json_mode=False,
        interactive=False,
        transcript=False,
        seed=None,
    ):
        self.session = Session(interpreter, seed=seed)
        self.interpreter = interpreter
        self.out = out
        self.err = err
        self.json_mode = json_mode
        self.interactive = interactive
        self.transcript = transcript  # scripted input echoed, as a readable conversation

    def emit(self, text: str) -> None:
        print(text, file=self.out, flush=True)

    def emit_json(self, data) -> None:
        self.emit(json.dumps(data, ensure_ascii=False, sort_keys=False))

    def reply(self, decision: Decision) -> None:
        if self.json_mode:
            self.emit_json(trace_dict(self.interpreter, decision.trace))
        elif self.interactive or self.transcript:
            self.emit(f"agent> {_said(decision)}")
        else:
            self.emit(_said(decision))

    def handle(self, line: str) -> bool:
        """Handle one input line; False when the user asked to quit."""
        line = line.strip()
        if not line or (not self.interactive and line.startswith("#")):
            return True
        if self.transcript:
            self.emit(f"customer> {line}")
        if not line.startswith(":"):
            self.reply(self.session.say(line))
            return True
        command, _, arg = line[1:].partition(" ")
        command, arg = command.lower(), arg.strip()
        if command in ("quit", "q", "exit"):
            return False
        handler = getattr(self, f"cmd_{command}", None)
        if handler is None:
            print(f"unknown command ':{command}'; :help lists the commands", file=self.err, flush=True)
            return True
        try:
            handler(arg)
        except CuecardError as exc:
            print(f"Error: {exc}", file=self.err, flush=True)
        return True

    # -- commands --------------------------------------------------------------

    def cmd_help(self, arg):
        self.emit(HELP)

    def cmd_silence(self, arg):
        self.reply(self.session.silence())

    def cmd_at(self, arg):
        if not arg:
            known = ", ".join(self.interpreter.ruleset.locations) or "none declared"
            print(f":at needs a location (known: {known})", file=self.err, flush=True)
            return
        self.session.move_to(arg)
        if self.json_mode:
            self.emit_json({"command": "at", "location": arg})
        else:
            self.emit(f"(the customer is at {arg})")

    def cmd_topic(self, arg):
        topic = self.session.state.topic
        if self.json_mode:
            self.emit_json({"command": "topic", "topic": topic})
        else:
            self.emit(f"topic: {topic or 'none'}")

    def cmd_why(self, arg):
        last = self.session.last
        if last is None:
            self.emit("nothing yet: say something first")
        elif self.json_mode:
            self.emit_json({"command": "why", "trace": trace_dict(self.interpreter, last.trace)})
        else:
            self.emit(explain(self.interpreter, last.trace))

    def cmd_history(self, arg):
        if self.json_mode:
            self.emit_json(
                {
                    "command": "history",
                    "turns": [
                        {
                            "customer": d.trace.utterance,
                            "action": d.action,
                            "says": d.says,
                            "topic": d.trace.topic_after,
                        }
                        for d in self.session.decisions
                    ],
                }
            )
            return
        if not self.session.decisions:
            self.emit("(no turns yet)")
        for d in self.session.decisions:
            said = "(silence)" if d.trace.utterance is None else d.trace.utterance
            self.emit(f"{d.trace.turn:>3} customer: {said}")
            self.emit(f"    agent:    {_said(d)}   [{d.action or '-'}, topic {d.trace.topic_after or 'none'}]")

    def cmd_memory(self, arg):
        notes = self.interpreter.plugin_memory(self.session.state)
        if self.json_mode:
            self.emit_json({"command": "memory", "plugins": {kind: list(lines) for kind, lines in notes}})
        elif not notes:
            self.emit("no scoring plugin: the rules remember only the topic and the last agent action")
        else:
            for kind, lines in notes:
                self.emit(f"{kind}:")
                for line in lines or ("(nothing yet)",):
                    self.emit(f"  {line}")

    def cmd_curiosity(self, arg):
        found = [
            scorer.learned(memory)
            for plugin, scorer, memory in self.interpreter.scorer_memories(self.session.state)
            if plugin.kind == CURIOSITY
        ]
        if self.json_mode:
            self.emit_json({"command": "curiosity", "learned": [line for lines in found for line in lines]})
        elif not found:
            self.emit(f"no curiosity plugin: the rule set names no {CURIOSITY} plugin (see `cuecard train curiosity`)")
        else:
            for lines in found:
                for line in lines:
                    self.emit(line)

    def cmd_reset(self, arg):
        self.session.reset()
        self.emit("(new conversation)")


def run(
    interpreter: Interpreter,
    stdin=sys.stdin,
    out=sys.stdout,
    err=sys.stderr,
    *,
    json_mode=False,
    transcript=False,
    seed=None,
) -> int:
    """Chat over ``stdin``; ``seed``: where each act's rotation of phrasings starts (None: its typical phrasing)."""
    interactive = stdin.isatty() and out.isatty() and not json_mode
    chat = Chat(
        interpreter,
        out,
        err,
        json_mode=json_mode,
        interactive=interactive,
        transcript=transcript and not json_mode,
        seed=seed,
    )
    if interactive:
        return _interactive(chat, interpreter)
    for line in stdin:
        if not chat.handle(line):
            break
    return 0


def _interactive(chat: Chat, interpreter: Interpreter) -> int:
    try:
        import readline  # noqa: F401  (importing it gives input() line editing)

        try:
            readline.read_history_file(HISTORY_FILE)
        except OSError:
            pass
    except ImportError:  # e.g. Windows without pyreadline
        readline = None
    rs = interpreter.ruleset
    chat.emit(
        f"cuecard chat: {rs.name} ({len(rs.actions)} actions, {len(rs.topics)} topics, {len(rs.rules)} rules). "
        ":help for commands."
    )
    try:
        while True:
            try:
                line = input("customer> ")
            except EOFError:
                chat.emit("")
                break
            except KeyboardInterrupt:
                chat.emit("")
                continue
            if not chat.handle(line):
                break
    finally:
        if readline is not None:
            try:
                readline.write_history_file(HISTORY_FILE)
            except OSError:
                pass
    return 0
