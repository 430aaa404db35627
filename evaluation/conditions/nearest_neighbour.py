"""Nearest neighbour (section 4.6.1): the closest training customer utterance, and what followed it."""

from __future__ import annotations

from collections import Counter

import numpy as np

from cuecard.runtime.vectorizer import UtteranceVectorizer

from ..judge import SILENT, carried
from .base import Condition, Responder


class _Nearest(Responder):
    def __init__(self, vectorizer, matrix, replies, after_silence):
        self.vectorizer, self.matrix, self.replies, self.after_silence = vectorizer, matrix, replies, after_silence

    def respond(self, text, location, gold_topic):
        if not text:
            return self.after_silence
        indices, weights = self.vectorizer.vector(text)
        if not len(indices):
            return SILENT
        scores = self.matrix[:, indices] @ weights  # rows are unit vectors: cosine similarity
        return self.replies[int(np.argmax(scores))]


class NearestNeighbour(Condition):
    name = "nearest-neighbour"
    description = "cosine-nearest training customer utterance; say the agent utterance that followed it"

    def fit(self, training):
        texts, replies, silences = [], [], Counter()
        for interaction in training.interactions:
            turns = interaction.turns
            for k in range(0, len(turns) - 1, 2):
                reply = carried(turns[k + 1].gold) or SILENT
                if turns[k].text:
                    texts.append(turns[k].text)
                    replies.append(reply)
                else:
                    silences[reply] += 1
        vectorizer = UtteranceVectorizer()
        matrix = vectorizer.fit_transform(texts).tocsc()
        after_silence = max(silences.items(), key=lambda kv: (kv[1], repr(kv[0])))[0] if silences else SILENT
        return _Nearest(vectorizer, matrix, replies, after_silence)
