"""Balance feedback for a batch of walks, one vectorised NumPy step per control period.

The robot's own sensors only: IMU orientation ``R`` (torso), gyro ``w`` [rad/s] (torso frame),
joint encoders ``q`` [rad], and the four touch zones per sole ``f_zi`` [N] (FSRs). Never the
simulator's CoM. Control period ``dt`` = 5 ms (the NAO's DCM runs at 10-12 ms). Per period:

**State estimation** (linearised forward kinematics around the plan, see
:mod:`zmpwalk.balance.reference`). With ``dq = q - q_ref``, for each foot ``f``::

    c_t = com_t + J_com dq,   f_t = foot_t + J_foot dq                   (torso frame)
    c_f = p_f + R (c_t - f_t)                                            (world, foot f not slipping)
    F_f = sum_z f_fz,  w_f = F_f / (F_l + F_r),  c = sum_f w_f c_f
    v = lowpass_tau_v( sum_f w_f (c_f - c_f,prev) / dt )
    xi = c + v / omega,  e = xi - xi_ref  with xi_ref = c_ref + v_ref / omega  (horizontal)
    CoP_f = sum_z f_fz r_z / F_f (foot frame, r_z the zone corners),  p = sum_f w_f (p_f + CoP_f)

**Laws**:

1. DCM feedback: desired ZMP ``p_d = p_ref + k_dcm e`` (``k_dcm > 1``).
2. CoM shift in the IK realising it: the commanded CoM offset ``d`` obeys the pendulum with the
   desired ZMP, ``d'' = omega^2 ((c - c_ref) - (p_d - p_ref))``, which closes to
   ``dc'' + k omega dc' + (k - 1) omega^2 dc = 0`` (critically damped at k = 2); the joints move
   by ``dq_dcom @ d`` (linearised IK, feet fixed, torso upright). ``|d|`` <= ``max_shift``.
3. Ankle admittance (foot damping control) from the measured CoP of each loaded foot
   (``w_f`` > ``min_load``): ``a_pitch' = A_p (CoP*_x - CoP_x) - a_pitch / T``,
   ``a_roll' = -A_r (CoP*_y - CoP_y) - a_roll / T``, with ``CoP* = p_d - p_f`` clipped to the
   sole shrunk by ``margin``; in double support only the pitch. Unloaded feet relax with ``T_swing``.
4. Gyro damping on the loaded ankles: ``a_pitch += K_gp w_y w_f``, ``a_roll -= K_gr w_x w_f``.
5. Foot-force difference control (Kajita et al. 2010): with both legs stiff, the load split of
   double support is set by sub-millimetre leg-length differences; the desired split is
   ``F_l* = alpha F``, ``alpha`` the position of ``p_d`` on the segment between the feet (0 or 1
   in planned single support), and the leg-length difference ``dz = z_l - z_r`` (foot heights
   relative to the torso) follows ``dz' = K_f ((F_l - F_r) - (F_l* - F_r*)) - dz / T_z``, applied
   as ``+-dz / 2`` through ``dq_dfoot``: a foot that carries too much is raised. The loop is an
   integrator through a very stiff contact: at K_f = 5e-4 m/(N s) (the gain before issue 10's CoP
   work) the load flipped between the feet at a high rate in the long double supports before and
   after the walk (23.8 mm CoP RMS in the first second standing at nao-rcss3d 0.06 m / 0.8 s;
   nao-v5 0.06 m / 0.8 s still flipped at 2.5e-4 and not at 2e-4); in those (double supports of
   at least ``stand_min``) it runs at ``force_diff_stand`` = 1e-4, in the walk's own at 3.5e-4.

6. Capture-point step adjustment (``gains.step``, :mod:`zmpwalk.balance.stepping`): where the
   measured DCM leaves what the stance sole's CoP can hold, the swinging foot is moved towards
   the DCM predicted at its landing, and the ZMP / DCM / CoM reference above is re-planned around
   the moved footholds (the CoM part realised through ``dq_dcom``). Every law above then uses the
   re-planned reference and the moved feet.

7. Swing-foot height (``gains.swing_z`` > 0): the planned swing foot's height above the stance
   foot, measured ``h = e_z . R (f_t,sw - f_t,st)`` (IMU + encoders), against the plan's
   ``h* = z_sw - z_st``: ``l_sw' = K_h (h* - h)``, applied as a leg-length change of the swing
   leg through ``dq_dfoot``; every foot not swinging in the plan leaks its ``l`` with ``T_h``.
   The plan's clearance bump leaves the foot within 0.5 mm of the floor for the last ~60 ms of a
   swing, so a leg that sags under the servos' finite stiffness or a tilted torso lands it
   that much early (measured 35-60 ms early on main), with the CoP between the feet in planned
   single support; the law lands it within about 30 ms. ``max_lift`` (2 mm) bounds it: a push
   towards the swinging foot tilts the torso and lowers that foot, and it must land to catch.
8. Sole levelling (``gains.swing_level`` > 0): an unloaded foot's ankle offsets relax (with
   ``T_swing``) to ``-swing_level`` times the torso's measured pitch and roll instead of to 0, so
   the swinging sole meets the floor flat instead of on an edge or corner; the tilt it takes
   out is clipped to ``max_level`` (0.01 rad): a walk tilts the torso by a few mrad, a push by
   far more, and a sole levelled against a push's tilt lands askew once the torso rights itself
   (unclipped, 8 of 30 lateral test pushes fell).

9. Servo deflection feed-forward (``gains.feedforward`` > 0, :mod:`zmpwalk.sim.feedforward`):
   ``feedforward`` times the planned motion's joint torques over the servo stiffness,
   ``tau* / kp``, is added to the servo inputs (the plan's, not a sensor's: computed once per
   episode by MuJoCo inverse dynamics). A position servo lags its target by ``tau / kp``, and at
   the fast steps that lag moved the CoM, hence the CoP, by as much as the ankle law corrected:
   its share was half of nao-v5 0.10 m / 0.4 s's 19.5 mm CoP error (four times stiffer leg
   servos: 9.9 mm). 0.75 measured better than 1 and 0.5 over the grid.

10. Heading (``gains.heading`` > 0): each stance foot turns on the floor under the swing leg's
   yaw moment (nao-v5 0.18 m / 0.4 s: -0.40 to -0.58 deg in every left stance, +0.51 to +0.67 deg in
   every right one), and the swing foot lands parallel to it (within 0.2 deg), so the walk's
   heading drifts (-3 deg after 8 s there, the feet 68 mm right of the plan, the CoP with them:
   most of its 34.5 mm RMS CoP error; 15.1 mm with this law). The stance foot's world yaw error, measured
   ``e_st = yaw(R) + J_yaw,st dq`` (IMU yaw + encoders; the planned torso does not turn), is taken
   out of the swing foot before it lands: the relative yaw of the feet (left minus right, hinge
   motion ``dq_dyaw``) moves over the swing from its value at lift-off ``u_0`` to
   ``u* = -+heading e_st`` (``+ e_l`` in left stance, ``- e_r`` in right stance),
   ``u = u_0 + (u* - u_0) s(phase / heading_end)`` with the smoothstep ``s``, and is held over the
   double support (both feet planted). ``|u|`` <= ``max_heading``. On the grid's 23 walkable
   cells (docs/balance/README.md) the CoP error's mean went 8.57 -> 7.73 mm (nao-v5 0.18 m /
   0.4 s 34.5 -> 15.1 mm, 76.0 -> 96.2 % inside), ``sum_tau2`` changed by -0.06 ... +0.7 %.
   With nao-v5's turn first computed with its HipYawPitch free (reference.py), completing the
   turn at 0.7 / 0.5 / 0.3 of the swing gave 7.69 / 7.67 / 7.69 mm and 21 / 22 / 22 cells with
   >= 99 % of the single supports inside (0.7 put nao-v5 0.14/0.4 at 98.6 %).

Law 3's schedule (``gains.ankle_pitch_calm``): the single-support pitch gain is
``ankle_pitch_calm`` while the *held* DCM error ``|e|_h = max(|e|, |e|_h exp(-dt / calm_hold))``
is at most ``calm_error`` and ``ankle_pitch`` from twice that (linear between). The 0.4 s steps'
CoP error repeats every step, which A_p = 1 follows too slowly; A_p = 3 everywhere let 8 of 608
pushes fall (lateral, nao-rcss3d, on the 1.25 ms physics), and A_p = 12 oscillated (CoP error
70-125 mm). The undisturbed walks keep ``|e|`` under 2.9-5.2 mm (about 8 at nao-v5 0.18 m / 0.4 s),
while a 1 N s push on the ~5 kg robot changes the CoM velocity by ~0.2 m/s, ``|e|`` by ~30 mm: the
pushed walk runs on the old gain.
Law 7's clearance (``gains.swing_clear``): the swing foot is held that much above the plan's
height over the swing, ramped to 0 over ``clear_ramp`` at lift-off and touch-down; the plan's
bump leaves the foot within 0.5 mm of the floor for its last ~60 ms, and the feet touched
20-25 ms early (about 10 N for 10-15 ms, then bounced), the CoP then between the feet in
planned single support.

Positive ankle pitch presses the toes (moves the CoP forward), positive ankle roll lifts the
sole's left edge (moves the CoP right): hence the signs.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from zmpwalk.balance import stepping as st
from zmpwalk.balance.capture import CaptureStepper
from zmpwalk.balance.reference import BalanceReference
from zmpwalk.errors import InvalidParameter
from zmpwalk.robot import Robot
from zmpwalk.validate import check_range


@dataclass(frozen=True)
class BalanceGains:
    """Gains of the laws in the module docstring.

    Attributes:
        k_dcm: DCM feedback gain [-] (> 1). max_shift: CoM shift limit [m].
        ankle_pitch, ankle_roll: admittance A_p, A_r [rad / (m s)]. ankle_leak: T [s].
        swing_leak: T_swing of unloaded feet [s]. max_ankle: ankle offset limit [rad].
        gyro_pitch, gyro_roll: K_gp, K_gr [s]. tau_v: CoM velocity filter [s].
        min_load: load share for a foot to count as loaded [-]. margin: sole margin [m].
        min_force: total sole force below which the robot is airborne [N].
        force_diff: K_f [m / (N s)]. force_leak: T_z [s]. max_dz: leg-length limit [m].
        step: the capture-point step law's parameters (law 6), None for no stepping.
        swing_z: K_h of the swing-foot height law 7 [1/s] (0: off). lift_leak: T_h [s].
        max_lift: its limit [m]. force_diff_stand: K_f in the double supports of at least
            ``stand_min`` [s] (standing before and after the walk) [m / (N s)]; None: ``force_diff``. swing_level: law 8's share of the torso tilt the unloaded
            feet's ankles take out [-] (0: off, 1: the whole tilt). max_level: the largest tilt
            it takes out [rad] (a push tilts the torso far more than a walk does).
        ankle_pitch_ds: A_p where not exactly one foot is loaded (double support) [rad / (m s)];
            None: ``ankle_pitch``.
        ankle_pitch_calm: A_p while the walk is undisturbed (law 3's schedule on the DCM error)
            [rad / (m s)]; None: no schedule. calm_error: the held DCM error up to which it applies
            in full [m]; it fades linearly to ``ankle_pitch`` at twice that. calm_hold: the decay
            time of the held error [s].
        feedforward: law 9's share of the planned motion's torques added to the servo inputs
            as ``tau* / kp`` (:mod:`zmpwalk.sim.feedforward`) [-] (0: off, 1: all of it).
        swing_clear: law 7's extra clearance [m] (0: off): the swinging leg is shortened by it
            over the planned swing, ramped in and out linearly over ``clear_ramp`` [s] at its
            ends, so the foot lands at the planned touch-down instead of early.
        heading: law 10's share of the stance foot's measured yaw error the swing foot takes out
            [-] (0: off). heading_end: the share of the swing by which it is taken out [-].
            max_heading: the largest relative yaw of the feet it commands [rad].
    """

    k_dcm: float = 2.0
    max_shift: float = 0.0
    ankle_pitch: float = 1.0
    ankle_roll: float = 4.0
    ankle_leak: float = 2.0
    swing_leak: float = 0.05
    max_ankle: float = 0.15
    gyro_pitch: float = 0.0
    gyro_roll: float = 0.0
    tau_v: float = 0.01
    min_load: float = 0.2
    margin: float = 0.005
    min_force: float = 5.0
    force_diff: float = 0.00035
    force_leak: float = 1.0
    max_dz: float = 0.015
    step: st.StepGains | None = st.StepGains()
    swing_z: float = 10.0
    swing_level: float = 1.0
    max_level: float = 0.01
    force_diff_stand: float | None = 0.0001
    stand_min: float = 0.3
    lift_leak: float = 0.05
    max_lift: float = 0.002
    ankle_pitch_ds: float | None = 1.0
    ankle_pitch_calm: float | None = 5.0
    calm_error: float = 0.01
    calm_hold: float = 0.5
    feedforward: float = 0.75
    swing_clear: float = 0.001
    clear_ramp: float = 0.03
    heading: float = 1.0
    heading_end: float = 0.5
    max_heading: float = 0.1

    def __post_init__(self) -> None:
        check_range("k_dcm", self.k_dcm, 1.0, 20.0, "", lo_open=True)
        for name in ("max_shift", "ankle_pitch", "ankle_roll", "max_ankle", "gyro_pitch",
                     "gyro_roll", "margin", "min_force", "force_diff", "max_dz", "swing_z",
                     "max_lift", "swing_level", "max_level", "feedforward", "swing_clear", "heading",
                     "max_heading"):
            check_range(name, getattr(self, name), 0.0, None, "")
        for name in ("ankle_leak", "swing_leak", "tau_v", "force_leak", "lift_leak", "clear_ramp"):
            check_range(name, getattr(self, name), 0.0, None, "s", lo_open=True)
        check_range("min_load", self.min_load, 0.0, 1.0, "")
        if self.force_diff_stand is not None:
            check_range("force_diff_stand", self.force_diff_stand, 0.0, None, "")
        if self.ankle_pitch_ds is not None:
            check_range("ankle_pitch_ds", self.ankle_pitch_ds, 0.0, None, "")
        if self.ankle_pitch_calm is not None:
            check_range("ankle_pitch_calm", self.ankle_pitch_calm, 0.0, None, "")
        check_range("calm_error", self.calm_error, 0.0, None, "m", lo_open=True)
        check_range("calm_hold", self.calm_hold, 0.0, None, "s", lo_open=True)
        check_range("stand_min", self.stand_min, 0.0, None, "s", lo_open=True)
        check_range("heading_end", self.heading_end, 0.0, 1.0, "", lo_open=True)


@dataclass(frozen=True)
class Sensors:
    """Sensor readings of b episodes.

    Attributes:
        R: (b, 3, 3) torso orientation from the IMU. gyro: (b, 3) [rad/s] in the torso frame.
        q: (b, J) encoder angles [rad] (hinge order). touch: (b, 2, 4) zone forces [N].
    """

    R: np.ndarray
    gyro: np.ndarray
    q: np.ndarray
    touch: np.ndarray


@dataclass(frozen=True)
class Geometry:
    """Foot geometry of the robot: touch-zone corners ``points (2, 4, 2)`` [m] in the foot frame
    and the sole box ``lo (2,)``, ``hi (2,)`` [m] (x back/front, y right/left, both feet), the
    hinge indices of the ankle pitch/roll joints ``ankle (2, 2)`` (foot, [pitch, roll]) and the
    hinge ranges ``joint_range (J, 2)`` [rad]."""

    points: np.ndarray
    lo: np.ndarray
    hi: np.ndarray
    ankle: np.ndarray
    joint_range: np.ndarray


@functools.cache
def foot_geometry(robot: Robot) -> Geometry:
    """Touch-zone corners, sole boxes and ankle hinges of ``robot``."""
    c = robot.constants
    points = np.stack([robot.touch_points(s)[:, :2] for s in ("left", "right")])
    lo = np.array([[-c.SOLE_BACK, -c.SOLE_INNER], [-c.SOLE_BACK, -c.SOLE_OUTER]])
    hi = np.array([[c.SOLE_FRONT, c.SOLE_OUTER], [c.SOLE_FRONT, c.SOLE_INNER]])
    ankle = np.array([[robot.tree.joint(c.LEG_JOINTS[s][4]), robot.tree.joint(c.LEG_JOINTS[s][5])]
                      for s in ("left", "right")])
    return Geometry(points, lo, hi, ankle, np.asarray(robot.tree.joint_range, float))


def batch_rows(active: np.ndarray) -> slice | np.ndarray:
    """``active`` (ascending batch indices) as a slice when it is one contiguous run (views
    instead of gathers), else itself."""
    n = len(active)
    if n and int(active[-1]) - int(active[0]) == n - 1:
        return slice(int(active[0]), int(active[0]) + n)
    return active


def _clip(x: np.ndarray, lo, hi) -> np.ndarray:
    """``np.clip`` without its Python wrapper (same values, NaN propagates)."""
    return np.minimum(np.maximum(x, lo), hi)


_BIG = np.finfo(float).max


def true_runs(col: np.ndarray) -> list[tuple[int, int]]:
    """``(start, end)`` of each run of True in the bool column ``col`` (end exclusive)."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], col.astype(np.int8), [0]])))
    return list(zip(edges[::2], edges[1::2], strict=True))


def _standing(support: np.ndarray, min_samples: float) -> np.ndarray:
    """(N, P) bool: the samples of double-support runs (code 0) at least ``min_samples`` long, per
    plan column of ``support (N, P)``."""
    out = np.zeros(support.shape, bool)
    for c in range(support.shape[1]):
        for a, b in true_runs(support[:, c] == 0):
            if b - a >= min_samples:
                out[a:b, c] = True
    return out


def _swing_ramp(support: np.ndarray, ramp_samples: float) -> np.ndarray:
    """(N, P) in [0, 1]: over each single-support run (code != 0) of ``support (N, P)``, the
    samples from its ends over ``ramp_samples`` (linear, 0 at the sample before lift-off and the
    one after touch-down), 1 in between; 0 in double support."""
    out = np.zeros(support.shape)
    for c in range(support.shape[1]):
        for a, b in true_runs(support[:, c] != 0):
            k = np.arange(a, b)
            out[a:b, c] = np.minimum(1.0, np.minimum(k - a + 1, b - k) / max(ramp_samples, 1.0))
    return out


def _swing_phase(support: np.ndarray) -> np.ndarray:
    """(N, P) in (0, 1]: over each single-support run (code != 0) of ``support (N, P)`` the share
    of the run elapsed at each sample (1 at its last sample); 0 in double support."""
    out = np.zeros(support.shape)
    for c in range(support.shape[1]):
        for a, b in true_runs(support[:, c] != 0):
            out[a:b, c] = np.arange(1, b - a + 1) / (b - a)
    return out


class BalanceController:
    """The laws of the module docstring for a batch of B walks sharing one control clock.

    ``refs`` are stacked :class:`BalanceReference` arrays, stored sample-major (N, B_plans, ...)
    so that one sample of the batch is one contiguous block; :meth:`step` returns the
    hinge-angle offsets (b, J) [rad] to add to the planned targets of walk sample ``i``. Every
    episode's state is its own row: calls on disjoint subsets of the batch (e.g. one per thread)
    give the same numbers as calls on the whole batch.
    """

    def __init__(self, refs: list[BalanceReference], geometry: Geometry, gains: BalanceGains,
                 dt: float) -> None:
        self.g, self.geo, self.dt = gains, geometry, dt
        unique: dict[int, int] = {}
        for r in refs:  # episodes sharing one plan (e.g. pushed copies) share its references
            unique.setdefault(id(r), len(unique))
        firsts = {i: r for r in refs for k, i in [(id(r), unique[id(r)])]}
        order = [firsts[i] for i in range(len(unique))]
        self.which = np.array([unique[id(r)] for r in refs])
        self.identity = bool((self.which == np.arange(len(refs))).all())
        keys = ["q", "com_t", "foot_t", "J_com", "J_foot", "dq_dfoot", "com", "com_vel", "zmp", "feet",
                "omega", "support"]
        replan = gains.step is not None and gains.step.replan
        if gains.max_shift > 0.0 or replan:  # the CoM-shift law and the re-planned CoM read dq_dcom
            if any(r.dq_dcom is None for r in order):
                raise InvalidParameter("max_shift > 0 or a re-planning step law needs references "
                                       "built with com_shift=True")
            keys.append("dq_dcom")
        if gains.heading > 0.0:  # law 10 reads the yaw Jacobians and turns the feet by dq_dyaw
            if any(r.dq_dyaw is None for r in order):
                raise InvalidParameter("heading > 0 needs references built with heading=True")
            keys += ["J_yaw", "dq_dyaw"]
        self.ref = {k: np.ascontiguousarray(np.stack([getattr(r, k) for r in order], axis=1))
                    for k in keys}
        # law 5's desired split in planned single support: 1 on the left foot, 0 on the right
        self.ref["split_fixed"] = self.ref["support"] != 0
        self.ref["split_value"] = np.where(self.ref["support"] == 1, 1.0, 0.0)
        self._rate_gain = np.array([gains.ankle_pitch, -gains.ankle_roll])
        if gains.force_diff_stand is not None:  # law 5's gain in the standing double supports
            self.ref["standing"] = _standing(self.ref["support"], gains.stand_min / dt)
        if gains.swing_clear:  # law 7's clearance ramp: 0 at lift-off and touch-down, 1 between
            self.ref["clear_ramp"] = _swing_ramp(self.ref["support"], gains.clear_ramp / dt)
        if gains.heading > 0.0:  # law 10's smoothstep over the swing, complete at heading_end
            x = np.minimum(1.0, _swing_phase(self.ref["support"]) / gains.heading_end)
            self.ref["turn_share"] = x * x * (3.0 - 2.0 * x)
        B = len(refs)
        self.turn = np.zeros(B)
        self.turn_start = np.zeros(B)
        self.shift = np.zeros((B, 2))
        self.shift_vel = np.zeros((B, 2))
        self.ankle = np.zeros((B, 2, 2))
        self.vel = np.zeros((B, 2))
        self.dz = np.zeros(B)
        self.lift = np.zeros((B, 2))
        self.e_hold = np.zeros(B)
        self.c_prev = np.zeros((B, 2, 3))
        self.started = np.zeros(B, bool)
        self._ankle_cols = geometry.ankle.reshape(4)
        # the ankle offsets' place in the output: out + ank @ scatter adds each offset to its
        # hinge exactly (one weight 1 per column, the rest exact zeros)
        self._ankle_scatter = np.zeros((4, len(geometry.joint_range)))
        self._ankle_scatter[np.arange(4), self._ankle_cols] = 1.0
        self._all_started = False
        self._sign = np.array([1.0, -1.0])
        self._lo = geometry.lo + gains.margin
        self._hi = geometry.hi - gains.margin
        self.stepper = None if gains.step is None else CaptureStepper(order, self.which, gains, geometry, dt)

    def _sample(self, i: int, sel: slice | np.ndarray) -> dict[str, np.ndarray]:
        """Sample ``i`` of the references of the active episodes, (b, ...) contiguous arrays."""
        if isinstance(sel, slice):
            return {k: v[i, sel] for k, v in self.ref.items()}
        return {k: v[i][sel] for k, v in self.ref.items()}

    def step(self, i: int, active: np.ndarray, s: Sensors) -> np.ndarray:
        g, dt, a = self.g, self.dt, np.asarray(active)
        rows = batch_rows(a)
        sel = rows if self.identity and isinstance(rows, slice) else self.which[a]  # their plans
        r = self._sample(i, sel)
        if self.stepper is not None:  # 6. the reference re-planned around the moved footholds
            self.stepper.replan(i, a, r)
        dq = s.q - r["q"]
        c_t = r["com_t"] + np.einsum("bkj,bj->bk", r["J_com"], dq)
        f_t = r["foot_t"] + np.einsum("bfkj,bj->bfk", r["J_foot"], dq)
        c_f = r["feet"] + np.einsum("bkl,bfl->bfk", s.R, c_t[:, None] - f_t)  # (b, 2, 3)
        F = np.add.reduce(s.touch, axis=2)  # (b, 2)
        total = np.add.reduce(F, axis=1, keepdims=True)
        w = np.where(total > g.min_force, F / np.maximum(total, 1e-9), 0.5)
        c = np.einsum("bf,bfk->bk", w, c_f)[:, :2]
        if not self._all_started:
            new = ~self.started[rows]
            if new.any():  # first sample of an episode: no velocity yet
                self.c_prev[a[new]] = c_f[new]
                self.started[a[new]] = True
            self._all_started = bool(self.started.all())
        raw_v = np.einsum("bf,bfk->bk", w, (c_f - self.c_prev[rows]) / dt)[:, :2]
        self.c_prev[rows] = c_f
        alpha = dt / (g.tau_v + dt)
        vel = self.vel[rows]
        vel += alpha * (raw_v - vel)
        self.vel[rows] = vel
        om = r["omega"][:, None]
        dc = c - r["com"][:, :2]
        e = dc + (vel - r["com_vel"][:, :2]) / om
        dp = g.k_dcm * e  # p_d - p_ref
        if self.stepper is not None:  # 6. move the swinging foot (used from this period on)
            self.stepper.adjust(i, a, sel, r, e, w)
        # 2. CoM shift through the pendulum with the desired ZMP (with max_shift 0, the default,
        # the shift is clamped to zero every period: skipped, it adds nothing to the output)
        shift = None
        if g.max_shift > 0.0:
            acc = om**2 * (dc - dp)
            shift_vel = self.shift_vel[rows]
            shift_vel += dt * acc
            shift = self.shift[rows]
            shift += dt * shift_vel
            norm = np.sqrt(np.add.reduce(shift * shift, axis=1, keepdims=True))  # np.linalg.norm
            over = norm > g.max_shift
            if over.any():
                shift = np.where(over, shift * g.max_shift / np.maximum(norm, 1e-12), shift)
                shift_vel = np.where(over, 0.0, shift_vel)
            self.shift[rows] = shift
            self.shift_vel[rows] = shift_vel
        # 3. ankle admittance from each foot's measured CoP
        p_d = r["zmp"] + dp
        # an unloaded foot's CoP is NaN (0 / 0 as the division gives it, without its warning)
        cop = np.divide(np.einsum("bfz,fzk->bfk", s.touch, self.geo.points), F[..., None],
                        out=np.full((len(a), 2, 2), np.nan), where=F[..., None] != 0.0)
        target = _clip(p_d[:, None] - r["feet"][:, :, :2], self._lo, self._hi)
        err = target - cop  # np.nan_to_num: NaN (an unloaded foot) -> 0, +-inf -> +-max
        np.copyto(err, 0.0, where=np.isnan(err))
        err = _clip(err, -_BIG, _BIG)
        loaded = w > g.min_load
        single = loaded[:, :1] != loaded[:, 1:]  # exactly one of the two feet
        ank = self.ankle[rows]
        rate = err * self._rate_gain  # (A_p err_x, -A_r err_y), the roll in single support only
        if g.ankle_pitch_calm is not None:  # 3'. A_p scheduled on the held DCM error
            hold = np.maximum(np.sqrt(np.einsum("bk,bk->b", e, e)),
                              self.e_hold[rows] * np.exp(-dt / g.calm_hold))
            self.e_hold[rows] = hold
            calm = _clip(2.0 - hold / g.calm_error, 0.0, 1.0)[:, None]  # 1 calm ... 0 disturbed
            rate[..., 0] = err[..., 0] * (g.ankle_pitch + calm * (g.ankle_pitch_calm - g.ankle_pitch))
        rate[..., 1] = np.where(single, rate[..., 1], 0.0)
        if g.ankle_pitch_ds is not None:  # the pitch admittance's own gain outside single support
            rate[..., 0] = np.where(single, rate[..., 0], err[..., 0] * g.ankle_pitch_ds)
        leak = np.where(loaded, 1.0 / g.ankle_leak, 1.0 / g.swing_leak)[..., None]
        rest = 0.0
        if g.swing_level > 0.0:  # 8. unloaded feet relax to the sole level against the torso tilt
            tilt = np.stack([-s.R[:, 2, 0], s.R[:, 2, 1]], axis=1)  # (b, 2) torso pitch, roll [rad]
            tilt = _clip(tilt, -g.max_level, g.max_level)
            rest = np.where(loaded[..., None], 0.0, -g.swing_level * tilt[:, None, :])
        ank = ank + dt * (np.where(loaded[..., None], rate, 0.0) - leak * (ank - rest))
        ank = _clip(ank, -g.max_ankle, g.max_ankle)
        self.ankle[rows] = ank
        # 4. gyro damping on the loaded ankles (skipped with zero gains, the default)
        if g.gyro_pitch or g.gyro_roll:
            damp = np.empty_like(ank)
            damp[..., 0] = g.gyro_pitch * s.gyro[:, 1:2] * w
            damp[..., 1] = -g.gyro_roll * s.gyro[:, 0:1] * w
            ank_out = ank + damp
        else:
            ank_out = ank
        # 5. foot-force difference control
        feet_xy = r["feet"][:, :, :2]
        seg = feet_xy[:, 0] - feet_xy[:, 1]
        alpha = _clip(np.einsum("bk,bk->b", p_d - feet_xy[:, 1], seg)
                      / np.maximum(np.einsum("bk,bk->b", seg, seg), 1e-9), 0.0, 1.0)
        alpha = np.where(r["split_fixed"], r["split_value"], alpha)
        tot = total[:, 0]
        diff_err = (F[:, 0] - F[:, 1]) - (2.0 * alpha - 1.0) * tot
        on = tot > g.min_force
        dz = self.dz[rows]
        k_f = g.force_diff if g.force_diff_stand is None else np.where(
            r["standing"], g.force_diff_stand, g.force_diff)
        dz = dz + dt * (np.where(on, k_f * diff_err, 0.0) - dz / g.force_leak)
        dz = _clip(dz, -g.max_dz, g.max_dz)
        self.dz[rows] = dz
        legs = 0.5 * dz[:, None] * self._sign
        # 7. swing-foot height: the swinging foot's measured height above the stance foot
        # (IMU + encoders) against the plan's; a foot lower than planned is raised
        if g.swing_z > 0.0:
            legs = legs + self._swing_lift(rows, a, r, s.R, f_t)
        out = np.einsum("bjk,bk->bj", r["dq_dfoot"], legs)
        if shift is not None:
            out = np.einsum("bjk,bk->bj", r["dq_dcom"], shift) + out
        if g.heading > 0.0:  # 10. the swing foot turned to the planned world yaw
            out += self._heading(rows, r, s.R, dq)[:, None] * r["dq_dyaw"]
        if self.stepper is not None:
            self.stepper.add_joints(i, a, r, out)
        out += ank_out.reshape(len(a), 4) @ self._ankle_scatter  # four distinct hinges
        return out

    def _heading(self, rows, r, R, dq) -> np.ndarray:
        """Law 10's relative foot yaw (b,) [rad], left minus right."""
        g = self.g
        sup = r["support"]
        err = np.arctan2(R[:, 1, 0], R[:, 0, 0])[:, None] + np.einsum("bfj,bj->bf", r["J_yaw"], dq)
        want = g.heading * np.where(sup == 1, err[:, 0], -err[:, 1])
        start = np.where(sup == 0, self.turn[rows], self.turn_start[rows])  # held at lift-off
        turn = np.where(sup == 0, start, start + (want - start) * r["turn_share"])
        turn = _clip(turn, -g.max_heading, g.max_heading)
        self.turn_start[rows] = start
        self.turn[rows] = turn
        return turn

    def _swing_lift(self, rows, a, r, R, f_t) -> np.ndarray:
        """Law 7's leg-length offsets (b, 2) [m]: the planned swing foot's height error integrated
        (``h' = K_h (z*_sw - z_sw)``), every other foot's offset leaking with ``T_h``."""
        g, dt = self.g, self.dt
        sup = r["support"]
        swinging = np.stack([sup == 2, sup == 1], axis=1)  # (b, 2): left swings in right support
        rel = np.einsum("bk,bk->b", R[:, 2], f_t[:, 0] - f_t[:, 1])  # z_left - z_right, world
        plan = r["feet"][:, 0, 2] - r["feet"][:, 1, 2]
        err = np.stack([plan - rel, rel - plan], axis=1)  # per foot: planned minus measured height
        if g.swing_clear:  # 7'. the target raised by the ramped clearance (fed forward below)
            clear = np.where(swinging, g.swing_clear * r["clear_ramp"][:, None], 0.0)
            err = err + clear
        lift = self.lift[rows]
        lift = lift + dt * np.where(swinging, g.swing_z * err, -lift / g.lift_leak)
        lift = _clip(lift, -g.max_lift, g.max_lift)
        self.lift[rows] = lift
        if g.swing_clear:  # 7'. the swinging leg shortened by the clearance, ramped at both ends
            lift = lift + clear
        return lift
