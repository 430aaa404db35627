"""Corpora: recorded (or simulated) interactions, read, written, normalised and counted.

:mod:`.model` (interactions of turns, frozen dataclasses), :mod:`.readers`
(one interface over the formats: :mod:`.jsonl_format`, :mod:`.csv_format`),
:mod:`.turn_taking` (the strict customer/agent alternation the compiler
needs), :mod:`.stats` (sizes, vocabulary, measured word error rate).  Imports
only :mod:`cuecard.runtime`; the compiler, the simulator and the evaluation
build on it.
"""
