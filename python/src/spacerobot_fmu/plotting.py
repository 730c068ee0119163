"""Figures to files: matplotlib's pyplot on the Agg backend (no display needed) and saving a
figure. Needs matplotlib (the [plot] extra), imported on first use so that importing a module
that plots costs nothing until it does; imports nothing of this package."""

from __future__ import annotations

from pathlib import Path


def pyplot():
    """matplotlib.pyplot, on the Agg backend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig, path: Path, dpi: int) -> Path:
    """Lay the figure out, write it to `path` and close it."""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    pyplot().close(fig)
    return path
