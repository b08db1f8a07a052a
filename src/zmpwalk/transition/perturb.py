"""Seeded per-trial perturbations of a speed-change experiment, so that trials differ.

Each trial draws, from ``numpy.random.default_rng(seed)`` in trial order (:func:`draw`):

* ``switch_jitter``: the speed command comes at ``at + U(-SWITCH_JITTER, +SWITCH_JITTER)`` [s];
* ``torso_mass_ratio``: the torso's mass and inertia are scaled by ``U(1 - MASS_SPREAD,
  1 + MASS_SPREAD)`` in the simulated model only; the plan and the IK use the nominal robot, so
  it is a model error the open-loop walk has to live with (the torso is 20 % of nao-v5's mass,
  26 % of nao-rcss3d's);
* ``friction``: the sliding friction of the sole-floor contact is ``U(FRICTION_RANGE)``. MuJoCo
  takes the larger of the two geoms' coefficients, so it is written to the floor and both soles
  (nominal: 0.8 nao-v5, 1.0 nao-rcss3d).

No pushes: ``mujoco.rollout`` runs the whole episode open loop from one initial state and
:func:`zmpwalk.sim.episode.simulate` passes controls only, so a push at a chosen time would need
``xfrc_applied`` in the rollout's control spec (a change in ``sim/``); a velocity kick of the
initial state would hit the standing robot, not the change. The three methods of one trial share
its draw, so they are compared under the same perturbation.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import mujoco
import numpy as np

from zmpwalk.sim.model import SimModel

#: Half-width of the switch-time jitter [s].
SWITCH_JITTER = 0.1
#: Torso mass spread [-] (+-5 %).
MASS_SPREAD = 0.05
#: Sole-floor sliding friction range [-].
FRICTION_RANGE = (0.7, 1.0)


@dataclass(frozen=True)
class Perturbation:
    """One trial's draw.

    Attributes:
        switch_jitter: offset of the command time [s].
        torso_mass_ratio: torso mass and inertia scale [-].
        friction: sole-floor sliding friction coefficient [-].
    """

    switch_jitter: float = 0.0
    torso_mass_ratio: float = 1.0
    friction: float | None = None

    def as_dict(self) -> dict:
        return {"switch_jitter_s": self.switch_jitter, "torso_mass_ratio": self.torso_mass_ratio,
                "friction": self.friction}


NOMINAL = Perturbation()


def draw(n: int, seed: int) -> list[Perturbation]:
    """``n`` perturbations from ``default_rng(seed)`` (trial k's draw does not depend on n)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        j, m, f = rng.uniform(size=3)
        out.append(Perturbation(
            switch_jitter=float(SWITCH_JITTER * (2.0 * j - 1.0)),
            torso_mass_ratio=float(1.0 + MASS_SPREAD * (2.0 * m - 1.0)),
            friction=float(FRICTION_RANGE[0] + (FRICTION_RANGE[1] - FRICTION_RANGE[0]) * f),
        ))
    return out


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
