import numpy as np
import pytest
import scipy.optimize
from scipy import sparse
from scipy.optimize import minimize
from sklearn.linear_model import LogisticRegression
from threadpoolctl import threadpool_info

from cuecard.runtime.logistic import fit_logistic


def _data(n_classes, seed=0):
    rng = np.random.default_rng(seed)
    n, d = 300, 40
    X = sparse.random(n, d, density=0.15, random_state=seed, format="csr") * 3
    true = rng.normal(size=(n_classes, d))
    labels = [f"c{int(i)}" for i in np.argmax(X @ true.T + rng.normal(size=(n, n_classes)), axis=1)]
    labels[:5] = ["c0"] * 5  # unbalanced classes: the class weights matter
    return X, labels


@pytest.mark.parametrize("n_classes", [2, 3, 5])
@pytest.mark.parametrize("C", [0.1, 10.0])
def test_the_fit_is_scikit_learns_balanced_logistic_regression(n_classes, C):
    """The topic estimator's regression is scikit-learn's (same objective, layout and optimiser), to its tolerance."""
    X, labels = _data(n_classes)
    classes = sorted(set(labels))
    coef, intercept = fit_logistic(X, labels, classes, C=C, max_iter=2000)
    reference = LogisticRegression(C=C, max_iter=2000, class_weight="balanced").fit(X, labels)
    assert list(reference.classes_) == classes
    assert coef.shape == reference.coef_.shape and intercept.shape == reference.intercept_.shape
    np.testing.assert_allclose(coef, reference.coef_, atol=1e-6)
    np.testing.assert_allclose(intercept, reference.intercept_, atol=1e-6)


def test_dense_input_and_extreme_scores_stay_finite():
    X = np.array([[0.0, 1.0], [0.0, 2.0], [800.0, 0.0], [900.0, 0.0]])
    coef, intercept = fit_logistic(X, ["a", "a", "b", "b"], ["a", "b"], C=1e6, max_iter=200)
    assert np.all(np.isfinite(coef)) and np.all(np.isfinite(intercept))
    assert (X @ coef[0] + intercept[0])[2] > 0 > (X @ coef[0] + intercept[0])[0]


def _blas_threads():
    return sorted((lib["filepath"], lib["num_threads"]) for lib in threadpool_info() if lib["user_api"] == "blas")


def test_the_fit_runs_blas_on_one_thread_and_gives_the_threads_back(monkeypatch):
    """L-BFGS-B's short vector operations run on one BLAS thread (faster on shared cores); the setting is restored."""
    before = _blas_threads()
    during = []

    def watched(*args, **kwargs):
        during.append(_blas_threads())
        return minimize(*args, **kwargs)

    monkeypatch.setattr(scipy.optimize, "minimize", watched)
    X, labels = _data(3)
    fit_logistic(X, labels, sorted(set(labels)), C=1.0, max_iter=100)
    assert len(during) == 1
    assert [path for path, _ in during[0]] == [path for path, _ in before]  # numpy's BLAS and scipy's, both limited
    assert all(threads == 1 for _, threads in during[0])
    assert _blas_threads() == before
