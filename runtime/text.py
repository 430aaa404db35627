"""Words of an utterance: the one tokeniser, the stemmer and the function words.

Everything in cuecard that splits text into words goes through :func:`tokens`
(the vectorizer, topic words, readable ids, the example checks, corpus
statistics), so "the same utterance" means the same thing everywhere.  Stems
come from PyStemmer (Snowball English, C code, no data files to download).

>>> tokens("Okay, how much is it? I'd say 1,200!")
['okay', 'how', 'much', 'is', 'it', "i'd", 'say', '1', '200']
>>> normalised("  Hello, THERE!  ") == normalised("hello there")
True
>>> content_stems("tell me about the cruises")
['tell', 'about', 'cruis']
"""

from __future__ import annotations

import re

import Stemmer

_TOKEN = re.compile(r"[a-z0-9]+(?:'[a-z]+)?")

# Words that carry grammar rather than content; excluded from the keyword block
# and from topic words only.  Deliberately small: wh-words, negations and modals are content here.
FUNCTION_WORDS = frozenset(
    """a an the and or but if of to in on at by for with from as into onto than then so
    i me my mine you your yours he him his she her hers it its we us our they them their
    this that these those there here is am are was were be been being do does did have has had
    uh um er ah oh okay ok yeah yes well like just really very um hmm mm""".split()
)

# A pronoun contracted with a verb is as much grammar as the two words are: never a topic word
# nor the last word of an id.  (Kept out of FUNCTION_WORDS, which also shapes the keyword block and
# so every distance the clustering sees.)
CONTRACTIONS = frozenset(
    """i'm i'll i'd i've you're you'll you'd you've he's she's it's we're we'll we've they're they'll
    that's there's here's let's""".split()
)


def tokens(text: str) -> list[str]:
    """The lower-case words of ``text``: letters and digits, with an inner apostrophe ("don't")."""
    return _TOKEN.findall(text.lower())


def id_words(text: str) -> list[str]:
    """The words of ``text`` as an id may spell them: a contraction in its parts ("don't" -> "don", "t").

    >>> id_words("Don't go!")
    ['don', 't', 'go']
    """
    return [part for word in tokens(text) for part in word.split("'")]


def normalised(text: str) -> str:
    """``text`` as its words joined by single spaces: how two utterances are compared for sameness."""
    return " ".join(tokens(text))


_STEMMER = None


def _stemmer():
    global _STEMMER
    if _STEMMER is None:
        _STEMMER = Stemmer.Stemmer("english")
    return _STEMMER


def stem_word(word: str) -> str:
    """The stem a word is compared by (topic words, the keyword block): ``stem_word("Cruises") == "cruis"``."""
    return _stemmer().stemWord(word.lower())


def stem_words(words: list[str]) -> list[str]:
    """The stem of each of ``words`` (lower-case words, as :func:`tokens` gives them)."""
    return _stemmer().stemWords(words)


def word_stems(text: str) -> list[str]:
    """The stems of ``text``'s words, in order, repeats kept."""
    return _stemmer().stemWords(tokens(text))


FUNCTION_STEMS = frozenset(Stemmer.Stemmer("english").stemWords(sorted(FUNCTION_WORDS)))
_GRAMMAR_STEMS = FUNCTION_STEMS | frozenset(Stemmer.Stemmer("english").stemWords(sorted(CONTRACTIONS)))


def content_stems(text: str) -> list[str]:
    """The stems of ``text``'s content words (not in FUNCTION_WORDS nor CONTRACTIONS), in order, repeats kept."""
    return [s for s in word_stems(text) if s not in _GRAMMAR_STEMS]
