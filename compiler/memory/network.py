"""The memory network in torch (thesis section 2.5.4, Figure 2.3a) and the no-memory perceptron (section 2.6.1).

Layer names match the weights file the runtime reads
(:func:`cuecard.runtime.memory_plugin.expected_shapes`): ``dense1..n``, ``gru``, ``out``.
"""

from __future__ import annotations

import torch
from torch import nn

from cuecard.runtime.memory_plugin import LEAK, dense_layer_names


class WordsReadout(nn.Module):
    """A linear read-out whose weight row for an action is made from the words the action says.

    ``W = (words @ E + own) @ U``: an action's row is the sum of its words'
    embeddings plus one of its own, projected.  Actions that share words
    share what they learn: "... which makes it suitable for travel" is one
    lesson whatever the feature and wherever it is said, where a row per
    action must learn each of them from their own few examples.  At export
    ``W`` is multiplied out, so the runtime reads an ordinary linear layer.
    """

    def __init__(self, width: int, action_words: torch.Tensor, size: int):
        super().__init__()
        self.register_buffer("words", action_words)
        self.embed = nn.Parameter(torch.randn(action_words.shape[1], size) * 0.1)
        self.own = nn.Parameter(torch.randn(action_words.shape[0], size) * 0.1)
        self.project = nn.Linear(width, size, bias=False)
        self.bias = nn.Parameter(torch.zeros(action_words.shape[0]))

    def weight(self) -> torch.Tensor:
        return (self.words @ self.embed + self.own) @ self.project.weight

    def forward(self, x):
        return x @ self.weight().T + self.bias


class MemoryNetwork(nn.Module):
    """Dense leaky-ReLU layers, a GRU (absent in the perceptron), a linear read-out (the softmax is in the loss).

    ``action_words`` (actions x agent words, each row summing to 1): the read-out is a :class:`WordsReadout`.
    """

    def __init__(
        self,
        n_inputs: int,
        dense: tuple[int, ...],
        gru_units: int,
        n_actions: int,
        dropout: float = 0.0,
        action_words: torch.Tensor | None = None,
        readout_size: int = 64,
        recall_words: int = 0,
    ):
        super().__init__()
        width = n_inputs
        for name, n in zip(dense_layer_names(len(dense)), dense):
            setattr(self, name, nn.Linear(width, n))
            width = n
        self.names = dense_layer_names(len(dense))
        self.act = nn.LeakyReLU(LEAK)
        self.drop = nn.Dropout(dropout)  # training only: eval mode (and the runtime's numpy pass) has none
        self.gru = nn.GRU(width, gru_units, batch_first=True) if gru_units else None
        # training only, never exported: from the state, which customer words were said so far (training.recall)
        self.recall = nn.Linear(gru_units, recall_words) if recall_words and gru_units else None
        if action_words is None:
            self.out = nn.Linear(gru_units or width, n_actions)
        else:
            self.out = WordsReadout(gru_units or width, action_words, readout_size)

    def forward(self, x: torch.Tensor, *, recall: bool = False):
        """Logits per step: (interactions, steps, actions); with ``recall``, also the recall head's logits."""
        for name in self.names:
            x = self.drop(self.act(getattr(self, name)(x)))
        if self.gru is not None:
            x, _ = self.gru(x)
        if recall:
            return self.out(x), self.recall(x)
        return self.out(x)

    def tensors(self) -> dict[str, torch.Tensor]:
        """The weights under the names the runtime reads."""
        out = {
            k: v.detach().contiguous() for k, v in self.state_dict().items() if not k.startswith(("out.", "recall."))
        }
        if isinstance(self.out, WordsReadout):
            out["out.weight"] = self.out.weight().detach().contiguous()
            out["out.bias"] = self.out.bias.detach().contiguous()
        else:
            out["out.weight"], out["out.bias"] = self.out.weight.detach(), self.out.bias.detach()
        return out


def parameter_count(n_inputs: int, dense: tuple[int, ...], gru_units: int, n_actions: int, *, gru_biases=2) -> int:
    """How many weights and biases such a network has.

    torch's GRU keeps two bias vectors per gate; the thesis's (Keras) one, which
    is how 2203 inputs, 3 x 800 dense, 800 GRU units and 1479 actions make its
    8,071,879 parameters (``gru_biases=1``).
    """
    total, width = 0, n_inputs
    for n in dense:
        total += width * n + n
        width = n
    if gru_units:
        total += 3 * gru_units * (width + gru_units + gru_biases)
        width = gru_units
    return total + width * n_actions + n_actions
