"""Progress bars on stderr (tqdm), shown only where someone watches and nobody asked for quiet.

``enabled(None)`` is True when stderr is a terminal and neither the CLI's ``--quiet`` (which sets
:data:`QUIET`) nor ``ZMPWALK_QUIET=1`` asked for silence; an explicit True/False wins. Bars never
go to stdout, so ``--json`` output stays one object.
"""

from __future__ import annotations

import os
import sys

#: Set by the CLI's ``--quiet``.
QUIET = False


def enabled(flag: bool | None = None) -> bool:
    """Whether to draw a bar (see the module docstring)."""
    if flag is not None:
        return bool(flag)
    if QUIET or os.environ.get("ZMPWALK_QUIET", "") not in ("", "0"):
        return False
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):  # a replaced or closed stderr
        return False


class _NoBar:
    def update(self, n: int = 1) -> None:
        pass

    def set_postfix(self, *args, **kwargs) -> None:
        pass

    def set_description(self, *args, **kwargs) -> None:
        pass

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def bar(total: int, desc: str = "", unit: str = "it", flag: bool | None = None, initial: int = 0):
    """A tqdm bar on stderr over ``total`` units, or a silent stand-in (same methods)."""
    if not enabled(flag):
        return _NoBar()
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, desc=desc, unit=unit, dynamic_ncols=True,
                file=sys.stderr, leave=False)
