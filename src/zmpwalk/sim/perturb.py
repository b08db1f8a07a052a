"""Apply one :class:`~zmpwalk.perturbations.Perturbation` to a compiled model (MuJoCo side)."""

from __future__ import annotations

import copy

import mujoco

from zmpwalk.perturbations import Perturbation
from zmpwalk.sim.model import SimModel


def perturbed_model(sm: SimModel, p: Perturbation) -> mujoco.MjModel:
    """A copy of ``sm.model`` with the torso mass and contact friction of ``p``."""
    m = copy.copy(sm.model)
    c = sm.robot.constants
    torso = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, c.ROOT_BODY)
    m.body_mass[torso] *= p.torso_mass_ratio
    m.body_inertia[torso] *= p.torso_mass_ratio
    if p.friction is not None:
        for name in ("floor", *c.SOLE_GEOMS.values()):
            g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, name)
            m.geom_friction[g, 0] = p.friction
    d = mujoco.MjData(m)
    mujoco.mj_setConst(m, d)  # subtree masses etc. from the new body mass
    return m
