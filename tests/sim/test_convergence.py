"""The energy measure is converged in the physics step: the default step vs 4x finer (issue 12).

The full table (every grid cell of both robots, 10 s walks at the baseline heights) is
``benchmarks/bench_convergence.py`` (``docs/convergence/euler_0.625ms_open_loop.json``: the
default, euler at 0.625 ms, within 1.98 % of 4x finer in every walking cell); this test checks
two cells on 4 s walks at the rule's height with the default gait so that it stays fast.
Tolerance: 2 % on sum_tau2 and on the Joule energy (the issue's bound), and the same fall outcome.
On 4 s walks at the rule's height three of the 18 plannable cells are 2.0-2.7 % off (start and
stop are a larger share of a short walk); these two are not. The previous default (implicitfast
at 1.25 ms) measured 2.12 % on the nao-v5 cell's 4 s walk (sum_tau2 4369.7 vs 4278.9) and needed
the quintic gait there.
"""

import mujoco
import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.sim.episode import applied_torque, run_episodes
from zmpwalk.sim.model import (
    CTRL_DT,
    INTEGRATOR,
    INTEGRATORS,
    SIM_DT,
    check_integrator,
    check_sim_dt,
    load_sim_model,
)
from zmpwalk.walking import WalkSpec

CELLS = [("nao-v5", 0.10, 0.6), ("nao-rcss3d", 0.06, 0.8)]
#: The previous default, a study option: implicitfast (servo damping implicit) at 1.25 ms.
IMPLICIT_DT = CTRL_DT / 4


def test_default_physics_is_euler_at_0_625_ms():
    assert INTEGRATOR == "euler" and SIM_DT == CTRL_DT / 8 == 0.000625


@pytest.mark.parametrize("robot, L, T", CELLS)
def test_energy_within_2_percent_of_a_4x_finer_step(robot, L, T):
    # Measured (sum_tau2 / Joule, step vs 4x finer): nao-v5 0.10/0.6 +0.55 / +0.74 % (4253.3 vs
    # 4229.9), nao-rcss3d 0.06/0.8 -0.01 / +0.02 % (2831.4 vs 2831.6).
    spec = WalkSpec(robot, L, T, duration=4.0)
    coarse, = run_episodes([spec])  # the project's physics, named nowhere
    fine, = run_episodes([spec], sim_dt=SIM_DT / 4)
    a, b = coarse.terms, fine.terms
    assert coarse.status == fine.status == "ok"
    assert (coarse.integrator, coarse.sim_dt) == (INTEGRATOR, SIM_DT)
    assert fine.integrator == INTEGRATOR and fine.sim_dt == SIM_DT / 4
    assert a["fallen"] == b["fallen"] is False
    assert a["sum_tau2"] == pytest.approx(b["sum_tau2"], rel=0.02)
    assert a["joule_energy_J"] == pytest.approx(b["joule_energy_J"], rel=0.02)


def test_sim_dt_must_divide_the_control_period():
    assert check_sim_dt(CTRL_DT / 4) == CTRL_DT / 4
    assert check_sim_dt(0.00125) == CTRL_DT / 4  # normalised: one cached model per step
    assert load_sim_model("nao-v5", 0.00125).n_substeps == 4
    assert load_sim_model("nao-v5") is load_sim_model("nao-v5", SIM_DT)
    with pytest.raises(InvalidParameter, match=r"^sim_dt = 0.002 s does not divide the control "
                                               r"period 0.005 s into whole physics steps"):
        check_sim_dt(0.002)
    with pytest.raises(InvalidParameter, match=r"^sim_dt = 0.01 s is out of range"):
        check_sim_dt(0.01)


def test_implicitfast_option_is_deterministic_and_its_own_model():
    spec = WalkSpec("nao-rcss3d", 0.06, 0.4, duration=3.0)
    r1, = run_episodes([spec], sim_dt=IMPLICIT_DT, integrator="implicitfast")
    r2, = run_episodes([spec], sim_dt=IMPLICIT_DT, integrator="implicitfast")
    assert r1.status == "ok" and r1.terms["sum_tau2"] > 0
    assert r1.integrator == "implicitfast" and r1.sim_dt == IMPLICIT_DT
    assert r1.terms == r2.terms  # identical numbers, not approximately
    d, = run_episodes([spec], sim_dt=IMPLICIT_DT)  # the project's integrator at that step
    assert d.integrator == INTEGRATOR and d.terms["sum_tau2"] != r1.terms["sum_tau2"]
    im = load_sim_model("nao-rcss3d", IMPLICIT_DT, integrator="implicitfast")
    assert im.model.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST and im.implicit_damping
    default = load_sim_model("nao-rcss3d", IMPLICIT_DT)
    assert default.model.opt.integrator == mujoco.mjtIntegrator.mjINT_EULER
    assert not default.implicit_damping and default is not im
    assert load_sim_model("nao-rcss3d", IMPLICIT_DT, integrator=None) is load_sim_model(
        "nao-rcss3d", IMPLICIT_DT, integrator=INTEGRATOR)


def test_explicit_servo_damping_is_what_the_sensor_reads():
    # With euler the servo's -kv qd acts at the start-of-step velocity (what actuatorfrc reads);
    # with implicitfast at the end-of-step one (the sensor minus kv (qd_next - qd)).
    tau, qd, qd_next = np.full((3, 22), 1.0), np.zeros((3, 22)), np.full((3, 22), 0.01)
    eu = load_sim_model("nao-rcss3d", SIM_DT, integrator="euler")
    im = load_sim_model("nao-rcss3d", SIM_DT, integrator="implicitfast")
    assert np.array_equal(applied_torque(eu, tau, qd, qd_next), tau)
    assert np.allclose(applied_torque(im, tau, qd, qd_next), tau - im.kv * 0.01)


def test_integrator_must_be_known():
    assert check_integrator(None) == INTEGRATOR == "euler"
    assert check_integrator("implicitfast") == "implicitfast"
    assert INTEGRATORS == ("implicitfast", "euler")
    with pytest.raises(InvalidParameter, match=r"^integrator = 'rk4' is not one of implicitfast, euler$"):
        check_integrator("rk4")
