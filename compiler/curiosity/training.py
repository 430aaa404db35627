"""Fit the curiosity learner (thesis section 3.4.4.1): cross entropy, early stopping, deterministic for a seed.

The thesis's network has three hidden layers of 800 leaky-ReLU units on
1,228-dimensional action vectors, trained for 2,000 epochs of momentum SGD
(learning rate 0.0005, batches of 128).  cuecard's inputs are the two
actions one-hot (the rule set's matcher has already placed each utterance),
its layers narrower and its optimiser Adam, stopping when the loss on a
held-out tenth of the training interactions has not fallen for
``patience`` epochs and keeping the best weights: the loss, not the
accuracy, because curiosity is read from the predicted probabilities.
The online learning's parameters (beta, k, th, l and the update's learning
rate, section 3.4.4.2) travel in the manifest; the rule set can override
them.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import numpy as np

from cuecard.runtime.curiosity_plugin import NOTHING, START
from cuecard.runtime.errors import CompileError

from .data import CuriosityData


@dataclass(frozen=True)
class CuriosityParams:
    """The network's size, how it is trained, and how it behaves online; validated once, at training."""

    hidden: tuple[int, ...] = (128, 128, 128)
    epochs: int = 60
    patience: int = 6
    batch: int = 128
    learning_rate: float = 1e-3
    validation: float = 0.1
    seed: int = 0
    # online (section 3.4.4.2): the thesis's beta, k, th and l; the update's own learning rate is cuecard's
    beta: float = 0.9
    k: int = 5
    th: float = 0.05
    l: int = 10  # noqa: E741 - the thesis's name
    online_learning_rate: float = 0.01  # chosen by measurement: docs/curiosity-plugin.md

    def validate(self) -> None:
        problems = []
        if not self.hidden or any(int(n) < 1 for n in self.hidden):
            problems.append("hidden must be one or more positive layer widths")
        for name in ("epochs", "patience", "batch"):
            if getattr(self, name) < 1:
                problems.append(f"{name} must be at least 1")
        if not 0 < self.learning_rate < 1:
            problems.append("learning_rate must be in (0, 1)")
        if not 0 < self.validation < 0.5:
            problems.append("validation must be in (0, 0.5)")
        if not 0 <= self.beta <= 1:
            problems.append("beta must be in [0, 1]")
        if self.k < 2:
            problems.append("k must be at least 2")
        if self.th < 0:
            problems.append("th must be >= 0")
        if self.l < 0:
            problems.append("l must be >= 0")
        if not 0 <= self.online_learning_rate <= 100:
            problems.append("online_learning_rate must be in [0, 100]")
        if problems:
            raise CompileError("curiosity training: " + "; ".join(problems))

    def as_dict(self) -> dict:
        out = asdict(self)
        out["hidden"] = list(self.hidden)
        return out


@dataclass
class TrainedCuriosity:
    params: CuriosityParams
    data: CuriosityData
    tensors: dict  # name -> numpy array, torch's layout
    history: list = field(default_factory=list)
    best_epoch: int = 0
    seconds: float = 0.0
    parameters: int = 0
    validation: dict = field(default_factory=dict)  # loss, top-1 and top-5 accuracy on the held-out triples


def encode(data: CuriosityData):
    """Inputs as (customer index, agent index offset past the customer inputs) and targets, over all triples,
    with the interaction each triple belongs to."""
    customer_inputs = {a: i for i, a in enumerate((START, *data.reactions))}
    offset = len(customer_inputs)
    agent_inputs = {a: offset + i for i, a in enumerate((NOTHING, *data.agent_actions))}
    reactions = {a: i for i, a in enumerate(data.reactions)}
    rows = [
        (customer_inputs[r.customer], agent_inputs[r.agent], reactions[r.reaction], n)
        for n, (_, triples) in enumerate(data.interactions)
        for r in triples
    ]
    a = np.asarray(rows, dtype=np.int64).reshape(-1, 4)
    return a[:, 0], a[:, 1], a[:, 2], a[:, 3], offset + len(agent_inputs)


def train_curiosity(data: CuriosityData, params: CuriosityParams | None = None, *, progress: Callable | None = None):
    """Fit the network of ``params`` on ``data``; ``progress(epoch, epochs, loss, validation top-1)`` per epoch."""
    params = params or CuriosityParams()
    params.validate()
    if len(data.interactions) < 10:
        raise CompileError(
            f"curiosity training needs at least 10 interactions, the corpus has {len(data.interactions)}"
        )
    import torch
    from torch import nn

    from .network import CuriosityNetwork

    started = time.perf_counter()
    torch.manual_seed(params.seed)
    customer, agent, target, owner, n_inputs = encode(data)
    rng = np.random.default_rng(params.seed)
    order = rng.permutation(len(data.interactions))
    n_val = max(1, int(round(params.validation * len(order))))
    held_out = np.isin(owner, order[:n_val])
    train, val = np.flatnonzero(~held_out), np.flatnonzero(held_out)
    if len(train) == 0 or len(val) == 0:
        raise CompileError("curiosity training: too few customer turns to hold some out for validation")
    net = CuriosityNetwork(n_inputs, tuple(params.hidden), len(data.reactions))
    optimiser = torch.optim.Adam(net.parameters(), lr=params.learning_rate)
    loss_fn = nn.CrossEntropyLoss()
    c_t, a_t, y_t = (torch.from_numpy(v) for v in (customer, agent, target))
    batches = torch.Generator().manual_seed(params.seed)
    train_t, val_t = torch.from_numpy(train), torch.from_numpy(val)
    best, best_state, best_epoch, waited, history = float("inf"), None, 0, 0, []
    for epoch in range(1, params.epochs + 1):
        net.train()
        total = 0.0
        for batch in train_t[torch.randperm(len(train_t), generator=batches)].split(params.batch):
            optimiser.zero_grad()
            loss = loss_fn(net(c_t[batch], a_t[batch]), y_t[batch])
            loss.backward()
            optimiser.step()
            total += float(loss.detach()) * len(batch)
        scores = _scores(net, c_t[val_t], a_t[val_t], y_t[val_t], loss_fn)
        history.append(
            {"epoch": epoch, "loss": round(total / len(train), 4), **{k: round(v, 4) for k, v in scores.items()}}
        )
        if progress is not None:
            progress(epoch, params.epochs, total / len(train), scores["top1"])
        if scores["validation_loss"] < best - 1e-5:
            best, best_epoch, waited = scores["validation_loss"], epoch, 0
            best_state = {k: v.clone() for k, v in net.state_dict().items()}
        else:
            waited += 1
            if waited >= params.patience:
                break
    net.load_state_dict(best_state)
    tensors = {k: v.detach().numpy().astype(np.float32) for k, v in net.state_dict().items()}
    return TrainedCuriosity(
        params=params,
        data=data,
        tensors=tensors,
        history=history,
        best_epoch=best_epoch,
        seconds=time.perf_counter() - started,
        parameters=int(sum(v.size for v in tensors.values())),
        validation={k: v for k, v in history[best_epoch - 1].items() if k in ("validation_loss", "top1", "top5")}
        | {"triples": len(val)},
    )


def _scores(net, c, a, y, loss_fn) -> dict:
    import torch

    net.eval()
    with torch.no_grad():
        logits = net(c, a)
        loss = float(loss_fn(logits, y))
    top = logits.topk(min(5, logits.shape[1]), dim=1).indices
    return {
        "validation_loss": loss,
        "top1": float((top[:, 0] == y).float().mean()),
        "top5": float((top == y[:, None]).any(1).float().mean()),
    }
