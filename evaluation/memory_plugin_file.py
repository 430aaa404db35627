"""``cuecard train memory`` as one library call: train, annotate, write the plugin, and name it in the rule set.

The training never reads gold (:mod:`cuecard.compiler.memory`); the
annotations of what the units remember do, where the corpus has memory
labels (:mod:`.memory_annotation`), which is why this call lives with the
evaluation.  With ``attach`` the rule set's ``plugins`` entry for the plugin
is written or updated in place (the old file kept as ``.bak``); everything
else in the file is left byte for byte.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from cuecard.compiler.memory import MemoryParams, memory_data, train_memory
from cuecard.compiler.memory.export import write_plugin
from cuecard.compiler.plugin_files import attach_plugin, plugin_entry, weights_file_for
from cuecard.corpus.readers import read_corpus
from cuecard.runtime.errors import CompileError
from cuecard.runtime.interpreter import Interpreter
from cuecard.runtime.loader import load
from cuecard.runtime.memory_plugin import MemoryInputs, MemoryNetwork, MemoryScorer

from .memory_annotation import annotate, run_network


@dataclass(frozen=True)
class TrainedPlugin:
    manifest_path: str
    weights_path: str
    manifest: dict
    entry: dict  # the rule set's plugins entry
    attached: bool
    backup: str | None

    def summary(self) -> str:
        m = self.manifest
        lines = [
            f"{m['architecture']}: {m['network']['parameters']:,} parameters, {m['training']['epochs_run']} epochs "
            f"(best {m['training']['best_epoch']}) in {m['training']['seconds']:.0f} s; validation accuracy "
            f"{100 * m['metrics']['validation_accuracy']:.1f}% of {m['metrics']['validation_turns']} turns",
        ]
        for a in m.get("annotations") or ():
            setters = "; ".join(f"{s['says']!r}" for s in a["set_by"][:2])
            lines.append(f"  unit {a['unit']:>3} {a['label']:<20} MI {a['mi_bits']:.3f} bits  set by {setters}")
        return "\n".join(lines)


def train_memory_plugin(
    rules_path: str,
    corpus_path: str,
    output: str,
    params: MemoryParams | None = None,
    *,
    annotations: bool = True,
    attach: bool = False,
    backup: bool = True,
    weight: float = 1.0,
    skip_bad: bool = False,
    progress: Callable | None = None,
) -> TrainedPlugin:
    """Train a memory plugin for the rule set at ``rules_path`` on a corpus; write ``output`` and its weights."""
    params = params or MemoryParams()
    params.validate()
    ruleset = load(rules_path)
    interactions = list(read_corpus(corpus_path, skip_bad=skip_bad))
    if not interactions:
        raise CompileError(f"{corpus_path}: no interactions")
    data = memory_data(ruleset, interactions, min_count=params.min_count)
    trained = train_memory(ruleset, data, params, progress=progress)
    # the weights first, so that the annotations run the network exactly as the runtime will
    manifest = write_plugin(trained, output, ruleset_path=rules_path, corpus_path=corpus_path)
    if annotations and params.architecture == "gru":
        scorer = MemoryScorer().fit(output, ruleset)
        network = MemoryNetwork(scorer.manifest_, scorer.weights_)
        activity = run_network(network, MemoryInputs(scorer.manifest_, ruleset), data, interactions)
        notes = annotate(activity, Interpreter(ruleset, scorers=[]), seed=params.seed)
        manifest = write_plugin(
            trained, output, ruleset_path=rules_path, corpus_path=corpus_path, annotations=notes, weights=False
        )
    entry = plugin_entry(output, rules_path, "memory-gru", weight)
    kept = attach_plugin(rules_path, entry, backup=backup) if attach else None
    return TrainedPlugin(output, weights_file_for(output), manifest, entry, attach, kept)
