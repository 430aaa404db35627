"""L2-regularised logistic regression with balanced class weights, fit by L-BFGS-B: the topic estimator's model.

The objective, its parameter layout and the optimiser's options are scikit-learn's
``LogisticRegression(C=C, class_weight="balanced")`` with its default solver (lbfgs):
a mean of the class-weighted losses plus ``||W||^2 / (2 C n)`` (the intercepts not
penalised), binomial for two classes and multinomial for more, started from zero.
The two fits agree to the optimiser's tolerance (a test compares them).  It is written
here because the runtime fits it at every uncached load: importing scikit-learn's
linear models takes longer than this fit on a rule set of a thousand rules.
"""

from __future__ import annotations

import numpy as np

from .blas_threads import one_blas_thread


def fit_logistic(X, labels, classes, *, C: float, max_iter: int, tol: float = 1e-4) -> tuple[np.ndarray, np.ndarray]:
    """(coefficients, intercepts) for ``labels`` (one per row of ``X``) drawn from ``classes`` (sorted, two or more).

    Two classes give one row (the log-odds of ``classes[1]``), as scikit-learn's binomial model does; more give one
    row per class.
    """
    from scipy.optimize import minimize  # imported here: only an uncached load fits

    index = {c: i for i, c in enumerate(classes)}
    y = np.fromiter((index[c] for c in labels), dtype=np.intp, count=len(labels))
    n_samples, n_features = X.shape
    counts = np.bincount(y, minlength=len(classes))
    weights = (n_samples / (len(classes) * counts))[y]  # 'balanced'
    weight_sum = float(weights.sum())
    l2 = 1.0 / (C * weight_sum)
    X = X.tocsr() if hasattr(X, "tocsr") else np.asarray(X, dtype=np.float64)
    XT = X.T.tocsr() if hasattr(X, "tocsr") else X.T
    if len(classes) == 2:
        target = (y == 1).astype(np.float64)

        def loss_gradient(w):
            raw = X @ w[:-1] + w[-1]
            # log(1 + exp(raw)) - target * raw, and its derivative, without overflow either way
            loss = np.logaddexp(0.0, raw) - target * raw
            pointwise = weights * (_sigmoid(raw) - target) / weight_sum
            grad = np.empty_like(w)
            grad[:-1] = XT @ pointwise + l2 * w[:-1]
            grad[-1] = pointwise.sum()
            return float((weights * loss).sum() / weight_sum) + 0.5 * l2 * float(w[:-1] @ w[:-1]), grad

        w0 = np.zeros(n_features + 1)
    else:
        k = len(classes)
        rows = np.arange(n_samples)

        def loss_gradient(w):
            # w holds the (k, n_features + 1) parameters in column order: a feature's classes side by side
            W = w.reshape((k, n_features + 1), order="F")
            raw = np.asarray(X @ W[:, :-1].T) + W[:, -1]
            top = raw.max(axis=1, keepdims=True)
            exp = np.exp(raw - top)
            total = exp.sum(axis=1, keepdims=True)
            loss = np.log(total[:, 0]) + top[:, 0] - raw[rows, y]
            pointwise = exp / total
            pointwise[rows, y] -= 1.0
            pointwise *= (weights / weight_sum)[:, None]
            grad = np.empty((k, n_features + 1), order="F")
            grad[:, :-1] = np.asarray(XT @ pointwise).T + l2 * W[:, :-1]
            grad[:, -1] = pointwise.sum(axis=0)
            coef = W[:, :-1].ravel()
            penalty = 0.5 * l2 * float(coef @ coef)
            return float((weights * loss).sum() / weight_sum) + penalty, grad.ravel(order="F")

        w0 = np.zeros(k * (n_features + 1))
    with one_blas_thread():  # L-BFGS-B calls BLAS for each of its many short vector operations
        result = minimize(
            loss_gradient,
            w0,
            method="L-BFGS-B",
            jac=True,
            options={"maxiter": max_iter, "maxls": 50, "gtol": tol, "ftol": 64 * np.finfo(float).eps},
        )
    if len(classes) == 2:
        return result.x[None, :-1], result.x[-1:]
    W = result.x.reshape((len(classes), n_features + 1), order="F")
    return np.ascontiguousarray(W[:, :-1]), W[:, -1].copy()


def _sigmoid(raw: np.ndarray) -> np.ndarray:
    out = np.empty_like(raw)
    positive = raw >= 0
    out[positive] = 1.0 / (1.0 + np.exp(-raw[positive]))
    e = np.exp(raw[~positive])
    out[~positive] = e / (1.0 + e)
    return out
