"""``cuecard train curiosity`` as one library call: train, write the plugin, and name it in the rule set."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from cuecard.corpus.readers import read_corpus
from cuecard.runtime.errors import CompileError
from cuecard.runtime.loader import load

from ..plugin_files import attach_plugin, plugin_entry, weights_file_for
from .data import curiosity_data
from .export import write_plugin
from .training import CuriosityParams, train_curiosity

KIND = "curiosity-mlp"


@dataclass(frozen=True)
class TrainedCuriosityPlugin:
    manifest_path: str
    weights_path: str
    manifest: dict
    entry: dict  # the rule set's plugins entry
    attached: bool
    backup: str | None

    def summary(self) -> str:
        m = self.manifest
        t, v = m["training"], m["metrics"]
        return (
            f"curiosity: {m['network']['parameters']:,} parameters, {t['epochs_run']} epochs (best {t['best_epoch']}) "
            f"in {t['seconds']:.0f} s; next customer action on {v['triples']} held-out turns: top-1 "
            f"{100 * v['top1']:.1f}%, top-5 {100 * v['top5']:.1f}%; online: beta {m['curiosity']['beta']}, "
            f"k {m['curiosity']['k']}, th {m['curiosity']['th']}, l {m['curiosity']['l']}"
        )


def train_curiosity_plugin(
    rules_path: str,
    corpus_path: str,
    output: str,
    params: CuriosityParams | None = None,
    *,
    attach: bool = False,
    backup: bool = True,
    skip_bad: bool = False,
    progress: Callable | None = None,
) -> TrainedCuriosityPlugin:
    """Train a curiosity plugin for the rule set at ``rules_path`` on a corpus; write ``output`` and its weights."""
    params = params or CuriosityParams()
    params.validate()
    ruleset = load(rules_path)
    interactions = list(read_corpus(corpus_path, skip_bad=skip_bad))
    if not interactions:
        raise CompileError(f"{corpus_path}: no interactions")
    trained = train_curiosity(curiosity_data(ruleset, interactions), params, progress=progress)
    manifest = write_plugin(trained, output, ruleset_path=rules_path, corpus_path=corpus_path)
    entry = plugin_entry(output, rules_path, KIND)
    kept = attach_plugin(rules_path, entry, backup=backup) if attach else None
    return TrainedCuriosityPlugin(output, weights_file_for(output), manifest, entry, attach, kept)
