"""Read and write corpus files, whatever their format, behind one interface.

A format is a module with ``NAME``, ``SUFFIXES``, ``read(path, fh)`` (yields
interactions, and a :class:`~cuecard.runtime.errors.CorpusError` in place of
each malformed record) and ``write(interactions, fh, with_gold)``;
:data:`FORMATS` lists them (:mod:`.jsonl_format`, :mod:`.csv_format`) and the
file name's suffix picks one.

Reading streams: a corpus larger than memory is read one interaction at a
time.  Every malformed record raises :class:`~cuecard.runtime.errors.CorpusError`
naming the file, line and field; with ``skip_bad=True`` the record is skipped
instead and the error kept in ``reader.skipped``.

>>> import io, json
>>> line = json.dumps({"id": "a", "turns": [{"speaker": "customer", "text": "hi"}]})
>>> [i.id for i in CorpusReader("x.jsonl", stream=io.StringIO(line + "\\n"))]
['a']
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Iterator

from cuecard.runtime.atomic_files import atomic_writer
from cuecard.runtime.errors import CorpusError

from . import csv_format, jsonl_format
from .model import Interaction

FORMATS = {module.NAME: module for module in (jsonl_format, csv_format)}


def corpus_format(path: str):
    """The format module a corpus file's name asks for."""
    name = os.fspath(path).lower()
    for module in FORMATS.values():
        if name.endswith(module.SUFFIXES):
            return module
    suffixes = ", ".join(s for module in FORMATS.values() for s in module.SUFFIXES)
    raise CorpusError(os.fspath(path), 1, None, f"unknown corpus format: name it {suffixes}")


class CorpusReader:
    """Iterate over the interactions of a corpus file, lazily."""

    def __init__(self, path, *, skip_bad: bool = False, stream=None):
        self.path = os.fspath(path)
        self.skip_bad = skip_bad
        self.stream = stream
        self.skipped: list[CorpusError] = []

    def __iter__(self) -> Iterator[Interaction]:
        fmt = corpus_format(self.path)
        if self.stream is not None:
            yield from self._read(fmt, self.stream)
            return
        try:
            fh = open(self.path, encoding="utf-8", newline="")
        except OSError as exc:
            raise CorpusError(self.path, 1, None, f"cannot read file: {exc.strerror or exc}") from None
        with fh:
            yield from self._read(fmt, fh)

    def _read(self, fmt, fh):
        records = fmt.read(self.path, fh)
        seen: set[str] = set()
        while True:
            try:
                interaction = next(records)
            except StopIteration:
                return
            except CorpusError:  # the file itself is unusable (e.g. no header): nothing to skip to
                raise
            except UnicodeDecodeError as exc:
                raise CorpusError(self.path, 1, None, f"file is not UTF-8: {exc.reason}") from None
            if isinstance(interaction, CorpusError):
                if not self.skip_bad:
                    raise interaction
                self.skipped.append(interaction)
                continue
            if interaction.id in seen:
                error = CorpusError(
                    self.path, interaction.source[1], "id", f"duplicate interaction id {interaction.id!r}"
                )
                if not self.skip_bad:
                    raise error
                self.skipped.append(error)
                continue
            seen.add(interaction.id)
            yield interaction


def read_corpus(path, *, skip_bad: bool = False) -> Iterator[Interaction]:
    """The interactions of a corpus file, one at a time."""
    return iter(CorpusReader(path, skip_bad=skip_bad))


def write_corpus(interactions: Iterable[Interaction], path, *, with_gold: bool = True) -> int:
    """Stream interactions to ``path`` (.jsonl or .csv) atomically; returns how many."""
    fmt = corpus_format(path)
    with atomic_writer(path) as fh:
        return fmt.write(interactions, fh, with_gold)
