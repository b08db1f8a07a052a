"""Per-trial perturbations: seeded, in their documented ranges, applied to a copy only."""

import mujoco
import numpy as np

from zmpwalk.sim.model import load_sim_model
from zmpwalk.transition import perturb


def test_draws_are_seeded_and_in_range():
    a, b = perturb.draw(50, 7), perturb.draw(50, 7)
    assert a == b
    assert perturb.draw(3, 7) == a[:3]  # trial k's draw does not depend on the number of trials
    assert perturb.draw(3, 8) != a[:3]
    j = np.array([p.switch_jitter for p in a])
    m = np.array([p.torso_mass_ratio for p in a])
    f = np.array([p.friction for p in a])
    assert np.all(np.abs(j) <= perturb.SWITCH_JITTER) and np.ptp(j) > 0.1
    assert np.all(np.abs(m - 1.0) <= perturb.MASS_SPREAD) and np.ptp(m) > 0.05
    assert np.all((f >= 0.7) & (f <= 1.0)) and np.ptp(f) > 0.2


def test_perturbed_model_is_a_copy():
    sm = load_sim_model("nao-v5")
    before = (sm.model.body_mass.copy(), sm.model.geom_friction.copy())
    p = perturb.Perturbation(0.0, 1.04, 0.75)
    m = perturb.perturbed_model(sm, p)
    torso = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "torso")
    np.testing.assert_allclose(m.body_mass[torso], 1.04 * before[0][torso], rtol=1e-12)
    np.testing.assert_allclose(m.body_subtreemass[torso], m.body_mass[1:].sum(), rtol=1e-9)
    for name in ("floor", "l_sole", "r_sole"):
        assert m.geom_friction[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, name), 0] == 0.75
    np.testing.assert_array_equal(sm.model.body_mass, before[0])  # the cached model is untouched
    np.testing.assert_array_equal(sm.model.geom_friction, before[1])
