"""What every scoring plugin's files share: the weights beside the manifest, checksums, the rule set's entry.

``attach_plugin`` names a plugin in a rule set: it updates the sha256 of the
plugin's entry, or adds one, and leaves everything else in the file byte for
byte (the old file kept as ``.bak``; a rule set that no longer loads is put
back as it was).
"""

from __future__ import annotations

import os
import re

from cuecard.runtime.atomic_files import atomic_write_text
from cuecard.runtime.errors import CompileError
from cuecard.runtime.loader import load
from cuecard.runtime.plugins import sha256_of


def weights_file_for(manifest_path: str) -> str:
    """``camera.memory.yaml`` -> ``camera.memory.safetensors``, beside it."""
    root, ext = os.path.splitext(manifest_path)
    return (root if ext in (".yaml", ".yml") else manifest_path) + ".safetensors"


def file_entry(path: str | None) -> dict:
    """A manifest's record of a file it was trained against: its name and sha256."""
    if path is None:
        return {}
    return {"file": os.path.basename(path), "sha256": sha256_of(path)}


def plugin_entry(manifest_path: str, ruleset_path: str, kind: str, weight: float = 1.0) -> dict:
    """The rule set's ``plugins`` entry for a manifest: kind, path relative to the rule set, sha256."""
    base = os.path.dirname(os.path.abspath(ruleset_path))
    entry = {
        "kind": kind,
        "path": os.path.relpath(os.path.abspath(manifest_path), base),
        "sha256": sha256_of(manifest_path),
    }
    if weight != 1.0:
        entry["weight"] = weight
    return entry


def entry_line(entry: dict) -> str:
    fields = ", ".join(f"{k}: {v}" for k, v in entry.items())
    return "  - {" + fields + "}"


_PLUGINS = re.compile(r"^plugins:[ \t]*(#.*)?$", re.M)


def attach_plugin(rules_path: str, entry: dict, *, backup: bool = True) -> str | None:
    """Name the plugin in the rule set: update the sha256 of its entry, or add one; returns the backup's path.

    Only that checksum changes in a file that already names the plugin (in
    any YAML style); otherwise a one-line entry is added under ``plugins:``
    (or a new ``plugins:`` at the end).
    """
    with open(rules_path, encoding="utf-8") as fh:
        text = fh.read()
    existing = [p for p in load(rules_path).plugins if os.path.normpath(p.path) == os.path.normpath(entry["path"])]
    if existing and existing[0].sha256 and existing[0].span is not None:
        lines = text.splitlines(keepends=True)
        start = sum(len(line) for line in lines[: existing[0].span.line - 1])
        at = text.find(existing[0].sha256, start)
        if at < 0:
            raise CompileError(f"{rules_path}: cannot find the sha256 of plugin {entry['path']!r} to update it")
        new = text[:at] + entry["sha256"] + text[at + len(existing[0].sha256) :]
    elif existing:
        raise CompileError(
            f"{rules_path}: plugin {entry['path']!r} is named without a sha256; add sha256: {entry['sha256']} to it"
        )
    else:
        found = _PLUGINS.search(text)
        line = entry_line(entry)
        if found:
            new = text[: found.end()] + "\n" + line + text[found.end() :]
        else:
            new = text + ("" if text.endswith("\n") else "\n") + "plugins:\n" + line + "\n"
    kept = None
    if backup:
        kept = rules_path + ".bak"
        atomic_write_text(kept, text)
    atomic_write_text(rules_path, new)
    try:
        load(rules_path)
    except Exception:
        atomic_write_text(rules_path, text)  # leave the user's file as it was
        raise
    return kept
