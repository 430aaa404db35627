"""Writing the evaluation's pictures: headless, atomically, and never leaving a figure open."""

from __future__ import annotations

from cuecard.runtime.atomic_files import atomic_writer


def pyplot():
    """matplotlib's pyplot on the Agg backend (no screen needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_png(fig, path: str, *, dpi: int = 120) -> None:
    """Write ``fig`` to ``path`` as a PNG (temp file, then rename) and close it, also on failure."""
    try:
        with atomic_writer(path, binary=True) as fh:
            fig.savefig(fh, format="png", dpi=dpi)
    finally:
        pyplot().close(fig)
