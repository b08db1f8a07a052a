"""Opt-in gait parameters that lift binding limits of grid cells (issue 11, Part B; measured in
the issue-11-grid note, 10 s walks at the gait's own fixed-height rule).

* nao-v5 0.14 m / 0.4 s: the default motor-safe gait walks but asks 1.14 x the knee's speed limit;
  a 10 mm swing apex and 5 % double support (a longer swing) bring it to 0.99 x (measured 0.992)
  and it still walks the full distance open loop (0.998).
* nao-v5 0.18 m / 0.6 s, out of reach with flat feet (no height between 0.181 and 0.261 m): a
  0.25 rad toe-off over 60 % of the double support (heel-strike over 20 %) opens heights
  0.2365-0.2385 m; with the balance feedback the walk covers the full distance (1.005), at 2.3 x
  the speed limits (the roll). ~25 s: it also needs the balance references to solve the pitched
  feet (balance/reference.py).

Since the per-speed swing presets (:mod:`zmpwalk.walking.swing_choice`) the default gait of both
cells is no longer the standard swing these studies started from, so they pin it
(:data:`STANDARD`); the default's own walks there are checked below too.
"""

from zmpwalk.sim.episode import prepare, run_episodes
from zmpwalk.sim.feedback import simulate_feedback
from zmpwalk.walking import WalkSpec
from zmpwalk.walking.swing_choice import preset_fields

FAST = {"swing_height": 0.01, "double_support_ratio": 0.05}
TOE_OFF = {"toe_off_angle": 0.25, "toe_off_fraction": 0.6, "heel_strike_fraction": 0.2}
STANDARD = preset_fields("nao-v5", "standard")


def test_short_double_support_and_low_swing_keep_v5_fastest_walk_within_the_motors():
    plain, tuned = run_episodes([WalkSpec("nao-v5", 0.14, 0.4, gait_params=STANDARD),
                                 WalkSpec("nao-v5", 0.14, 0.4, gait_params={**STANDARD, **FAST})],
                                nthread=2)
    assert plain.terms["peak_target_speed_ratio"] > 1.1  # measured 1.135
    t = tuned.terms
    assert t["peak_target_speed_ratio"] <= 1.0 and t["speed_clipped_samples"] == 0
    assert not t["fallen"] and t["distance_m"] >= 0.95 * t["commanded_distance_m"]


def test_toe_off_and_feedback_walk_v5_at_0_18_m_steps():
    spec = WalkSpec("nao-v5", 0.18, 0.6, foot_roll=True, gait_params=TOE_OFF)
    res = simulate_feedback([prepare(spec)], feedback=True, nthread=1)[0]
    assert res.status == "ok"
    t = res.terms
    assert not t["fallen"] and t["distance_m"] >= 0.95 * t["commanded_distance_m"]


def test_flat_feet_leave_v5_0_18_m_steps_out_of_reach_with_the_standard_swing_only():
    standard, default = run_episodes([WalkSpec("nao-v5", 0.18, 0.6, gait_params=STANDARD),
                                      WalkSpec("nao-v5", 0.18, 0.6)], nthread=2)
    assert standard.status == "infeasible"
    assert standard.message.startswith("no fixed height between")
    # the default's "short" swing (5 % double support, 40 mm ZMP travel) plans and walks it open
    # loop: measured 0.997 of the distance at 0.97 x the speed limits
    t = default.terms
    assert default.status == "ok" and not t["fallen"]
    assert t["distance_m"] >= 0.95 * t["commanded_distance_m"]
    assert t["peak_target_speed_ratio"] <= 1.0
