"""Simulated corpora: a domain as a scenario file, a simulator, a recognition-noise model.

:mod:`.scenario` (the file format, checked at load), :mod:`.simulator`
(interactions with gold labels, deterministic per seed and index),
:mod:`.recognition_noise` (the thesis's 23% word error rate and its split
into correct, minor and nonsense utterances).  Imports :mod:`cuecard.corpus`
and :mod:`cuecard.runtime` only: the compiler never needs it.
"""
