"""Scoring plugins: rescore the candidate agent actions a rule allows.

The contract, one for every scorer, stateless or not (docs/runtime.md, "Scoring plugins"):

- ``fit(path, ruleset)`` loads the plugin's file (already checked against the
  rule set's ``sha256``) and checks it against the rule set; it returns
  ``self``.  As in scikit-learn, ``__init__`` only stores keyword parameters
  (the rule set's ``options``), fitted attributes end in ``_``, and using an
  unfitted scorer raises a clear error.
- ``start()`` is the scorer's memory at the start of a conversation.
- ``observe(memory, turn)`` is that memory after one more customer turn
  (:class:`ObservedTurn`: what the agent did before it, what the customer
  said and did, where): called once per turn, before scoring, so a scorer
  never recomputes the history.  A memory is a value: ``observe`` returns a
  new one and leaves the old one as it was, so the interpreter's step stays
  pure and one fitted scorer serves any number of conversations.
- ``score(memory, candidates)``: one number in [0, 1] per candidate agent
  action id.
- ``describe(memory)``: what the scorer remembers, in words, for the trace.
- ``explain(memory, candidates)``: optional, one line per candidate, in words
  (why it scored so), for ``:why``; computed only when asked for.

How a score counts is the class's ``combine``: ``"product"`` (the default)
multiplies the candidate's probability by the score raised to the plugin's
``weight``; ``"utility"`` (the curiosity learner, thesis equation 3.4.3)
keeps the ``top_k_`` candidates that score best so far and gives each
``(1 - beta_) x its score so far + beta_ x the plugin's score``.

A rule set names its plugins by ``kind``; :func:`get_scorer` finds the class
in the built-in registry, then among the ``cuecard.scorers`` entry points, and
fails with the list of known kinds.  The plugin file is checked against its
``sha256`` before the scorer sees it.
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from importlib import import_module
from importlib.metadata import entry_points

from .errors import PluginError

ENTRY_POINT_GROUP = "cuecard.scorers"


@dataclass(frozen=True)
class ObservedTurn:
    """What a scorer sees of one customer turn, before the agent replies to it.

    ``previous_agent_action``: what the agent did last (its reply to the turn
    before, or what an operator made it do instead), None at the start or
    after something that is no action of the rule set.
    """

    turn: int
    previous_agent_action: str | None
    customer_text: str | None  # None: a yield (silence)
    customer_action: str | None  # None: silence or not understood
    location: str | None
    topic: str | None


class Scorer:
    """Base class; see the module's docstring for the contract.

    A stateless scorer implements ``fit`` and ``score`` and inherits the rest.
    """

    kind = "scorer"
    combine = "product"  # or "utility": see the module's docstring

    def fit(self, path: str | None, ruleset=None) -> Scorer:  # pragma: no cover - interface
        raise NotImplementedError

    def start(self):
        """The memory a conversation starts with."""
        self._check_fitted()
        return None

    def observe(self, memory, turn: ObservedTurn):
        """The memory after ``turn``; ``memory`` itself is not changed."""
        return memory

    def score(self, memory, candidates: tuple[str, ...]) -> list[float]:  # pragma: no cover - interface
        raise NotImplementedError

    def describe(self, memory) -> tuple[str, ...]:
        """What the scorer remembers now, one line each, in words."""
        return ()

    def explain(self, memory, candidates: tuple[str, ...]) -> list[str]:
        """One line per candidate saying why it scored so ("" for nothing to say)."""
        return [""] * len(candidates)

    def _check_fitted(self) -> None:
        if not getattr(self, "fitted_", False):
            raise PluginError(f"{type(self).__name__} is not fitted; call fit() first")


class ConstantScorer(Scorer):
    """Gives every candidate the same score, or a fixed score per action id.

    The test double for the plugin interface: ``ConstantScorer(scores={"a": 0.9})``.
    It remembers how many turns it has seen, which the tests use to prove that
    conversations do not share a memory.
    """

    kind = "constant"

    def __init__(self, value: float = 1.0, scores: dict | None = None):
        self.value = value
        self.scores = scores

    def fit(self, path: str | None = None, ruleset=None) -> ConstantScorer:
        if not 0.0 <= float(self.value) <= 1.0:
            raise PluginError(f"constant scorer value must be in [0, 1], not {self.value!r}")
        self.scores_ = {str(k): float(v) for k, v in (self.scores or {}).items()}
        for action_id, score in self.scores_.items():
            if not 0.0 <= score <= 1.0:
                raise PluginError(f"constant scorer score for {action_id!r} must be in [0, 1], not {score!r}")
        self.fitted_ = True
        return self

    def start(self) -> int:
        self._check_fitted()
        return 0

    def observe(self, memory: int, turn: ObservedTurn) -> int:
        return memory + 1

    def score(self, memory, candidates) -> list[float]:
        self._check_fitted()
        return [self.scores_.get(c, float(self.value)) for c in candidates]

    def describe(self, memory) -> tuple[str, ...]:
        return (f"has seen {memory} turn{'s' if memory != 1 else ''} of this conversation",)


BUILTIN_SCORERS: dict[str, type[Scorer]] = {ConstantScorer.kind: ConstantScorer}
# built in, imported on first use (their module imports this one)
_BUILTIN_MODULES = {
    "memory-gru": ("cuecard.runtime.memory_plugin", "MemoryScorer"),
    "curiosity-mlp": ("cuecard.runtime.curiosity_plugin", "CuriosityScorer"),
}


def known_kinds() -> list[str]:
    names = set(BUILTIN_SCORERS) | set(_BUILTIN_MODULES)
    names.update(ep.name for ep in entry_points(group=ENTRY_POINT_GROUP))
    return sorted(names)


def get_scorer(kind: str) -> type[Scorer]:
    """The scorer class registered under ``kind``."""
    if kind in BUILTIN_SCORERS:
        return BUILTIN_SCORERS[kind]
    if kind in _BUILTIN_MODULES:
        module, name = _BUILTIN_MODULES[kind]
        return getattr(import_module(module), name)
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        if ep.name == kind:
            cls = ep.load()
            if not (isinstance(cls, type) and issubclass(cls, Scorer)):
                raise PluginError(
                    f"plugin kind {kind!r} (entry point {ep.value}) is not a cuecard.Scorer subclass; "
                    "see docs/runtime.md, 'Scoring plugins', for the contract"
                )
            return cls
    raise PluginError(f"unknown plugin kind {kind!r}; known kinds: {', '.join(known_kinds())}")


def sha256_of(path: str) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def load_weights_file(manifest, shapes: dict) -> dict:
    """A plugin's safetensors weights as float32 numpy arrays, after checking the file's sha256 against the
    manifest's (``manifest.path``, ``.weights``, ``.weights_path``, ``.weights_sha256``) and every tensor's shape
    against ``shapes``; any mismatch is a :class:`PluginError` naming the file."""
    import numpy as np

    path = manifest.weights_path
    if not os.path.isfile(path):
        raise PluginError(f"{manifest.path}: weights file {manifest.weights!r} not found (looked at {path})")
    actual = sha256_of(path)
    if actual != manifest.weights_sha256:
        raise PluginError(
            f"{manifest.path}: weights file {manifest.weights!r} fails its checksum: sha256 is {actual}, "
            f"the manifest says {manifest.weights_sha256}"
        )
    from safetensors import SafetensorError
    from safetensors.numpy import load_file

    try:
        tensors = load_file(path)
    except (SafetensorError, OSError, ValueError) as exc:
        raise PluginError(f"{path}: not a readable safetensors file ({exc})") from None
    for name, shape in shapes.items():
        if name not in tensors:
            raise PluginError(f"{path}: tensor {name!r} is missing")
        if tuple(tensors[name].shape) != shape:
            raise PluginError(
                f"{path}: tensor {name!r} has shape {tuple(tensors[name].shape)}, the manifest implies {shape}"
            )
    return {k: v.astype(np.float32) for k, v in tensors.items()}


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
        scorer = cls(**dict(plugin.options)).fit(path, ruleset)
        out.append((plugin, scorer))
    return out
