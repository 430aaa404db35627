"""Where the data-parallel steps of a compile run: in this process, or as Dask tasks on a cluster.

A step that is the same function over parts of the corpus (vectorising,
assigning utterances to clusters, counting over the replays of the
interactions) asks the state's :class:`Workers` to ``map`` it over
partitions and combines the results in partition order, so the result is
the same bytes wherever the parts ran.  The clustering of the sample and the
topic loop run once, here.

:class:`InProcess` (the default) runs each part in turn; :class:`DaskWorkers`
sends them to a ``dask.distributed`` scheduler: an existing cluster's
address (``cuecard compile --dask tcp://host:8786``) or a local cluster of N
worker processes (``--workers N``).  Dask is an optional extra
(``pip install 'cuecard[dask]'``); without it the compile runs as before.
"""

from __future__ import annotations

import contextlib
import pickle
from collections.abc import Callable, Iterator, Sequence

from cuecard.runtime.errors import CompileError

from .progress import advance


class WorkersError(CompileError):
    """The Dask cluster could not be used (not installed, unreachable)."""


def partitions(items: Sequence, parts: int) -> list[Sequence]:
    """``items`` cut into at most ``parts`` contiguous slices of near-equal size, in order (none empty)."""
    n = len(items)
    parts = max(1, min(parts, n))
    bounds = [round(k * n / parts) for k in range(parts + 1)]
    return [items[bounds[k] : bounds[k + 1]] for k in range(parts) if bounds[k + 1] > bounds[k]]


class InProcess:
    """Every part in this process, one after the other: the compile as it always ran.

    ``parts`` > 1 cuts the work as a cluster would, to check that the result does not depend on it.
    """

    def __init__(self, parts: int = 1):
        self.parts = parts
        self.partitioned = parts > 1  # the steps take their partitioned path (else: the whole corpus at once)

    def map(self, fn: Callable, items: Sequence, what: str = "", **shared) -> list:
        """``[fn(part, **shared) for part in partitions(items, parts)]``, in order.

        ``what`` names the step in the progress reports of a cluster; here the steps report themselves, as always.
        """
        return self.map_parts(fn, partitions(items, self.parts), what, **shared)

    def map_parts(self, fn: Callable, parts: list, what: str = "", **shared) -> list:
        """``[fn(part, **shared) for part in parts]``, in order."""
        return [fn(part, **shared) for part in parts]


class DaskWorkers:
    """Parts as tasks on a Dask cluster; ``shared`` values are sent to every worker once."""

    partitioned = True

    def __init__(self, client, parts: int | None = None):
        self.client = client
        workers = len(client.scheduler_info().get("workers", {})) or 1
        self.parts = parts or 4 * workers  # a few per worker, so a slow one holds up less

    def map(self, fn: Callable, items: Sequence, what: str = "", **shared) -> list:
        return self.map_parts(fn, partitions(items, self.parts), what, **shared)

    def map_parts(self, fn: Callable, parts: list, what: str = "", **shared) -> list:
        if not parts:
            return []
        from dask.distributed import as_completed

        # Pickled here, before they are sent: the client serialises in its own thread, and a large object pickled
        # there while this thread goes on failed at 50,000 interactions ("dictionary changed size during iteration").
        sent = {
            name: self.client.scatter(pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL), broadcast=True, hash=False)
            for name, value in shared.items()
        }
        data = self.client.scatter([pickle.dumps(part, protocol=pickle.HIGHEST_PROTOCOL) for part in parts], hash=False)
        futures = self.client.map(_run_pickled, data, fn=fn, pure=False, **sent)
        if what:
            for done, _ in enumerate(as_completed(futures), 1):
                advance(f"{what} on Dask", done, len(futures))
        return self.client.gather(futures)  # in the order of the parts, whatever order they finished in


def _run_pickled(part: bytes, fn: Callable, **shared: bytes):
    """On a worker: ``fn`` of a part, with the shared values, each sent as the bytes it was pickled to."""
    return fn(pickle.loads(part), **{name: pickle.loads(value) for name, value in shared.items()})


@contextlib.contextmanager
def dask_workers(address: str | None = None, workers: int | None = None) -> Iterator[DaskWorkers]:
    """A :class:`DaskWorkers` on the scheduler at ``address``, or on a local cluster of ``workers`` processes."""
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError as error:
        raise WorkersError(
            "--dask and --workers need Dask's distributed scheduler: pip install 'cuecard[dask]'"
        ) from error
    with contextlib.ExitStack() as stack:
        if address:
            try:
                client = stack.enter_context(Client(address, timeout="10s"))
            except (OSError, TimeoutError) as error:
                raise WorkersError(f"cannot reach the Dask scheduler at {address}: {error}") from error
        else:
            cluster = stack.enter_context(
                LocalCluster(n_workers=workers or 2, threads_per_worker=1, processes=True, dashboard_address=None)
            )
            client = stack.enter_context(Client(cluster))
        yield DaskWorkers(client)
