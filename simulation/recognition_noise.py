"""A speech-recognition noise model with a configurable word error rate.

Section 4.3.3 of the thesis measured a 23% word error rate; section 2.3.1.5
found 53% of utterances recognised correctly, 30% with minor errors and 17%
complete nonsense.  The model reproduces that split at a WER of 0.23 and
scales it with the WER asked for:

- *nonsense*: every word replaced by an unrelated one (an error per word);
- *minor*: a binomial number of word errors -- substitution by a confusable
  word (similar spelling, standing in for similar sound), deletion, insertion
  of a filler, or a clipped start or end of the utterance;
- *correct*: untouched.

The per-word error rate inside minor utterances is set so that the expected
WER over all utterances equals the target; ``cuecard corpus stats`` measures
the result against the gold clean text.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

import numpy as np
from rapidfuzz import process
from rapidfuzz.distance import Levenshtein

REFERENCE_WER = 0.23
FILLERS = ("uh", "um", "the", "a", "and", "so", "i", "you", "it", "oh")
COMMON = tuple(
    """a about after all also and any are as at be because but by can come could day do does even
    first for from get give go good have he her here him his how i if in into is it its just know
    like look make me more most my new no not now of on one only or other our out over people say
    see she so some take than that the their them then there these they thing think this time to
    two up us use very want way we well what when which who will with would year you your yes okay
    right sure fine nice great thanks sorry eh huh hmm""".split()
)


@dataclass(frozen=True)
class NoiseModel:
    """Corrupt clean utterances like a speech recogniser would."""

    wer: float = REFERENCE_WER
    nonsense: float = 0.17
    minor: float = 0.30

    def shares(self) -> tuple[float, float, float]:
        """(nonsense share, minor share, per-word error rate inside minor utterances)."""
        if self.wer <= 0:
            return 0.0, 0.0, 0.0
        scale = self.wer / REFERENCE_WER
        p_nonsense = min(self.nonsense * scale, self.wer * 0.9)
        p_minor = min(1.0 - p_nonsense, self.minor * scale)
        per_word = min(1.0, (self.wer - p_nonsense) / p_minor) if p_minor > 0 else 0.0
        return p_nonsense, p_minor, per_word


class Recogniser:
    """A noise model bound to a vocabulary of confusable words."""

    def __init__(self, model: NoiseModel, vocabulary):
        self.model = model
        self.p_nonsense, self.p_minor, self.per_word = model.shares()
        words = sorted({w for w in vocabulary if w.isalpha()} | set(COMMON))
        self.words = words
        self.confusable = _confusion_table(words)

    def corrupt(self, text: str, rng: random.Random) -> tuple[str, str]:
        """(recognised text, 'correct' | 'minor' | 'nonsense')."""
        words = text.split()
        if not words:
            return text, "correct"
        draw = rng.random()
        if draw < self.p_nonsense:
            return " ".join(rng.choice(self.words) for _ in words), "nonsense"
        if draw < self.p_nonsense + self.p_minor:
            errors = sum(rng.random() < self.per_word for _ in words)
            if errors:
                return " ".join(self._minor(words, errors, rng)) or rng.choice(FILLERS), "minor"
        return text, "correct"

    def _minor(self, words: list[str], errors: int, rng: random.Random) -> list[str]:
        if errors < len(words) and rng.random() < 0.15:  # a clipped utterance: the recogniser missed an end
            return words[errors:] if rng.random() < 0.5 else words[: len(words) - errors]
        out = list(words)
        for position in sorted(rng.sample(range(len(words)), errors), reverse=True):
            op = rng.random()
            if op < 0.6:
                out[position] = self._confuse(out[position], rng)
            elif op < 0.85:
                del out[position]
            else:
                out.insert(position + 1, rng.choice(FILLERS))
        return out

    def _confuse(self, word: str, rng: random.Random) -> str:
        options = self.confusable.get(word.lower())
        if not options:
            options = [w for w in (rng.choice(self.words) for _ in range(3)) if w != word.lower()] or ["uh"]
        return rng.choice(options)


def _confusion_table(words: list[str], per_word: int = 4) -> dict[str, list[str]]:
    """For every word, the few most similar other words (by spelling)."""
    if len(words) < 2:
        return {}
    scores = process.cdist(words, words, scorer=Levenshtein.normalized_similarity, dtype=np.float32, workers=1)
    np.fill_diagonal(scores, -1.0)
    top = np.argsort(-scores, axis=1, kind="stable")[:, :per_word]
    return {w: [words[j] for j in top[i] if scores[i, j] > 0.3] for i, w in enumerate(words)}
