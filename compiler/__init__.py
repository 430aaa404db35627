"""The compiler: a corpus in, a rule set out (thesis chapter 4).

:mod:`.pipeline` runs the stages of :mod:`.stages` in order over one
:class:`~.state.CompileState` (the data between stages, in :mod:`.state`);
:mod:`.params` holds their parameters, validated once.  The algorithms the
stages use sit beside them, one module each: :mod:`.speech_clustering` with
:mod:`.dynamic_tree_cut`, :mod:`.typical_utterances`, :mod:`.topic_clustering`,
:mod:`.p_trans`, :mod:`.topic_words`, :mod:`.topic_names`, :mod:`.replay`
(replaying and counting replies) and :mod:`.example_cleaning`.
:mod:`.merge` keeps a person's hand edits when a compile replaces a file,
:mod:`.compile_file` is ``cuecard compile`` as one call.

Imports :mod:`cuecard.corpus` and :mod:`cuecard.runtime`; never the
simulation or the evaluation.
"""
