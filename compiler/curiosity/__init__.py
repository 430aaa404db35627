"""Train the curiosity plugin (thesis chapter 3) against a compiled rule set.

:mod:`.data` turns a corpus into (customer action, agent action) -> next
customer action triples, placed with the rule set's own matcher;
:mod:`.training` fits the MLP (three leaky-ReLU hidden layers, softmax over
the customer's reactions; cross entropy, Adam, early stopping) and
:mod:`.export` writes the weights (safetensors) and the manifest.  Nothing
here reads a corpus's gold.
"""

from .data import CuriosityData, curiosity_data
from .training import CuriosityParams, TrainedCuriosity, train_curiosity

__all__ = ["CuriosityData", "CuriosityParams", "TrainedCuriosity", "curiosity_data", "train_curiosity"]
