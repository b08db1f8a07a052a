"""Matplotlib, headless: the one place figures get their backend and are written.

Every plot of zmpwalk (walks, schedules, plans, speed changes, the reproduction report) draws on
:func:`pyplot` (the ``Agg`` backend, imported on first use so that the CLI starts fast) and
writes with :func:`save_png` (atomic, parent folders created, the figure closed).
"""

from __future__ import annotations

import os
from pathlib import Path

from zmpwalk.atomic import atomic_path


def pyplot():
    """``matplotlib.pyplot`` on the headless ``Agg`` backend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_png(fig, path: str | os.PathLike, dpi: int) -> Path:
    """Write ``fig`` as PNG to ``path`` atomically at ``dpi``, close it; returns the path."""
    try:
        with atomic_path(path, ".png") as tmp:
            fig.savefig(tmp, dpi=dpi, format="png")
    finally:
        pyplot().close(fig)
    return Path(path)
