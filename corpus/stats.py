"""Corpus statistics: sizes, turns, vocabulary per role, and the measured word error rate.

A *turn* here is what the thesis counts: one customer/agent pair after
turn-taking normalisation (section 4.3.3: 2481 pairs in 192 interactions,
12.9 per interaction).  The word error rate is measured only where gold
says what was really said (``clean``, or ``asr: correct``): word-level edit distance between the
clean and the recognised text, summed, over the clean words, summed.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

from rapidfuzz.distance import Levenshtein

from cuecard.runtime.text import tokens as words_of

from .readers import CorpusReader
from .turn_taking import normalise_turns


@dataclass
class CorpusStats:
    interactions: int = 0
    turns: int = 0  # customer/agent pairs after normalisation
    utterances: dict = field(default_factory=lambda: {"customer": 0, "agent": 0})
    yields: dict = field(default_factory=lambda: {"customer": 0, "agent": 0})
    words: dict = field(default_factory=lambda: {"customer": 0, "agent": 0})
    vocabulary: dict = field(default_factory=lambda: {"customer": 0, "agent": 0})
    turns_per_interaction: float = 0.0
    turns_per_interaction_sd: float = 0.0
    words_per_utterance: dict = field(default_factory=dict)
    locations: int = 0
    gold_utterances: int = 0
    word_error_rate: float | None = None
    skipped: int = 0

    def as_dict(self) -> dict:
        return asdict(self)


def corpus_stats(interactions) -> CorpusStats:
    """One pass over the interactions (streamed: memory does not grow with the corpus)."""
    stats = CorpusStats()
    vocab = {"customer": set(), "agent": set()}
    locations = set()
    total = squares = 0.0
    edits = reference = 0
    for interaction in interactions:
        normal = normalise_turns(interaction)
        pairs = len(normal.turns) // 2
        stats.interactions += 1
        stats.turns += pairs
        total += pairs
        squares += pairs * pairs
        for turn in normal.turns:
            if turn.location:
                locations.add(turn.location)
            if turn.is_yield:
                stats.yields[turn.speaker] += 1
                continue
            tokens = words_of(turn.text)
            stats.utterances[turn.speaker] += 1
            stats.words[turn.speaker] += len(tokens)
            vocab[turn.speaker].update(tokens)
        for turn in interaction.turns:  # gold is per recorded utterance, before merging
            gold = turn.gold or {}
            if "asr" not in gold and "clean" not in gold:
                continue
            clean = gold.get("clean", turn.text)  # no clean text: recognised correctly
            if isinstance(clean, str) and clean:
                e, r = word_errors(clean, turn.text or "")
                edits += e
                reference += r
                stats.gold_utterances += 1
    n = stats.interactions
    if n:
        stats.turns_per_interaction = total / n
        stats.turns_per_interaction_sd = math.sqrt(max(0.0, squares / n - (total / n) ** 2))
    stats.vocabulary = {role: len(words) for role, words in vocab.items()}
    stats.words_per_utterance = {
        r: (stats.words[r] / stats.utterances[r] if stats.utterances[r] else 0.0) for r in vocab
    }
    stats.locations = len(locations)
    stats.word_error_rate = edits / reference if reference else None
    return stats


def corpus_file_stats(path, *, skip_bad: bool = False) -> tuple[CorpusStats, list]:
    """The statistics of a corpus file, and the malformed records skipped (``skip_bad``; else the first one raises)."""
    reader = CorpusReader(path, skip_bad=skip_bad)
    stats = corpus_stats(reader)
    stats.skipped = len(reader.skipped)
    return stats, reader.skipped


def format_skipped(errors, limit: int = 20) -> str:
    """The first ``limit`` skipped records, one per line, and how many more there were."""
    lines = [f"skipped: {error}" for error in errors[:limit]]
    if len(errors) > limit:
        lines.append(f"skipped: ... and {len(errors) - limit} more")
    return "\n".join(lines)


def word_errors(reference: str, hypothesis: str) -> tuple[int, int]:
    """(word edits, reference words): the WER numerator and denominator.

    >>> word_errors("how much is it", "how much is")
    (1, 4)
    """
    ref = reference.lower().split()
    hyp = (hypothesis or "").lower().split()
    return Levenshtein.distance(ref, hyp), len(ref)


def format_stats(stats: CorpusStats, path: str) -> str:
    lines = [
        f"corpus                 {path}",
        f"interactions           {stats.interactions}",
        f"turns (pairs)          {stats.turns}",
        f"turns per interaction  {stats.turns_per_interaction:.1f} (sd {stats.turns_per_interaction_sd:.1f})",
    ]
    for role in ("customer", "agent"):
        lines.append(
            f"{role:<9} utterances   {stats.utterances[role]} (+{stats.yields[role]} yields), "
            f"{stats.words_per_utterance[role]:.1f} words each, vocabulary {stats.vocabulary[role]} words"
        )
    if stats.locations:
        lines.append(f"locations              {stats.locations}")
    if stats.word_error_rate is not None:
        lines.append(
            f"word error rate        {100 * stats.word_error_rate:.1f}% (measured on {stats.gold_utterances} "
            "utterances with gold clean text)"
        )
    else:
        lines.append("word error rate        (no gold clean text in this corpus)")
    if stats.skipped:
        lines.append(f"skipped records        {stats.skipped}")
    return "\n".join(lines)
