"""Fit the memory network (thesis section 2.6.2): inverse-frequency weighted cross entropy, Adam, early stopping.

The thesis trained an 800-unit network for 200 epochs.  cuecard's defaults
are sized for two CPU cores: narrower layers, and training that stops when
the validation accuracy (on a held-out tenth of the training interactions)
has not improved for ``patience`` epochs, keeping the best weights.
Everything random is drawn from ``seed``: the same data and seed give the
same weights.

Two departures from the thesis, each a parameter, because with the
thesis's recipe the GRU's state did not hold the customer's type at all.
Measured while developing it with one-off scripts, on a simulated camera
shop (seed 0; 1,500 training and 500 held-out interactions, a compile with
50 plugin alternatives), the thesis's recipe (a weight
row per action, one loss, learning rate 0.001) left the type as readable
from the GRU's state by a linear probe on held-out turns as by chance (12%
against 13%) and the GRU alone right on 7% of the memory-dependent turns:

- ``readout="words"``: an action's output weights are made from the words it
  says (:class:`~.network.WordsReadout`), so "... which makes it suitable
  for travel" is learnt once for every feature and camera: GRU right on
  memory-dependent turns 7% -> 11%, overall 67% -> 75%; probe still 15%.
- ``recall``: a second loss, predicting from the state which customer words
  have been said so far in the interaction (presence weighted like absence,
  so "travel" counts as much as "the").  The answer loss gives a
  memory-setting statement a gradient only through the rare answers that
  need it; this gives it one every turn after.  With the words read-out,
  weight 5 and learning rate 0.003 (40 epochs): probe 54%, GRU right on
  memory-dependent turns 24%; with dropout 0.3 too (60 epochs), 58% and 29%.

And one departure in the inputs, ``inputs="words+action"`` (default): the
customer action the rule set's matcher hears, one-hot, beside the bags of
words.  With recognition noise a customer's type is spread over many words;
the matched action is the same turn denoised, as the runtime hears it.
Measured with ``benchmarks/memory_eval.py --n 2000`` (seeds 0 and 1, the
same compiles), against ``inputs="words"``: rules + plugin right on
memory-dependent turns 20.1% -> 26.5% and 15.2% -> 21.1%, GRU alone 22.4%
-> 28.0% and 18.8% -> 28.1%, overall 78.0% -> 78.1% and 71.9% -> 74.3%.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import numpy as np

from cuecard.runtime.errors import CompileError

from .data import NO_TARGET, MemoryData, tensors

ARCHITECTURES = ("gru", "perceptron")
INPUTS = ("words", "words+action")


@dataclass(frozen=True)
class MemoryParams:
    """The network's size and how it is trained; validated once, at :func:`train_memory`."""

    architecture: str = "gru"
    # "words": bags of words and locations (section 2.5.2); "words+action": also the customer action the rule
    # set's matcher hears, one-hot (beyond the thesis; see the module's docstring for what it measured)
    inputs: str = "words+action"
    dense: tuple[int, ...] = (256, 256, 256)
    gru_units: int = 128
    epochs: int = 60
    patience: int = 12
    batch: int = 32
    learning_rate: float = 3e-3
    dropout: float = 0.3  # after each dense layer, while training
    weight_decay: float = 0.0
    validation: float = 0.1
    stop_on: str = "accuracy"  # what early stopping watches on the validation turns: "accuracy" or "loss"
    # "actions": a weight row per action (the thesis); "words": rows made from the words the actions say
    readout: str = "words"
    readout_size: int = 64
    # an action's loss weight is its frequency to the power -class_weight_power: 1 the thesis's inverse frequency
    class_weight_power: float = 1.0
    # beyond the thesis: weight of a second loss, predicting from the GRU's state which customer words were said
    # so far in the interaction; 0: none (the thesis).  See the module's docstring for what each measured
    recall: float = 5.0
    min_count: int = 2  # customer words said fewer times are left out of the vocabulary
    seed: int = 0

    def validate(self) -> None:
        problems = []
        if self.architecture not in ARCHITECTURES:
            problems.append(f"architecture must be one of {', '.join(ARCHITECTURES)}, not {self.architecture!r}")
        if not self.dense or any(int(n) < 1 for n in self.dense):
            problems.append("dense must be one or more positive layer widths")
        if self.architecture == "gru" and self.gru_units < 1:
            problems.append("gru_units must be at least 1")
        for name in ("epochs", "patience", "batch", "min_count"):
            if getattr(self, name) < 1:
                problems.append(f"{name} must be at least 1")
        if not 0 < self.learning_rate < 1:
            problems.append("learning_rate must be in (0, 1)")
        if not 0 <= self.dropout < 1:
            problems.append("dropout must be in [0, 1)")
        if self.weight_decay < 0:
            problems.append("weight_decay must be >= 0")
        if self.inputs not in INPUTS:
            problems.append(f"inputs must be one of {', '.join(INPUTS)}, not {self.inputs!r}")
        if self.readout not in ("actions", "words"):
            problems.append(f"readout must be 'actions' or 'words', not {self.readout!r}")
        if not 0 <= self.class_weight_power <= 1:
            problems.append("class_weight_power must be in [0, 1]")
        if self.recall < 0:
            problems.append("recall must be >= 0")
        if self.readout_size < 1:
            problems.append("readout_size must be at least 1")
        if self.stop_on not in ("accuracy", "loss"):
            problems.append(f"stop_on must be 'accuracy' or 'loss', not {self.stop_on!r}")
        if not 0 < self.validation < 0.5:
            problems.append("validation must be in (0, 0.5)")
        if problems:
            raise CompileError("memory training: " + "; ".join(problems))

    def as_dict(self) -> dict:
        out = asdict(self)
        out["dense"] = list(self.dense)
        if self.architecture == "perceptron":
            out.pop("gru_units")
        return out


@dataclass
class TrainedMemory:
    """A fitted network, what it was fitted on, and how the fit went."""

    params: MemoryParams
    data: MemoryData
    network: object  # the torch module, in eval mode
    history: list = field(default_factory=list)  # per epoch: loss, validation accuracy
    best_epoch: int = 0
    seconds: float = 0.0
    parameters: int = 0
    validation_accuracy: float = 0.0
    validation_turns: int = 0

    @property
    def gru_units(self) -> int:
        return self.params.gru_units if self.params.architecture == "gru" else 0


def class_weights(y: np.ndarray, n_actions: int, power: float = 1.0) -> np.ndarray:
    """Loss weight per action, proportional to how often it is the target to the power ``-power``.

    Normalised so that the weighted number of targets is the number of targets.
    """
    counts = np.bincount(y[y != NO_TARGET], minlength=n_actions).astype(np.float64)
    weights = np.zeros(n_actions)
    seen = counts > 0
    weights[seen] = counts[seen] ** -power
    weights *= counts.sum() / max((weights * counts).sum(), 1e-12)
    return weights.astype(np.float32)


def train_memory(
    ruleset,
    data: MemoryData,
    params: MemoryParams | None = None,
    *,
    progress: Callable | None = None,
) -> TrainedMemory:
    """Fit the network of ``params`` on ``data`` (from :func:`~.data.memory_data` under ``ruleset``).

    ``progress``: None, or a callable given ``(epoch, epochs, loss, validation accuracy)`` after each epoch;
    the CLI passes a tqdm bar.
    """
    params = params or MemoryParams()
    params.validate()
    import torch
    from torch import nn

    from cuecard.runtime.memory_plugin import MemoryInputs

    from .network import MemoryNetwork, parameter_count

    if len(data.interactions) < 10:
        raise CompileError(f"memory training needs at least 10 interactions, the corpus has {len(data.interactions)}")
    started = time.perf_counter()
    torch.manual_seed(params.seed)
    inputs = MemoryInputs(draft_manifest(data, params), ruleset)
    x, y, lengths = tensors(data, inputs, ruleset)
    n_words = len(data.customer_vocabulary)
    units = params.gru_units if params.architecture == "gru" else 0
    use_recall = params.recall > 0 and units > 0 and n_words > 0
    if not (y != NO_TARGET).any():
        raise CompileError("memory training: no agent turn of the corpus could be placed on an action of the rule set")
    n_actions = len(data.actions)
    rng = np.random.default_rng(params.seed)
    order = rng.permutation(len(x))
    n_val = max(1, int(round(params.validation * len(x))))
    val, train = order[:n_val], order[n_val:]
    x_t, y_t = torch.from_numpy(x), torch.from_numpy(y)
    weights = torch.from_numpy(class_weights(y[train], n_actions, params.class_weight_power))
    words = _action_words(ruleset, data, inputs) if params.readout == "words" else None
    net = MemoryNetwork(
        inputs.n,
        tuple(params.dense),
        units,
        n_actions,
        params.dropout,
        words,
        params.readout_size,
        recall_words=n_words if use_recall else 0,
    )
    if use_recall:
        said = torch.from_numpy(np.maximum.accumulate(x[:, :, :n_words], axis=1))  # every customer word so far
        steps = torch.from_numpy(np.arange(x.shape[1])[None, :] < lengths[:, None])
        # a word's presence weighs as much as its absence: the rare words ("travel", "beginner") are the ones
        # worth remembering, and a plain mean would be lowered most by getting "the" and "it" right
        present = said[steps].mean(0).clamp(1e-4, 1 - 1e-4)
        recall_loss = nn.BCEWithLogitsLoss(reduction="none", pos_weight=((1 - present) / present).clamp(1, 100))
    optimiser = torch.optim.Adam(net.parameters(), lr=params.learning_rate, weight_decay=params.weight_decay)
    loss_fn = nn.CrossEntropyLoss(weight=weights, ignore_index=NO_TARGET)
    batches = torch.Generator().manual_seed(params.seed)
    train_t, val_t = torch.from_numpy(train), torch.from_numpy(val)
    best, best_state, best_epoch, waited, history = -float("inf"), None, 0, 0, []
    best_accuracy = 0.0
    for epoch in range(1, params.epochs + 1):
        net.train()
        total, count = 0.0, 0
        for batch in train_t[torch.randperm(len(train_t), generator=batches)].split(params.batch):
            optimiser.zero_grad()
            if use_recall:
                logits, recalled = net(x_t[batch], recall=True)
                loss = loss_fn(logits.reshape(-1, n_actions), y_t[batch].reshape(-1))
                mask = steps[batch]
                loss = loss + params.recall * recall_loss(recalled, said[batch]).mean(-1)[mask].mean()
            else:
                logits = net(x_t[batch])
                loss = loss_fn(logits.reshape(-1, n_actions), y_t[batch].reshape(-1))
            loss.backward()
            optimiser.step()
            total += float(loss.detach()) * len(batch)
            count += len(batch)
        accuracy, val_loss = _validation(net, x_t[val_t], y_t[val_t], loss_fn, n_actions)
        history.append(
            {
                "epoch": epoch,
                "loss": round(total / count, 4),
                "validation_loss": round(val_loss, 4),
                "validation_accuracy": round(accuracy, 4),
            }
        )
        if progress is not None:
            progress(epoch, params.epochs, total / count, accuracy)
        watched = accuracy if params.stop_on == "accuracy" else -val_loss
        if watched > best + 1e-6:
            best, best_epoch, waited = watched, epoch, 0
            best_accuracy = accuracy
            best_state = {k: v.clone() for k, v in net.state_dict().items()}
        else:
            waited += 1
            if waited >= params.patience:
                break
    net.load_state_dict(best_state)
    net.eval()
    return TrainedMemory(
        params=params,
        data=data,
        network=net,
        history=history,
        best_epoch=best_epoch,
        seconds=time.perf_counter() - started,
        parameters=parameter_count(inputs.n, tuple(params.dense), units, n_actions),
        validation_accuracy=best_accuracy,
        validation_turns=int((y[val] != NO_TARGET).sum()),
    )


def _action_words(ruleset, data: MemoryData, inputs):
    """Actions x (agent words and locations): what each action says, and where, each row summing to 1."""
    import torch

    from cuecard.runtime.text import tokens

    locations = {loc: i for i, loc in enumerate(data.locations)}
    words = {w: i for i, w in enumerate(data.agent_vocabulary)}
    rows = np.zeros((len(data.actions), len(words) + len(locations)), dtype=np.float32)
    for i, action in enumerate(data.actions):
        says, location = inputs.agent_part(action)
        for w in set(tokens(says)):
            if w in words:
                rows[i, words[w]] = 1.0
        if location in locations:
            rows[i, len(words) + locations[location]] = 1.0
        rows[i] /= max(rows[i].sum(), 1.0)
    return torch.from_numpy(rows)


def _validation(net, x, y, loss_fn, n_actions) -> tuple[float, float]:
    """Accuracy and weighted loss on the validation interactions."""
    import torch

    net.eval()
    with torch.no_grad():
        logits = net(x)
        loss = float(loss_fn(logits.reshape(-1, n_actions), y.reshape(-1)))
    predicted = logits.argmax(-1)
    mask = y != NO_TARGET
    accuracy = float((predicted[mask] == y[mask]).float().mean()) if mask.any() else 0.0
    return accuracy, loss


def draft_manifest(data: MemoryData, params: MemoryParams):
    """The manifest's input part, so that training encodes turns with the runtime's own code."""
    from cuecard.runtime.memory_plugin import MemoryManifest

    return MemoryManifest(
        path="",
        architecture=params.architecture,
        weights="",
        weights_sha256="",
        actions=data.actions,
        customer_vocabulary=data.customer_vocabulary,
        agent_vocabulary=data.agent_vocabulary,
        locations=data.locations,
        dense=tuple(params.dense),
        gru_units=params.gru_units if params.architecture == "gru" else 0,
        annotations=(),
        data={},
        customer_actions=data.customer_actions if params.inputs == "words+action" else (),
    )
