"""Planned heights of the three methods around a speed change (planning only, no MuJoCo).

Tolerances, from the shapes involved: the default heights differ in offset by 7 mm at
(0.06 m, 0.8 s) -> (0.10 m, 0.6 s), so a switch of the Fourier series jumps by millimetres in one
5 ms sample (second difference hundreds of m/s^2); the new gait's own oscillation (b2 = -3 mm at
0.6 s) moves at most 2 (2 pi/0.6) 3 mm = 0.063 m/s and accelerates at most 0.33 m/s^2, i.e. per
5 ms sample |dz| <= 0.32 mm and |dzd| <= 1.6 mm/s. A continuous CPG output must stay within a few
times that: |dz| < 0.5 mm, |dzd| < 10 mm/s (|zdd| < 2 m/s^2) per sample.
"""

import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.transition import TransitionSpec, change_range, plan_trial, switch_metrics
from zmpwalk.transition.perturb import Perturbation

SPEC = TransitionSpec("nao-v5", (0.06, 0.8), (0.10, 0.6), at=2.5, trials=1, duration=6.0)


@pytest.fixture(scope="module")
def plans():
    p = Perturbation(switch_jitter=0.05)
    return {m: plan_trial(SPEC, m, 0, p) for m in ("abrupt", "latched", "cpg")}


def test_footsteps_and_boundary_are_shared(plans):
    a, l, c = plans["abrupt"], plans["latched"], plans["cpg"]
    assert a.t_command == pytest.approx(2.55) and a.t_boundary == pytest.approx(2.9)
    assert a.plan.steps == l.plan.steps == c.plan.steps
    steps = a.plan.steps.steps
    assert [(s.step_length, s.step_period) for s in steps[:2]] == [(0.06, 0.8)] * 2
    assert {(s.step_length, s.step_period) for s in steps[2:]} == {(0.10, 0.6)}
    # before the command the heights agree: exactly for latched, within the CPG's learning
    # accuracy (RMS < 1 % of the 3 mm amplitude; peaks 0.1 mm) for cpg
    t = a.plan.samples().t
    early = t < a.t_command - 1e-9
    for m, tol in (("latched", 1e-12), ("cpg", 1e-4)):
        z = plans[m].plan.samples().com_pos[:, 2]
        np.testing.assert_allclose(z[early], a.plan.samples().com_pos[early, 2], atol=tol)


def test_switches_happen_where_documented(plans):
    for m, t_jump in (("abrupt", 2.55), ("latched", 2.9)):
        s = plans[m].plan.samples()
        dz = np.abs(np.diff(s.com_pos[:, 2]))
        i = int(np.argmax(dz))
        assert s.t[i + 1] == pytest.approx(t_jump, abs=0.005), m
        assert dz[i] > 5e-3, m  # offset 7 mm (+ phase) in one sample


def test_cpg_is_continuous_and_gentler(plans):
    met = {m: switch_metrics(tp.plan, tp.t_command, tp.t_boundary) for m, tp in plans.items()}
    c = met["cpg"]
    assert c["max_dz_step"] < 5e-4 and c["max_dzd_step"] < 1e-2
    assert c["peak_zdd"] < 2.0
    for m in ("abrupt", "latched"):
        assert met[m]["peak_zdd"] > 100.0 * c["peak_zdd"], m
        assert met[m]["max_dz_step"] > 10 * c["max_dz_step"], m
    # The CPG's offset follows the new speed's C within a second (mean error over the next
    # stride < 1 mm, the offset change is 7 mm); its oscillation re-locks more slowly (frequency
    # learning), so only a bound on the error: < 5 mm, under the 7 mm jump it replaces.
    tp = plans["cpg"]
    s = tp.plan.samples()
    err = s.com_pos[:, 2] - tp.heights[1].pos(s.t)
    late = (s.t >= tp.t_command + 0.6) & (s.t < tp.t_command + 1.8)
    assert abs(err[late].mean()) < 1e-3
    walking = (s.t >= tp.t_command + 0.6) & (s.t < tp.plan.timeline.footsteps[-1].t_land)
    assert np.abs(err[walking]).max() < 5e-3


def test_change_time_outside_the_walk():
    lo, hi = change_range(SPEC)
    assert (lo, hi) == pytest.approx((1.3, 2.9))
    for at in (1.35, 2.85):
        with pytest.raises(InvalidParameter, match=r"^at = .* s is outside the walk; expected "
                           r"1\.4 < at <= 2\.8 s"):
            plan_trial(TransitionSpec("nao-v5", (0.06, 0.8), (0.10, 0.6), at=at, duration=6.0),
                       "abrupt", 0, Perturbation(switch_jitter=0.1 if at > 2 else -0.1))


@pytest.mark.parametrize("kw,message", [
    ({"trials": 0}, "trials = 0 is out of range; expected 1 <= trials <= 1000"),
    ({"before": (0.1,)}, "before has 1 values; expected (step length [m], step period [s])"),
    ({"after": (0.1, 0.1)}, "step_period = 0.1 s is out of range; expected 0.2 <= step_period <= 2"),
    ({"at": float("nan")}, "at = nan s is not finite"),
    ({"robot": "nao"}, "robot = 'nao' is not a valid choice"),
])
def test_spec_validation(kw, message):
    args = {"robot": "nao-v5", "before": (0.06, 0.8), "after": (0.1, 0.6), "at": 4.0, **kw}
    with pytest.raises(InvalidParameter) as info:
        TransitionSpec(**args)
    assert message in str(info.value)


def test_paper_change_cpg_stays_in_reach_with_the_offset_first_and_the_reseed():
    # The paper's change (0.10, 0.8) -> (0.14, 0.4) on nao-v5 with the heights the measurement
    # used (shipped table's (0.10, 0.8), rule C at 0.14/0.4 + b2 = -3 mm; written out so that a
    # new table or rule does not move the test). Before the two-part command the CPG's output
    # was still 8 mm above the new height 0.45 s into the new steps and the right leg ran out of
    # reach (RHipPitch 0.558 rad > 0.484, trial 0); now the plan's IK is in reach and the
    # change stays smooth: peak |zdd| 2.3 m/s^2 measured (abrupt 879, latched 365), bound 4.
    from zmpwalk.sim.episode import prepare_plan
    from zmpwalk.walking import WalkSpec

    table = {(0.1, 0.8): [0.26360, -0.00007, -0.00625, -0.00031, -0.00047],
             (0.14, 0.4): [0.25120, 0.0, -0.003, 0.0, 0.0]}
    spec = TransitionSpec("nao-v5", (0.10, 0.8), (0.14, 0.4), at=4.0, trials=1, table=table)
    tp = plan_trial(spec, "cpg", 0, Perturbation(switch_jitter=0.027))
    assert tp.t_boundary == pytest.approx(4.5)
    prepare_plan(WalkSpec("nao-v5", 0.14, 0.4, duration=10.0), tp.plan)  # raises if out of reach
    m = switch_metrics(tp.plan, tp.t_command, tp.t_boundary)
    assert m["peak_zdd"] < 4.0 and m["max_dz_step"] < 1e-3  # 0.61 mm measured; abrupt ~12 mm
    s = tp.plan.samples()
    err = s.com_pos[:, 2] - tp.heights[1].pos(s.t)
    late = (s.t >= tp.t_boundary + 2.0) & (s.t < tp.plan.timeline.footsteps[-1].t_land)
    assert np.sqrt(np.mean(err[late] ** 2)) < 2e-3  # measured 1.3 mm RMS (old CPG 0.8 mm)
