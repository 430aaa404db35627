"""What the memory GRU's units remember (thesis section 2.7), from a corpus's gold memory labels.

For every memory label the gold offers (the camera shop's customer types:
set from the turn the customer states it to the end of the interaction,
as the thesis labels them), the GRU unit whose activation has the highest
mutual information with it, estimated by the k-nearest-neighbour method for
a discrete and a continuous variable (Ross 2014, k=3; scikit-learn's
``mutual_info_classif``), in bits as Table 2.5; per annotated unit, the
share of its update and reset gate values within 0.1 of 0 or 1 (Table 2.6,
Figure 2.4), its mean activation with the label set and unset, and -- beyond
the thesis -- the customer actions of the rule set on the turns where the
unit started to hold its label, by their typical utterances.

This reads gold and so lives in the evaluation: the training never does.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass

import numpy as np

from cuecard.corpus.turn_taking import normalise_turns
from cuecard.runtime.memory_plugin import GATE_BAR, MemoryInputs, MemoryNetwork

K_NEIGHBOURS = 3
MAX_SAMPLES = 8000  # turns the mutual information is estimated on (the estimate's cost grows as n log n per unit)
SETTERS = 3


@dataclass(frozen=True)
class Activity:
    """Per customer turn of a corpus: the GRU state, the gates (thesis convention), labels and what was said."""

    h: np.ndarray  # turns x units
    update: np.ndarray
    reset: np.ndarray
    labels: list  # per turn: the set of memory labels set by then
    texts: list  # per turn: the customer's utterance
    starts: np.ndarray  # per turn: True on an interaction's first turn


def run_network(network: MemoryNetwork, inputs: MemoryInputs, data, interactions) -> Activity:
    """The network over every interaction of ``data`` (as trained: the placed agent actions as history).

    ``interactions`` are the same interactions with their gold, in the same order, for the labels.
    """
    hs, ups, rs, labels, texts, starts = [], [], [], [], [], []
    for (_, exchanges), inter in zip(data.interactions, interactions):
        turns = normalise_turns(inter).turns
        h = np.zeros(network.units, dtype=np.float32)
        previous = None
        for t, ex in enumerate(exchanges):
            step = network.step(h, inputs.vector(previous, ex.customer_text, ex.customer_location, ex.customer_action))
            h = step.h
            hs.append(h)
            ups.append(step.update)
            rs.append(step.reset)
            gold = turns[2 * t].gold or {}
            labels.append(frozenset(gold.get("memory") or ()))
            texts.append(ex.customer_text)
            starts.append(t == 0)
            previous = ex.agent_action
    return Activity(np.array(hs), np.array(ups), np.array(rs), labels, texts, np.array(starts))


def annotate(activity: Activity, interpreter, *, seed: int = 0) -> dict:
    """The manifest's ``annotations`` and ``gates`` sections (empty annotations when the gold has no memory labels)."""
    from sklearn.feature_selection import mutual_info_classif

    names = sorted({label for labels in activity.labels for label in labels})
    n = len(activity.labels)
    rng = np.random.default_rng(seed)
    sample = np.sort(rng.choice(n, size=min(n, MAX_SAMPLES), replace=False)) if n else np.zeros(0, dtype=int)
    found = {}
    for name in names:
        y = np.array([name in labels for labels in activity.labels])
        if y[sample].all() or not y[sample].any():
            continue
        mi = mutual_info_classif(
            activity.h[sample], y[sample], discrete_features=False, n_neighbors=K_NEIGHBOURS, random_state=seed
        )
        found[name] = (y, mi / math.log(2))
    # each label its own unit, the labels with the most informative units choosing first: a unit that is set by
    # every memory-setting statement alike tells two labels apart no better than it tells either from none
    taken, out = set(), []
    for name in sorted(found, key=lambda n: (-found[n][1].max(), n)):
        y, bits = found[name]
        unit = next((int(u) for u in np.argsort(-bits, kind="stable") if int(u) not in taken), int(np.argmax(bits)))
        taken.add(unit)
        on, off = float(activity.h[y, unit].mean()), float(activity.h[~y, unit].mean())
        threshold, above, balanced = _stump(activity.h[:, unit], y)
        out.append(
            {
                "label": name,
                "unit": unit,
                "mi_bits": round(float(bits[unit]), 4),
                "mean_mi_bits_all_units": round(float(bits.mean()), 4),
                "activation": {"set": round(on, 3), "unset": round(off, 3)},
                # the unit reads as holding the label when its activation is above (or below) this; how well
                # that reading tells set from unset turns, as balanced accuracy on the training turns
                "holds_when": {
                    "above" if above else "below": round(threshold, 4),
                    "balanced_accuracy": round(balanced, 4),
                },
                "gates_binary": {
                    "update": round(_binary(activity.update[:, unit]), 4),
                    "reset": round(_binary(activity.reset[:, unit]), 4),
                },
                "set_by": _setters(activity, unit, threshold, above, interpreter),
            }
        )
    out.sort(key=lambda a: a["label"])
    return {
        "annotations": out,
        "gates": {
            "binary_share_all_units": {
                "update": round(_binary(activity.update), 4),
                "reset": round(_binary(activity.reset), 4),
            },
            "bar": f"a gate value within {GATE_BAR} of 0 or 1 counts as binary",
            "turns": n,
        },
        "annotation_method": (
            f"mutual information between each gold memory label and each GRU unit's activation, k-nearest-neighbour "
            f"estimator (Ross 2014, k={K_NEIGHBOURS}) on {len(sample)} of {n} training turns, in bits"
        ),
    }


def _binary(values: np.ndarray) -> float:
    values = np.asarray(values)
    if values.size == 0:
        return 0.0
    return float(((values <= GATE_BAR) | (values >= 1 - GATE_BAR)).mean())


def _stump(h: np.ndarray, y: np.ndarray) -> tuple[float, bool, float]:
    """The threshold on one unit's activation that best tells label-set turns from the others (balanced accuracy)."""
    best = (0.0, True, 0.5)
    for threshold in np.unique(np.quantile(h, np.linspace(0.02, 0.98, 49))):
        for above in (True, False):
            said = h > threshold if above else h <= threshold
            balanced = 0.5 * (said[y].mean() + (~said[~y]).mean())
            if balanced > best[2] + 1e-9:
                best = (float(threshold), above, float(balanced))
    return best


def _setters(activity: Activity, unit: int, threshold: float, above: bool, interpreter) -> list:
    """What the customer said on the turns where the unit came to hold its label, most frequent first.

    By customer action (its typical utterance); an utterance no action matched counts as itself.
    """
    h = activity.h[:, unit]
    holds = h > threshold if above else h <= threshold
    before = np.concatenate([[False], holds[:-1]])
    before[activity.starts] = (0.0 > threshold) == above
    counts = Counter()
    for t in np.flatnonzero(holds & ~before):
        text = activity.texts[t]
        key = interpreter.customer_key(text)
        counts[key if interpreter.ruleset.has_action(key) else (key, text)] += 1
    out = []
    for key, count in counts.most_common(SETTERS):
        if isinstance(key, tuple):
            out.append({"action": key[0], "says": key[1] if key[1] is not None else "(silence)", "turns": count})
        else:
            out.append({"action": key, "says": interpreter.ruleset.action(key).says, "turns": count})
    return out
