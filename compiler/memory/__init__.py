"""Train the memory plugin (thesis chapter 2) against a compiled rule set.

:mod:`.data` turns a corpus into per-turn inputs and the agent action that
followed, :mod:`.network` is the torch network, :mod:`.training` fits it
(inverse-frequency weighted cross entropy, Adam, early stopping) and
:mod:`.export` writes the weights (safetensors) and the manifest.  Nothing
here reads a corpus's gold: the annotations of what the units remember,
which need gold memory labels, are the evaluation's (``cuecard.evaluation.memory_annotation``).
"""

from .data import MemoryData, memory_data
from .training import MemoryParams, TrainedMemory, train_memory

__all__ = ["MemoryData", "MemoryParams", "TrainedMemory", "memory_data", "train_memory"]
