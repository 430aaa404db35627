"""Where a benchmark's table goes: ``benchmarks/results/NAME.md``, with the command, date and machine that made it.

Every run writes its own file anew (atomically), so a table in ``benchmarks/results/`` is always what its
command printed last; the README and docs/ link to these files rather than copying their numbers.
"""

from __future__ import annotations

import datetime
import os
import platform
import shlex
import subprocess
import sys

from cuecard.runtime.atomic_files import atomic_write_text

RESULTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")


def _commit() -> str:
    try:
        out = subprocess.run(
            ["git", "-C", RESULTS, "describe", "--always", "--dirty"], capture_output=True, text=True, check=True
        )
        return out.stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def _portable(argument: str) -> str:
    """A path outside the checkout by its last name, in capitals (``DATA`` for ``/somewhere/data``): the table
    says what was run, not where this machine keeps its corpora."""
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    if os.path.isabs(argument) and os.path.exists(argument) and not argument.startswith(root + os.sep):
        return os.path.basename(argument.rstrip(os.sep)).upper() or argument
    return argument


def write_results(name: str, title: str, table: str, argv=None) -> str:
    """Write ``table`` (Markdown or preformatted text) as ``benchmarks/results/NAME.md``; returns the path."""
    argv = sys.argv if argv is None else argv
    command = "python " + " ".join(shlex.quote(_portable(a)) for a in [os.path.relpath(argv[0]), *argv[1:]])
    machine = f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}"
    when = datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")
    body = (
        f"# {title}\n\n"
        f"- command: `{command}`\n- date: {when}\n- machine: {machine}\n- code: {_commit()}\n\n"
        f"```\n{table.rstrip()}\n```\n"
    )
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, name + ".md")
    atomic_write_text(path, body)
    return path
