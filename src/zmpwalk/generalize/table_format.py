"""The file format of a learned-height table: ``{"L,T": [C, b1, b2, a1, a2], ...}``.

Keys are ``"step length [m],step period [s]"``, values the Fourier terms [m] (DESIGN 3.3 order),
optionally wrapped as ``{"table": {...}}`` (the package data, ``zmpwalk/data/learned_<robot>.json``).
Read by :mod:`zmpwalk.generalize.table` (the learned tables and their models) and by
:mod:`zmpwalk.transition` (``--table``); it lives here, in the lower of the two layers.
"""

from __future__ import annotations

import json
import math
from importlib import resources
from pathlib import Path

import numpy as np

from zmpwalk.errors import InvalidParameter

HeightTable = dict[tuple[float, float], tuple[float, float, float, float, float]]


def _key(text: str) -> tuple[float, float]:
    parts = str(text).split(",")
    try:
        L, T = (float(p) for p in parts)
    except ValueError:
        raise InvalidParameter(
            f"table key {text!r} is not 'L,T'; expected step length [m] and period [s]") from None
    if not (math.isfinite(L) and math.isfinite(T)):
        raise InvalidParameter(f"table key {text!r} is not finite")
    return round(L, 6), round(T, 6)


def parse_table(doc: object, origin: str = "table") -> HeightTable:
    """A table from its JSON document (``{"L,T": [C, b1, b2, a1, a2], ...}``).

    Raises:
        InvalidParameter: not a mapping, a bad key, or a value that is not 5 finite numbers.
    """
    if isinstance(doc, dict) and set(doc) == {"table"}:
        doc = doc["table"]
    if not isinstance(doc, dict):
        raise InvalidParameter(f"{origin} is a {type(doc).__name__}; expected a JSON object "
                               '{"L,T": [C, b1, b2, a1, a2]}')
    table: HeightTable = {}
    for k, v in doc.items():
        try:
            vec = np.asarray(v, dtype=float).ravel()
        except (TypeError, ValueError):
            vec = np.array([])
        if vec.shape != (5,) or not np.isfinite(vec).all():
            raise InvalidParameter(
                f"{origin}[{k!r}] = {v!r}; expected 5 finite numbers [C, b1, b2, a1, a2] [m]")
        table[_key(k)] = tuple(float(x) for x in vec)  # type: ignore[assignment]
    return table


def load_table(path: str | Path | None, robot: str) -> tuple[HeightTable, str | None]:
    """The learned table of ``path``, else the packaged ``learned_<robot>.json``, else empty.

    Returns ``(table, where it came from or None)``.

    Raises:
        InvalidParameter: ``path`` is unreadable or not valid JSON of the documented shape.
    """
    if path is not None:
        if Path(path).exists() and not Path(path).is_file():  # a FIFO would block the read
            raise InvalidParameter(f"--table {path}: not a regular file; expected a JSON file")
        try:
            doc = json.loads(Path(path).read_text())
        except (OSError, ValueError, RecursionError) as exc:
            raise InvalidParameter(f"--table {path}: {exc}") from None
        return parse_table(doc, str(path)), str(path)
    res = resources.files("zmpwalk").joinpath("data", f"learned_{robot}.json")
    if res.is_file():
        return parse_table(json.loads(res.read_text()), f"learned_{robot}.json"), \
            f"zmpwalk/data/learned_{robot}.json"
    return {}, None
