"""Output paths checked before any work starts, so that a bad path never costs a simulation.

:func:`check_output_file` accepts a path when the file can be written there: the path is not
empty, names no folder and no special file (named pipe, device, socket), an existing file is
writable, and the nearest existing folder above it is a folder in which a file can be created
(probed by creating and removing an empty temp file, so read-only mounts, ``/proc`` and missing
permissions are all caught; nothing is left behind). Missing parent folders are fine: the atomic
writer creates them. :func:`check_output_dir` does the same for an output folder and the files a
command writes in it. Messages name the path and what was expected, in the format of
:mod:`zmpwalk.validate`; they are :class:`~zmpwalk.errors.OutputPathError` (exit 2 in the CLI).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterable
from pathlib import Path

from zmpwalk.atomic import special_kind
from zmpwalk.errors import OutputPathError


def _nearest_existing(path: Path) -> Path:
    p = path
    while True:
        try:
            os.stat(p)
            return p
        except (FileNotFoundError, NotADirectoryError):
            if p.parent == p:
                return p
            p = p.parent


def _probe_folder(folder: Path, label: str) -> None:
    """Create and remove an empty temp file in ``folder`` (the only sure writability test)."""
    try:
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".zmpwalk-probe-")
    except OSError as exc:
        raise OutputPathError(f"{label}: cannot create a file in {str(folder)!r} "
                              f"({exc.strerror or exc}); expected a writable folder") from None
    os.close(fd)
    os.remove(tmp)


def _check_parents(path: Path, label: str) -> None:
    """The nearest existing ancestor of ``path`` must be a writable folder."""
    anc = _nearest_existing(path.parent if str(path.parent) else Path("."))
    kind = special_kind(os.stat(anc).st_mode)
    if kind is not None and kind != "a folder":
        raise OutputPathError(f"{label}: {str(anc)!r} is {kind}, not a folder; expected a path "
                              "whose parents are folders")
    if kind is None:
        raise OutputPathError(f"{label}: {str(anc)!r} is a file, not a folder; expected a path "
                              "whose parents are folders")
    _probe_folder(anc, label)


def _check_name(path: Path, label: str) -> None:
    text = str(path)
    if not text.strip():
        raise OutputPathError(f"{label} is empty; expected a path")
    if "\x00" in text:
        raise OutputPathError(f"{label} contains a NUL character; expected a path")
    anc = _nearest_existing(path.parent if str(path.parent) else Path("."))
    try:
        name_max = os.pathconf(anc if os.path.isdir(anc) else ".", "PC_NAME_MAX")
    except (OSError, ValueError):
        name_max = 255
    for part in path.parts:
        if len(os.fsencode(part)) > name_max:
            raise OutputPathError(f"{label}: the name {part[:20]!r}... has {len(os.fsencode(part))} "
                                  f"bytes; expected at most {name_max}")


def _label(path, flag: str | None) -> str:
    """How the message names the path: ``--plot 'x.png'``; ``'x.png'`` for ``flag=""`` (argparse
    prefixes the flag itself); ``output 'x.png'`` for None."""
    if flag is None:
        return f"output {str(path)!r}"
    return f"{flag} {str(path)!r}" if flag else repr(str(path))


def check_output_file(path: str | os.PathLike, flag: str | None = None) -> Path:
    """``Path(path)`` if a file can be written there (see the module docstring).

    ``flag`` (e.g. ``"--plot"``) names the path in the message.

    Raises:
        OutputPathError: the path is empty, a folder, a special file, read-only, or under a file
            or an unwritable folder.
    """
    p = Path(path) if str(path) else Path("")
    label = _label(path, flag)
    if not str(path).strip():
        raise OutputPathError(f"{label} is empty; expected a file path")
    _check_name(p, label)
    if str(path).endswith(os.sep) or str(path).endswith("/."):
        raise OutputPathError(f"{label} ends with a folder separator; expected a file path")
    try:
        mode = os.stat(p).st_mode
    except FileNotFoundError:
        mode = None
    except NotADirectoryError:
        mode = None  # a parent is a file: _check_parents says so
    if mode is not None:
        kind = special_kind(mode)
        if kind == "a folder":
            raise OutputPathError(f"{label} is a folder; expected a file path, e.g. "
                                  f"{os.path.join(str(path), 'out' + (p.suffix or '.txt'))!r}")
        if kind is not None:
            raise OutputPathError(f"{label} is {kind}; expected a regular file or a new path")
        if not os.access(p, os.W_OK):
            raise OutputPathError(f"{label} is read-only; expected a writable file")
    _check_parents(p, label)
    return p


def check_output_dir(path: str | os.PathLike, flag: str | None = None,
                     files: Iterable[str] = (), dirs: Iterable[str] = ()) -> Path:
    """``Path(path)`` if it is (or can be made) a writable folder; ``files`` and ``dirs`` inside it
    (names relative to it) must be writable files and folders too.

    Raises:
        OutputPathError: as :func:`check_output_file`, or the path is a file.
    """
    p = Path(path)
    label = _label(path, flag)
    if not str(path).strip():
        raise OutputPathError(f"{label} is empty; expected a folder path")
    _check_name(p, label)
    try:
        mode = os.stat(p).st_mode
    except (FileNotFoundError, NotADirectoryError):
        mode = None
    if mode is None:
        _check_parents(p, label)
        return p
    kind = special_kind(mode)
    if kind != "a folder":
        raise OutputPathError(f"{label} is {kind or 'a file'}; expected a folder")
    _probe_folder(p, label)
    for name in files:
        check_output_file(p / name, flag)
    for name in dirs:
        q = p / name
        if q.exists() and not q.is_dir():
            raise OutputPathError(f"{_label(q, flag)} is a file; expected a folder")
        if q.is_dir():
            _probe_folder(q, _label(q, flag))
    return p


def check_distinct(paths: dict[str, str | os.PathLike]) -> None:
    """Raise :class:`OutputPathError` when two flags of ``{flag: path}`` name the same file."""
    seen: dict[str, str] = {}
    for flag, path in paths.items():
        key = os.path.normcase(os.path.realpath(os.path.abspath(str(path))))
        if key in seen:
            raise OutputPathError(f"{seen[key]} and {flag} both name {str(path)!r}; expected "
                                  "different files")
        seen[key] = flag
