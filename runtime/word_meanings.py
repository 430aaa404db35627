"""Topic words said in other words: "the england one" for london, "the camel holiday" for the desert.

A topic's words (:class:`~cuecard.runtime.model.Topic` ``words``) are the
words the corpus's customers named it by; a new customer names a package as
it comes to mind, and often in a word only the agent ever said ("morocco",
"camel") or nobody did ("polar").  Under a sentence-embedding representation
the rule set already carries a model of meaning, so a word of the utterance
that no customer example of the rule set uses counts as the topic word it
means most like, when

- its cosine to that word, each encoded alone, is at least
  ``matcher.word_meaning`` (:data:`MatcherSettings.word_meaning
  <cuecard.runtime.model.MatcherSettings>`), and
- it is at least :data:`MARGIN` more like that topic's words than any other
  topic's ("south" is about as like "city" as "antarctica": neither's), and
- the agent's actions of that topic say it: the rule set's own evidence
  that the word goes with the topic ("central london in england").  Meaning
  alone is not enough: "whereabouts" is as like "city" as "england" is like
  "london", and a word nobody in the corpus said is left unread.

A word a customer example uses was the compiler's to judge: it found the
word no mark of a topic, and a neighbour in meaning does not overrule it.
Words are read once per interpreter and cached; a turn encodes only its
new words, in one batch.

>>> class Toy:  # three "dimensions" of meaning: city, sand, ice
...     table = {"london": [1, 0, 0], "sahara": [0, 1, 0], "england": [0.8, 0.1, 0.1], "camels": [0.1, 0.7, 0.2],
...              "south": [0.5, 0.5, 0.2], "town": [0.9, 0.1, 0.0]}
...     def encode(self, words):
...         rows = np.array([self.table[w] for w in words], dtype=np.float32)
...         return rows / np.linalg.norm(rows, axis=1, keepdims=True)
>>> agents = {"london": ["central london in england", "the south bank"], "desert": ["camels cross the sahara"]}
>>> meanings = TopicWordMeanings({"london": ("london", "london"), "sahara": ("desert", "sahara")},
...                              lambda: ["hello there"], lambda: agents, Toy(), threshold=0.45)
>>> meanings.find(["england", "camels", "south", "town", "hello", "london"])
{'england': ('london', 'london'), 'camels': ('desert', 'sahara')}

"camels" is said by the agent of the desert and means it, "south" is said
by london's agent but is no more like london than like the desert, and
"town", however like london, is said by no agent of the rule set.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

import numpy as np

from .text import tokens

MARGIN = 0.1  # cosine by which the nearest topic must beat every other (see the module's docstring)
MIN_LENGTH = 3  # letters: "a", "an", "of" mean little alone
KEPT = 100_000  # words whose reading is kept (a replay of a large corpus hears many)


class TopicWordMeanings:
    """Reads a word no customer example uses as the topic word it means, if it means one clearly enough."""

    def __init__(
        self,
        words: dict,
        customer_texts: Callable[[], Iterable[str]],
        agent_texts: Callable[[], dict[str, list[str]]],
        embedder,
        *,
        threshold: float,
    ):
        """``words``: stem -> (topic, the word as the rule set writes it); ``customer_texts``: the rule set's
        customer examples; ``agent_texts``: topic -> what its agent actions say (both callables, called the first
        time a word is looked up); ``embedder``: anything with ``encode(texts)`` giving unit rows; ``threshold``:
        the cosine a word must reach (0: off)."""
        self.threshold = float(threshold)
        self.targets = list(dict.fromkeys(words.values()))
        self._spelled = {word for _, word in self.targets}  # a topic word itself is found by its stem
        self.embedder = embedder
        self._customer_texts, self._agent_texts = customer_texts, agent_texts
        self._known: frozenset | None = None
        self._spoken: dict | None = None
        self._targets: np.ndarray | None = None  # the topic words' embeddings, and each one's topic
        self._topic_of: np.ndarray | None = None
        self._topics: list[str] = sorted({topic for topic, _ in self.targets})
        self._read: dict = {}

    def __bool__(self) -> bool:
        return bool(self.threshold > 0 and len(self._topics) > 0)

    def find(self, typed: list[str]) -> dict[str, tuple[str, str]]:
        """word -> (topic, topic word) for those of ``typed`` that mean a topic word (see the module)."""
        if not self:
            return {}
        known, spoken = self.known()
        candidates = (w for w in dict.fromkeys(typed) if len(w) >= MIN_LENGTH and w not in self._read)
        new = [w for w in candidates if w in spoken and w not in known and w not in self._spelled]
        read = self._read_words(new) if new else {}
        if len(self._read) < KEPT:
            self._read.update(read)
        return {w: hit for w in typed if (hit := self._read.get(w) or read.get(w)) is not None}

    def _read_words(self, new: list[str]) -> dict:
        """word -> (topic, topic word) or None, for words not read before."""
        if self._targets is None:
            self._targets = np.asarray(self.embedder.encode([word for _, word in self.targets]), dtype=np.float32)
            self._topic_of = np.array([self._topics.index(topic) for topic, _ in self.targets])
        similarity = np.asarray(self.embedder.encode(new), dtype=np.float32) @ self._targets.T
        out = {}
        for word, row in zip(new, similarity):
            best = np.full(len(self._topics), -1.0, dtype=np.float32)
            np.maximum.at(best, self._topic_of, row)  # per topic, its word nearest this one
            order = np.argsort(-best)
            clear = len(order) == 1 or best[order[0]] - best[order[1]] >= MARGIN
            out[word] = None
            if best[order[0]] >= self.threshold and clear and self._topics[order[0]] in self._spoken[word]:
                closest = np.flatnonzero(self._topic_of == order[0])
                out[word] = self.targets[int(closest[np.argmax(row[closest])])]
        return out

    def known(self) -> tuple[frozenset, dict]:
        """Every word of the rule set's customer examples; word -> the topics whose agent actions say it."""
        if self._known is None:
            self._known = frozenset(word for text in self._customer_texts() for word in tokens(text))
            self._spoken = {}
            for topic, texts in self._agent_texts().items():
                for text in texts:
                    for word in tokens(text):
                        self._spoken.setdefault(word, set()).add(topic)
        return self._known, self._spoken
