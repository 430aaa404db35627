"""Topic words typed with a slip: "lodon" for london, "sahra" for the sahara, "antartica".

A customer who types a product's name types it as they remember it, and a
topic word (:class:`~cuecard.runtime.model.Topic` ``words``) is compared by
stem, so one letter off and it names nothing.  A word of the utterance that
is one edit (``matcher.word_typos``: an insertion, a deletion, a substitution
or two neighbours swapped, the optimal string alignment distance) from a
topic word counts as that word when it is not a word the rule set itself
uses anywhere (an example or what an action says: "dessert" in a bakery's
rule set is no slip of "desert") and it is long enough that one edit rarely
turns one English word into another (:data:`MIN_LENGTH` letters, the topic
word too: "city" is one edit from "pity").  A word one edit from the words
of two topics is neither's.

>>> words = {"london": ("london", "london"), "sahara": ("desert", "sahara"), "citi": ("london", "city")}
>>> slips = TopicWordSlips(words, lambda: ["what about the desert", "how much is it"], edits=1)
>>> slips.find("lodon"), slips.find("sahra"), slips.find("pity"), slips.find("london")
(('london', 'london'), ('desert', 'sahara'), None, None)
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from rapidfuzz import process
from rapidfuzz.distance import OSA

from .text import tokens

MIN_LENGTH = 5  # letters, of the typed word and of the topic word
KEPT = 100_000  # typed words whose reading is kept (a replay of a large corpus types many)


class TopicWordSlips:
    """Reads a typed word as the topic word it is one slip from, if any."""

    def __init__(self, words: dict, known_texts: Callable[[], Iterable[str]], *, edits: int = 1):
        """``words``: stem -> (topic, the word as the rule set writes it); ``known_texts``: every text of the rule
        set, read the first time a word could be a slip; ``edits``: how many edits a slip may be (0: none)."""
        self.edits = edits
        self.targets = [hit for hit in words.values() if len(hit[1]) >= MIN_LENGTH]
        self.spelled = [word for _, word in self.targets]
        self._known_texts = known_texts
        self._known: frozenset | None = None
        self._read: dict = {}

    def __bool__(self) -> bool:
        return bool(self.edits and self.targets)

    def find(self, typed: str) -> tuple[str, str] | None:
        """(topic, topic word) that ``typed`` is a slip of, or None."""
        if len(typed) < MIN_LENGTH or not self:
            return None
        if typed in self._read:
            return self._read[typed]
        near = process.extract(typed, self.spelled, scorer=OSA.distance, score_cutoff=self.edits, limit=None)
        hit = None
        if near and near[0][1] > 0:  # a topic word itself is no slip (its stem is found without this)
            closest = [self.targets[i] for _, distance, i in near if distance == near[0][1]]
            if len({topic for topic, _ in closest}) == 1 and typed not in self.known():
                hit = closest[0]
        if len(self._read) < KEPT:
            self._read[typed] = hit
        return hit

    def known(self) -> frozenset:
        """Every word the rule set's texts use."""
        if self._known is None:
            self._known = frozenset(word for text in self._known_texts() for word in tokens(text))
        return self._known
