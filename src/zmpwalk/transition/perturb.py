"""Seeded per-trial perturbations of a speed-change experiment, so that trials differ: the draws
of :mod:`zmpwalk.perturbations` (documented there) and the model edit of
:func:`zmpwalk.sim.perturb.perturbed_model`, re-exported under the experiment's name."""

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
