"""Atomic file output: every result, figure, video and checkpoint of zmpwalk is written through here.

A file is written to a temporary name in its own folder and renamed onto its target only when
complete (``os.replace`` is atomic on POSIX), so a killed run never leaves a half-written result;
the temporary file is removed on failure. Files get mode 0644 (``mkstemp`` makes 0600).
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from zmpwalk.jsonsafe import json_safe

FILE_MODE = 0o644


@contextmanager
def atomic_path(path: str | os.PathLike, suffix: str = "") -> Iterator[str]:
    """Yield a temporary path next to ``path`` (parents created); on success it replaces ``path``.

    ``suffix`` keeps the extension for writers that infer the format from the name.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=suffix or ".tmp")
    os.close(fd)
    try:
        yield tmp
        os.chmod(tmp, FILE_MODE)
        os.replace(tmp, target)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (flushed to disk before the rename)."""
    with atomic_path(path) as tmp, open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    return Path(path)


def atomic_write_text(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def atomic_write_json(path: str | os.PathLike, obj) -> Path:
    """Write ``obj`` as indented, strict JSON (:func:`zmpwalk.jsonsafe.json_safe`) atomically."""
    text = json.dumps(json_safe(obj), indent=2, allow_nan=False)
    return atomic_write_bytes(path, (text + "\n").encode())
