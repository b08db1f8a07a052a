"""The fixed height of the baseline walk, chosen in MuJoCo (:mod:`zmpwalk.walking.baseline_scan`).

:func:`baseline_height` scans down from the reach rule in 2 mm steps and returns the highest
height whose simulated walk **stays up** (status ok and no fall over the whole planned walk: the
same episode the baseline is measured with, its options, e.g. the multi-body correction, kept).
A height whose plan or IK fails counts as not walking. Four heights are simulated per
``mujoco.rollout`` call. Deterministic (the episodes are) and cached per walk description in
the process.
"""

from __future__ import annotations

import functools
from dataclasses import replace

from zmpwalk.walking.baseline_scan import BATCH, DEPTH, STEP, BaselineHeight, scan_baseline

__all__ = ["BATCH", "DEPTH", "STEP", "BaselineHeight", "baseline_height"]


def _stays_up(specs, nthread: int) -> list[bool]:
    from zmpwalk.sim.episode import run_episodes

    return [r.status == "ok" and not r.terms["fallen"] for r in run_episodes(specs, nthread=nthread)]


@functools.lru_cache(maxsize=256)
def _search(spec, nthread: int) -> BaselineHeight:
    from zmpwalk.walking import fixed_height

    rule = float(fixed_height(spec.robot, spec.step_length, spec.step_period, spec.duration,
                              foot_roll=spec.foot_roll, motor_safe=spec.motor_safe,
                              gait_params=spec.gait_params, multibody=spec.multibody))
    return scan_baseline(rule, lambda hs: _stays_up([replace(spec, height=(h, 0.0, 0.0, 0.0, 0.0))
                                                     for h in hs], nthread))


def baseline_height(spec, *, nthread: int = 1) -> BaselineHeight:
    """The baseline fixed height of the walk ``spec`` (a :class:`~zmpwalk.walking.WalkSpec` whose
    ``height`` is ignored: robot, speed, duration and episode options are kept).

    Raises:
        Infeasible: the walk has no reach rule (no fixed height keeps it in reach).
    """
    return _search(replace(spec, height=None), int(nthread))
