"""Building a whole rule set at once, without the garbage collector's pauses.

Loading a rule set makes hundreds of thousands of small objects (YAML nodes,
actions, rules, spans) that all live on.  CPython's cyclic collector runs
every few hundred allocations and walks the young objects each time, which
doubles the time of such a build for nothing: none of these objects is
garbage yet.  Pausing it for the build, and only for the build, is the
remedy the CPython documentation gives for this case.

A rule set that was built lives as long as its interpreter, and right after
the pause the collector's young passes would still walk all of it, once per
generation (`benchmarks/runtime.py` prints the collector's share of a load).
``long_lived`` hands everything alive to the oldest generation at the end of
the pause instead (``gc.freeze`` then ``gc.unfreeze``, which moves the frozen
objects to the oldest generation): nothing is exempt from collection, a full
collection still visits it, but no young pass does.  The objects the rest of
the process made before the build move there too, so cyclic garbage among
them waits for a full collection.
"""

from __future__ import annotations

import contextlib
import gc


@contextlib.contextmanager
def collector_paused(*, long_lived: bool = False):
    """No cyclic garbage collection inside the block; as it was after (also on an error).

    ``long_lived``: what the block built lives on; at its end (the outermost pause only) everything alive is
    handed to the collector's oldest generation.
    """
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            if long_lived:
                gc.freeze()
                gc.unfreeze()
            gc.enable()
