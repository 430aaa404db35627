"""NMF topic (section 4.6.1): the proposed system with NMF in place of the topic-state estimator.

Five NMF topics over tf-idf vectors of the training utterances (both roles);
the state becomes an utterance's strongest topic when its weight exceeds 0.05
and stays otherwise.  The rules are relearned the compiler's way (argmax
P(agent action | customer action, state), pairs seen once pruned, stateless
fallbacks) with the NMF state in place of the estimator's; the customer's
utterances are matched to actions by the compiled rule set's own matcher.
"""

from __future__ import annotations

from collections import Counter, defaultdict

import numpy as np

from cuecard.runtime.interpreter import Interpreter

from ...pipeline import CompileParams, _decide
from .base import Condition, Responder

N_TOPICS = 5
THRESHOLD = 0.05


class _TopicModel:
    def __init__(self, texts, n_topics: int, seed: int = 0):
        from sklearn.decomposition import NMF
        from sklearn.feature_extraction.text import TfidfVectorizer

        self.tfidf = TfidfVectorizer(sublinear_tf=True)
        matrix = self.tfidf.fit_transform(texts)
        self.nmf = NMF(n_components=min(n_topics, matrix.shape[0], matrix.shape[1]), init="nndsvda", random_state=seed, max_iter=500)
        self.nmf.fit(matrix)

    def topic(self, text: str | None) -> int | None:
        if not text:
            return None
        weights = self.nmf.transform(self.tfidf.transform([text]))[0]
        best = int(np.argmax(weights))
        return best if weights[best] > THRESHOLD else None


class _NmfChat(Responder):
    def __init__(self, interpreter, model, rules, fallback, information, says):
        self.interpreter, self.model, self.rules, self.fallback = interpreter, model, rules, fallback
        self.information, self.says = information, says
        self.reset()

    def reset(self):
        self.state = None

    def respond(self, text, location, gold_topic):
        key = self.interpreter.customer_key(text)
        moved = self.model.topic(text)
        self.state = moved if moved is not None else self.state
        action = self.rules.get((key, self.state)) or self.fallback.get(key)
        moved = self.model.topic(self.says.get(action))  # the agent's own words move the topic too
        self.state = moved if moved is not None else self.state
        return self.information.of(action)


class NmfTopic(Condition):
    name = "nmf-topic"
    description = "the compiled actions with an NMF topic state (five topics, tf-idf, weight above 0.05)"

    def fit(self, training):
        artifacts = training.report.artifacts
        turns, sequences = artifacts["turns"], artifacts["sequences"]  # the compiler's own, gold-free
        texts = [t.text for inter in turns for t in inter.turns if t.text]
        model = _TopicModel(texts, N_TOPICS)
        stateful, stateless = defaultdict(Counter), defaultdict(Counter)
        for inter, pairs in zip(turns, sequences):
            state = None
            for key, agent, text, turn in pairs:
                moved = model.topic(text)
                state = moved if moved is not None else state
                if agent is not None:
                    stateful[(key, state)][agent] += 1
                    stateless[key][agent] += 1
                reply = inter.turns[2 * turn + 1].text if 2 * turn + 1 < len(inter.turns) else None
                moved = model.topic(reply)
                state = moved if moved is not None else state
        params = CompileParams()
        fallback = {k: choice[0] for k, seen in stateless.items() if (choice := _decide(seen, params))}
        rules = {k: choice[0] for k, seen in stateful.items() if (choice := _decide(seen, params)) and choice[0] != fallback.get(k[0])}
        says = {a.id: a.says for a in training.ruleset.actions if a.role == "agent"}
        return _NmfChat(Interpreter(training.ruleset, scorers=[]), model, rules, fallback, training.information, says)
