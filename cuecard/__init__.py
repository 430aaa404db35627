"""cuecard: learn a service robot's behaviour from human-human interactions.

The public API, re-exported from the packages that define it:

- rule sets: :func:`load`, :func:`loads`, :func:`dump`, :class:`RuleSet` and
  its parts (:class:`Action`, :class:`Topic`, :class:`Rule`, :class:`Plugin`);
- running them: :class:`Interpreter` (the pure step), :class:`Session` (the
  conversation state around it), :class:`Turn`, :class:`Decision`, :class:`Trace`;
- checking them: :func:`lint_file`, :func:`lint_paths`, :func:`run_tests`,
  :func:`load_tests`; reading them: :func:`rules_table` (the rules per topic, as
  ``cuecard show`` prints them), :func:`action_page` (one act);
- plugins: :class:`Scorer` (the contract), :class:`ObservedTurn`,
  :class:`ConstantScorer`, :class:`MemoryScorer`, :class:`CuriosityScorer`,
  :func:`get_scorer`; training them: :class:`MemoryParams`,
  :func:`train_memory_plugin`, :class:`CuriosityParams`,
  :func:`train_curiosity_plugin`; a simulated live customer: :class:`LiveCustomer`;
- corpora and the compiler (imported on first use, so the runtime stays
  light): :class:`Interaction`, :func:`read_corpus`, :func:`write_corpus`,
  :func:`load_scenario`, :func:`simulate`, :func:`corpus_stats`,
  :func:`import_corpus` (STAR, CamRest676 and table logs, with gold),
  :func:`compile_corpus`, :class:`CompileParams` (:func:`params_from_options` from
  flat options, as the command line has them, and presets), :func:`dask_workers` and
  :class:`DaskWorkers` (a compile's data-parallel steps on a Dask cluster),
  :func:`evaluate` (the offline evaluation, which alone reads gold);
- utterances by meaning: :class:`SentenceEmbedder` (all-MiniLM-L6-v2, offline; the
  ``cuecard[embeddings]`` extra);
- errors: :class:`CuecardError` and its subclasses (the tree is in
  :mod:`cuecard.runtime.errors`), :class:`Diagnostic`.

>>> import cuecard
>>> rs = cuecard.load("rules/travel_agent.yaml")        # doctest: +SKIP
>>> cuecard.Session(cuecard.Interpreter(rs)).say("how much is it").says   # doctest: +SKIP
"""

__version__ = "0.1.0"

from cuecard.runtime.conversation_tests import load_tests, run_tests
from cuecard.runtime.curiosity_plugin import CuriosityScorer
from cuecard.runtime.embeddings import SentenceEmbedder
from cuecard.runtime.errors import (
    CompileError,
    ConversationTestError,
    CorpusError,
    CuecardError,
    Diagnostic,
    EmbeddingsUnavailable,
    EvaluationError,
    FileError,
    ParameterError,
    PluginError,
    RuleSetError,
    RuleSyntaxError,
    RuntimeStateError,
    ScenarioError,
    Span,
)
from cuecard.runtime.interpreter import Decision, Interpreter, Session, State, Trace, Turn
from cuecard.runtime.lint import lint_file, lint_paths
from cuecard.runtime.loader import load, loads
from cuecard.runtime.memory_plugin import MemoryScorer
from cuecard.runtime.model import Action, Condition, Effect, Plugin, Rule, RuleSet, Topic
from cuecard.runtime.plugins import ConstantScorer, ObservedTurn, Scorer, get_scorer
from cuecard.runtime.show import action_page, rules_table
from cuecard.runtime.writer import dump, format_source

_LAZY = {
    "CompileParams": "cuecard.compiler.params",
    "CuriosityParams": "cuecard.compiler.curiosity",
    "Interaction": "cuecard.corpus.model",
    "LiveCustomer": "cuecard.simulation.live",
    "MemoryParams": "cuecard.compiler.memory",
    "train_curiosity_plugin": "cuecard.compiler.curiosity.plugin_file",
    "train_memory_plugin": "cuecard.evaluation.memory_plugin_file",
    "compile_corpus": "cuecard.compiler.pipeline",
    "DaskWorkers": "cuecard.compiler.workers",
    "dask_workers": "cuecard.compiler.workers",
    "corpus_stats": "cuecard.corpus.stats",
    "evaluate": "cuecard.evaluation.offline",
    "import_corpus": "cuecard.corpus.importing",
    "load_scenario": "cuecard.simulation.scenario",
    "params_from_options": "cuecard.compiler.params",
    "read_corpus": "cuecard.corpus.readers",
    "simulate": "cuecard.simulation.simulator",
    "write_corpus": "cuecard.corpus.readers",
}


def __getattr__(name):
    # the compiler pulls in scipy's clustering, networkx and rapidfuzz: import it only when asked for
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'cuecard' has no attribute {name!r}")


__all__ = [
    "Action",
    "CompileError",
    "CompileParams",
    "Condition",
    "ConstantScorer",
    "ConversationTestError",
    "CorpusError",
    "CuecardError",
    "CuriosityParams",
    "CuriosityScorer",
    "DaskWorkers",
    "Decision",
    "Diagnostic",
    "Effect",
    "EmbeddingsUnavailable",
    "EvaluationError",
    "FileError",
    "Interaction",
    "Interpreter",
    "LiveCustomer",
    "MemoryParams",
    "MemoryScorer",
    "ObservedTurn",
    "ParameterError",
    "Plugin",
    "PluginError",
    "Rule",
    "RuleSet",
    "RuleSetError",
    "RuleSyntaxError",
    "RuntimeStateError",
    "ScenarioError",
    "Scorer",
    "SentenceEmbedder",
    "Session",
    "Span",
    "State",
    "Topic",
    "Trace",
    "Turn",
    "__version__",
    "action_page",
    "compile_corpus",
    "corpus_stats",
    "dask_workers",
    "dump",
    "evaluate",
    "format_source",
    "get_scorer",
    "import_corpus",
    "lint_file",
    "lint_paths",
    "load",
    "load_scenario",
    "load_tests",
    "loads",
    "params_from_options",
    "read_corpus",
    "rules_table",
    "run_tests",
    "simulate",
    "train_curiosity_plugin",
    "train_memory_plugin",
    "write_corpus",
]
