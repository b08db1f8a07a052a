"""Atomic file output: every result, figure, video and checkpoint of zmpwalk is written through here.

A file is written to a temporary name in its own folder and renamed onto its target only when
complete (``os.replace`` is atomic on POSIX), so a killed run never leaves a half-written result;
the temporary file is removed on failure. Files get mode 0644 (``mkstemp`` makes 0600).

The target must be a regular file or a new path: a folder, a named pipe, a device or a socket is
refused with :class:`~zmpwalk.errors.OutputPathError` (a rename would replace it with a regular
file). A symbolic link is followed: the file it points to is replaced and the link stays. An
``OSError`` while writing (disk full, quota) is re-raised naming the target, not the temp file.

:func:`atomic_group` stages several files and renames them only when all are complete, so a
command that writes a CSV and a plot leaves neither when the plot fails.
"""

from __future__ import annotations

import json
import os
import stat
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from zmpwalk.errors import OutputPathError
from zmpwalk.jsonsafe import json_safe

FILE_MODE = 0o644
#: Characters of the target's name kept in the temp file's name (the rest would overflow NAME_MAX).
_PREFIX_CHARS = 40

_KINDS = ((stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a named pipe"), (stat.S_ISCHR, "a character device"),
          (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"))


def special_kind(mode: int) -> str | None:
    """``"a folder"``, ``"a named pipe"``, ... for a non-regular ``st_mode``; None for a regular file."""
    for test, kind in _KINDS:
        if test(mode):
            return kind
    return None if stat.S_ISREG(mode) else "not a regular file"


def check_regular_target(path: str | os.PathLike) -> Path:
    """``path`` (symbolic links resolved) if it is a regular file or does not exist yet.

    Raises:
        OutputPathError: ``path`` is a folder, a named pipe, a device or a socket.
    """
    target = Path(os.path.realpath(path)) if os.path.islink(path) else Path(path)
    try:
        mode = os.stat(target).st_mode
    except FileNotFoundError:
        return target
    except NotADirectoryError:
        return target  # a parent is a file: the mkdir below says so
    kind = special_kind(mode)
    if kind is not None:
        raise OutputPathError(f"output {str(path)!r} is {kind}; expected a regular file or a new path")
    return target


def _named(exc: OSError, target: Path) -> OSError:
    """``exc`` with the target's name instead of a temp file's (or none)."""
    return type(exc)(exc.errno, exc.strerror or str(exc), str(target))


def _stage(path: str | os.PathLike, suffix: str) -> tuple[Path, str]:
    target = check_regular_target(path)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
    except FileExistsError:
        raise OutputPathError(f"output {str(path)!r}: a parent is a file, not a folder; expected a "
                              "path in a folder") from None
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name[:_PREFIX_CHARS]}.",
                               suffix=suffix or ".tmp")
    os.close(fd)
    return target, tmp


def _commit(path, target: Path, tmp: str) -> None:
    check_regular_target(path)  # it may have changed while we wrote
    os.chmod(tmp, FILE_MODE)
    os.replace(tmp, target)


@contextmanager
def atomic_path(path: str | os.PathLike, suffix: str = "") -> Iterator[str]:
    """Yield a temporary path next to ``path`` (parents created); on success it replaces ``path``.

    ``suffix`` keeps the extension for writers that infer the format from the name.

    Raises:
        OutputPathError: ``path`` is not a regular file or a new path, or a parent is a file.
        OSError: writing failed (named after ``path``).
    """
    target, tmp = _stage(path, suffix)
    try:
        try:
            yield tmp
        except OSError as exc:
            if exc.filename in (None, tmp):
                raise _named(exc, target) from exc
            raise
        _commit(path, target, tmp)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


class AtomicGroup:
    """Temp paths of several targets, all renamed at the end of :func:`atomic_group`."""

    def __init__(self) -> None:
        self._staged: list[tuple[str | os.PathLike, Path, str]] = []

    def path(self, path: str | os.PathLike, suffix: str = "") -> str:
        """A temporary path for ``path`` (as :func:`atomic_path`)."""
        target, tmp = _stage(path, suffix)
        self._staged.append((path, target, tmp))
        return tmp


@contextmanager
def atomic_group() -> Iterator[AtomicGroup]:
    """Stage files with ``group.path(target)``; on success all are renamed, on failure none is.

    The renames happen one after another (each atomic): a crash between two of them can leave
    the first file only, never a partial one.
    """
    group = AtomicGroup()
    try:
        try:
            yield group
        except OSError as exc:
            for _path, target, tmp in group._staged:
                if exc.filename == tmp:
                    raise _named(exc, target) from exc
            if exc.filename is None and group._staged:  # e.g. ENOSPC: the file being written
                raise _named(exc, group._staged[-1][1]) from exc
            raise
        for path, _target, _tmp in group._staged:
            check_regular_target(path)
        for path, target, tmp in group._staged:
            _commit(path, target, tmp)
    finally:
        for _path, _target, tmp in group._staged:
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
