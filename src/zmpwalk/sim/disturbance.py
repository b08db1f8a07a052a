"""Disturbances of a walk: pushes at the torso and model errors (torso mass, sole friction).

* :class:`Push`: a constant external force ``(fx, fy, fz)`` [N] in the world frame at the torso's
  centre of mass from ``t`` for ``duration`` [s] (``t`` counted from the start of the planned walk,
  the prelude excluded). It enters the rollout as the torso's ``xfrc_applied`` at every physics
  step whose start lies in ``[t, t + duration)``; its impulse is ``|f| * duration`` [N s].
* :func:`model_variant`: a copy of the compiled model with the torso's mass and inertia scaled
  by ``mass_scale`` and the sole-floor sliding friction set to ``friction`` (MuJoCo takes the
  larger of two geoms' coefficients, so it is written to the floor and both soles). The plan and
  the IK keep the nominal robot: it is a model error the walk has to live with.

``parse_pushes("T:FX,FY,FZ:D; ...")`` reads the CLI's ``--push`` text.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass

import mujoco
import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.sim.model import SimModel

#: Largest push force accepted [N] (the robot weighs ~50 N; 10 times that is no push but a hit).
MAX_PUSH_FORCE = 500.0
#: Longest push [s].
MAX_PUSH_DURATION = 10.0
#: Accepted torso mass scales and sole friction coefficients.
MASS_SCALE_RANGE = (0.5, 2.0)
FRICTION_RANGE = (0.05, 2.0)


@dataclass(frozen=True)
class Push:
    """An external force at the torso's CoM (world frame).

    Attributes:
        t: start [s] from the start of the planned walk (>= 0).
        force: (fx, fy, fz) [N], each |f| <= :data:`MAX_PUSH_FORCE`.
        duration: how long it acts [s], 0 < duration <= :data:`MAX_PUSH_DURATION`.
    """

    t: float
    force: tuple[float, float, float]
    duration: float

    def __post_init__(self) -> None:
        if not math.isfinite(self.t) or self.t < 0.0:
            raise InvalidParameter(f"push time = {self.t:g} s is out of range; expected >= 0")
        f = tuple(float(v) for v in self.force)
        if len(f) != 3:
            raise InvalidParameter(f"push force has {len(f)} components; expected 3 (FX,FY,FZ) [N]")
        for name, v in zip(("FX", "FY", "FZ"), f, strict=True):
            if not math.isfinite(v) or abs(v) > MAX_PUSH_FORCE:
                raise InvalidParameter(f"push {name} = {v:g} N is out of range; expected "
                                       f"-{MAX_PUSH_FORCE:g} <= {name} <= {MAX_PUSH_FORCE:g}")
        if not math.isfinite(self.duration) or not 0.0 < self.duration <= MAX_PUSH_DURATION:
            raise InvalidParameter(f"push duration = {self.duration:g} s is out of range; "
                                   f"expected 0 < D <= {MAX_PUSH_DURATION:g}")
        object.__setattr__(self, "force", f)

    @property
    def impulse(self) -> float:
        """|force| * duration [N s]."""
        return float(np.linalg.norm(self.force) * self.duration)

    def as_dict(self) -> dict:
        return {"t_s": self.t, "force_N": list(self.force), "duration_s": self.duration,
                "impulse_Ns": self.impulse}


def parse_pushes(text: str) -> tuple[Push, ...]:
    """Pushes from ``"T:FX,FY,FZ:D; T:FX,FY,FZ:D"`` (times [s], forces [N], durations [s])."""
    out = []
    entries = [e.strip() for e in text.split(";")]
    if not any(entries):
        raise InvalidParameter(f"--push {text!r} has no entry; expected 'T:FX,FY,FZ:D; ...'")
    for e in entries:
        if not e:
            continue
        parts = e.split(":")
        comps = parts[1].split(",") if len(parts) == 3 else []
        try:
            if len(comps) != 3:
                raise ValueError
            t, d = float(parts[0]), float(parts[2])
            f = tuple(float(c) for c in comps)
        except ValueError:
            raise InvalidParameter(f"push {e!r} is not T:FX,FY,FZ:D (time [s], force [N], "
                                   "duration [s]), e.g. '2.0:30,0,0:0.05'") from None
        out.append(Push(t, f, d))
    return tuple(out)


def torso_body(sm: SimModel) -> int:
    """Body id of the torso (the root body)."""
    return mujoco.mj_name2id(sm.model, mujoco.mjtObj.mjOBJ_BODY, sm.robot.constants.ROOT_BODY)


def push_wrenches(sm: SimModel, pushes, n_steps: int, walk_start_step: int) -> np.ndarray:
    """(n_steps, nbody, 6) ``xfrc_applied`` rows: the pushes summed on the torso's force.

    Physics step ``i`` starts at ``(i - walk_start_step) * sim_dt`` from the start of the walk.
    """
    out = np.zeros((n_steps, sm.model.nbody, 6))
    t = (np.arange(n_steps) - walk_start_step) * sm.sim_dt
    b = torso_body(sm)
    eps = 1e-9 * sm.sim_dt  # a push from 2.0 s for 0.05 s covers 50 steps, not 49 or 51
    for p in pushes:
        on = (t >= p.t - eps) & (t < p.t + p.duration - eps)
        out[on, b, :3] += p.force
    return out


def check_variant(mass_scale: float = 1.0, friction: float | None = None) -> None:
    """Raise InvalidParameter naming a torso mass scale or friction out of range."""
    lo, hi = MASS_SCALE_RANGE
    if not math.isfinite(mass_scale) or not lo <= mass_scale <= hi:
        raise InvalidParameter(f"mass scale = {mass_scale:g} is out of range; expected {lo:g} <= K <= {hi:g}")
    if friction is not None:
        lo, hi = FRICTION_RANGE
        if not math.isfinite(friction) or not lo <= friction <= hi:
            raise InvalidParameter(f"friction = {friction:g} is out of range; expected {lo:g} <= MU <= {hi:g}")


def model_variant(sm: SimModel, mass_scale: float = 1.0, friction: float | None = None) -> mujoco.MjModel:
    """A copy of ``sm.model`` with the torso mass/inertia scaled and the sole friction set."""
    check_variant(mass_scale, friction)
    m = copy.copy(sm.model)
    c = sm.robot.constants
    torso = torso_body(sm)
    m.body_mass[torso] *= mass_scale
    m.body_inertia[torso] *= mass_scale
    if friction is not None:
        for name in ("floor", *c.SOLE_GEOMS.values()):
            g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, name)
            m.geom_friction[g, 0] = friction
    mujoco.mj_setConst(m, mujoco.MjData(m))  # subtree masses etc. from the new body mass
    return m
