"""Topic-state estimation (thesis section 4.5.3).

A logistic-regression classifier maps a customer utterance to a topic or to the
extra class 'no state update'.  It is trained on the example utterances of the
rule set's *customer topic triggers* (labelled with their topic) and of every
other customer action (labelled 'no state update').  The thesis balanced the
classes by randomly subsampling the 'no update' actions; we keep every example
and balance with class weights instead, which is deterministic and uses all the
evidence the file holds.  Agent actions that are triggers set the topic
directly; that happens in the interpreter.
"""

from __future__ import annotations

import math

import numpy as np

from .errors import ParameterError
from .logistic import fit_logistic

NO_UPDATE = "(no update)"


class TopicStateEstimator:
    """Predict the new topic state, or no update, from an utterance vector."""

    def __init__(self, C: float = 10.0, max_iter: int = 2000):
        self.C = C
        self.max_iter = max_iter

    def fit_vectors(self, vectors, owners, ruleset) -> TopicStateEstimator:
        """Fit from utterance vectors (rows), the customer action of each, and the rule set."""
        labels = training_labels(owners, ruleset)
        self.classes_ = tuple(sorted(set(labels), key=lambda c: (c == NO_UPDATE, c)))
        self.n_examples_ = len(labels)
        n_features = vectors.shape[1] if vectors is not None else 0
        if len(self.classes_) < 2:
            # nothing to tell apart: a constant estimator (often: no topics at all)
            self.coef_ = np.zeros((1, n_features))
            self.intercept_ = np.zeros(1)
            self._by_feature = np.ascontiguousarray(self.coef_.T)
            return self
        if not self.C > 0:
            raise ParameterError(f"C must be positive, not {self.C!r}")
        fitted_classes = sorted(self.classes_)
        coef, intercept = fit_logistic(vectors, labels, fitted_classes, C=self.C, max_iter=self.max_iter)
        order = [fitted_classes.index(c) for c in self.classes_]
        if coef.shape[0] == 1:  # binary: one row for fitted_classes[1]
            coef = np.vstack([-coef[0] / 2, coef[0] / 2])
            intercept = np.array([-intercept[0] / 2, intercept[0] / 2])
        self.coef_ = np.ascontiguousarray(coef[order])
        self.intercept_ = intercept[order]
        self._by_feature = np.ascontiguousarray(self.coef_.T)  # one row per feature: a turn reads a few rows
        return self

    def fitted_state(self) -> tuple[dict, dict]:
        """(parameters and classes, arrays): what :meth:`from_fitted_state` rebuilds it from."""
        plain = {"C": self.C, "max_iter": self.max_iter, "classes": list(self.classes_), "n_examples": self.n_examples_}
        return plain, {"coef": self.coef_, "intercept": self.intercept_}

    @classmethod
    def from_fitted_state(cls, plain: dict, arrays: dict) -> TopicStateEstimator:
        """The fitted estimator :meth:`fitted_state` described."""
        out = cls(C=float(plain["C"]), max_iter=int(plain["max_iter"]))
        out.classes_ = tuple(plain["classes"])
        out.n_examples_ = int(plain["n_examples"])
        coef, intercept = (
            np.asarray(arrays["coef"], dtype=np.float64),
            np.asarray(arrays["intercept"], dtype=np.float64),
        )
        if coef.ndim != 2 or coef.shape[0] != intercept.shape[0]:
            raise ValueError("coefficients and intercepts differ in shape")
        out.coef_, out.intercept_ = np.ascontiguousarray(coef), intercept
        out._by_feature = np.ascontiguousarray(out.coef_.T)
        return out

    def probabilities(self, indices, weights) -> dict[str, float]:
        """P(class | utterance) for every class, topics and 'no update'."""
        if not hasattr(self, "classes_"):
            raise RuntimeError("TopicStateEstimator is not fitted; call fit() first")
        if len(self.classes_) < 2:
            return {c: 1.0 for c in self.classes_}
        logits = (weights @ self._by_feature[indices] + self.intercept_).tolist()
        top = max(logits)
        exps = [math.exp(x - top) for x in logits]
        total = sum(exps)
        return {c: x / total for c, x in zip(self.classes_, exps)}

    def predict(self, indices, weights) -> tuple[str | None, dict[str, float]]:
        """The new topic (None: no update) and the class probabilities."""
        probs = self.probabilities(indices, weights)
        if not probs:
            return None, probs
        best = max(self.classes_, key=lambda c: (probs[c], c == NO_UPDATE))
        return (None if best == NO_UPDATE else best), probs


def training_labels(owners, ruleset) -> list[str]:
    """The estimator's label for each utterance, from the customer action it belongs to.

    A customer trigger's utterances are labelled with its topic, every other
    customer action's with 'no update'; with no customer trigger at all there
    is nothing to learn and every label is 'no update'.
    """
    topic_of = ruleset.triggers_of("customer")
    return [topic_of.get(owner, NO_UPDATE) for owner in owners]
