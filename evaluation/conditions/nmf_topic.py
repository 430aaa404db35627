"""NMF topic (section 4.6.1): the proposed system with NMF in place of the topic-state estimator.

Five NMF topics over tf-idf vectors of the training utterances (both roles);
the state becomes an utterance's strongest topic when its weight exceeds 0.05
and stays otherwise.  The rules are relearned the compiler's way (argmax
P(agent action | customer action, state), pairs seen once pruned, stateless
fallbacks) with the NMF state in place of the estimator's; the customer's
utterances are matched to actions by the compiled rule set's own matcher.
"""

from __future__ import annotations

import numpy as np

from cuecard.compiler.replay import count_replies, decide, replay
from cuecard.runtime.interpreter import Interpreter

from .base import Condition, Responder

N_TOPICS = 5
THRESHOLD = 0.05


class _TopicModel:
    def __init__(self, texts, n_topics: int, seed: int = 0):
        from sklearn.decomposition import NMF
        from sklearn.feature_extraction.text import TfidfVectorizer

        self.tfidf = TfidfVectorizer(sublinear_tf=True)
        matrix = self.tfidf.fit_transform(texts)
        self.nmf = NMF(
            n_components=min(n_topics, matrix.shape[0], matrix.shape[1]),
            init="nndsvda",
            random_state=seed,
            max_iter=500,
        )
        self.nmf.fit(matrix)

    def topic(self, text: str | None) -> int | None:
        if not text:
            return None
        weights = self.nmf.transform(self.tfidf.transform([text]))[0]
        best = int(np.argmax(weights))
        return best if weights[best] > THRESHOLD else None


class _NmfTracker:
    """The replay's topic state: moved by the NMF topic of what each side says (see :mod:`cuecard.compiler.replay`)."""

    def __init__(self, model):
        self.model = model

    def heard(self, state, exchange):
        moved = self.model.topic(exchange.text)
        return moved if moved is not None else state

    def replied(self, state, exchange):
        moved = self.model.topic(exchange.reply)
        return moved if moved is not None else state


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
        compiled = training.report.state  # the compiler's own turns and sequences, gold-free
        texts = [t.text for inter in compiled.turns for t in inter.turns if t.text]
        model = _TopicModel(texts, N_TOPICS)
        counts = count_replies(replay(compiled.sequences, _NmfTracker(model)))
        params = training.params  # the fold's, as for the proposed rules
        fallback = {k: choice.action for k, seen in counts.overall.items() if (choice := decide(seen, params))}
        rules = {
            k: choice.action
            for k, seen in counts.by_topic.items()
            if (choice := decide(seen, params)) and choice.action != fallback.get(k[0])
        }
        says = {a.id: a.says for a in training.ruleset.actions if a.role == "agent"}
        return _NmfChat(Interpreter(training.ruleset, scorers=[]), model, rules, fallback, training.information, says)
