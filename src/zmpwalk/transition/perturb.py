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

from zmpwalk.perturbations import (
    FRICTION_RANGE,
    MASS_SPREAD,
    NOMINAL,
    SWITCH_JITTER,
    Perturbation,
    draw,
)
from zmpwalk.sim.perturb import perturbed_model

__all__ = ["FRICTION_RANGE", "MASS_SPREAD", "NOMINAL", "SWITCH_JITTER", "Perturbation", "draw",
           "perturbed_model"]
