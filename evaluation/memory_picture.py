"""``cuecard explain memory``: what the annotated GRU units did in one interaction, in the style of Figure 2.5.

Rows are the interaction's customer turns, top to bottom, labelled with what
the agent said before (s_{t-1}), what the customer said (c_t) and what the
network would say (predicted s_t); columns are the annotated units.  A
cell's colour is the unit's activation h_t (blue -1, white 0, red +1); the
mark in it is the gates' state (Table 2.6): none to *preserve*, a grey
triangle to *augment*, a black one to *overwrite*.  Turns whose gold says
the customer stated a memory label are highlighted in yellow, as in the
thesis (the picture reads gold for that alone).
"""

from __future__ import annotations

import os

import numpy as np

from cuecard.compiler.memory import memory_data
from cuecard.corpus.readers import read_corpus
from cuecard.corpus.turn_taking import normalise_turns
from cuecard.runtime.errors import EvaluationError, PluginError
from cuecard.runtime.loader import load
from cuecard.runtime.memory_plugin import MemoryNetwork, MemoryScorer, gate_state, read_manifest

from .figures import pyplot, save_png

LABEL_CHARS = 46


def default_rules(manifest_path: str) -> str:
    """The rule set the manifest says it was trained against, beside the manifest."""
    manifest = read_manifest(manifest_path)
    name = ((manifest.data.get("trained_against") or {}).get("ruleset") or {}).get("file")
    if not name:
        raise PluginError(f"{manifest_path}: the manifest names no rule set; pass --rules")
    return os.path.join(os.path.dirname(os.path.abspath(manifest_path)), name)


def memory_rows(manifest_path: str, corpus_path: str, interaction_id: str, rules_path: str | None = None) -> dict:
    """Per customer turn of one interaction: what was said, the prediction, and each annotated unit's h and gates."""
    ruleset = load(rules_path or default_rules(manifest_path))
    scorer = MemoryScorer().fit(manifest_path, ruleset)
    manifest = scorer.manifest_
    if manifest.architecture != "gru":
        raise PluginError(f"{manifest_path}: a {manifest.architecture} has no memory units to show")
    if not manifest.annotations:
        raise PluginError(f"{manifest_path}: the manifest has no annotated units (train on a corpus with memory gold)")
    found = [i for i in read_corpus(corpus_path) if i.id == interaction_id]
    if not found:
        raise EvaluationError(f"{corpus_path}: no interaction with id {interaction_id!r}")
    interaction = found[0]
    data = memory_data(ruleset, [interaction])
    network = MemoryNetwork(manifest, scorer.weights_)
    turns = normalise_turns(interaction).turns
    h = np.zeros(network.units, dtype=np.float32)
    previous, rows = None, []
    for t, ex in enumerate(data.interactions[0][1]):
        step = network.step(
            h, scorer.inputs_.vector(previous, ex.customer_text, ex.customer_location, ex.customer_action)
        )
        h = step.h
        predicted = manifest.actions[int(np.argmax(step.logits))]
        gold = turns[2 * t].gold or {}
        rows.append(
            {
                "agent_before": ruleset.action(previous).says if previous else ("(start)" if t == 0 else None),
                "customer": ex.customer_text,
                "predicted": ruleset.action(predicted).says or predicted,
                "memory_setting": gold.get("memory_setting"),
                "units": [
                    (float(h[a.unit]), gate_state(float(step.update[a.unit]), float(step.reset[a.unit])))
                    for a in manifest.annotations
                ],
            }
        )
        previous = ex.agent_action
    return {"columns": [f"{a.unit} {a.label}" for a in manifest.annotations], "rows": rows}


def _short(text: str | None) -> str:
    text = "(silence)" if text is None else text
    return text if len(text) <= LABEL_CHARS else text[: LABEL_CHARS - 3] + "..."


def write_memory_picture(manifest_path, corpus_path, interaction_id, output, *, rules_path=None) -> int:
    """Draw the picture; returns the number of turns drawn."""
    plt = pyplot()
    found = memory_rows(manifest_path, corpus_path, interaction_id, rules_path)
    rows, columns = found["rows"], found["columns"]
    values = np.array([[h for h, _ in r["units"]] for r in rows])
    fig, ax = plt.subplots(figsize=(3.5 + 0.9 * len(columns), 1.0 + 0.62 * len(rows)))
    ax.imshow(values, cmap="bwr", vmin=-1, vmax=1, aspect="auto")
    for i, r in enumerate(rows):
        for j, (_, gates) in enumerate(r["units"]):
            if gates != "preserve":
                colour = "0.55" if gates == "augment" else "black"
                ax.plot(j, i, marker="^", markersize=9, color=colour, markeredgecolor="black")
    labels = [
        f"s: {_short(r['agent_before'])}\nc: {_short(r['customer'])}\npredicted: {_short(r['predicted'])}" for r in rows
    ]
    ax.set_yticks(range(len(rows)), labels, fontsize=6)
    for tick, r in zip(ax.get_yticklabels(), rows):
        if r["memory_setting"]:
            tick.set_backgroundcolor("yellow")
    ax.set_xticks(range(len(columns)), columns, rotation=45, ha="left", fontsize=7)
    ax.xaxis.tick_top()
    ax.set_title(
        f"{interaction_id}\nh_t: blue -1, red +1; gates: grey triangle augment, black overwrite, none preserve",
        fontsize=7,
        pad=40,
    )
    fig.tight_layout()
    save_png(fig, output, dpi=130)
    return len(rows)
