"""Pushes and model variants: parsing with exact messages, wrench rows, scaled mass, friction."""

import mujoco
import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.sim.disturbance import Push, model_variant, parse_pushes, push_wrenches, torso_body
from zmpwalk.sim.model import load_sim_model


def test_parse_pushes():
    a, b = parse_pushes("2.0:30,0,0:0.05; 3.5:0,-20,0:0.1;")
    assert a == Push(2.0, (30.0, 0.0, 0.0), 0.05) and b.force == (0.0, -20.0, 0.0)
    assert a.impulse == pytest.approx(1.5) and b.as_dict()["impulse_Ns"] == pytest.approx(2.0)


@pytest.mark.parametrize("text, message", [
    ("", r"^--push '' has no entry; expected 'T:FX,FY,FZ:D; \.\.\.'$"),
    ("2:30,0:0.05", r"^push '2:30,0:0\.05' is not T:FX,FY,FZ:D \(time \[s\], force \[N\], duration \[s\]\), e\.g\. '2\.0:30,0,0:0\.05'$"),
    ("x:1,2,3:0.1", r"^push 'x:1,2,3:0\.1' is not T:FX,FY,FZ:D"),
    ("-1:30,0,0:0.05", r"^push time = -1 s is out of range; expected >= 0$"),
    ("1:600,0,0:0.05", r"^push FX = 600 N is out of range; expected -500 <= FX <= 500$"),
    ("1:0,0,nan:0.05", r"^push FZ = nan N is out of range; expected -500 <= FZ <= 500$"),
    ("1:30,0,0:0", r"^push duration = 0 s is out of range; expected 0 < D <= 10$"),
])
def test_bad_pushes_are_named(text, message):
    with pytest.raises(InvalidParameter, match=message):
        parse_pushes(text)


def test_push_wrench_rows_cover_the_push_exactly():
    sm = load_sim_model("nao-v5", 0.001)  # 1 ms physics steps, whatever the default
    w = push_wrenches(sm, [Push(0.1, (30.0, 0.0, 0.0), 0.05), Push(0.12, (0.0, 5.0, 0.0), 0.01)], 400, 100)
    b = torso_body(sm)
    on = np.flatnonzero(w[:, b, 0])
    h = sm.sim_dt  # 1 ms: the push starts 100 steps after the walk start (step 100), 50 steps
    n1, n2 = round(0.05 / h), round(0.01 / h)
    assert on[0] == 100 + round(0.1 / h) and len(on) == n1
    assert np.count_nonzero(w[:, b, 1]) == n2 and w.sum() == pytest.approx(30 * n1 + 5 * n2)
    assert np.count_nonzero(np.delete(w, b, axis=1)) == 0


def test_model_variant_scales_the_torso_and_sets_friction():
    sm = load_sim_model("nao-rcss3d")
    m = model_variant(sm, 1.1, 0.5)
    b = torso_body(sm)
    assert m.body_mass[b] == pytest.approx(1.1 * sm.model.body_mass[b])
    assert np.allclose(m.body_inertia[b], 1.1 * sm.model.body_inertia[b])
    floor = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "floor")
    assert m.geom_friction[floor, 0] == 0.5 and sm.model.geom_friction[floor, 0] == 1.0
    assert sm.model.body_mass[b] != m.body_mass[b]  # the cached model is untouched
    with pytest.raises(InvalidParameter, match=r"^mass scale = 3 is out of range; expected 0\.5 <= K <= 2$"):
        model_variant(sm, 3.0)
    with pytest.raises(InvalidParameter, match=r"^friction = 0 is out of range; expected 0\.05 <= MU <= 2$"):
        model_variant(sm, 1.0, 0.0)
