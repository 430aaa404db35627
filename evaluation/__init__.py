"""Offline evaluation (thesis section 4.6): the only part of cuecard that reads ``gold``.

:mod:`.folds` splits interactions for cross-validation, :mod:`.judge` replaces the
thesis's human judge by the gold labels, :mod:`.conditions` holds the systems
compared (one small module each, one interface), and :mod:`.offline` runs them
fold by fold and tabulates Table 4.6.
"""
