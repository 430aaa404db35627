"""The memory plugin at run time: a trained GRU (or the no-memory perceptron) that rescores a rule's candidates.

A plugin is two files: a YAML *manifest* a person can read (what it was
trained against, its action ids in output order, vocabularies,
hyperparameters, validation metrics, and what its GRU units remember) and
the *weights* beside it in safetensors (no pickle).  The rule set names the
manifest with its sha256; the manifest names the weights with theirs.
Loading checks both, the tensor shapes against the manifest, and the action
ids against the rule set: any mismatch is a :class:`PluginError` naming the
file and the field.

The network is the thesis's (Doering, *Data-driven Robot Behavior Learning
for Natural Human-Robot Interaction*, section 2.5): per customer turn the
input is a binary bag of words of the agent's previous action and of the
customer's utterance (one vocabulary per role) with one-hot locations; three
dense leaky-ReLU layers; a GRU; a softmax over the rule set's agent actions.
The forward pass runs in numpy, so chatting with a plugin does not import
torch.  The agent's previous action is read as the words of what the action
says (its typical utterance): that is what the robot says when the rules
choose it, and all a recorded or overridden agent turn is once placed.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from .errors import PluginError
from .plugins import ObservedTurn, Scorer, load_weights_file
from .text import tokens
from .yamlsource import decode, read_yaml

MANIFEST_FORMAT = "cuecard-memory-plugin"
MANIFEST_VERSION = 1
ARCHITECTURES = ("gru", "perceptron")
LEAK = 0.01  # torch's LeakyReLU default, which training uses
GATE_BAR = 0.1  # a gate value within this of 0 or 1 counts as binary (Table 2.6)
GATE_STATES = ("preserve", "augment", "overwrite")


def dense_layer_names(n: int) -> list[str]:
    return [f"dense{i}" for i in range(1, n + 1)]


# -- the manifest ---------------------------------------------------------------------


@dataclass(frozen=True)
class UnitAnnotation:
    """What one GRU unit remembers (thesis section 2.7), as the manifest writes it."""

    label: str  # the memory label (a customer type in the camera shop)
    unit: int
    mi_bits: float
    on: float  # the unit's mean activation while the label is set
    off: float  # ... and while it is not
    threshold: float  # the unit reads as holding the label above (or below, ``above`` False) this activation
    above: bool
    balanced_accuracy: float  # how well that reading told set from unset turns in training
    set_by: tuple[tuple[str, str], ...] = ()  # (customer action id, its typical utterance) that set it

    RELIABLE = 0.7  # below this balanced accuracy the unit's reading is not claimed as a memory

    def holds(self, activation: float) -> bool:
        """Whether the unit, at this activation, reads as holding its label (and the reading is reliable)."""
        if self.balanced_accuracy < self.RELIABLE:
            return False
        return activation > self.threshold if self.above else activation <= self.threshold


@dataclass(frozen=True)
class MemoryManifest:
    """A memory plugin's manifest, validated."""

    path: str
    architecture: str
    weights: str  # the weights file, relative to the manifest
    weights_sha256: str
    actions: tuple[str, ...]  # agent action ids in output order
    customer_vocabulary: tuple[str, ...]
    agent_vocabulary: tuple[str, ...]
    locations: tuple[str, ...]
    dense: tuple[int, ...]
    gru_units: int
    annotations: tuple[UnitAnnotation, ...]
    data: dict  # the whole manifest as read, for display
    # the rule set's customer actions, when the matched one is an input too (``inputs: words+action``)
    customer_actions: tuple[str, ...] = ()

    @property
    def weights_path(self) -> str:
        return os.path.join(os.path.dirname(os.path.abspath(self.path)), self.weights)

    @property
    def n_inputs(self) -> int:
        customer = len(self.customer_vocabulary) + len(self.locations) + len(self.customer_actions)
        if self.architecture == "perceptron":
            return customer
        return customer + len(self.agent_vocabulary) + len(self.locations)


def read_manifest(path: str) -> MemoryManifest:
    """Read and validate a memory plugin's manifest (YAML through the rule set's safe loader)."""
    try:
        with open(path, "rb") as fh:
            raw = fh.read()
    except OSError as exc:
        raise PluginError(f"cannot read memory plugin manifest {path}: {exc.strerror}") from None
    text, problems = decode(path, raw)
    if text is None:
        raise PluginError(f"memory plugin manifest {problems[0]}")
    doc = read_yaml(path, text)
    if doc.diagnostics:
        raise PluginError(f"memory plugin manifest {doc.diagnostics[0]}")
    data = doc.data

    def where(*keys) -> str:
        span = doc.span(keys) if data is not None else None
        line = f":{span.line}" if span is not None and span.line else ""
        return f"{path}{line}: field {'.'.join(str(k) for k in keys)}" if keys else f"{path}{line}: the manifest"

    def need(cond, keys, what):
        if not cond:
            raise PluginError(f"{where(*keys)} {what}")

    need(isinstance(data, dict), (), "must be a mapping (is this a memory plugin manifest?)")
    need(data.get("format") == MANIFEST_FORMAT, ("format",), f"must be {MANIFEST_FORMAT!r}")
    need(data.get("version") == MANIFEST_VERSION, ("version",), f"must be {MANIFEST_VERSION}")
    need(data.get("architecture") in ARCHITECTURES, ("architecture",), f"must be one of {', '.join(ARCHITECTURES)}")
    weights = data.get("weights")
    need(isinstance(weights, dict), ("weights",), "must be a mapping with file and sha256")
    need(isinstance(weights.get("file"), str), ("weights", "file"), "must be a file name")
    need(isinstance(weights.get("sha256"), str), ("weights", "sha256"), "must be a sha256")

    def strings(key):
        value = data.get(key)
        need(isinstance(value, list) and all(isinstance(v, str) for v in value), (key,), "must be a list of strings")
        return tuple(value)

    network = data.get("network")
    need(isinstance(network, dict), ("network",), "must be a mapping")
    dense = network.get("dense")
    need(
        isinstance(dense, list) and dense and all(isinstance(n, int) and n > 0 for n in dense),
        ("network", "dense"),
        "must be a list of layer widths",
    )
    units = network.get("gru_units", 0)
    need(isinstance(units, int) and units >= 0, ("network", "gru_units"), "must be a whole number")
    annotations = []
    for i, entry in enumerate(data.get("annotations") or []):
        need(isinstance(entry, dict), ("annotations", i), "must be a mapping")
        try:
            holds = entry["holds_when"]
            above = "above" in holds
            annotations.append(
                UnitAnnotation(
                    label=str(entry["label"]),
                    unit=int(entry["unit"]),
                    mi_bits=float(entry["mi_bits"]),
                    on=float(entry["activation"]["set"]),
                    off=float(entry["activation"]["unset"]),
                    threshold=float(holds["above"] if above else holds["below"]),
                    above=above,
                    balanced_accuracy=float(holds["balanced_accuracy"]),
                    set_by=tuple((str(s["action"]), str(s["says"])) for s in entry.get("set_by") or ()),
                )
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise PluginError(f"{where('annotations', i)} is malformed ({exc!s})") from None
        need(0 <= annotations[-1].unit < units, ("annotations", i, "unit"), f"must be a GRU unit below {units}")
    return MemoryManifest(
        path=path,
        architecture=data["architecture"],
        weights=weights["file"],
        weights_sha256=weights["sha256"],
        actions=strings("actions"),
        customer_vocabulary=strings("customer_vocabulary"),
        agent_vocabulary=strings("agent_vocabulary"),
        locations=strings("locations"),
        dense=tuple(dense),
        gru_units=units,
        annotations=tuple(annotations),
        data=data,
        customer_actions=strings("customer_actions") if "customer_actions" in data else (),
    )


def expected_shapes(manifest: MemoryManifest) -> dict[str, tuple[int, ...]]:
    """Every tensor the weights file must hold, and its shape (torch's layout: out x in)."""
    shapes = {}
    width = manifest.n_inputs
    for name, n in zip(dense_layer_names(len(manifest.dense)), manifest.dense):
        shapes[f"{name}.weight"], shapes[f"{name}.bias"] = (n, width), (n,)
        width = n
    if manifest.architecture == "gru":
        h = manifest.gru_units
        shapes.update(
            {
                "gru.weight_ih_l0": (3 * h, width),
                "gru.weight_hh_l0": (3 * h, h),
                "gru.bias_ih_l0": (3 * h,),
                "gru.bias_hh_l0": (3 * h,),
            }
        )
        width = h
    shapes["out.weight"], shapes["out.bias"] = (len(manifest.actions), width), (len(manifest.actions),)
    return shapes


def load_weights(manifest: MemoryManifest) -> dict[str, np.ndarray]:
    """The weights, after checking their file's sha256 and every tensor's shape."""
    return load_weights_file(manifest, expected_shapes(manifest))


def check_actions(manifest: MemoryManifest, ruleset) -> None:
    """Raise unless the plugin's output actions are exactly the rule set's agent actions (and the customer actions
    it reads, where it reads them, the rule set's customer actions)."""
    if manifest.customer_actions:
        heard = {a.id for a in ruleset.actions_of("customer")}
        if set(manifest.customer_actions) != heard:
            gone = sorted(set(manifest.customer_actions) ^ heard)
            raise PluginError(
                f"{manifest.path}: the customer actions the plugin reads no longer match the rule set's "
                f"({len(gone)} differ, e.g. {', '.join(gone[:3])}); retrain it with `cuecard train memory`"
            )
    mine = set(manifest.actions)
    theirs = {a.id for a in ruleset.actions_of("agent")}
    if mine == theirs:
        return
    missing, extra = sorted(theirs - mine), sorted(mine - theirs)
    parts = []
    if missing:
        parts.append(f"{len(missing)} agent action(s) of the rule set it cannot score, e.g. {', '.join(missing[:3])}")
    if extra:
        parts.append(f"{len(extra)} action(s) the rule set no longer has, e.g. {', '.join(extra[:3])}")
    raise PluginError(
        f"{manifest.path}: the plugin's actions no longer match the rule set's ({'; '.join(parts)}); "
        "retrain it with `cuecard train memory`"
    )


# -- the input --------------------------------------------------------------------------


class MemoryInputs:
    """One customer turn as the network's input vector (section 2.5.2)."""

    def __init__(self, manifest: MemoryManifest, ruleset):
        self.architecture = manifest.architecture
        self.customer_index = {w: i for i, w in enumerate(manifest.customer_vocabulary)}
        self.agent_index = {w: i for i, w in enumerate(manifest.agent_vocabulary)}
        self.location_index = {loc: i for i, loc in enumerate(manifest.locations)}
        self.heard_index = {a: i for i, a in enumerate(manifest.customer_actions)}
        self.n_customer = len(self.customer_index) + len(self.location_index) + len(self.heard_index)
        self.n = manifest.n_inputs
        self._agent = {}
        for action in ruleset.actions_of("agent"):
            self._agent[action.id] = (action.says or "", action.location)

    def agent_part(self, action_id: str | None) -> tuple[str, str | None]:
        return self._agent.get(action_id, ("", None)) if action_id else ("", None)

    def vector(
        self,
        previous_agent_action: str | None,
        customer_text: str | None,
        location: str | None,
        customer_action: str | None = None,
    ) -> np.ndarray:
        """``customer_action``: the rule set's match of the utterance (None: silence or unknown); read only by a
        network trained with ``inputs: words+action``."""
        says, agent_location = self.agent_part(previous_agent_action)
        return self.encode(customer_text, location, says, agent_location, customer_action)

    def encode(self, customer_text, customer_location, agent_text, agent_location, customer_action=None) -> np.ndarray:
        """From words and locations (training uses this with the placed agent action's words)."""
        x = np.zeros(self.n, dtype=np.float32)
        self._fill(x, 0, self.customer_index, customer_text, customer_location)
        heard = self.heard_index.get(customer_action)
        if heard is not None:
            x[len(self.customer_index) + len(self.location_index) + heard] = 1.0
        if self.architecture == "gru":
            self._fill(x, self.n_customer, self.agent_index, agent_text, agent_location)
        return x

    def _fill(self, x, offset, vocabulary, text, location):
        for word in tokens(text or ""):
            i = vocabulary.get(word)
            if i is not None:
                x[offset + i] = 1.0
        if location is not None and location in self.location_index:
            x[offset + len(vocabulary) + self.location_index[location]] = 1.0


# -- the network, in numpy --------------------------------------------------------------


def _sigmoid(x):
    return 0.5 * (1.0 + np.tanh(0.5 * x))  # the logistic function, without overflow


@dataclass(frozen=True)
class GruStep:
    """One step's output: the new state and the gates, in the thesis's convention."""

    h: np.ndarray
    update: np.ndarray  # z_t of equation 2.5.1: 1 takes the candidate state (torch's gate is 1 - this)
    reset: np.ndarray  # r_t of equation 2.5.2
    logits: np.ndarray


class MemoryNetwork:
    """The forward pass of the trained network, one turn at a time (torch's GRU equations)."""

    def __init__(self, manifest: MemoryManifest, weights: dict[str, np.ndarray]):
        self.dense = [
            (weights[f"{name}.weight"], weights[f"{name}.bias"]) for name in dense_layer_names(len(manifest.dense))
        ]
        self.recurrent = manifest.architecture == "gru"
        self.units = manifest.gru_units
        if self.recurrent:
            self.w_ih, self.w_hh = weights["gru.weight_ih_l0"], weights["gru.weight_hh_l0"]
            self.b_ih, self.b_hh = weights["gru.bias_ih_l0"], weights["gru.bias_hh_l0"]
        self.w_out, self.b_out = weights["out.weight"], weights["out.bias"]

    def encode(self, x: np.ndarray) -> np.ndarray:
        for w, b in self.dense:
            x = w @ x + b
            x = np.where(x > 0, x, LEAK * x)
        return x

    def step(self, h: np.ndarray, x: np.ndarray) -> GruStep:
        e = self.encode(x)
        if not self.recurrent:
            return GruStep(h, h, h, self.w_out @ e + self.b_out)
        n = self.units
        gi = self.w_ih @ e + self.b_ih
        gh = self.w_hh @ h + self.b_hh
        r = _sigmoid(gi[:n] + gh[:n])
        z = _sigmoid(gi[n : 2 * n] + gh[n : 2 * n])
        candidate = np.tanh(gi[2 * n :] + r * gh[2 * n :])
        new = (1.0 - z) * candidate + z * h
        return GruStep(new, 1.0 - z, r, self.w_out @ new + self.b_out)


def gate_state(update: float, reset: float) -> str:
    """Table 2.6: update 0 preserves; update 1 with reset 1 augments, with reset 0 overwrites."""
    if update < 0.5:
        return "preserve"
    return "augment" if reset >= 0.5 else "overwrite"


def softmax(logits: np.ndarray) -> np.ndarray:
    e = np.exp(logits - logits.max())
    return e / e.sum()


# -- the scorer ---------------------------------------------------------------------------


@dataclass(frozen=True)
class UnitMemory:
    """What one annotated unit holds in a conversation: since when, and what the gates did this turn."""

    holds: bool
    gates: str  # preserve | augment | overwrite (this turn)
    since: tuple[tuple[int, str], ...] = ()  # (turn, what the customer said) that set it, since its last overwrite


@dataclass(frozen=True)
class Memory:
    """A conversation's memory: the GRU state, this turn's action probabilities, the annotated units."""

    h: np.ndarray
    probabilities: np.ndarray | None
    units: tuple[UnitMemory, ...]
    turn: int = 0


class MemoryScorer(Scorer):
    """Kind ``memory-gru``: rescore candidates by the trained network's probability of each.

    A candidate's score is its probability divided by the highest of the
    candidates' (so the best-liked candidate scores 1 and the rule's
    probabilities decide among equals); an action the network never learned
    to say scores ``floor``.
    """

    kind = "memory-gru"

    def __init__(self, floor: float = 1e-3):
        self.floor = floor

    def fit(self, path: str | None, ruleset=None) -> MemoryScorer:
        if not 0.0 <= float(self.floor) <= 1.0:
            raise PluginError(f"memory-gru option floor must be in [0, 1], not {self.floor!r}")
        if path is None or ruleset is None:
            raise PluginError("the memory-gru plugin needs its manifest file and the rule set it scores for")
        self.manifest_ = read_manifest(path)
        self.weights_ = load_weights(self.manifest_)
        check_actions(self.manifest_, ruleset)
        self.network_ = MemoryNetwork(self.manifest_, self.weights_)
        self.inputs_ = MemoryInputs(self.manifest_, ruleset)
        self.index_ = {a: i for i, a in enumerate(self.manifest_.actions)}
        self.fitted_ = True
        return self

    def start(self) -> Memory:
        self._check_fitted()
        h = np.zeros(self.manifest_.gru_units, dtype=np.float32)
        h.setflags(write=False)
        units = tuple(UnitMemory(a.holds(0.0), "preserve") for a in self.manifest_.annotations)
        return Memory(h, None, units)

    def observe(self, memory: Memory, turn: ObservedTurn) -> Memory:
        x = self.inputs_.vector(turn.previous_agent_action, turn.customer_text, turn.location, turn.customer_action)
        step = self.network_.step(memory.h, x)
        h = step.h.astype(np.float32)
        h.setflags(write=False)
        units = []
        said = "(silence)" if turn.customer_text is None else repr(turn.customer_text)
        for note, before in zip(self.manifest_.annotations, memory.units):
            i = note.unit
            gates = gate_state(float(step.update[i]), float(step.reset[i])) if self.network_.recurrent else "overwrite"
            holds = note.holds(float(h[i]))
            if not holds:
                since = ()
            elif gates == "preserve" and before.holds:
                since = before.since
            elif gates == "augment" and before.holds:
                since = before.since + ((turn.turn, said),)
            else:
                since = ((turn.turn, said),)
            units.append(UnitMemory(holds, gates, since))
        probabilities = softmax(step.logits)
        probabilities.setflags(write=False)
        return Memory(h, probabilities, tuple(units), turn.turn)

    def score(self, memory: Memory, candidates) -> list[float]:
        self._check_fitted()
        if memory.probabilities is None:
            return [1.0] * len(candidates)
        p = [float(memory.probabilities[self.index_[c]]) if c in self.index_ else 0.0 for c in candidates]
        best = max(p, default=0.0)
        return [max(float(self.floor), v / best) if best > 0 else 1.0 for v in p]

    def describe(self, memory: Memory) -> tuple[str, ...]:
        """What the annotated units hold, in words, and what each unit's gates did this turn."""
        lines = []
        for note, unit in zip(self.manifest_.annotations, memory.units):
            if unit.holds and unit.since:
                events = " and ".join(f"{said} at turn {t}" for t, said in unit.since)
                lines.append(f"remembers {note.label}: the customer said {events}")
        if not self.manifest_.annotations:
            return tuple(lines)
        if not lines:
            lines.append("remembers none of " + ", ".join(sorted({n.label for n in self.manifest_.annotations})))
        past = {"preserve": "kept", "augment": "added to", "overwrite": "overwrote"}
        lines.append(
            "units: "
            + "; ".join(
                f"{note.unit} {note.label} h={float(memory.h[note.unit]):+.2f} {past[unit.gates]}"
                for note, unit in zip(self.manifest_.annotations, memory.units)
            )
        )
        return tuple(lines)
