"""The curiosity learner's MLP in torch (thesis section 3.4.4.1).

Layer names match the weights file the runtime reads
(:func:`cuecard.runtime.curiosity_plugin.expected_shapes`): ``hidden1..n``, ``out``.
"""

from __future__ import annotations

from torch import nn

from cuecard.runtime.curiosity_plugin import LEAK, hidden_layer_names


class CuriosityNetwork(nn.Module):
    """(customer action, agent action), both one-hot, through leaky-ReLU layers to the next customer action."""

    def __init__(self, n_inputs: int, hidden: tuple[int, ...], n_outputs: int):
        super().__init__()
        self.names = hidden_layer_names(len(hidden))
        width = n_inputs
        for name, n in zip(self.names, hidden):
            setattr(self, name, nn.Linear(width, n))
            width = n
        self.out = nn.Linear(width, n_outputs)
        self.act = nn.LeakyReLU(LEAK)

    def forward(self, customer, agent):
        """Logits for index tensors ``customer`` and ``agent`` (the agent's offset past the customer inputs)."""
        first = getattr(self, self.names[0])
        columns = first.weight.T  # a one-hot input picks a column of the first layer: two inputs, two columns
        z = self.act(columns[customer] + columns[agent] + first.bias)
        for name in self.names[1:]:
            z = self.act(getattr(self, name)(z))
        return self.out(z)
