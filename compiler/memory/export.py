"""Write a trained memory network as a plugin: safetensors weights and a YAML manifest a person can read.

Both files are written atomically; the manifest records the weights' sha256,
and the rule set records the manifest's (:func:`~cuecard.compiler.plugin_files.plugin_entry`).  The manifest
lists what the plugin was trained against (rule-set and corpus checksums),
the network, how it was trained and how it scored on validation, the
annotations of what its units remember (when the caller computed them from a
corpus's gold), then the long lists: action ids in output order, locations,
vocabularies.
"""

from __future__ import annotations

import os

import yaml

from cuecard.runtime.atomic_files import atomic_write_text, atomic_writer
from cuecard.runtime.memory_plugin import MANIFEST_FORMAT, MANIFEST_VERSION
from cuecard.runtime.plugins import sha256_of

from ..plugin_files import file_entry, weights_file_for
from .training import TrainedMemory, draft_manifest


def write_plugin(
    trained: TrainedMemory,
    manifest_path: str,
    *,
    ruleset_path: str | None,
    corpus_path: str | None,
    annotations: dict | None = None,
    metrics: dict | None = None,
    weights: bool = True,
) -> dict:
    """Write the weights and the manifest; returns the manifest as written.

    ``weights=False``: the weights file beside the manifest is already this network's (only the manifest is
    rewritten, e.g. with the annotations computed from the weights as the runtime reads them).
    """
    from safetensors.numpy import save

    weights_path = weights_file_for(manifest_path)
    if weights:
        tensors = {k: v.numpy() for k, v in trained.network.tensors().items()}
        with atomic_writer(weights_path, binary=True) as fh:
            fh.write(save(tensors, metadata={"format": MANIFEST_FORMAT}))
    data, params = trained.data, trained.params
    inputs = draft_manifest(data, params)  # what the runtime will read, so the manifest says it once
    manifest = {
        "format": MANIFEST_FORMAT,
        "version": MANIFEST_VERSION,
        "architecture": params.architecture,
        "description": _description(params.architecture),
        "weights": {"file": os.path.basename(weights_path), "sha256": sha256_of(weights_path)},
        "trained_against": {
            "ruleset": file_entry(ruleset_path) | {"agent_actions": len(data.actions)},
            "corpus": file_entry(corpus_path)
            | {
                "interactions": len(data.interactions),
                "customer_turns": data.turns,
                "agent_turns_placed": round(data.placed, 4),
            },
        },
        "network": {
            "inputs": inputs.n_inputs,
            "dense": list(params.dense),
            "activation": "leaky relu (slope 0.01)",
            "gru_units": trained.gru_units,
            "outputs": len(data.actions),
            "parameters": trained.parameters,
        },
        "training": {
            "loss": "cross entropy, each action weighted inversely to its frequency",
            "optimiser": "adam",
            **{k: v for k, v in params.as_dict().items() if k != "architecture"},
            "epochs_run": len(trained.history),
            "best_epoch": trained.best_epoch,
            "seconds": round(trained.seconds, 1),
        },
        "metrics": {
            "validation_accuracy": round(trained.validation_accuracy, 4),
            "validation_turns": trained.validation_turns,
            **(metrics or {}),
        },
    }
    if annotations is not None:
        manifest.update(annotations)
    manifest.update(
        {
            "actions": list(data.actions),
            "locations": list(data.locations),
            **({"customer_actions": list(inputs.customer_actions)} if inputs.customer_actions else {}),
            "customer_vocabulary": list(data.customer_vocabulary),
            "agent_vocabulary": list(data.agent_vocabulary),
        }
    )
    header = (
        f"# A cuecard memory plugin ({params.architecture}); the weights are in {os.path.basename(weights_path)}.\n"
        "# Written by `cuecard train memory`; the rule set names this file with its sha256.\n"
    )
    atomic_write_text(manifest_path, header + yaml.safe_dump(manifest, sort_keys=False, width=120, allow_unicode=True))
    return manifest


def _description(architecture: str) -> str:
    if architecture == "perceptron":
        return (
            "The no-memory perceptron (thesis section 2.6.1): the customer's utterance and location through dense "
            "leaky-ReLU layers to a softmax over the rule set's agent actions; it remembers nothing."
        )
    return (
        "The memory GRU (thesis sections 2.5.2-2.5.4): per customer turn, a bag of words of the agent's previous "
        "action and of the customer's utterance with one-hot locations, dense leaky-ReLU layers, a GRU, and a "
        "softmax over the rule set's agent actions."
    )
