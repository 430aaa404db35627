"""Scoring plugins: rescore the candidate agent actions a rule allows.

A scorer follows the scikit-learn estimator contract: ``__init__`` only stores
keyword parameters, ``fit`` validates them and returns ``self``, fitted
attributes end in ``_``, and scoring an unfitted scorer raises a clear error.

A rule set names its plugins by ``kind``; :func:`get_scorer` finds the class
in the built-in registry, then among the ``cuecard.scorers`` entry points, and
fails with the list of known kinds.  The plugin file is checked against its
``sha256`` before the scorer sees it.  (The trained memory-GRU and curiosity
plugins are separate issues; the registry holds only the constant scorer,
which is the test double.)
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from importlib.metadata import entry_points

from .errors import PluginError

ENTRY_POINT_GROUP = "cuecard.scorers"


@dataclass(frozen=True)
class TurnRecord:
    """What a scorer sees of one past turn."""

    customer_text: str | None
    customer_action: str | None
    topic: str | None
    agent_action: str | None
    location: str | None = None


class Scorer:
    """Base class.  Subclasses implement ``fit(path)`` and ``score(history, candidates)``.

    ``score`` returns one number in [0, 1] per candidate agent action id.
    """

    kind = "scorer"

    def fit(self, path: str | None) -> Scorer:  # pragma: no cover - interface
        raise NotImplementedError

    def score(self, history: tuple[TurnRecord, ...], candidates: tuple[str, ...]) -> list[float]:  # pragma: no cover
        raise NotImplementedError

    def _check_fitted(self) -> None:
        if not getattr(self, "fitted_", False):
            raise PluginError(f"{type(self).__name__} is not fitted; call fit() first")


class ConstantScorer(Scorer):
    """Gives every candidate the same score, or a fixed score per action id.

    The test double for the plugin interface: ``ConstantScorer(scores={"a": 0.9})``.
    """

    kind = "constant"

    def __init__(self, value: float = 1.0, scores: dict | None = None):
        self.value = value
        self.scores = scores

    def fit(self, path: str | None = None) -> ConstantScorer:
        if not 0.0 <= float(self.value) <= 1.0:
            raise PluginError(f"constant scorer value must be in [0, 1], not {self.value!r}")
        self.scores_ = {str(k): float(v) for k, v in (self.scores or {}).items()}
        for action_id, score in self.scores_.items():
            if not 0.0 <= score <= 1.0:
                raise PluginError(f"constant scorer score for {action_id!r} must be in [0, 1], not {score!r}")
        self.fitted_ = True
        return self

    def score(self, history, candidates) -> list[float]:
        self._check_fitted()
        return [self.scores_.get(c, float(self.value)) for c in candidates]


BUILTIN_SCORERS: dict[str, type[Scorer]] = {ConstantScorer.kind: ConstantScorer}


def known_kinds() -> list[str]:
    names = set(BUILTIN_SCORERS)
    names.update(ep.name for ep in entry_points(group=ENTRY_POINT_GROUP))
    return sorted(names)


def get_scorer(kind: str) -> type[Scorer]:
    """The scorer class registered under ``kind``."""
    if kind in BUILTIN_SCORERS:
        return BUILTIN_SCORERS[kind]
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        if ep.name == kind:
            return ep.load()
    raise PluginError(f"unknown plugin kind {kind!r}; known kinds: {', '.join(known_kinds())}")


def sha256_of(path: str) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def plugin_path(plugin, ruleset_path: str | None) -> str:
    """A plugin's file, resolved relative to its rule set."""
    base = os.path.dirname(os.path.abspath(ruleset_path)) if ruleset_path else os.getcwd()
    return os.path.normpath(os.path.join(base, plugin.path))


def verify_plugin_file(plugin, ruleset_path: str | None) -> str:
    """The resolved path of a plugin's file; raise if missing or its checksum differs."""
    path = plugin_path(plugin, ruleset_path)
    if not os.path.isfile(path):
        raise PluginError(f"plugin file {plugin.path!r} not found (looked at {path})")
    if plugin.sha256 is not None:
        actual = sha256_of(path)
        if actual != plugin.sha256:
            raise PluginError(
                f"plugin file {plugin.path!r} fails its checksum: sha256 is {actual}, the rule set says {plugin.sha256}"
            )
    return path


def load_scorers(ruleset) -> list[tuple[object, Scorer]]:
    """Instantiate and fit every plugin a rule set names, after checking its file."""
    out = []
    for plugin in ruleset.plugins:
        cls = get_scorer(plugin.kind)
        path = verify_plugin_file(plugin, ruleset.path)
        scorer = cls(**dict(plugin.options)).fit(path)
        out.append((plugin, scorer))
    return out
