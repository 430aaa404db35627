"""Write a trained curiosity learner as a plugin: safetensors weights and a YAML manifest a person can read.

Both files are written atomically; the manifest records the weights' sha256
and the rule set records the manifest's.  The manifest says what the plugin
was trained against (rule-set and corpus checksums), the network, how it was
trained and how it scored on held-out interactions, how it behaves online
(beta, k, th, l and the update's learning rate, which the rule set's plugin
entry may override), then the long lists: the reactions in output order and
the agent actions it reads.
"""

from __future__ import annotations

import os

import yaml

from cuecard.runtime.atomic_files import atomic_write_text, atomic_writer
from cuecard.runtime.curiosity_plugin import MANIFEST_FORMAT, MANIFEST_VERSION, NOTHING, START
from cuecard.runtime.plugins import sha256_of

from ..plugin_files import file_entry, weights_file_for
from .training import TrainedCuriosity

DESCRIPTION = (
    "The curiosity learner (thesis sections 3.4.2-3.4.3): from the customer's action and a candidate agent action, "
    "both one-hot, through leaky-ReLU layers to a softmax over what the customer does next. A candidate's curiosity "
    "is the normalised entropy of the top k predicted reactions; the robot says the candidate of highest "
    "(1 - beta) appropriateness + beta curiosity among the rule's top k, and after each customer turn learns the "
    "reaction it saw (gradient steps until the loss is below th, at most l)."
)


def write_plugin(trained: TrainedCuriosity, manifest_path: str, *, ruleset_path: str | None, corpus_path: str | None):
    """Write the weights and the manifest; returns the manifest as written."""
    from safetensors.numpy import save

    weights_path = weights_file_for(manifest_path)
    with atomic_writer(weights_path, binary=True) as fh:
        fh.write(save(trained.tensors, metadata={"format": MANIFEST_FORMAT}))
    data, params = trained.data, trained.params
    training = {k: v for k, v in params.as_dict().items() if k not in ("beta", "k", "th", "l", "online_learning_rate")}
    manifest = {
        "format": MANIFEST_FORMAT,
        "version": MANIFEST_VERSION,
        "description": DESCRIPTION,
        "weights": {"file": os.path.basename(weights_path), "sha256": sha256_of(weights_path)},
        "trained_against": {
            "ruleset": file_entry(ruleset_path) | {"customer_actions": len(data.reactions) - 2},
            "corpus": file_entry(corpus_path)
            | {
                "interactions": len(data.interactions),
                "customer_turns": data.triples,
                "agent_turns_placed": round(data.placed, 4),
            },
        },
        "network": {
            "inputs": f"{len(data.reactions) + 1} customer (one-hot, {START} first) + "
            f"{len(data.agent_actions) + 1} agent (one-hot, {NOTHING} first)",
            "hidden": list(params.hidden),
            "activation": "leaky relu (slope 0.01)",
            "outputs": len(data.reactions),
            "parameters": trained.parameters,
        },
        "curiosity": {
            "beta": params.beta,
            "k": params.k,
            "th": params.th,
            "l": params.l,
            "learning_rate": params.online_learning_rate,
        },
        "training": {
            "loss": "cross entropy",
            "optimiser": "adam",
            **training,
            "epochs_run": len(trained.history),
            "best_epoch": trained.best_epoch,
            "seconds": round(trained.seconds, 1),
        },
        "metrics": {k: (round(v, 4) if isinstance(v, float) else v) for k, v in trained.validation.items()},
        "reactions": list(data.reactions),
        "agent_actions": list(data.agent_actions),
    }
    header = (
        f"# A cuecard curiosity plugin; the weights are in {os.path.basename(weights_path)}.\n"
        "# Written by `cuecard train curiosity`; the rule set names this file with its sha256.\n"
    )
    atomic_write_text(manifest_path, header + yaml.safe_dump(manifest, sort_keys=False, width=120, allow_unicode=True))
    return manifest
