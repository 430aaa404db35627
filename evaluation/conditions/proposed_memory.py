"""Proposed with its memory plugin: the compiled rules' candidates rescored by a memory GRU (chapter 2).

What a user gets from ``cuecard compile --plugin memory``, cross-validated:
the fold is compiled with ``PLUGIN_ALTERNATIVES`` alternatives per rule
(unless its parameters name some), the memory GRU is trained on the fold's
training interactions with its defaults (:class:`~cuecard.compiler.memory.MemoryParams`),
written as a plugin file (safetensors and a manifest, in a temporary folder)
and loaded by the runtime as a chat would load it, at weight 1.  Between
customer turns the recorded agent's reply is the history, as for proposed.

Not among the default conditions: it trains a network per fold.  Real data
is where it was measured (docs/evaluation.md, "On real corpora").
"""

from __future__ import annotations

import dataclasses
import os
import tempfile

from cuecard.compiler.memory import MemoryParams, memory_data, train_memory
from cuecard.compiler.memory.export import write_plugin
from cuecard.compiler.pipeline import compile_corpus
from cuecard.compiler.progress import advance
from cuecard.runtime.errors import EvaluationError
from cuecard.runtime.interpreter import Interpreter
from cuecard.runtime.memory_plugin import MemoryScorer
from cuecard.runtime.model import ROLES, Plugin

from .base import Condition
from .proposed import RuleSetResponder

PLUGIN_ALTERNATIVES = 12  # what cuecard compile --plugin memory keeps


class ProposedMemory(Condition):
    name = "proposed-memory"
    description = "the compiled rules' candidates rescored by a memory GRU plugin trained on the fold (chapter 2)"

    def fit(self, training):
        params = training.params
        if not params.plugin_alternatives:
            params = dataclasses.replace(params, plugin_alternatives=PLUGIN_ALTERNATIVES)
        ruleset, report = compile_corpus(training.compiled, params, name="fold")
        clusters = lambda state: [list(state.actions[role].ids) for role in ROLES]  # noqa: E731
        if clusters(report.state) != clusters(training.report.state):
            # what an answer carries is known for the fold's own speech clusters (alternatives keep more of them as
            # actions of the rule set, but must not change them)
            raise EvaluationError("the fold compiled with plugin alternatives clustered its speech otherwise")
        memory = MemoryParams()
        data = memory_data(ruleset, training.interactions, min_count=memory.min_count)  # gold stripped there
        what = f"training the memory GRU (at most {memory.epochs} epochs)"
        trained = train_memory(ruleset, data, memory, progress=lambda epoch, epochs, *_: advance(what, epoch, epochs))
        advance(what, memory.epochs, memory.epochs)  # early stopping ends the bar too
        with tempfile.TemporaryDirectory(prefix="cuecard-eval-memory-") as folder:
            path = os.path.join(folder, "memory.yaml")
            write_plugin(trained, path, ruleset_path=None, corpus_path=None)
            scorer = MemoryScorer().fit(path, ruleset)  # reads both files now; nothing later does
        interpreter = Interpreter(ruleset, scorers=[(Plugin("memory-gru", path), scorer)])
        return RuleSetResponder(interpreter, training.information)
