"""ZMPWALK_PHYSICS replaces the project's physics for a whole process (issue 12; e.g. the previous
default, implicitfast at 1.25 ms)."""

import mujoco
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.physics import CONE, PHYSICS_ENV, default_cone, physics_document, physics_override
from zmpwalk.sim.episode import run_episodes
from zmpwalk.sim.model import INTEGRATOR, SIM_DT, default_physics, load_sim_model
from zmpwalk.walking import WalkSpec


def test_unset_is_the_project_physics(monkeypatch):
    monkeypatch.delenv(PHYSICS_ENV, raising=False)
    assert physics_override() is None
    assert physics_document() == {"integrator": INTEGRATOR, "sim_dt_s": SIM_DT, "ctrl_dt_s": 0.005,
                                  "substeps": 8, "cone": "pyramidal", "source": "project"}
    assert default_physics() == (INTEGRATOR, SIM_DT) and default_cone() == CONE == "pyramidal"
    assert load_sim_model("nao-v5").model.opt.cone == mujoco.mjtCone.mjCONE_PYRAMIDAL
    assert load_sim_model("nao-v5") is load_sim_model("nao-v5", SIM_DT, integrator=INTEGRATOR)
    monkeypatch.setenv(PHYSICS_ENV, "  ")
    assert physics_override() is None


def test_override_reaches_every_walk_that_names_no_physics(monkeypatch):
    # Another physics than the project's (euler 0.625 ms), so that an ignored override fails.
    assert (INTEGRATOR, SIM_DT) != ("implicitfast", 0.00125)
    monkeypatch.setenv(PHYSICS_ENV, "implicitfast:0.00125")
    assert default_physics() == ("implicitfast", 0.00125)
    assert physics_document() == {"integrator": "implicitfast", "sim_dt_s": 0.00125,
                                  "ctrl_dt_s": 0.005, "substeps": 4, "cone": CONE,
                                  "source": PHYSICS_ENV}
    # a caller's physics (walk --integrator / --sim-dt) wins over the override
    assert physics_document("euler", 0.0003125) == {"integrator": "euler", "sim_dt_s": 0.0003125,
                                                    "ctrl_dt_s": 0.005, "substeps": 16,
                                                    "cone": CONE, "source": "given"}
    sm = load_sim_model("nao-rcss3d")
    assert sm.integrator == "implicitfast" and sm.sim_dt == 0.00125 and sm.n_substeps == 4
    # an explicit argument still wins over the override
    sm = load_sim_model("nao-rcss3d", SIM_DT, integrator=INTEGRATOR)
    assert sm.integrator == INTEGRATOR and sm.sim_dt == SIM_DT
    r, = run_episodes([WalkSpec("nao-rcss3d", 0.06, 0.4, duration=3.0)])
    assert r.status == "ok" and r.integrator == "implicitfast" and r.sim_dt == 0.00125


def test_override_names_the_friction_cone(monkeypatch):
    # the elliptic cone (a study option): models compiled with it, documents recording it, the
    # project's cone compiled apart (the cache keys on the cone)
    monkeypatch.setenv(PHYSICS_ENV, f"{INTEGRATOR}:{SIM_DT}:elliptic")
    assert default_physics() == (INTEGRATOR, SIM_DT) and default_cone() == "elliptic"
    doc = physics_document()
    assert (doc["cone"], doc["source"]) == ("elliptic", PHYSICS_ENV)
    sm = load_sim_model("nao-rcss3d")
    assert sm.cone == "elliptic" and sm.model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    r, = run_episodes([WalkSpec("nao-rcss3d", 0.06, 0.4, duration=3.0)])
    monkeypatch.delenv(PHYSICS_ENV)
    base = load_sim_model("nao-rcss3d")
    assert base is not sm and base.cone == "pyramidal"
    r0, = run_episodes([WalkSpec("nao-rcss3d", 0.06, 0.4, duration=3.0)])
    # the cone acts: the same walk's energy differs (it is the same to the last digit on one cone)
    assert r.status == r0.status == "ok" and r.terms["sum_tau2"] != r0.terms["sum_tau2"]


@pytest.mark.parametrize("value", ["euler", "rk4:0.001", "euler:abc", "euler:-1", "euler:inf",
                                   ":0.001", "euler:0.000625:round", "euler:0.000625:elliptic:x",
                                   "euler:0.000625:"])
def test_bad_override_names_the_variable(monkeypatch, value):
    monkeypatch.setenv(PHYSICS_ENV, value)
    message = (f"{PHYSICS_ENV} = {value!r}; expected INTEGRATOR:SIM_DT[:CONE] with INTEGRATOR one of "
               "implicitfast, euler, SIM_DT a step in seconds and CONE one of pyramidal, elliptic, "
               "e.g. 'implicitfast:0.00125' or 'euler:0.000625:elliptic'")
    with pytest.raises(InvalidParameter) as exc:
        physics_override()
    assert str(exc.value) == message
    with pytest.raises(InvalidParameter):
        default_cone()


def test_override_step_must_divide_the_control_period(monkeypatch):
    monkeypatch.setenv(PHYSICS_ENV, "euler:0.002")
    with pytest.raises(InvalidParameter, match=r"^sim_dt = 0.002 s does not divide"):
        default_physics()

