"""Seeded perturbations of the simulated model (pure NumPy): the draws, not the model edit.

Used by the speed-change experiment (:mod:`zmpwalk.transition`), the robustness check of learned
gaits (:mod:`zmpwalk.pipeline.robustness`) and the perturbed scoring walks of learning
(:mod:`zmpwalk.learn.score_walks`); :func:`zmpwalk.sim.perturb.perturbed_model` applies one.

Each trial draws, from ``numpy.random.default_rng(seed)`` in trial order (:func:`draw`):

* ``switch_jitter``: the speed command comes at ``at + U(-SWITCH_JITTER, +SWITCH_JITTER)`` [s];
* ``torso_mass_ratio``: the torso's mass and inertia are scaled by ``U(1 - MASS_SPREAD,
  1 + MASS_SPREAD)`` in the simulated model only; the plan and the IK use the nominal robot, so
  it is a model error the open-loop walk has to live with (the torso is 20 % of nao-v5's mass,
  26 % of nao-rcss3d's);
* ``friction``: the sliding friction of the sole-floor contact is ``U(FRICTION_RANGE)``. MuJoCo
  takes the larger of the two geoms' coefficients, so it is written to the floor and both soles
  (nominal: 0.8 nao-v5, 1.0 nao-rcss3d).

The draw holds no pushes: pushes are an option of their own (``zmpwalk walk --push``, applied
in the closed-loop stepper of :mod:`zmpwalk.sim.feedback`). The three methods of one speed-change
trial share its draw, so they are compared under the same perturbation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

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
