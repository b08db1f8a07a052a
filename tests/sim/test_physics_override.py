"""ZMPWALK_PHYSICS replaces the project's physics for a whole process (issue 12; e.g. the previous
default, implicitfast at 1.25 ms)."""

import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.physics import PHYSICS_ENV, physics_document, physics_override
from zmpwalk.sim.episode import run_episodes
from zmpwalk.sim.model import INTEGRATOR, SIM_DT, default_physics, load_sim_model
from zmpwalk.walking import WalkSpec


def test_unset_is_the_project_physics(monkeypatch):
    monkeypatch.delenv(PHYSICS_ENV, raising=False)
    assert physics_override() is None
    assert physics_document() == {"integrator": INTEGRATOR, "sim_dt_s": SIM_DT, "ctrl_dt_s": 0.005,
                                  "substeps": 8, "source": "project"}
    assert default_physics() == (INTEGRATOR, SIM_DT)
    assert load_sim_model("nao-v5") is load_sim_model("nao-v5", SIM_DT, integrator=INTEGRATOR)
    monkeypatch.setenv(PHYSICS_ENV, "  ")
    assert physics_override() is None


def test_override_reaches_every_walk_that_names_no_physics(monkeypatch):
    # Another physics than the project's (euler 0.625 ms), so that an ignored override fails.
    assert (INTEGRATOR, SIM_DT) != ("implicitfast", 0.00125)
    monkeypatch.setenv(PHYSICS_ENV, "implicitfast:0.00125")
    assert default_physics() == ("implicitfast", 0.00125)
    assert physics_document() == {"integrator": "implicitfast", "sim_dt_s": 0.00125,
                                  "ctrl_dt_s": 0.005, "substeps": 4, "source": PHYSICS_ENV}
    # a caller's physics (walk --integrator / --sim-dt) wins over the override
    assert physics_document("euler", 0.0003125) == {"integrator": "euler", "sim_dt_s": 0.0003125,
                                                    "ctrl_dt_s": 0.005, "substeps": 16,
                                                    "source": "given"}
    sm = load_sim_model("nao-rcss3d")
    assert sm.integrator == "implicitfast" and sm.sim_dt == 0.00125 and sm.n_substeps == 4
    # an explicit argument still wins over the override
    sm = load_sim_model("nao-rcss3d", SIM_DT, integrator=INTEGRATOR)
    assert sm.integrator == INTEGRATOR and sm.sim_dt == SIM_DT
    r, = run_episodes([WalkSpec("nao-rcss3d", 0.06, 0.4, duration=3.0)])
    assert r.status == "ok" and r.integrator == "implicitfast" and r.sim_dt == 0.00125


@pytest.mark.parametrize("value", ["euler", "rk4:0.001", "euler:abc", "euler:-1", "euler:inf",
                                   ":0.001"])
def test_bad_override_names_the_variable(monkeypatch, value):
    monkeypatch.setenv(PHYSICS_ENV, value)
    with pytest.raises(InvalidParameter, match=rf"^{PHYSICS_ENV} = '.*'; expected INTEGRATOR:SIM_DT"):
        physics_override()


def test_override_step_must_divide_the_control_period(monkeypatch):
    monkeypatch.setenv(PHYSICS_ENV, "euler:0.002")
    with pytest.raises(InvalidParameter, match=r"^sim_dt = 0.002 s does not divide"):
        default_physics()

