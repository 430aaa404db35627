"""One BLAS thread for work made of many small vector operations.

BLAS splits even a dot product of a few hundred thousand numbers over every
core.  For the short operations that dominate an online update or an L-BFGS
iteration, its threads wake, wait and spin for work one core does in
microseconds, and on a machine whose cores are shared they also fight the
thread that does the work.  Measured on two cores: a curiosity plugin's online
update took 2.4-3.3 ms against 0.8 ms on one thread (worse beside torch's idle
OpenMP threads after training), and the topic estimator's fit on a 10,000-rule
set 0.60-1.16 s against 0.34-0.48 s (L-BFGS-B's steps call BLAS for every
vector operation).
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
