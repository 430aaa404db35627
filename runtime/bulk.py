"""Building a whole rule set at once, without the garbage collector's pauses.

Loading a rule set makes hundreds of thousands of small objects (YAML nodes,
actions, rules, spans) that all live on.  CPython's cyclic collector runs
every few hundred allocations and walks the young objects each time, which
doubles the time of such a build for nothing: none of these objects is
garbage yet.  Pausing it for the build, and only for the build, is the
remedy the CPython documentation gives for this case.
"""

from __future__ import annotations

import contextlib
import gc


@contextlib.contextmanager
def collector_paused():
    """No cyclic garbage collection inside the block; as it was after (also on an error)."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()
