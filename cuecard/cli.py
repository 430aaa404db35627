"""The ``cuecard`` command line.  Each command turns its arguments into one public call.

A :class:`CuecardError` becomes ``Error: ...`` on stderr with exit status 1;
a usage error exits with 2.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys

from cuecard import __version__
from cuecard.runtime.errors import CuecardError, FileError, RuleSetError


def _add_chat(sub):
    p = sub.add_parser(
        "chat",
        help="chat with a rule set (REPL; scripted when stdin is not a terminal)",
        description="Type what the customer says and see the agent's reply. With stdin not a "
        "terminal, reads one customer line per input line and prints one reply per line.",
    )
    p.add_argument("rules", help="rule-set YAML file")
    p.add_argument("--json", action="store_true", help="print the full trace of each turn as one JSON object per line")
    p.add_argument(
        "--transcript",
        action="store_true",
        help="with scripted input, echo each customer line: a readable conversation",
    )
    p.add_argument(
        "--no-cache",
        action="store_true",
        help="load and fit the rule set afresh, neither reading nor writing the load cache (docs/runtime.md)",
    )
    p.add_argument(
        "--seed",
        type=int,
        help="where each act's rotation of phrasings starts, the same for the same seed (default: at its typical "
        "phrasing); an act said again says its next phrasing either way",
    )
    p.set_defaults(func=cmd_chat)


def _add_lint(sub):
    p = sub.add_parser(
        "lint",
        help="check rule sets for errors, conflicts, dead rules and gaps",
        description="Print findings as 'path:line:col: CODE message'. Exit 1 when any error-level "
        "finding remains after --select/--ignore (or any finding with --strict).",
    )
    p.add_argument(
        "paths",
        nargs="*",
        help="rule-set files or folders (folders: every *.yaml except *.tests.yaml and plugin manifests)",
    )
    p.add_argument(
        "--format",
        choices=("concise", "full", "json"),
        default="concise",
        help="concise: one line per finding; full: with the source line and a caret; json: a list",
    )
    p.add_argument("--select", default="", help="comma-separated code prefixes to report, e.g. CC2,CC401")
    p.add_argument("--ignore", default="", help="comma-separated code prefixes to leave out")
    p.add_argument("--strict", action="store_true", help="exit 1 on warnings too")
    p.add_argument(
        "--min-support", type=int, default=2, metavar="N", help="CC501: minimum support of a compiled rule (default 2)"
    )
    p.add_argument("--explain", metavar="CODE", help="describe a lint code and exit")
    p.set_defaults(func=cmd_lint)


def _add_test(sub):
    p = sub.add_parser(
        "test",
        help="run conversation tests against a rule set",
        description="Run dialogues of customer lines with the expected agent action (and optionally "
        "topic) after each. A failure shows the trace of the turn that went wrong; exit 1 on any failure.",
    )
    p.add_argument("rules", help="rule-set YAML file")
    p.add_argument("tests", nargs="?", help="test file (default: RULES with .tests.yaml in place of .yaml)")
    p.add_argument("-q", "--quiet", action="store_true", help="print only failures and the summary")
    p.add_argument(
        "--no-cache",
        action="store_true",
        help="load and fit the rule set afresh, neither reading nor writing the load cache (docs/runtime.md)",
    )
    p.set_defaults(func=cmd_test)


def _add_fmt(sub):
    p = sub.add_parser(
        "fmt",
        help="rewrite rule lines canonically, keeping comments and layout",
        description="Rewrite every rule line into its canonical spelling, in place. Comments and the "
        "rest of the file are kept byte for byte; the old file is kept as FILE.bak.",
    )
    p.add_argument("paths", nargs="+", help="rule-set files")
    p.add_argument("--check", action="store_true", help="change nothing; exit 1 if a file would change")
    p.add_argument("--no-backup", action="store_true", help="do not keep FILE.bak")
    p.set_defaults(func=cmd_fmt)


def _add_show(sub):
    p = sub.add_parser(
        "show",
        help="print a rule set's rules as a table, or one act's phrasings, examples and rules",
        description="Print the rules as a table per topic (the rules without a topic first), the way the thesis's "
        "Table 4.5 prints them: IF the customer's act | topic | THEN the agent's act | support | p. With --action, "
        "one act: its phrasings, examples, topics and every rule that hears, says or lists it.",
    )
    p.add_argument("rules", help="rule-set YAML file")
    which = p.add_mutually_exclusive_group()
    which.add_argument("--topic", help="only this topic's rules ('none': the rules for before any topic)")
    which.add_argument("--action", help="one act's page instead of the table")
    p.add_argument("--width", type=int, help="the table's width in characters (default: the terminal's)")
    p.set_defaults(func=cmd_show)


def _add_schema(sub):
    p = sub.add_parser(
        "schema",
        help="print the JSON Schema of rule-set files (for editors)",
        description="Print the JSON Schema rule-set files follow. Point your editor at it, e.g. with "
        "'# yaml-language-server: $schema=PATH' as the first line of a rule set.",
    )
    p.add_argument("-o", "--output", help="write it to this file instead of stdout")
    p.set_defaults(func=cmd_schema)


def _add_eval(sub):
    p = sub.add_parser(
        "eval",
        help="cross-validate the compiler against baselines on a corpus with gold labels",
        description="The thesis's offline evaluation (section 4.6, Table 4.6): each fold compiles its "
        "training interactions; every condition answers the held-out customer turns; the gold judges "
        "whether each answer carries what the turn needed. Only evaluation reads gold.",
    )
    p.add_argument("corpus", help="corpus file with gold labels (.jsonl or .csv), e.g. from cuecard simulate")
    p.add_argument(
        "--folds", default="10", help="number of folds over interactions, or 'loo' for hold-one-out (default 10)"
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the fold split (default 0)")
    p.add_argument(
        "--group-by",
        metavar="FIELD",
        help="hold out whole groups: folds over the values of each interaction's gold FIELD (e.g. task, in an "
        "imported STAR corpus: trained on some tasks, tested on the others)",
    )
    p.add_argument(
        "--conditions",
        help="comma-separated subset of: most-frequent, nearest-neighbour, without-state, nmf-topic, rnn, lstm, "
        "proposed, oracle-topic (default: these), and proposed-memory (the rules rescored by a memory GRU trained "
        "on each fold)",
    )
    p.add_argument("--json", action="store_true", help="print counts and tests as JSON instead of the table")
    p.add_argument("--chart", metavar="PNG", help="also write a bar chart of percent correct per condition and subset")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    _add_tuning(p)
    p.set_defaults(func=cmd_eval)


def _add_simulate(sub):
    p = sub.add_parser(
        "simulate",
        help="simulate a corpus from a scenario file, with gold labels",
        description="Generate interactions from a scenario (a YAML file, or a bundled name: travel-agent, "
        "camera-shop), with ASR noise and gold labels, streamed to a .jsonl or .csv file.",
    )
    p.add_argument("scenario", help="scenario file or bundled scenario name")
    p.add_argument("-n", "--interactions", type=int, help="how many (default: the scenario's own)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0): the same seed gives the same corpus")
    p.add_argument(
        "--wer", type=float, help="word error rate to simulate (default: the scenario's, 0.23 in the thesis)"
    )
    p.add_argument("-o", "--output", required=True, help="corpus file to write (.jsonl or .csv)")
    p.add_argument(
        "--live",
        metavar="RULES",
        help="closed loop: the scenario's customers react turn by turn to what this rule set's robot says "
        "(with its plugins); the conversations are written with gold",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument(
        "--probes",
        action="store_true",
        help="write the scenario's probe dialogues instead, a conversation-test file for `cuecard test RULES FILE`: "
        "ambiguous questions about each product, judged by what the reply says",
    )
    p.set_defaults(func=cmd_simulate)


def _add_corpus(sub):
    p = sub.add_parser("corpus", help="inspect corpora", description="Inspect corpus files.")
    corpus_sub = p.add_subparsers(dest="corpus_command", metavar="COMMAND", required=True)
    stats = corpus_sub.add_parser(
        "stats",
        help="interactions, turns, vocabulary per role, measured word error rate",
        description="Read a corpus (.jsonl or .csv) and print its statistics; where gold holds "
        "the clean text, the measured word error rate.",
    )
    stats.add_argument("file", help="corpus file")
    stats.add_argument(
        "--skip-bad", action="store_true", help="skip malformed records (reported and counted) instead of stopping"
    )
    stats.add_argument("--json", action="store_true", help="print the statistics as JSON")
    stats.set_defaults(func=cmd_corpus_stats)
    importing = corpus_sub.add_parser(
        "import",
        help="convert another corpus format (STAR, CamRest676, a CSV/JSON log) to a cuecard corpus with gold",
        description="Read a corpus in another format and write it as a cuecard corpus (.jsonl or .csv), with gold "
        "from the corpus's own labels: what each agent turn carries, what each customer turn needed (what the agent "
        "answered), which customer turns are ambiguous. Non-speech events are dropped and counted. The output is "
        "written atomically; the first bad record stops the import unless --skip-bad.",
    )
    formats = importing.add_subparsers(dest="import_format", metavar="FORMAT", required=True)
    from cuecard.corpus.importing import IMPORTERS  # the importers' options only: cheap to import

    for name, module in IMPORTERS.items():
        f = formats.add_parser(name, help=module.HELP, description=module.__doc__.split("\n\n")[0])
        f.add_argument("src", help="the corpus to import (a file or folder)")
        f.add_argument("-o", "--output", required=True, help="corpus file to write (.jsonl or .csv)")
        f.add_argument("--skip-bad", action="store_true", help="skip bad records (counted and reported)")
        module.add_arguments(f)
        f.set_defaults(func=cmd_corpus_import)


def _add_tuning(p):
    """The compile's parameters as options (cuecard compile, and cuecard eval, whose folds compile too)."""
    from cuecard.compiler.params import CUTS, PRESETS, CompileParams  # plain dataclasses: cheap to import

    defaults = CompileParams()
    speech, topics = defaults.speech, defaults.topics
    tuning = p.add_argument_group("parameters (docs/compiler.md explains each)")
    tuning.add_argument(
        "--preset",
        choices=tuple(PRESETS),
        help="'human': the departures measured on human corpora (--act-replies 0.85 --no-topic-words "
        "--max-assign-distance 0.8 --after-rules --after-choice product --count-as heard --answer-families "
        "--topic-rule-check; a value given too, such as --max-assign-distance, wins); 'thesis' (default): the "
        "thesis's method",
    )
    tuning.add_argument(
        "--min-cluster-size",
        type=int,
        help=f"Dynamic Tree Cut minimum cluster size (default {speech.min_cluster_size})",
    )
    tuning.add_argument(
        "--deep-split", type=int, choices=range(5), help=f"Dynamic Tree Cut deepSplit 0-4 (default {speech.deep_split})"
    )
    tuning.add_argument(
        "--cut",
        choices=CUTS,
        help="how the speech clustering's tree is cut: 'dynamic', Dynamic Tree Cut (default, the thesis), or "
        "'height', at one cosine distance (--cut-height), which found real customers' intents better",
    )
    tuning.add_argument(
        "--cut-height",
        type=float,
        help=f"with --cut height: the height (default {speech.cut_height:g}, measured for the n-grams the "
        "compiler clusters)",
    )
    tuning.add_argument(
        "--sample-size", type=int, help=f"cluster at most this many utterances per role (default {speech.sample_size})"
    )
    tuning.add_argument(
        "--max-assign-distance",
        type=float,
        help="an utterance farther than this (cosine distance) from every speech cluster is left unplaced, in the "
        "compile and by the rule set's matcher (its threshold is 1 minus this; "
        f"default {speech.max_assign_distance:g})",
    )
    per_interaction = {"theta1", "theta2"}  # stored per interaction; shown as the thesis's counts on 192
    for name, what in (
        ("theta1", "support filter, per interaction"),
        ("theta2", "seed pairs' support, per interaction"),
        ("theta3", "minimum Fit"),
        ("theta4", "best Fit over second best"),
        ("theta5", "P_trans for a topic trigger"),
    ):
        value = getattr(topics, name, None) if name != "theta5" else defaults.theta5
        shown = f"{value * 192:g}/192" if name in per_interaction else f"{value:g}"
        tuning.add_argument(f"--{name}", type=float, help=f"{what} (default {shown})")
    from cuecard.compiler.params import AFTER_CHOICES, COUNT_AS, PAIRS

    tuning.add_argument(
        "--pairs",
        choices=PAIRS,
        help=f"which action pairs count as topic support: the agent's, or all as in "
        f"the thesis (default {topics.pairs}; 'all' where the agent's words do not tell the topics apart)",
    )
    tuning.add_argument(
        "--resolution",
        type=float,
        help=f"Louvain resolution of the topic seeds: higher splits the agent's actions into more, smaller topics "
        f"(default {topics.resolution:g}, chosen on the travel agent; another domain may want 1 to 1.2)",
    )
    tuning.add_argument(
        "--theta5-customer",
        type=float,
        help=f"P_trans for a customer action to be a topic trigger "
        f"(default {defaults.theta5_customer:g}; the thesis: theta5)",
    )
    tuning.add_argument(
        "--no-topic-words",
        dest="topic_words",
        action="store_false",
        default=None,
        help="no topic words: only actions move the topic state, as in the thesis",
    )
    tuning.add_argument(
        "--representation",
        choices=("ngram", "embedding", "ngram+embedding"),
        help="how the rule set matches utterances: stem n-grams (default), the sentence embedding of "
        "cuecard[embeddings], or half each; declared in the file (the speech clustering stays on n-grams)",
    )
    tuning.add_argument(
        "--after-rules",
        dest="after_rules",
        action="store_true",
        default=None,
        help="also rules conditioned on the agent's previous action where the replies after it differ "
        "(IF customer yes, after shall_i_book_it THEN ...); not in the thesis",
    )
    tuning.add_argument(
        "--after-choice",
        dest="after_choice",
        choices=AFTER_CHOICES,
        help="how an after rule's answer is chosen: from the replies seen after the pair alone (counts, the "
        "default), or from the customer action's and the previous action's replies combined, the pair's own "
        "over them (product); with --after-rules",
    )
    tuning.add_argument(
        "--count-as",
        dest="count_as",
        choices=COUNT_AS,
        help="which customer action a training turn's reply counts under: its speech cluster (clusters, the "
        "default, the thesis) or the action the rule set's matcher places it on, as the runtime will (heard)",
    )
    tuning.add_argument(
        "--answer-families",
        dest="answer_families",
        action="store_true",
        default=None,
        help="count agent actions of one topic (or none) that are one template with other values together when "
        "a rule is chosen ('it will be sunny ... in detroit', 'it will be raining ... in chicago'); not in the thesis",
    )
    tuning.add_argument(
        "--topic-rule-check",
        dest="topic_rule_check",
        action="store_true",
        default=None,
        help="keep a topic's rule only where, replayed under the topic state the runtime estimates, its answer "
        "was said more often than the answer without the topic; not in the thesis",
    )
    tuning.add_argument(
        "--family-distance",
        type=float,
        help="with --answer-families: the most of a template's words that may differ "
        f"(default {defaults.family_distance:g})",
    )
    tuning.add_argument(
        "--word-odds",
        type=float,
        help="a topic word's turns must move to its topic at this many times the odds of any turn "
        f"(default {defaults.word_odds:g}; 0: no such test)",
    )
    tuning.add_argument(
        "--max-examples",
        type=int,
        help=f"example utterances kept per act beside its phrasings (default {defaults.max_examples})",
    )
    from cuecard.compiler.params import EARLIER, MERGES

    acts = defaults.acts
    tuning.add_argument(
        "--acts",
        choices=MERGES,
        help="whose speech clusters the corpus uses interchangeably become one act with its phrasings: both roles' "
        "(default), the agent's or the customer's only, or none (the thesis: every speech cluster is an action)",
    )
    tuning.add_argument(
        "--act-alpha",
        type=float,
        help=f"the level at which a context tells two clusters apart: two acts (default {acts.act_alpha:g})",
    )
    tuning.add_argument(
        "--act-replies",
        type=float,
        help="two customer clusters are one act where the acts replying to them have at least this cosine "
        f"(default {acts.act_replies:g}; --preset human: 0.85)",
    )
    tuning.add_argument(
        "--act-earlier",
        choices=EARLIER,
        help="an agent phrasing said after what the customer told of themselves (a memory-dependent one): part of "
        "the act but not said in turn (fold, the default), an act of its own (apart; --plugin memory sets it), or a "
        "phrasing like any other (merge)",
    )
    tuning.add_argument(
        "--plugin-alternatives",
        type=int,
        help="list up to N alternatives per rule, however improbable, for a scoring plugin to choose from "
        "(default 0; --plugin sets it to 12 unless given)",
    )


def _add_compile(sub):
    p = sub.add_parser(
        "compile",
        help="compile a corpus into a rule set",
        description="Turn an unannotated corpus (.jsonl or .csv) into a rule set by the method of the "
        "thesis's chapter 4. Re-compiling onto an existing file keeps its hand-written and locked rules "
        "and reports what changed; the old file is kept as .bak. Gold labels are never read.",
    )
    p.add_argument("corpus", nargs="+", help="corpus file(s): several are compiled as one corpus, in order")
    p.add_argument("-o", "--output", required=True, help="rule-set file to write")
    p.add_argument("--name", help="rule-set name (default: from the output file name)")
    p.add_argument("--dry-run", action="store_true", help="compile and show what would change, write nothing")
    cluster = p.add_mutually_exclusive_group()
    cluster.add_argument(
        "--dask",
        metavar="ADDRESS",
        help="run the data-parallel steps (vectorising, assignment, counting) on the Dask scheduler at ADDRESS, "
        "e.g. tcp://10.0.0.5:8786; the same rule set as without (needs: pip install 'cuecard[dask]')",
    )
    cluster.add_argument(
        "--workers", type=int, metavar="N", help="the same on a local Dask cluster of N worker processes"
    )
    p.add_argument("--force", action="store_true", help="replace an existing output file that does not load")
    p.add_argument("--skip-bad", action="store_true", help="skip malformed corpus records instead of stopping")
    p.add_argument("--show-diff", action="store_true", help="list every added, removed and changed rule")
    _add_tuning(p)
    p.add_argument(
        "--plugin",
        choices=("memory", "curiosity"),
        help="also train a scoring plugin on the same corpus and name it in the rule set (memory: the memory GRU, "
        "written beside the output as NAME.memory.yaml and NAME.memory.safetensors; curiosity: the curiosity "
        "learner with its defaults and --seed, as NAME.curiosity.yaml and .safetensors)",
    )
    p.add_argument("--profile-memory", action="store_true", help="also measure each stage's peak memory (slower)")
    p.add_argument(
        "--no-progress",
        action="store_true",
        help="no progress bars (for the compile's longer steps, and for training with --plugin)",
    )
    p.add_argument(
        "--no-cache",
        action="store_true",
        help="do not fit the written rule set into the load cache, from which the next cuecard chat or test of "
        "the file starts (see docs/runtime.md, the load cache)",
    )
    _memory_options(p)
    p.set_defaults(func=cmd_compile)


def _memory_options(p):
    from cuecard.compiler.memory import MemoryParams
    from cuecard.compiler.memory.training import INPUTS

    d = MemoryParams()
    g = p.add_argument_group("network and training (docs/memory-plugin.md explains each)")
    g.add_argument(
        "--architecture",
        choices=("gru", "perceptron"),
        default=d.architecture,
        help="gru: the memory network (default); perceptron: the no-memory perceptron of section 2.6.1",
    )
    g.add_argument(
        "--inputs",
        choices=INPUTS,
        default=d.inputs,
        help=f"words: bags of words and locations (the thesis); words+action: also the customer action the rule "
        f"set's matcher hears (default {d.inputs})",
    )
    g.add_argument(
        "--dense",
        default=",".join(map(str, d.dense)),
        help=f"widths of the dense leaky-ReLU layers (default {','.join(map(str, d.dense))})",
    )
    g.add_argument("--gru-units", type=int, default=d.gru_units, help=f"GRU units (default {d.gru_units})")
    g.add_argument("--epochs", type=int, default=d.epochs, help=f"at most this many epochs (default {d.epochs})")
    g.add_argument(
        "--patience",
        type=int,
        default=d.patience,
        help=f"stop after this many epochs without a better validation accuracy (default {d.patience})",
    )
    g.add_argument("--learning-rate", type=float, default=d.learning_rate, help=f"Adam (default {d.learning_rate:g})")
    g.add_argument("--dropout", type=float, default=d.dropout, help=f"after each dense layer (default {d.dropout:g})")
    g.add_argument(
        "--readout",
        choices=("words", "actions"),
        default=d.readout,
        help=f"words: an action's output weights made from the words it says; actions: a row per action, the "
        f"thesis (default {d.readout})",
    )
    g.add_argument(
        "--recall",
        type=float,
        default=d.recall,
        help=f"weight of the second loss, recalling the customer's words so far; 0: the thesis (default {d.recall:g})",
    )
    g.add_argument("--seed", type=int, default=d.seed, help="the same seed and data give the same weights (default 0)")


def _memory_params(args):
    from cuecard.compiler.memory import MemoryParams
    from cuecard.runtime.errors import CompileError

    try:
        dense = tuple(int(v) for v in args.dense.split(",") if v.strip())
    except ValueError:
        raise CompileError(f"--dense must be comma-separated layer widths, not {args.dense!r}") from None
    return MemoryParams(
        architecture=args.architecture,
        inputs=args.inputs,
        dense=dense,
        gru_units=args.gru_units,
        epochs=args.epochs,
        patience=args.patience,
        learning_rate=args.learning_rate,
        dropout=args.dropout,
        readout=args.readout,
        recall=args.recall,
        seed=args.seed,
    )


def _add_explain(sub):
    p = sub.add_parser("explain", help="draw what a trained plugin did", description="Draw what a trained plugin did.")
    explain_sub = p.add_subparsers(dest="explain_command", metavar="PLUGIN", required=True)
    m = explain_sub.add_parser(
        "memory",
        help="the memory GRU's annotated units over one interaction, as a PNG (thesis Figure 2.5)",
        description="Rows are the interaction's turns with what was said, columns the annotated units; cells are "
        "coloured by activation and marked with the gates' state (augment, overwrite). Memory-setting turns "
        "(by the corpus's gold) are highlighted.",
    )
    m.add_argument("plugin", help="memory plugin manifest (NAME.memory.yaml)")
    m.add_argument("corpus", help="corpus file holding the interaction")
    m.add_argument("--interaction", required=True, metavar="ID", help="the interaction's id")
    m.add_argument("--rules", help="the rule set (default: the one the manifest was trained against, beside it)")
    m.add_argument("-o", "--output", required=True, help="PNG file to write")
    m.set_defaults(func=cmd_explain_memory)


def cmd_explain_memory(args) -> int:
    from cuecard.evaluation.memory_picture import write_memory_picture

    turns = write_memory_picture(args.plugin, args.corpus, args.interaction, args.output, rules_path=args.rules)
    _stderr(f"wrote {args.output}: {turns} turns of {args.interaction}")
    return 0


def _add_train(sub):
    p = sub.add_parser("train", help="train a scoring plugin for a rule set", description="Train a scoring plugin.")
    train_sub = p.add_subparsers(dest="train_command", metavar="PLUGIN", required=True)
    m = train_sub.add_parser(
        "memory",
        help="the memory GRU (thesis chapter 2): rescores a rule's candidates by what was said turns earlier",
        description="Train the memory GRU on a corpus against a rule set and write it as a plugin: a YAML manifest "
        "(-o) and safetensors weights beside it. Training never reads gold; where the corpus has gold memory "
        "labels, the manifest also says which GRU units remember them. --attach names the plugin in the rule set "
        "(the old file kept as .bak).",
    )
    m.add_argument("rules", help="rule-set YAML file the plugin scores for")
    m.add_argument("corpus", help="corpus file (.jsonl or .csv)")
    m.add_argument("-o", "--output", required=True, help="manifest to write, e.g. shop.memory.yaml")
    m.add_argument("--attach", action="store_true", help="name the plugin in the rule set (keeps RULES.bak)")
    m.add_argument("--weight", type=float, default=1.0, help="the plugin's weight in the rule set (default 1)")
    m.add_argument("--no-annotations", action="store_true", help="skip the annotations of what the units remember")
    m.add_argument("--skip-bad", action="store_true", help="skip malformed corpus records instead of stopping")
    m.add_argument("--no-progress", action="store_true", help="no progress bar")
    _memory_options(m)
    m.set_defaults(func=cmd_train_memory)
    c = train_sub.add_parser(
        "curiosity",
        help="the curiosity learner (thesis chapter 3): prefers, among a rule's top candidates, the ones whose "
        "outcome it is unsure of, and learns each customer's reactions during the conversation",
        description="Train the curiosity learner on a corpus against a rule set and write it as a plugin: a YAML "
        "manifest (-o) and safetensors weights beside it. It predicts the customer's next action from the "
        "customer's action and the agent's, each placed by the rule set's matcher. Training never reads gold. "
        "--attach names the plugin in the rule set (the old file kept as .bak).",
    )
    c.add_argument("rules", help="rule-set YAML file the plugin scores for")
    c.add_argument("corpus", help="corpus file (.jsonl or .csv)")
    c.add_argument("-o", "--output", required=True, help="manifest to write, e.g. shop.curiosity.yaml")
    c.add_argument("--attach", action="store_true", help="name the plugin in the rule set (keeps RULES.bak)")
    c.add_argument("--skip-bad", action="store_true", help="skip malformed corpus records instead of stopping")
    c.add_argument("--no-progress", action="store_true", help="no progress bar")
    _curiosity_options(c)
    c.set_defaults(func=cmd_train_curiosity)


def _curiosity_options(p):
    from cuecard.compiler.curiosity import CuriosityParams

    d = CuriosityParams()
    g = p.add_argument_group("network and training")
    g.add_argument(
        "--hidden",
        default=",".join(map(str, d.hidden)),
        help=f"widths of the leaky-ReLU hidden layers (default {','.join(map(str, d.hidden))}; the thesis: 800 each)",
    )
    g.add_argument("--epochs", type=int, default=d.epochs, help=f"at most this many epochs (default {d.epochs})")
    g.add_argument(
        "--patience",
        type=int,
        default=d.patience,
        help=f"stop after this many epochs without a lower validation loss (default {d.patience})",
    )
    g.add_argument("--learning-rate", type=float, default=d.learning_rate, help=f"Adam (default {d.learning_rate:g})")
    g.add_argument("--seed", type=int, default=d.seed, help="the same seed and data give the same weights (default 0)")
    o = p.add_argument_group("online (the rule set's plugin entry can override each)")
    o.add_argument(
        "--beta", type=float, default=d.beta, help=f"weight of curiosity in the utility (default {d.beta:g})"
    )
    o.add_argument(
        "--k", type=int, default=d.k, help=f"candidates explored, and reactions in the entropy (default {d.k})"
    )
    o.add_argument("--th", type=float, default=d.th, help=f"online updates stop below this loss (default {d.th:g})")
    o.add_argument("--l", type=int, default=d.l, help=f"at most this many online updates per turn (default {d.l})")
    o.add_argument(
        "--online-learning-rate",
        type=float,
        default=d.online_learning_rate,
        help=f"gradient step of the online updates (default {d.online_learning_rate:g})",
    )


def _curiosity_params(args):
    from cuecard.compiler.curiosity import CuriosityParams
    from cuecard.runtime.errors import CompileError

    try:
        hidden = tuple(int(v) for v in args.hidden.split(",") if v.strip())
    except ValueError:
        raise CompileError(f"--hidden must be comma-separated layer widths, not {args.hidden!r}") from None
    return CuriosityParams(
        hidden=hidden,
        epochs=args.epochs,
        patience=args.patience,
        learning_rate=args.learning_rate,
        seed=args.seed,
        beta=args.beta,
        k=args.k,
        th=args.th,
        l=args.l,
        online_learning_rate=args.online_learning_rate,
    )


CURIOSITY_ALTERNATIVES = 4  # the rule's action and four more: the thesis's k = 5

# the compile options that are parameters, as params_from_options names them
COMPILE_OPTIONS = (
    "min_cluster_size",
    "deep_split",
    "cut",
    "cut_height",
    "sample_size",
    "max_assign_distance",
    "theta1",
    "theta2",
    "theta3",
    "theta4",
    "pairs",
    "resolution",
    "theta5",
    "theta5_customer",
    "topic_words",
    "after_rules",
    "after_choice",
    "count_as",
    "answer_families",
    "family_distance",
    "topic_rule_check",
    "representation",
    "word_odds",
    "max_examples",
    "plugin_alternatives",
    "acts",
    "act_alpha",
    "act_replies",
    "act_earlier",
)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="cuecard",
        description="Compile human-human interactions into readable IF-THEN rule sets; lint, test and chat with them.",
    )
    parser.add_argument("--version", action="version", version=f"cuecard {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for add in (
        _add_compile,
        _add_chat,
        _add_lint,
        _add_test,
        _add_fmt,
        _add_show,
        _add_schema,
        _add_simulate,
        _add_corpus,
        _add_eval,
        _add_train,
        _add_explain,
    ):
        add(sub)
    return parser


# -- commands -------------------------------------------------------------------


def _stderr(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def cmd_chat(args) -> int:
    from cuecard.repl import run
    from cuecard.runtime.interpreter import Interpreter

    interpreter = Interpreter.from_file(args.rules, cache=not args.no_cache)
    return run(interpreter, json_mode=args.json, transcript=args.transcript, seed=args.seed)


def cmd_lint(args) -> int:
    from cuecard.runtime.lint_report import explain_code, lint_report

    if args.explain:
        print(explain_code(args.explain))
        return 0
    report = lint_report(
        args.paths, select=_prefixes(args.select), ignore=_prefixes(args.ignore), min_support=args.min_support
    )
    text = report.format(args.format)
    if text:
        print(text)
    if report.summary() and args.format != "json":
        _stderr(report.summary())
    return 1 if report.failed(strict=args.strict) else 0


def _prefixes(text: str):
    return text.split(",") if text else None


def cmd_test(args) -> int:
    from cuecard.runtime.conversation_tests import run_test_file

    report = run_test_file(args.rules, args.tests, cache=not args.no_cache)
    print(report.format(quiet=args.quiet))
    return 0 if report.ok else 1


def cmd_fmt(args) -> int:
    from cuecard.runtime.writer import format_file

    changed = 0
    for path in args.paths:
        result = format_file(path, check=args.check, backup=not args.no_backup)
        changed += result.changed
        if result.line():
            print(result.line())
    return 1 if args.check and changed else 0


def cmd_show(args) -> int:
    import shutil

    from cuecard.runtime.loader import load
    from cuecard.runtime.show import action_page, rules_table

    ruleset = load(args.rules)
    if args.action:
        print(action_page(ruleset, args.action))
        return 0
    width = args.width or shutil.get_terminal_size((100, 24)).columns
    print(rules_table(ruleset, topic=args.topic, width=max(60, width)))
    return 0


def cmd_schema(args) -> int:
    from cuecard.runtime.atomic_files import atomic_write_text
    from cuecard.runtime.schema import ruleset_schema_text

    if args.output:
        atomic_write_text(args.output, ruleset_schema_text())
        print(f"schema written to {args.output}")
    else:
        sys.stdout.write(ruleset_schema_text())
    return 0


def _epoch_bar(args, total: int, what: str = "training memory", accuracy_name: str = "val_acc"):
    """A tqdm bar over epochs showing loss and validation accuracy, or None with --no-progress."""
    if getattr(args, "no_progress", False):
        return None, None
    from tqdm import tqdm

    bar = tqdm(total=total, unit=" epoch", desc=what, file=sys.stderr)

    def progress(epoch, epochs, loss, accuracy):
        bar.set_postfix({"loss": f"{loss:.3f}", accuracy_name: f"{100 * accuracy:.1f}%"})
        bar.update(1)

    return bar, progress


def _train_memory(args, rules, corpus, output, *, attach, backup=True):
    from cuecard.evaluation.memory_plugin_file import train_memory_plugin

    params = _memory_params(args)
    bar, progress = _epoch_bar(args, params.epochs)
    try:
        result = train_memory_plugin(
            rules,
            corpus,
            output,
            params,
            annotations=not getattr(args, "no_annotations", False),
            attach=attach,
            backup=backup,
            weight=getattr(args, "weight", 1.0),
            skip_bad=args.skip_bad,
            progress=progress,
        )
    finally:
        if bar is not None:
            bar.close()
    _report_plugin(result, rules)
    return result


def _report_plugin(result, rules) -> None:
    """What a training wrote, and how the rule set names it."""
    from cuecard.compiler.plugin_files import entry_line

    print(result.summary())
    _stderr(f"wrote {result.manifest_path} and {result.weights_path}")
    if result.attached:
        kept = f" (the old file is kept as {result.backup})" if result.backup else ""
        _stderr(f"named it in {rules}{kept}")
    else:
        _stderr(f"to use it, add to {rules}:\nplugins:\n{entry_line(result.entry)}\n(or run again with --attach)")


def cmd_train_memory(args) -> int:
    _train_memory(args, args.rules, args.corpus, args.output, attach=args.attach)
    return 0


def _train_curiosity(args, rules, corpus, output, params, *, attach, backup=True):
    from cuecard.compiler.curiosity.plugin_file import train_curiosity_plugin

    bar, progress = _epoch_bar(args, params.epochs, "training curiosity", "val_top1")
    try:
        result = train_curiosity_plugin(
            rules, corpus, output, params, attach=attach, backup=backup, skip_bad=args.skip_bad, progress=progress
        )
    finally:
        if bar is not None:
            bar.close()
    _report_plugin(result, rules)
    return result


def cmd_train_curiosity(args) -> int:
    _train_curiosity(args, args.rules, args.corpus, args.output, _curiosity_params(args), attach=args.attach)
    return 0


def _step_bars(delay: float = 2.0):
    """(reporter, close) drawing one bar with the time left for each long step of a compile.

    A step shows only once it has run ``delay`` seconds: most steps of a small corpus take less.
    """
    from tqdm import tqdm

    bar, current = None, None

    def report(what: str, done: int, total: int) -> None:
        nonlocal bar, current
        if bar is None or what != current:
            if bar is not None:
                bar.close()
            fmt = "    {desc}: {percentage:3.0f}% [{elapsed} so far, about {remaining} left]"
            bar, current = tqdm(total=total, desc=what, bar_format=fmt, file=sys.stderr, leave=False, delay=delay), what
        bar.update(done - bar.n)
        if done >= total:
            bar.close()
            bar, current = None, None

    def close() -> None:
        if bar is not None:
            bar.close()

    return report, close


def compile_params(args):
    """The compile parameters the command line's tuning options give (each left out keeps its default)."""
    from cuecard.compiler.params import params_from_options

    return params_from_options(args.preset, **{name: getattr(args, name) for name in COMPILE_OPTIONS})


def cmd_compile(args) -> int:
    from cuecard.compiler.compile_file import compile_file

    if args.plugin and args.plugin_alternatives is None:
        # the memory plugin's answer is often a rare sibling of the plain one; curiosity explores the top k
        args.plugin_alternatives = 12 if args.plugin == "memory" else CURIOSITY_ALTERNATIVES
    if args.plugin == "memory" and args.act_earlier is None:
        args.act_earlier = "apart"  # the plugin chooses the memory-dependent phrasings: they must be acts it can pick
    params = compile_params(args)
    if args.plugin and len(args.corpus) > 1:
        raise CuecardError("--plugin trains on one corpus file; compile one, or train with cuecard train")
    if args.workers is not None and args.workers < 1:
        raise CuecardError(f"--workers must be at least 1, not {args.workers}")
    steps, close_bars = (None, lambda: None) if args.no_progress else _step_bars()
    with contextlib.ExitStack() as stack:
        workers = None
        if args.dask or args.workers:
            from cuecard.compiler.workers import dask_workers

            where = args.dask or f"a local cluster of {args.workers} workers"
            _stderr(f"starting Dask on {where} ...")
            workers = stack.enter_context(dask_workers(args.dask, args.workers))
        try:
            result = compile_file(
                args.corpus,
                args.output,
                params,
                name=args.name,
                dry_run=args.dry_run,
                force=args.force,
                skip_bad=args.skip_bad,
                progress=_stderr,
                steps=steps,
                profile_memory=args.profile_memory,
                workers=workers,
            )
        finally:
            close_bars()
    if result.skipped:
        _stderr(result.skipped_lines())
    _stderr(result.stage_lines())
    print(result.summary(show_diff=args.show_diff))
    _stderr(result.closing_line())
    if args.plugin == "memory" and not args.dry_run:
        import os

        root, _ = os.path.splitext(args.output)
        # the compile kept the user's old file as .bak; naming the plugin must not replace that backup
        _train_memory(args, args.output, args.corpus[0], f"{root}.memory.yaml", attach=True, backup=False)
    if args.plugin == "curiosity" and not args.dry_run:
        import os

        from cuecard.compiler.curiosity import CuriosityParams

        root, _ = os.path.splitext(args.output)
        params = CuriosityParams(seed=args.seed)
        _train_curiosity(args, args.output, args.corpus[0], f"{root}.curiosity.yaml", params, attach=True, backup=False)
    if not args.dry_run and not args.no_cache:
        _fill_load_cache(args.output)
    return 0


def _fill_load_cache(path: str) -> None:
    """Load and fit the file just written into the load cache: the user's next chat with it starts at once."""
    from cuecard.runtime.load_cache import cache_folder, load_fitted

    _stderr(f"fitting {path} into the load cache ({cache_folder()}) ...")
    try:
        load_fitted(path)
    except RuleSetError as exc:  # the file is written; chat and lint will say what is wrong with it
        _stderr(f"not cached: {path} does not load ({len(exc.diagnostics)} problems; run cuecard lint {path})")


def cmd_simulate(args) -> int:
    from cuecard.simulation.simulate_file import simulate_file

    if args.probes:
        from cuecard.simulation.probes import write_probes

        count = write_probes(args.scenario, args.output)
        _stderr(f"wrote {count} probe dialogues of {args.scenario} to {args.output}")
        return 0

    bar = None

    def advance(done, total):
        nonlocal bar
        if bar is None:
            from tqdm import tqdm

            bar = tqdm(total=total, unit=" interactions", desc=f"simulating {args.scenario}", file=sys.stderr)
        bar.update(1)

    try:
        result = simulate_file(
            args.scenario,
            args.output,
            n=args.interactions,
            seed=args.seed,
            wer=args.wer,
            progress=None if args.no_progress else advance,
            live=args.live,
        )
    finally:
        if bar is not None:
            bar.close()
    _stderr(result.line())
    return 0


def cmd_eval(args) -> int:
    from cuecard.evaluation.offline import evaluate_file, format_table, write_chart

    folds = args.folds if args.folds == "loo" else _positive_int(args.folds, "--folds")
    conditions = [c.strip() for c in args.conditions.split(",") if c.strip()] if args.conditions else None
    bar = None

    def advance(step):
        nonlocal bar
        if bar is None:
            from tqdm import tqdm

            bar = tqdm(total=step.total, unit=" runs", desc="folds x conditions", file=sys.stderr)
        bar.update(1)

    from cuecard.compiler.progress import reporting

    # the long steps inside a run (each fold's compile, its replays) draw their own bar, as in cuecard compile
    steps, close_steps = (None, lambda: None) if args.no_progress else _step_bars()
    try:
        with reporting(steps):
            result = evaluate_file(
                args.corpus,
                folds=folds,
                seed=args.seed,
                conditions=conditions,
                progress=None if args.no_progress else advance,
                group_by=args.group_by,
                params=compile_params(args),
            )
    finally:
        close_steps()
        if bar is not None:
            bar.close()
    if args.chart:
        write_chart(result, args.chart)
    print(result.as_json(args.corpus) if args.json else format_table(result))
    return 0


def _positive_int(text: str, flag: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise CuecardError(f"{flag} must be a whole number or 'loo', not {text!r}") from None
    if value < 2:
        raise CuecardError(f"{flag} must be at least 2")
    return value


def cmd_corpus_stats(args) -> int:
    from cuecard.corpus.stats import corpus_file_stats, format_skipped, format_stats

    stats, skipped = corpus_file_stats(args.file, skip_bad=args.skip_bad)
    if skipped:
        _stderr(format_skipped(skipped))
    print(json.dumps(stats.as_dict(), indent=2) if args.json else format_stats(stats, args.file))
    return 0


def cmd_corpus_import(args) -> int:
    from cuecard.corpus.importing import import_corpus

    own = {"func", "command", "corpus_command", "import_format", "src", "output", "skip_bad"}
    options = {k: v for k, v in vars(args).items() if k not in own}
    report = import_corpus(args.import_format, args.src, args.output, skip_bad=args.skip_bad, **options)
    for error in report.skipped[1:]:
        _stderr(f"skipped: {error}")
    print(report.summary())
    if report.interactions:
        # what a person does next; an imported corpus is recorded talk, which the thesis's defaults compile poorly
        hint = f"next: cuecard compile {args.output} --preset human (the departures for recorded human talk)"
        if report.judged:
            hint += f"; cuecard eval {args.output} --preset human cross-validates it against the recorded replies"
        _stderr(hint)
    return 0


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return args.func(args)
    except FileError as exc:
        print(exc.render(), file=sys.stderr)
        print(f"Error: {len(exc.diagnostics)} problem(s) in the file; nothing was run.", file=sys.stderr)
        return 1
    except CuecardError as exc:
        print(f"Error: {exc}", file=sys.stderr)
        return 1
    except OSError as exc:
        print(f"Error: {exc.filename or ''}: {exc.strerror or exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
