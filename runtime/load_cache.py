"""The load cache: a rule set already loaded and fit once comes back at once.

Loading a large rule set means composing its YAML, validating it against the
schema, parsing every rule line and refitting the matcher and the topic
estimator from its examples -- seconds for thousands of rules, every time
``cuecard chat`` starts.  All of that is a function of the file's bytes and
of cuecard's code, so it is cached under a key made of the two: the SHA-256
of the file, cuecard's version and a fingerprint of the runtime's own source
(a developer's edit to the matcher invalidates the cache like a release
does).  The rule set stays the only source of truth: an entry is derived
from it, found only by its exact contents, and rebuilt whenever it is
missing, stale or unreadable.

An entry is one ``.npz`` file (numpy arrays, read with ``allow_pickle=False``)
holding the rule set as plain data (:mod:`.model_codec`), the vectoriser's
vocabulary and the matcher's and estimator's arrays: no pickle, nothing in
it can run code.  Entries are written atomically; the oldest beyond
``MAX_ENTRIES`` are removed.  The folder is ``$CUECARD_CACHE_DIR``, else
``$XDG_CACHE_HOME/cuecard/rulesets``, else ``~/.cache/cuecard/rulesets``;
a folder that cannot be written just means no cache.
"""

from __future__ import annotations

import contextlib
import glob
import hashlib
import json
import os
import zipfile
from importlib import metadata

import numpy as np

from . import model_codec
from .atomic_files import atomic_writer
from .bulk import collector_paused
from .fitting import FittedRuleSet, fit_ruleset
from .loader import load, loads
from .matcher import NearestCentroidMatcher
from .representation import restore_vectorizer
from .topic_state import TopicStateEstimator
from .vectorizer import UtteranceVectorizer
from .yamlsource import MAX_BYTES, decode

CACHE_FORMAT = 1
MAX_ENTRIES = 32
MAX_ENTRY_BYTES = 1 << 30
ENVIRONMENT = "CUECARD_CACHE_DIR"
_PARTS = {"vectorizer": UtteranceVectorizer, "matcher": NearestCentroidMatcher, "topic_estimator": TopicStateEstimator}
_fingerprint: str | None = None


def cache_folder() -> str:
    """Where entries are kept (see the module's docstring)."""
    if os.environ.get(ENVIRONMENT):
        return os.environ[ENVIRONMENT]
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "cuecard", "rulesets")


def code_fingerprint() -> str:
    """A hash of cuecard's version and the runtime's source and grammar files (what a load depends on)."""
    global _fingerprint
    if _fingerprint is None:
        try:
            version = metadata.version("cuecard")
        except metadata.PackageNotFoundError:  # run from a source tree without installing
            version = "unknown"
        digest = hashlib.sha256(f"{version}/{CACHE_FORMAT}".encode())
        here = os.path.dirname(os.path.abspath(__file__))
        grammars = os.path.join(os.path.dirname(here), "grammars")
        for name in sorted(glob.glob(os.path.join(here, "*.py")) + glob.glob(os.path.join(grammars, "*.*"))):
            with open(name, "rb") as fh:
                digest.update(os.path.basename(name).encode() + b"\0" + fh.read())
        _fingerprint = digest.hexdigest()
    return _fingerprint


def entry_key(raw: bytes) -> str:
    """The key of a rule-set file with contents ``raw``."""
    return hashlib.sha256(code_fingerprint().encode() + b"\0" + raw).hexdigest()


def load_fitted(path: str | os.PathLike, *, cache: bool = True, folder: str | None = None) -> FittedRuleSet:
    """Load the rule set at ``path`` and fit it, or read both from the cache; ``cache=False`` does neither.

    Raises what :func:`~.loader.load` raises for a bad file: an invalid rule
    set is never cached, so its errors come from the loader every time.
    """
    name = os.fspath(path)
    if not cache:
        return fit_ruleset(load(name))
    try:
        if os.path.getsize(name) > MAX_BYTES:
            return fit_ruleset(load(name))
        with open(name, "rb") as fh:
            raw = fh.read(MAX_BYTES + 1)
    except OSError:
        return fit_ruleset(load(name))  # the loader words the error
    text, _ = decode(name, raw)
    if text is None:
        return fit_ruleset(load(name))
    key = entry_key(raw)
    entry = os.path.join(folder or cache_folder(), key + ".npz")
    fitted = read_entry(entry, key, name)
    if fitted is None:
        fitted = fit_ruleset(loads(text, name))  # the bytes that were hashed, not a second read
        write_entry(entry, key, fitted)
    return fitted


def read_entry(entry: str, key: str, path: str) -> FittedRuleSet | None:
    """The fitted rule set in ``entry``, or None if it is missing, stale or unreadable."""
    with collector_paused(long_lived=True):
        return _read_entry(entry, key, path)


def _read_entry(entry: str, key: str, path: str) -> FittedRuleSet | None:
    try:
        if os.path.getsize(entry) > MAX_ENTRY_BYTES:
            return None
        with np.load(entry, allow_pickle=False) as archive:
            arrays = {name: archive[name] for name in archive.files}
        plain = json.loads(arrays.pop("plain").tobytes().decode("utf-8"))
        if plain.get("format") != CACHE_FORMAT or plain.get("key") != key:
            return None
        parts = {}
        for part, cls in _PARTS.items():
            prefix = part + "."
            mine = {k[len(prefix) :]: v for k, v in arrays.items() if k.startswith(prefix)}
            restore = restore_vectorizer if part == "vectorizer" else cls.from_fitted_state
            parts[part] = restore(plain[part], mine)
        text = arrays.pop("strings").tobytes().decode("utf-8")
        ends = arrays.pop("string_ends").tolist()
        strings = [text[a:b] for a, b in zip([0, *ends[:-1]], ends)]
        ruleset = model_codec.decode(plain["ruleset"], strings, path)
    except (OSError, ValueError, KeyError, TypeError, zipfile.BadZipFile, EOFError, model_codec.CodecError):
        return None
    with contextlib.suppress(OSError):
        os.utime(entry)  # recently used: kept longest
    return FittedRuleSet(ruleset, **parts)


def write_entry(entry: str, key: str, fitted: FittedRuleSet) -> bool:
    """Write ``fitted`` as ``entry`` atomically; False (and no cache) where the folder cannot be written."""
    data, strings = model_codec.encode(fitted.ruleset)
    plain = {"format": CACHE_FORMAT, "key": key, "ruleset": data}
    ends = np.cumsum([len(s) for s in strings], dtype=np.int64)  # in characters: the text is sliced decoded
    arrays = {"strings": np.frombuffer("".join(strings).encode("utf-8"), dtype=np.uint8), "string_ends": ends}
    for part in _PARTS:
        plain[part], mine = getattr(fitted, part).fitted_state()
        arrays.update({f"{part}.{k}": np.asarray(v) for k, v in mine.items()})
    arrays["plain"] = np.frombuffer(json.dumps(plain, separators=(",", ":")).encode("utf-8"), dtype=np.uint8)
    try:
        with atomic_writer(entry, binary=True) as fh:
            np.savez(fh, **arrays)
    except OSError:
        return False
    prune(os.path.dirname(entry))
    return True


def prune(folder: str, keep: int = MAX_ENTRIES) -> None:
    """Remove all but the ``keep`` most recently used entries."""
    with contextlib.suppress(OSError):
        entries = [os.path.join(folder, n) for n in os.listdir(folder) if n.endswith(".npz")]
        entries.sort(key=os.path.getmtime, reverse=True)
        for old in entries[keep:]:
            with contextlib.suppress(OSError):
                os.unlink(old)
