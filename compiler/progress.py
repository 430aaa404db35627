"""Progress inside a compile stage: the long loops say how far they are, whoever compiles shows it.

A stage is a function of the compile state, so a progress callback is not
one of its arguments; the loops that take long on a large corpus (the
clustering's distance blocks, the assignment to centroids, every replay of
the corpus) call :func:`advance`, which reports to the callback that
:func:`reporting` installed for the compile, if any (the CLI draws bars with
an estimated time left).  Nothing a stage computes depends on it.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable
from contextvars import ContextVar

Reporter = Callable[[str, int, int], None]  # (what, done, total)

_reporter: ContextVar[Reporter | None] = ContextVar("cuecard_compile_progress", default=None)


@contextlib.contextmanager
def reporting(reporter: Reporter | None):
    """Send the :func:`advance` calls made inside the block to ``reporter`` (None: nowhere)."""
    token = _reporter.set(reporter)
    try:
        yield
    finally:
        _reporter.reset(token)


def advance(what: str, done: int, total: int) -> None:
    """``done`` of ``total`` steps of ``what`` are finished."""
    reporter = _reporter.get()
    if reporter is not None:
        reporter(what, done, total)


def counted(items, what: str, total: int | None = None):
    """``items``, reporting each one finished as a step of ``what`` (``total``: its length by default).

    Items of no known length pass through unreported: a bar without an end tells no time left.
    """
    if total is None and hasattr(items, "__len__"):
        total = len(items)
    if _reporter.get() is None or total is None:
        yield from items
        return
    for done, item in enumerate(items, 1):
        yield item
        advance(what, done, total)
