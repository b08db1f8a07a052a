"""Which swing a motor-safe walk uses at a speed: the first preset whose joint targets stay within
the motors' speed limits (pure NumPy; issue 11, "a swing that respects the motors").

The standard swing (:data:`~zmpwalk.walking.gait_setup.SWING_HEIGHT`,
:data:`~zmpwalk.walking.gait_setup.DOUBLE_SUPPORT_RATIO`, the robot's
:data:`~zmpwalk.walking.gait_setup.SWING_RAMP`) asks the knee and ankle of the fastest gaits for
more than their motors give (nao-v5 0.14 m / 0.4 s 1.14x, nao-rcss3d 0.14 m / 0.4 s 1.34x, 0.18 m /
0.4 s 2.01x, 0.18 m / 0.6 s 1.39x; the 0.18 m steps of nao-v5 and nao-rcss3d 0.18 m / 0.8 s cannot
be planned at all). A faster swing has more time and moves the ZMP along the sole in single support,
which also shortens the legs' reach at lift-off and touch-down:

* ``"fast"``: half the double support (5 % of the step), the cruise profile with a 20 % ramp and
  40 mm of heel-to-toe ZMP travel in single support;
* ``"short"``: the same with a 10 mm apex and a 15 % ramp;
* ``"low"``: the same with an 8 mm apex and a 10 % ramp (the lowest peak speeds of the first four,
  at the price of the swing's largest accelerations and least clearance);
* ``"lift"``: 5 % double support, an 11 mm apex, an 8 % ramp and 50 mm of ZMP travel;
* ``"glide"``: 5 % double support, an 8 mm apex, an 8 % ramp and 70 mm of ZMP travel (named, not
  chosen: below);
* ``"toe"``: 5 % double support, an 8 mm apex, an 8.5 % ramp, 50 mm of ZMP travel and a toe-off of
  0.05 rad over the last 80 % of the double support (no heel-strike): the only preset that sets
  :data:`TOE_OFF_FIELDS` as well (below).

The last three are for the 0.18 m / 0.4 s steps, where none of the first four keeps the motors'
speeds (``low``: nao-v5 1.07 x, nao-rcss3d 1.02 x, the knee). There the peak is the trailing leg's
knee extending through the double support into lift-off (the stance leg stretching behind the CoM,
0.95-1.05 x from late single support to the first 5 ms of the swing): a longer heel-to-toe ZMP
travel slows the CoM over that window and a shorter ramp turns the lifted leg's knee round sooner.
``lift`` is tried after the first four, so every speed that one of those keeps within the limits
walks as before. Measured (euler 0.625 ms, 10 s walks at the baseline height, with the default
balance feedback; open loop in brackets):

* nao-rcss3d 0.18 m / 0.4 s takes ``lift`` (0.984 x, 240.3 mm): 0.981 of the distance (falls at
  3.4 s). With ``low`` it fell at 7.9 s (3.2 s): its 8 mm apex lets the swing toe stub and the feet
  slip in the first steps; with ``glide`` it falls at 3.6 s.
* nao-v5 0.18 m / 0.4 s plans ``lift`` at 1.05 x; it kept ``low`` (1.07 x, the knee; the servo
  clips the 108 samples over the limit; 0.987 (0.981) of the distance) until ``toe`` joined the
  order (below). ``glide`` keeps its targets
  within the limits (0.978 x, 230.7 mm) and walks 0.987 (0.974), but it is the worse walk, so it is
  not in :data:`PRESET_ORDER`: open loop it walked 6 of 10 perturbed walks (torso mass +-5 %,
  friction 0.7-1.0; the four with friction >= 0.88 fell at 3.2-3.5 s, ``low`` walked 10/10), with
  the default feedback 8 of 32 pushes of the push grid felled it (``low``: 0/32), and CMA-ES learned
  a gait 12.0 % dearer than the best fixed height there, which walked 4 of 10 perturbed re-walks
  (``low``: +13.3 %, 10/10). Every within-limits variant tried (ramp 0.075-0.085, ZMP travel
  0.075-0.09 m) walked 5-6 of the 10 perturbed walks: staying within the limits there takes at least
  60 mm of ZMP travel, and 70-90 mm is what makes the walk sensitive to high friction.
* ``toe`` at nao-v5 0.18 m / 0.4 s (chosen there since 2026-12-25: it is last in
  :data:`PRESET_ORDER`, so no other cell changes, and every cell of both grids then plans within
  the limits; it was named, not chosen, before learning could tell a fragile open-loop start,
  :data:`zmpwalk.learn.baselines.ROBUST_WALKS`): the toe-off lifts the trailing heel in the
  16 ms before lift-off, so the stance knee stretches less (the peak is that knee at lift-off,
  1.7 s, as with ``low``): 0.992 x at its own fixed height, 230.7 mm (the same as ``low``'s; the
  closing step's LAnklePitch dorsiflexion bounds the heights from below: 0.02 mm lower, at
  230.72 mm, it leaves its range by 0.2 mrad at 8.64 s), no sample
  clipped. 10 s walks: 0.998 of the distance with the feedback (CoP vs planned ZMP 44.3 mm RMS,
  70.8 % of the single support in the polygon; ``low``: 34.5 mm, 76.0 %), 0.975 open loop; open
  loop 9 of the 10 perturbed walks of the robustness draw (``low`` 10/10) and the three scoring
  walks of ``learn --score-walks 3``. It is near a cliff: on 20 fresh draws it walked 13 (seed
  2025) and 17 (seed 4242), ``low`` 20 and 20 (``glide`` 5 of seed 4242's); the falls are again at
  friction >= 0.85, and it costs more: ``sum_tau2`` 41009 against ``low``'s 34012 with the
  feedback (+20.6 %), 51551 against 47853 open loop. Pushes with the feedback 0/32 and model
  errors 0/3, as ``low``; its neighbours (apex 7 mm, ramp 9 %, toe-off 0.04 rad over 60 %)
  walked 5-8 of the 10. Within the limits at the rule height it
  needs all of 50 mm of ZMP travel, a ramp <= 9.5 % and a 0.04-0.05 rad toe-off; 45 mm or a 10 %
  ramp stay over 1.0 x (the first and the last full steps bind), and toe-off alone on ``low``
  reaches 1.04 x. Re-measured with the heading law (balance law 10): with the feedback 0.999 of
  the distance, CoP 16.49 mm RMS, 95.8 % of the single support in the polygon (the force sensors'
  reading 16.15 mm, 99.93 %), ``sum_tau2`` 41089 (``low``: 15.07 mm, 96.2 %, 34244); pushes 0/32
  and model errors 0/3 (open loop 8/32 pushes fell); its open-loop start walked 16 of 20 perturbed
  walks, so ``learn --feedback auto`` learns it with the feedback.

:func:`swing_preset` takes the first of :data:`PRESET_ORDER` whose walk at its own fixed-height
rule keeps every joint target within its limit; when none does, the plannable one of
:data:`FALLBACK_ORDER` with the lowest peak (the standard one when none can be planned). The choice is made once per robot and speed on a
:data:`REFERENCE_DURATION` walk, so every walk of that speed (any duration, any height) uses the
same swing. Measured open loop on euler 0.625 ms at the baseline heights
(``benchmarks/bench_grid.py``, docs/grid/): the standard swing keeps every cell it is kept for,
and the other presets are chosen at nao-v5 0.14 m / 0.4 s and the 0.18 m steps, nao-rcss3d
0.14 m / 0.4 s and the 0.18 m steps (docs/grid/README.md has the cells, their presets and peaks).
"""

from __future__ import annotations

import functools

from zmpwalk.errors import Infeasible, InvalidParameter, Unreachable

#: The order in which the presets are tried (module docstring; ``glide`` is named, not chosen).
PRESET_ORDER = ("standard", "fast", "short", "low", "lift", "toe")
#: Where none of :data:`PRESET_ORDER` keeps the limits, the lowest peak of these is taken (the flat
#: apex family: ``lift``'s 11 mm apex is only taken within the limits).
FALLBACK_ORDER = ("standard", "fast", "short", "low")
#: Every named preset.
PRESETS = (*PRESET_ORDER, "glide")
#: The walk the choice is made on [s] (the grid's and the experiment's walks).
REFERENCE_DURATION = 10.0
#: The GaitParams fields every preset sets.
PRESET_FIELDS = ("swing_height", "double_support_ratio", "swing_ramp", "zmp_travel_x")
#: The GaitParams fields the ``toe`` preset sets on top of :data:`PRESET_FIELDS` (a toe-off in the
#: double support before each lift-off from behind; no heel-strike).
TOE_OFF_FIELDS = ("toe_off_angle", "toe_off_fraction")


#: The presets other than ``standard`` (module docstring), as their :data:`PRESET_FIELDS` values:
#: apex [m] (None: the standard swing's), double support [-], cruise ramp [-], ZMP travel [m].
_FIXED = {
    "fast": (None, 0.05, 0.2, 0.04),
    "short": (0.010, 0.05, 0.15, 0.04),
    "low": (0.008, 0.05, 0.1, 0.04),
    "lift": (0.011, 0.05, 0.08, 0.05),
    "glide": (0.008, 0.05, 0.08, 0.07),
    "toe": (0.008, 0.05, 0.085, 0.05),
}
#: The :data:`TOE_OFF_FIELDS` of the presets that roll the rear foot: angle [rad], fraction [-].
_TOE_OFF = {"toe": (0.05, 0.8)}


def preset_fields(robot_name: str, preset: str) -> dict[str, float]:
    """The GaitParams fields of ``preset`` for the robot (:data:`PRESET_FIELDS`, and
    :data:`TOE_OFF_FIELDS` for ``toe``)."""
    from zmpwalk.walking.gait_setup import DOUBLE_SUPPORT_RATIO, SWING_HEIGHT, SWING_RAMP

    if preset == "standard":
        return {"swing_height": SWING_HEIGHT, "double_support_ratio": DOUBLE_SUPPORT_RATIO,
                "swing_ramp": SWING_RAMP.get(robot_name, 0.0), "zmp_travel_x": 0.0}
    if preset not in _FIXED:
        raise InvalidParameter(f"swing preset = {preset!r}; expected one of {', '.join(PRESETS)}")
    apex, ds, ramp, travel = _FIXED[preset]
    fields = {"swing_height": SWING_HEIGHT if apex is None else apex, "double_support_ratio": ds,
              "swing_ramp": ramp, "zmp_travel_x": travel}
    if preset in _TOE_OFF:
        fields.update(zip(TOE_OFF_FIELDS, _TOE_OFF[preset], strict=True))
    return fields


def preset_peak(robot_name: str, step_length: float, step_period: float, preset: str) -> float:
    """Peak joint-target speed over its limit [-] of the preset's walk at its fixed-height rule
    (:data:`REFERENCE_DURATION`, flat feet, multi-body correction); inf when it cannot be planned."""
    return _peak(robot_name, float(step_length), float(step_period), preset)


@functools.lru_cache(maxsize=512)
def _peak(robot_name: str, step_length: float, step_period: float, preset: str) -> float:
    from zmpwalk.robot import get_robot
    from zmpwalk.walking.chain import plan_and_targets
    from zmpwalk.walking.height_rule import fixed_height
    from zmpwalk.walking.speed import target_speed_report

    params = tuple(sorted(preset_fields(robot_name, preset).items()))
    robot = get_robot(robot_name)
    try:
        C = fixed_height(robot, step_length, step_period, REFERENCE_DURATION, foot_roll=False,
                         motor_safe=True, gait_params=params, multibody=True)
        walk = plan_and_targets(robot, step_length, step_period, (C, 0.0, 0.0, 0.0, 0.0),
                                REFERENCE_DURATION, multibody=True, foot_roll=False,
                                motor_safe=True, gait_params=params)
    except (Infeasible, Unreachable):
        return float("inf")
    return target_speed_report(robot, walk.targets.t, walk.targets.ctrl).peak_ratio


@functools.lru_cache(maxsize=512)
def swing_preset(robot_name: str, step_length: float, step_period: float) -> str:
    """The swing preset of a motor-safe, flat-footed walk of the robot at this speed (see the
    module docstring): the first of :data:`PRESET_ORDER` within the speed limits, else the
    plannable one of :data:`FALLBACK_ORDER` with the lowest peak, else ``"standard"``."""
    peaks = {}
    for preset in PRESET_ORDER:
        peaks[preset] = preset_peak(robot_name, step_length, step_period, preset)
        if peaks[preset] <= 1.0:
            return preset
    best = min(FALLBACK_ORDER, key=lambda p: (peaks[p], FALLBACK_ORDER.index(p)))
    return best if peaks[best] < float("inf") else "standard"


def walk_preset(robot_name: str, step_length: float, step_period: float, motor_safe: bool,
                foot_roll: bool, overrides=()) -> str | None:
    """The preset a walk takes, or None where the choice does not apply: the quintic gait, foot
    roll, or gait overrides (names) that set every one of :data:`PRESET_FIELDS` themselves."""
    if not motor_safe or foot_roll or set(PRESET_FIELDS) <= set(overrides):
        return None
    return swing_preset(robot_name, float(step_length), float(step_period))
