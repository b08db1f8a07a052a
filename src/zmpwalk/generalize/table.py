"""Learned tables: the walkable learned gaits of one robot, read from ``results.json`` or the
package data, and written back as package data.

Package data, per robot (``zmpwalk/data``):

* ``learned_<robot>.json``: ``{"table": {"L,T": [C, b1, b2, a1, a2]}}`` [m], the format
  :func:`zmpwalk.generalize.table_format.load_table` reads (it accepts exactly that one key, so provenance
  cannot live in this file);
* ``learned_<robot>.meta.json``: where the table came from (``source``: the results file, its
  CMA-ES budget and seed, wall time, when it was written and at which commit of zmpwalk; the
  run's own commit is not in ``results.json``), each speed's learned and baseline
  ``sum_tau2``, the grid speeds left out and why, and the generalisation ``model`` kind in use.

A grid speed enters the table when its scenario finished (``status`` ok) and its learned gait
walked the 10 s re-evaluation without falling.
"""

from __future__ import annotations

import json
import subprocess
import time
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from zmpwalk.atomic import atomic_write_json
from zmpwalk.errors import InvalidParameter
from zmpwalk.gait.height import FOURIER_TERMS as PARAM_NAMES
from zmpwalk.generalize.table_format import parse_table
from zmpwalk.robot import ROBOT_NAMES
from zmpwalk.validate import check_choice

#: Per-speed numbers kept from ``results.json`` (None where the run has none).
COST_KEYS = ("sum_tau2_learned", "sum_tau2_fixed_offset", "sum_tau2_best_fixed", "sum_tau2_rule",
             "rule_height_m", "joule_learned_J", "feedback")


@dataclass(frozen=True)
class LearnedTable:
    """The walkable learned gaits of one robot.

    Attributes:
        robot: registry name.
        speeds: (N, 2) step length [m], step period [s].
        params: (N, 5) learned ``(C, b1, b2, a1, a2)`` [m].
        costs: per speed, the :data:`COST_KEYS` of its scenario (empty from a bare table).
        excluded: grid speeds left out, ``{"step_length_m", "step_period_s", "reason"}``.
        source: provenance (see the module docstring).
    """

    robot: str
    speeds: np.ndarray
    params: np.ndarray
    costs: tuple[dict, ...] = ()
    excluded: tuple[dict, ...] = ()
    source: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        check_choice("robot", self.robot, ROBOT_NAMES)
        S = np.atleast_2d(np.asarray(self.speeds, float)).reshape(-1, 2)
        P = np.atleast_2d(np.asarray(self.params, float)).reshape(-1, 5)
        if len(S) != len(P) or not (np.isfinite(S).all() and np.isfinite(P).all()):
            raise InvalidParameter(
                f"learned table of {self.robot}: {len(S)} speeds and {len(P)} parameter rows; "
                "expected as many of each, all finite")
        object.__setattr__(self, "speeds", S)
        object.__setattr__(self, "params", P)

    def __len__(self) -> int:
        return len(self.speeds)

    def as_mapping(self) -> dict[str, list[float]]:
        """``{"L,T": [C, b1, b2, a1, a2]}`` (the package-data table)."""
        return {f"{L:g},{T:g}": [float(v) for v in p]
                for (L, T), p in zip(self.speeds, self.params, strict=True)}

    @property
    def feedback(self) -> tuple[bool, ...]:
        """Per speed, whether its gait was learned (and is walked) with the balance feedback
        (its scenario's ``feedback``; False where the costs do not say)."""
        if not self.costs:
            return (False,) * len(self)
        return tuple(bool(c.get("feedback")) for c in self.costs)

    def without(self, i: int) -> LearnedTable:
        """The table with row ``i`` left out (for leave-one-out)."""
        keep = np.arange(len(self)) != i
        costs = tuple(c for k, c in enumerate(self.costs) if k != i)
        return LearnedTable(self.robot, self.speeds[keep], self.params[keep], costs,
                            self.excluded, self.source)


def from_results(doc: dict, path: str | None = None) -> LearnedTable:
    """The table of a ``results.json`` document (see the module docstring for what enters)."""
    rows, costs, excluded = [], [], []
    for s in doc.get("scenarios", []):
        L, T = float(s["step_length_m"]), float(s["step_period_s"])
        if s.get("status") != "ok" or not s.get("params"):
            reason = f"{s.get('status')}: {s.get('message', '')}".strip()
        elif s.get("fallen_learned"):
            reason = "the learned gait fell in its 10 s re-evaluation"
        else:
            rows.append(((L, T), [float(s["params"][k]) for k in PARAM_NAMES]))
            costs.append({k: s.get(k) for k in COST_KEYS})
            continue
        excluded.append({"step_length_m": L, "step_period_s": T, "reason": reason[:300]})
    cfg = doc.get("config", {})
    source = {
        "results": path, "robot": doc.get("robot"), "config": cfg,
        "budget": f"CMA-ES population {cfg.get('popsize')} x {cfg.get('iterations')} iterations "
                  f"({(cfg.get('popsize') or 0) * (cfg.get('iterations') or 0)} trials) per speed, "
                  f"seed {cfg.get('seed')}, sigma0 {cfg.get('sigma0')}, cost {cfg.get('cost')}"
                  + (" (reproduce --quick)" if doc.get("quick") else ""),
        "quick": bool(doc.get("quick", False)),
        "wall_time_s": doc.get("wall_time_s"),
        **({"physics": doc["physics"]} if doc.get("physics") else {}),
    }
    if not rows:
        raise InvalidParameter(
            f"results {path or ''} of {doc.get('robot')} have no walkable learned gait; "
            "expected at least one scenario with status ok that did not fall".replace("  ", " "))
    S = np.array([r[0] for r in rows])
    P = np.array([r[1] for r in rows])
    return LearnedTable(str(doc["robot"]), S, P, tuple(costs), tuple(excluded), source)


def read_results(path: str | Path) -> LearnedTable:
    """:func:`from_results` of a ``results.json`` file (raises InvalidParameter if unreadable)."""
    try:
        doc = json.loads(Path(path).read_text())
    except (OSError, ValueError) as exc:
        raise InvalidParameter(f"results {path}: {exc}") from None
    return from_results(doc, str(path))


def _data_file(name: str, folder: str | Path | None = None):
    return Path(folder) / name if folder is not None else resources.files("zmpwalk").joinpath(
        "data", name)


def package_meta(robot: str, folder: str | Path | None = None) -> dict:
    """``learned_<robot>.meta.json`` of ``folder`` (default: the package data); {} if absent."""
    res = _data_file(f"learned_{robot}.meta.json", folder)
    return json.loads(res.read_text()) if res.is_file() else {}


def load_shipped(robot: str, folder: str | Path | None = None) -> LearnedTable:
    """The learned table of ``robot`` from ``folder`` (default: the package data), with the
    costs, exclusions and provenance of its meta file when there is one.

    Raises:
        InvalidParameter: no table for ``robot``, or a malformed one.
    """
    check_choice("robot", robot, ROBOT_NAMES)
    name = f"learned_{robot}.json"
    res = _data_file(name, folder)
    if not res.is_file():
        raise InvalidParameter(f"no learned table {name} for {robot}; expected it in "
                               f"{folder or 'zmpwalk/data'} (zmpwalk reproduce writes it)")
    table = parse_table(json.loads(res.read_text()), name)
    meta = package_meta(robot, folder)
    keys = sorted(table)
    by_key = {(round(c["step_length_m"], 6), round(c["step_period_s"], 6)): c
              for c in meta.get("speeds", [])}
    costs = tuple({k: by_key.get(key, {}).get(k) for k in COST_KEYS} for key in keys)
    return LearnedTable(robot, np.array(keys), np.array([table[k] for k in keys]), costs,
                        tuple(meta.get("excluded", [])), meta.get("source", {}))


def _git_commit() -> str | None:
    """The commit of the source checkout zmpwalk runs from (None outside a git checkout)."""
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=Path(__file__).parent,
                             capture_output=True, text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None if out.returncode == 0 else None


def write_table(table: LearnedTable, folder: str | Path, model: str,
                extra: dict | None = None) -> tuple[Path, Path]:
    """Write ``learned_<robot>.json`` and ``learned_<robot>.meta.json`` into ``folder``.

    Args:
        model: the generalisation model kind to record as in use.
        extra: more metadata (e.g. the leave-one-out summary), stored under its keys.

    Returns:
        The two paths.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    t_path = folder / f"learned_{table.robot}.json"
    m_path = folder / f"learned_{table.robot}.meta.json"
    atomic_write_json(t_path, {"table": table.as_mapping()})
    speeds = [{"step_length_m": float(L), "step_period_s": float(T), **c}
              for (L, T), c in zip(table.speeds, table.costs, strict=False)]
    atomic_write_json(m_path, {
        "robot": table.robot,
        "note": f"learned_{table.robot}.json holds the table alone (zmpwalk.transition reads "
                "exactly {'table': ...}); its provenance is here",
        "source": {**table.source, "written": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
                   "written_at_commit": _git_commit()},
        "model": model,
        "speeds": speeds,
        "excluded": list(table.excluded),
        **(extra or {}),
    })
    return t_path, m_path
