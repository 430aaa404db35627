"""One BLAS thread for work made of many small vector operations.

BLAS splits even a dot product of a few hundred thousand numbers over every
core.  For the short operations that dominate an online update or an L-BFGS
iteration, its threads wake, wait and spin for work one core does in
microseconds, and on a machine whose cores are shared they also fight the
thread that does the work (worse beside torch's idle OpenMP threads after
training).  Both users are of that kind: a curiosity plugin's online update (a
few dozen products of vectors with matrices of some hundred rows) and the topic
estimator's L-BFGS-B fit (BLAS for each vector operation over the coefficients);
on two cores each ran faster on one thread (the commits that limited them give the
figures).  The limit is the process's while the block runs: BLAS called meanwhile
from another thread runs on one thread too.
"""

from __future__ import annotations

_CONTROLLER = None  # the process's BLAS libraries, found once (threadpoolctl inspects the loaded libraries: ~20 ms)


def one_blas_thread():
    """A context in which numpy's and scipy's BLAS run on one thread (``threadpoolctl``; about 15 us to enter)."""
    global _CONTROLLER
    if _CONTROLLER is None:
        # scipy's own BLAS is a library apart from numpy's; load it before the libraries are listed (free where
        # scipy.optimize, as the estimator's fit, or scipy.linalg, as the plugin's updates, is loaded already)
        from scipy.linalg import cython_blas  # noqa: F401
        from threadpoolctl import ThreadpoolController

        _CONTROLLER = ThreadpoolController()
    return _CONTROLLER.limit(limits=1, user_api="blas")
