"""The curiosity plugin at run time: a trained MLP that predicts the customer's reaction and learns it online.

Thesis chapter 3 (Doering, *Data-driven Robot Behavior Learning for Natural
Human-Robot Interaction*, sections 3.4.2-3.4.3).  The rules are the
appropriateness learner: their candidates and probabilities.  The curiosity
learner predicts, from the customer's action h(t) and a candidate agent
action r(t), the customer's next action h(t+1); a candidate's *curiosity* is
the normalised entropy of the top-k predicted reactions (equation 3.4.2),
and the interpreter chooses by utility = (1 - beta) appropriateness + beta
curiosity (equation 3.4.3) among the rule's top-k candidates.  After each
customer turn the observed action is back-propagated with the previous
customer and agent actions as input, until the loss is below ``th`` or after
``l`` iterations (Algorithm 1): the robot comes to know this customer, and
grows less curious about what it has seen them do.

A plugin is two files, as the memory plugin: a YAML manifest a person can
read and safetensors weights beside it.  The forward pass and the online
updates run in numpy, so chatting does not import torch; the adapted
weights are part of the conversation's memory (a value: an update makes new
arrays and leaves the trained ones as they were), so a new conversation
starts from the trained weights.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from .blas_threads import one_blas_thread
from .errors import PluginError
from .plugins import ObservedTurn, Scorer, load_weights_file
from .rule_index import SILENCE, UNKNOWN
from .yamlsource import decode, read_yaml

MANIFEST_FORMAT = "cuecard-curiosity-plugin"
MANIFEST_VERSION = 1
LEAK = 0.01  # torch's LeakyReLU default, which training uses
START = "<start>"  # the customer input before the first turn
NOTHING = "<nothing>"  # the agent input when the agent did nothing the rule set knows (or nothing yet)


def reaction_classes(ruleset) -> tuple[str, ...]:
    """What the customer can do next, in the network's output order: the rule set's customer actions, then
    silence and an utterance like none of them."""
    return tuple(a.id for a in ruleset.actions_of("customer")) + (SILENCE, UNKNOWN)


def customer_key(turn: ObservedTurn) -> str:
    """The reaction class of an observed customer turn."""
    if turn.customer_text is None:
        return SILENCE
    return turn.customer_action if turn.customer_action is not None else UNKNOWN


def hidden_layer_names(n: int) -> list[str]:
    return [f"hidden{i}" for i in range(1, n + 1)]


# -- the manifest ---------------------------------------------------------------------


@dataclass(frozen=True)
class CuriosityManifest:
    """A curiosity plugin's manifest, validated."""

    path: str
    weights: str  # the weights file, relative to the manifest
    weights_sha256: str
    reactions: tuple[str, ...]  # output order: customer action ids, then <silence>, <unknown>
    agent_actions: tuple[str, ...]  # the agent inputs after <nothing>
    hidden: tuple[int, ...]
    beta: float
    k: int
    th: float
    l: int  # noqa: E741 - the thesis's name for the iteration limit
    learning_rate: float  # of the online updates
    data: dict  # the whole manifest as read, for display
    scope: str = "all"  # what an online update changes (see ``adapt``)
    min_probability: float = 0.0  # candidates below this rule probability are not explored (0: the thesis's top k)
    min_share: float = 0.0  # ... nor those below this share of the most appropriate candidate's probability

    @property
    def weights_path(self) -> str:
        return os.path.join(os.path.dirname(os.path.abspath(self.path)), self.weights)

    @property
    def customer_inputs(self) -> tuple[str, ...]:
        return (START, *self.reactions)

    @property
    def agent_inputs(self) -> tuple[str, ...]:
        return (NOTHING, *self.agent_actions)

    @property
    def n_inputs(self) -> int:
        return len(self.customer_inputs) + len(self.agent_inputs)


def read_manifest(path: str) -> CuriosityManifest:
    """Read and validate a curiosity plugin's manifest (YAML through the rule set's safe loader)."""
    try:
        with open(path, "rb") as fh:
            raw = fh.read()
    except OSError as exc:
        raise PluginError(f"cannot read curiosity plugin manifest {path}: {exc.strerror}") from None
    text, problems = decode(path, raw)
    if text is None:
        raise PluginError(f"curiosity plugin manifest {problems[0]}")
    doc = read_yaml(path, text)
    if doc.diagnostics:
        raise PluginError(f"curiosity plugin manifest {doc.diagnostics[0]}")
    data = doc.data

    def where(*keys) -> str:
        span = doc.span(keys) if data is not None else None
        line = f":{span.line}" if span is not None and span.line else ""
        return f"{path}{line}: field {'.'.join(str(k) for k in keys)}" if keys else f"{path}{line}: the manifest"

    def need(cond, keys, what):
        if not cond:
            raise PluginError(f"{where(*keys)} {what}")

    need(isinstance(data, dict), (), "must be a mapping (is this a curiosity plugin manifest?)")
    need(data.get("format") == MANIFEST_FORMAT, ("format",), f"must be {MANIFEST_FORMAT!r}")
    need(data.get("version") == MANIFEST_VERSION, ("version",), f"must be {MANIFEST_VERSION}")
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
    hidden = network.get("hidden")
    need(
        isinstance(hidden, list) and hidden and all(isinstance(n, int) and n > 0 for n in hidden),
        ("network", "hidden"),
        "must be a list of layer widths",
    )
    behaviour = data.get("curiosity")
    need(isinstance(behaviour, dict), ("curiosity",), "must be a mapping with beta, k, th, l and learning_rate")

    def number(key, low, high, integer=False):
        value = behaviour.get(key)
        ok = isinstance(value, int) if integer else isinstance(value, (int, float))
        need(
            ok and not isinstance(value, bool) and low <= value <= high,
            ("curiosity", key),
            f"must be in [{low}, {high}]",
        )
        return value

    reactions = strings("reactions")
    need(len(reactions) >= 2 and reactions[-2:] == (SILENCE, UNKNOWN), ("reactions",), f"must end {SILENCE}, {UNKNOWN}")
    return CuriosityManifest(
        path=path,
        weights=weights["file"],
        weights_sha256=weights["sha256"],
        reactions=reactions,
        agent_actions=strings("agent_actions"),
        hidden=tuple(hidden),
        beta=float(number("beta", 0, 1)),
        k=int(number("k", 2, 10_000, integer=True)),
        th=float(number("th", 0, 100)),
        l=int(number("l", 0, 10_000, integer=True)),
        learning_rate=float(number("learning_rate", 0, 100)),
        data=data,
        scope=_scope(behaviour.get("scope", "all"), where(*("curiosity", "scope"))),
        min_probability=float(number("min_probability", 0, 1)) if "min_probability" in behaviour else 0.0,
        min_share=float(number("min_share", 0, 1)) if "min_share" in behaviour else 0.0,
    )


def expected_shapes(manifest: CuriosityManifest) -> dict[str, tuple[int, ...]]:
    """Every tensor the weights file must hold, and its shape (torch's layout: out x in)."""
    shapes, width = {}, manifest.n_inputs
    for name, n in zip(hidden_layer_names(len(manifest.hidden)), manifest.hidden):
        shapes[f"{name}.weight"], shapes[f"{name}.bias"] = (n, width), (n,)
        width = n
    shapes["out.weight"], shapes["out.bias"] = (len(manifest.reactions), width), (len(manifest.reactions),)
    return shapes


def load_weights(manifest: CuriosityManifest) -> dict[str, np.ndarray]:
    """The weights, after checking their file's sha256 and every tensor's shape."""
    return load_weights_file(manifest, expected_shapes(manifest))


def check_actions(manifest: CuriosityManifest, ruleset) -> None:
    """Raise unless the plugin reads and predicts exactly the rule set's actions."""
    for role, mine, theirs in (
        ("customer", manifest.reactions, reaction_classes(ruleset)),
        ("agent", manifest.agent_actions, tuple(a.id for a in ruleset.actions_of("agent"))),
    ):
        if set(mine) == set(theirs):
            continue
        missing, extra = sorted(set(theirs) - set(mine)), sorted(set(mine) - set(theirs))
        parts = []
        if missing:
            parts.append(
                f"{len(missing)} {role} action(s) of the rule set it does not know, e.g. {', '.join(missing[:3])}"
            )
        if extra:
            parts.append(f"{len(extra)} the rule set no longer has, e.g. {', '.join(extra[:3])}")
        raise PluginError(
            f"{manifest.path}: the plugin's {role} actions no longer match the rule set's ({'; '.join(parts)}); "
            "retrain it with `cuecard train curiosity`"
        )


# -- the network, in numpy, with its online update ----------------------------------------


@dataclass(frozen=True)
class Layers:
    """The network's weights.  Never written to: an online update makes new arrays.

    ``first`` is the first layer stored by input, (inputs, units), the transpose of torch's (units, inputs): the
    input is two one-hots, so a forward pass reads two of its rows and an update writes two, each one contiguous
    run of memory instead of a column strided across the matrix.  ``hidden``: (weight, bias) of the layers after
    it; ``out``: the output layer's.
    """

    first: tuple[np.ndarray, np.ndarray]
    hidden: tuple[tuple[np.ndarray, np.ndarray], ...]
    out: tuple[np.ndarray, np.ndarray]

    @classmethod
    def from_tensors(cls, manifest: CuriosityManifest, tensors: dict[str, np.ndarray]) -> Layers:
        names = hidden_layer_names(len(manifest.hidden))
        first = _frozen(np.ascontiguousarray(tensors[f"{names[0]}.weight"].T), tensors[f"{names[0]}.bias"])
        hidden = tuple(_frozen(tensors[f"{name}.weight"], tensors[f"{name}.bias"]) for name in names[1:])
        return cls(first, hidden, _frozen(tensors["out.weight"], tensors["out.bias"]))


def _frozen(*arrays):
    for a in arrays:
        a.setflags(write=False)
    return arrays


def _leaky(x):
    return np.where(x > 0, x, LEAK * x)


def _softmax_rows(z):
    e = np.exp(z - z.max(axis=-1, keepdims=True))
    return e / e.sum(axis=-1, keepdims=True)


def forward(layers: Layers, customer: np.ndarray, agent: np.ndarray) -> np.ndarray:
    """Reaction probabilities for rows of (customer input index, agent input index), the agent's offset by the
    customer inputs already: the input is two one-hots, so the first layer is two of its rows."""
    w, b = layers.first
    z = _leaky(w[customer] + w[agent] + b)
    for w, b in layers.hidden:
        z = _leaky(z @ w.T + b)
    w, b = layers.out
    return _softmax_rows(z @ w.T + b)


SCOPES = ("all", "agent")


def _rank_one(dtype):
    """``ger(alpha, x, y, a=m.T)``: m += alpha * outer(y, x) in place, BLAS's rank-one update for the dtype.

    ``m -= rate * np.outer(y, x)`` makes two temporaries of the matrix's size; an online update makes
    three such updates per gradient step, and they were the larger part of its time.
    """
    from scipy.linalg import blas  # imported here: only a conversation that learns needs it

    return blas.sger if dtype == np.float32 else blas.dger


def adapt(
    layers: Layers, customer: int, agent: int, target: int, *, th: float, limit: int, rate: float, scope: str = "all"
):
    """Back-propagate one observed reaction (cross entropy, plain gradient descent) until the loss is below
    ``th`` or after ``limit`` updates.  ``scope``: "all" updates every layer (the thesis); "agent" only the
    first layer's row of the agent action (what this customer does after that action, and nothing else).
    Returns the new layers (the old ones untouched), the reaction's probability before and after, and the
    number of updates made."""
    with one_blas_thread():
        return _adapt(layers, customer, agent, target, th=th, limit=limit, rate=rate, scope=scope)


def _adapt(layers: Layers, customer: int, agent: int, target: int, *, th: float, limit: int, rate: float, scope: str):
    everything = scope == "all"
    first_w, first_b = layers.first
    hidden = list(layers.hidden)
    out_w, out_b = layers.out
    before = after = None
    updates = 0
    copied = False
    while True:
        # forward, keeping what the backward pass needs
        x = first_w[customer] + first_w[agent]
        x += first_b
        pre, acts = [x], [np.where(x > 0, x, LEAK * x)]
        for w, b in hidden:
            x = w @ acts[-1]
            x += b
            pre.append(x)
            acts.append(np.where(x > 0, x, LEAK * x))
        logits = out_w @ acts[-1]
        logits += out_b
        p = np.exp(logits - logits.max())
        p /= p.sum()
        after = float(p[target])
        if before is None:
            before = after
        if -np.log(max(after, 1e-12)) < th or updates >= limit:
            break
        if not copied:  # the trained weights are shared by every conversation: update copies
            first_w = first_w.copy()
            if everything:
                first_b = first_b.copy()
                hidden = [(w.copy(), b.copy()) for w, b in hidden]
                out_w, out_b = out_w.copy(), out_b.copy()
            ger = _rank_one(out_w.dtype)
            copied = True
        grad = p
        grad[target] -= 1.0  # d loss / d logits
        delta = out_w.T @ grad
        if everything:
            ger(-rate, acts[-1], grad, a=out_w.T, overwrite_a=True)
            out_b -= rate * grad
        for i in range(len(hidden), 0, -1):
            delta = np.where(pre[i] > 0, delta, LEAK * delta)
            w, b = hidden[i - 1]
            below = w.T @ delta
            if everything:
                ger(-rate, acts[i - 1], delta, a=w.T, overwrite_a=True)
                b -= rate * delta
            delta = below
        delta = np.where(pre[0] > 0, delta, LEAK * delta)
        step = rate * delta  # the input is two one-hots: only their two rows have a gradient
        first_w[agent] -= step
        if everything:
            first_w[customer] -= step
            first_b -= step
        updates += 1
    if copied:
        layers = Layers(
            _frozen(first_w, first_b),
            tuple(_frozen(w, b) for w, b in hidden),
            _frozen(out_w, out_b) if everything else layers.out,
        )
    return layers, before, after, updates


def normalised_entropy(probabilities: np.ndarray, k: int) -> np.ndarray:
    """Equation 3.4.2 per row: the entropy of the top-k probabilities, renormalised, over ln k."""
    k = min(k, probabilities.shape[-1])
    top = -np.sort(-probabilities, axis=-1)[..., :k]
    top = top / np.maximum(top.sum(axis=-1, keepdims=True), 1e-12)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = -np.where(top > 0, top * np.log(top), 0.0).sum(axis=-1)
    return h / np.log(k)


# -- the scorer ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Learned:
    """One online update: after the customer did ``before`` and the agent ``agent``, the customer did ``reaction``."""

    turn: int
    before: str  # the customer's previous action (START before the first turn)
    agent: str  # the agent action in between (NOTHING: none the rule set knows)
    reaction: str
    p_before: float  # the reaction's predicted probability before the update ...
    p_after: float  # ... and after it
    updates: int


@dataclass(frozen=True)
class CuriosityMemory:
    """A conversation's curiosity: the adapted weights, the customer's last action, what was learned."""

    layers: Layers
    customer: str  # the customer's last action, the input for the next prediction
    learned: tuple[Learned, ...] = ()


class CuriosityScorer(Scorer):
    """Kind ``curiosity-mlp``: a candidate's score is its curiosity, combined with the rules' probability as
    utility = (1 - beta) probability + beta curiosity over the rule's top ``k`` candidates.

    Options (the rule set's plugin entry): ``beta``, ``k``, ``th``, ``l``, ``learning_rate``, ``scope`` and
    ``min_probability`` override the manifest's; ``adapt: false`` switches the online learning off.
    """

    kind = "curiosity-mlp"
    combine = "utility"

    def __init__(
        self,
        beta=None,
        k=None,
        th=None,
        l=None,  # noqa: E741 - the thesis's name
        learning_rate=None,
        adapt=True,
        scope=None,
        min_probability=None,
        min_share=None,
    ):
        self.beta, self.k, self.th, self.l, self.learning_rate, self.adapt = beta, k, th, l, learning_rate, adapt
        self.scope, self.min_probability, self.min_share = scope, min_probability, min_share

    def fit(self, path: str | None, ruleset=None) -> CuriosityScorer:
        if path is None or ruleset is None:
            raise PluginError("the curiosity-mlp plugin needs its manifest file and the rule set it scores for")
        self.manifest_ = read_manifest(path)
        m = self.manifest_
        self.beta_ = _option("beta", self.beta, m.beta, 0.0, 1.0)
        self.top_k_ = int(_option("k", self.k, m.k, 2, 10_000))
        self.th_ = _option("th", self.th, m.th, 0.0, 100.0)
        self.limit_ = int(_option("l", self.l, m.l, 0, 10_000))
        self.rate_ = _option("learning_rate", self.learning_rate, m.learning_rate, 0.0, 100.0)
        self.min_probability_ = _option("min_probability", self.min_probability, m.min_probability, 0.0, 1.0)
        self.min_share_ = _option("min_share", self.min_share, m.min_share, 0.0, 1.0)
        self.scope_ = m.scope if self.scope is None else self.scope
        if self.scope_ not in SCOPES:
            raise PluginError(f"curiosity-mlp option scope must be one of {', '.join(SCOPES)}, not {self.scope_!r}")
        if not isinstance(self.adapt, bool):
            raise PluginError(f"curiosity-mlp option adapt must be true or false, not {self.adapt!r}")
        check_actions(m, ruleset)
        self.layers_ = Layers.from_tensors(m, load_weights(m))
        self.customer_index_ = {a: i for i, a in enumerate(m.customer_inputs)}
        offset = len(m.customer_inputs)
        self.agent_index_ = {a: offset + i for i, a in enumerate(m.agent_inputs)}
        self.reaction_index_ = {a: i for i, a in enumerate(m.reactions)}
        self.says_ = {a.id: a.says or "" for a in ruleset.actions}
        self.fitted_ = True
        return self

    def start(self) -> CuriosityMemory:
        self._check_fitted()
        return CuriosityMemory(self.layers_, START)

    def observe(self, memory: CuriosityMemory, turn: ObservedTurn) -> CuriosityMemory:
        reaction = customer_key(turn)
        agent = turn.previous_agent_action if turn.previous_agent_action in self.agent_index_ else NOTHING
        if not self.adapt:
            return CuriosityMemory(memory.layers, reaction, memory.learned)
        layers, p_before, p_after, updates = adapt(
            memory.layers,
            self.customer_index_[memory.customer],
            self.agent_index_[agent],
            self.reaction_index_[reaction],
            th=self.th_,
            limit=self.limit_,
            rate=self.rate_,
            scope=self.scope_,
        )
        learned = Learned(turn.turn, memory.customer, agent, reaction, p_before, p_after, updates)
        return CuriosityMemory(layers, reaction, memory.learned + (learned,))

    def predict(self, memory: CuriosityMemory, candidates) -> np.ndarray:
        """Reaction probabilities (candidates x reactions) to each candidate agent action, now."""
        self._check_fitted()
        c = self.customer_index_[memory.customer]
        agents = [self.agent_index_.get(a, self.agent_index_[NOTHING]) for a in candidates]
        return forward(memory.layers, np.full(len(agents), c), np.asarray(agents))

    def score(self, memory: CuriosityMemory, candidates) -> list[float]:
        if not candidates:
            return []
        return [float(v) for v in normalised_entropy(self.predict(memory, candidates), self.top_k_)]

    def reactions(self, memory: CuriosityMemory, candidates, top: int = 3) -> list[tuple[tuple[str, float], ...]]:
        """Per candidate, the most likely customer reactions by what they say, with their probabilities."""
        if not candidates:
            return []
        out = []
        for row in self.predict(memory, candidates):
            best = np.argsort(-row, kind="stable")[:top]
            out.append(tuple((self.says_of(self.manifest_.reactions[i]), float(row[i])) for i in best))
        return out

    def says_of(self, reaction: str) -> str:
        if reaction == SILENCE:
            return "(silence)"
        if reaction == UNKNOWN:
            return "(something unlike any action)"
        says = self.says_.get(reaction, reaction)
        return repr(says) if says else "(waits)"

    def explain(self, memory: CuriosityMemory, candidates) -> list[str]:
        """Per candidate, in words: the reactions it expects (Figure 3.11's layout)."""
        return [
            "reactions " + ", ".join(f"{says} {p:.2f}" for says, p in row) for row in self.reactions(memory, candidates)
        ]

    def describe(self, memory: CuriosityMemory) -> tuple[str, ...]:
        """For the trace: what this turn taught the plugin (``learned`` has the whole conversation)."""
        if not memory.learned:
            return ("has learned nothing about this customer yet",)
        n = len(memory.learned)
        return (f"learned {self.lesson(memory.learned[-1])}" + (f" ({n} reactions so far)" if n > 1 else ""),)

    def learned(self, memory: CuriosityMemory) -> tuple[str, ...]:
        """What the plugin has learned about this customer, one line per online update (``:curiosity``)."""
        if not memory.learned:
            return ("has learned nothing about this customer yet",)
        return tuple(f"turn {e.turn}: {self.lesson(e)}" for e in memory.learned)

    def lesson(self, e: Learned) -> str:
        if e.before == START:
            context = "at the start"
        else:
            agent = "no action of the rule set" if e.agent == NOTHING else self.says_of(e.agent)
            context = f"after {self.says_of(e.before)} and {agent}"
        updates = f"{e.updates} update{'s' if e.updates != 1 else ''}"
        return (
            f"{context}, the customer did {self.says_of(e.reaction)} (p {e.p_before:.2f} -> {e.p_after:.2f}, {updates})"
        )


def _scope(value, where: str) -> str:
    if value not in SCOPES:
        raise PluginError(f"{where} must be one of {', '.join(SCOPES)}")
    return value


def _option(name, given, default, low, high) -> float:
    value = default if given is None else given
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not low <= value <= high:
        raise PluginError(f"curiosity-mlp option {name} must be a number in [{low}, {high}], not {value!r}")
    return float(value)
