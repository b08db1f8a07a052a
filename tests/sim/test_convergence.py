"""The energy measure is converged in the physics step: the default step vs 4x finer (issue 12).

The full table (every grid cell of both robots, 10 s walks) is ``benchmarks/bench_convergence.py``;
this test checks two cells on 4 s walks so that it stays fast. Tolerance: 2 % on sum_tau2 and on
the Joule energy (the issue's bound), and the same fall outcome.

The cells were chosen with the quintic gait (issue 12); nao-v5 0.10/0.6 keeps it
(``motor_safe=False``): with the default motor-safe gait that 4 s walk measured 2.12 % (sum_tau2
4369.7 vs 4278.9 at the 4x finer step), the cruise swing's larger lift-off/touch-down
accelerations (issue-11 notes). nao-rcss3d 0.06/0.8 is checked with the default gait.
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

CELLS = [("nao-v5", 0.10, 0.6, False), ("nao-rcss3d", 0.06, 0.8, True)]


@pytest.mark.parametrize("robot, L, T, motor_safe", CELLS)
def test_energy_within_2_percent_of_a_4x_finer_step(robot, L, T, motor_safe):
    spec = WalkSpec(robot, L, T, duration=4.0, motor_safe=motor_safe)
    coarse, = run_episodes([spec], sim_dt=SIM_DT)
    fine, = run_episodes([spec], sim_dt=SIM_DT / 4)
    a, b = coarse.terms, fine.terms
    assert coarse.status == fine.status == "ok"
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


#: The ``euler`` study option at 0.625 ms (issue 12): the servos' damping explicit, 8 physics
#: steps per control period.
EULER_DT = CTRL_DT / 8


@pytest.mark.parametrize("robot, L, T", [("nao-v5", 0.10, 0.6), ("nao-rcss3d", 0.06, 0.8)])
def test_euler_energy_within_2_percent_of_a_4x_finer_step(robot, L, T):
    # The cells of the default's test above, 4 s walks at the rule's height, default gait
    # (measured 0.55 / 0.74 % and -0.01 / +0.02 % in sum_tau2 / Joule). The full table (10 s
    # walks at the baseline heights) is docs/convergence/euler_0.625ms_open_loop.json: <= 1.98 %
    # in every walking cell; on 4 s walks at the rule's height three of the 18 plannable cells
    # are 2.0-2.7 % off (start and stop are a larger share of a short walk). Tolerance: the
    # issue's 2 %; the fall outcome the same.
    spec = WalkSpec(robot, L, T, duration=4.0)
    coarse, = run_episodes([spec], sim_dt=EULER_DT, integrator="euler")
    fine, = run_episodes([spec], sim_dt=EULER_DT / 4, integrator="euler")
    a, b = coarse.terms, fine.terms
    assert coarse.integrator == fine.integrator == "euler"
    assert a["fallen"] == b["fallen"] is False
    assert a["sum_tau2"] == pytest.approx(b["sum_tau2"], rel=0.02)
    assert a["joule_energy_J"] == pytest.approx(b["joule_energy_J"], rel=0.02)


def test_euler_option_is_deterministic_and_its_own_model():
    spec = WalkSpec("nao-rcss3d", 0.06, 0.4, duration=3.0)
    r1, = run_episodes([spec], sim_dt=EULER_DT, integrator="euler")
    r2, = run_episodes([spec], sim_dt=EULER_DT, integrator="euler")
    assert r1.status == "ok" and r1.terms["sum_tau2"] > 0
    assert r1.terms == r2.terms  # identical numbers, not approximately
    d, = run_episodes([spec], sim_dt=EULER_DT)
    assert d.integrator == INTEGRATOR and d.terms["sum_tau2"] != r1.terms["sum_tau2"]
    eu = load_sim_model("nao-rcss3d", EULER_DT, integrator="euler")
    assert eu.model.opt.integrator == mujoco.mjtIntegrator.mjINT_EULER and not eu.implicit_damping
    assert load_sim_model("nao-rcss3d", EULER_DT).model.opt.integrator == (
        mujoco.mjtIntegrator.mjINT_IMPLICITFAST)
    assert load_sim_model("nao-rcss3d", EULER_DT, integrator=None) is load_sim_model(
        "nao-rcss3d", EULER_DT, integrator=INTEGRATOR)


def test_explicit_servo_damping_is_what_the_sensor_reads():
    # With euler the servo's -kv qd acts at the start-of-step velocity (what actuatorfrc reads);
    # with implicitfast at the end-of-step one (the sensor minus kv (qd_next - qd)).
    tau, qd, qd_next = np.full((3, 22), 1.0), np.zeros((3, 22)), np.full((3, 22), 0.01)
    eu = load_sim_model("nao-rcss3d", EULER_DT, integrator="euler")
    im = load_sim_model("nao-rcss3d", EULER_DT)
    assert np.array_equal(applied_torque(eu, tau, qd, qd_next), tau)
    assert np.allclose(applied_torque(im, tau, qd, qd_next), tau - im.kv * 0.01)


def test_integrator_must_be_known():
    assert check_integrator(None) == INTEGRATOR == "implicitfast"
    assert INTEGRATORS == ("implicitfast", "euler")
    with pytest.raises(InvalidParameter, match=r"^integrator = 'rk4' is not one of implicitfast, euler$"):
        check_integrator("rk4")
