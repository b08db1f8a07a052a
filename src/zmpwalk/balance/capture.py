"""Balance law 6 for a batch of walks: the capture-point step law's state and arithmetic.

The law itself (foot offsets, re-planned reference, landing prediction, reach and joint limits)
is :mod:`zmpwalk.balance.stepping`; :class:`CaptureStepper` applies it to the rows of a
:class:`~zmpwalk.balance.controller.BalanceController` batch, in three calls per control period:
:meth:`~CaptureStepper.replan` (the sample's references moved to the footholds),
:meth:`~CaptureStepper.adjust` (the swinging feet moved by the law) and
:meth:`~CaptureStepper.add_joints` (the hinge offsets realising the moves).

**Work only where the law acts.** An episode whose foot offsets and re-planned CoM shift are
all zero (``live`` False: every unpushed walk, and a pushed one until its first move) has the
plan's references, so re-planning it adds zeros and its hinge offsets are zero: both are skipped
for it. Its offsets change in a period only if its swing foot may move (swinging, unloaded, more
than ``freeze`` before the landing) and the predicted landing error leaves the deadband; the
prediction ``e_land = h D + (e - h) G`` (``h`` the DCM error clipped to the stance sole's CoP
range, ``D = exp(-(k - 1) omega tau)``, ``G = exp(omega tau)``) is evaluated for every episode
from per-plan-sample constants (the planned stance sole range and ``D``, ``G``), and the full
law runs only on the episodes where ``|e_land| <= d`` fails with a relative margin of 1e-9 on
``d`` (which covers ``exp``'s last-bit differences between array shapes) or that are ``live``.
Every skipped term is an exact zero, so the numbers are bit for bit those of the full law on
every episode (``tests/balance/test_capture.py`` checks both against the full law's arithmetic).
"""

from __future__ import annotations

import numpy as np

from zmpwalk.balance import stepping as st
from zmpwalk.errors import InvalidParameter

#: Relative margin on the deadband of the quick test (module docstring).
QUICK_MARGIN = 1e-9

_STEP_KEYS = ("swing", "tau", "share", "A", "A_land", "dq_dxy")


def _rows(mask: np.ndarray) -> slice | np.ndarray:
    """The positions of ``mask``: a full slice when all are set (views), else an index array."""
    return slice(None) if mask.all() else np.flatnonzero(mask)


class CaptureStepper:
    """Law 6 state of B episodes: foot offsets ``off`` (B, 2, 2) [m] (foot, x/y), the
    re-planned CoM shift ``dcom`` (B, 2) [m], ``live`` (B,) (some offset or shift nonzero),
    and what the walks did: ``max_offset`` (B,) [m], ``adjusted`` (B,) landings with an
    offset > 1 mm.

    Args:
        order: the distinct references of the batch (P of them) with their ``step`` data.
        which: (B,) index into ``order`` of each episode.
        gains: the controller's :class:`~zmpwalk.balance.controller.BalanceGains` (``step`` set).
        geometry: the robot's :class:`~zmpwalk.balance.controller.Geometry`. dt: control period [s].
    """

    def __init__(self, order, which: np.ndarray, gains, geometry, dt: float) -> None:
        if any(r.step is None for r in order):
            raise InvalidParameter("capture-point stepping needs balance_reference(..., stepping=True)")
        self.g, self.sg, self.geo, self.dt, self.which = gains, gains.step, geometry, dt, which
        # sample-major (N, P, ...): one sample of the batch is one block
        self.ref = {k: np.ascontiguousarray(np.stack([getattr(r.step, k) for r in order], axis=1))
                    for k in _STEP_KEYS}
        self.quick = self._quick_constants(order)
        B = len(which)
        self.off = np.zeros((B, 2, 2))
        self.dcom = np.zeros((B, 2))
        self.live = np.zeros(B, bool)
        self.max_offset = np.zeros(B)
        self.adjusted = np.zeros(B, int)
        self.prev_swing = np.full(B, -1)
        self._deadband = np.array([self.sg.deadband_x, self.sg.deadband_y]) * (1.0 - QUICK_MARGIN)

    def _quick_constants(self, order) -> dict[str, np.ndarray]:
        """Per plan sample (N, P, ...): may the swing foot move (swinging, ``tau > freeze``), which
        foot swings (0 in double support), the planned stance sole's CoP range ``-c_lo``,
        ``c_hi`` (N, P, 2) about the planned ZMP (the expressions of :meth:`_law`) and the
        landing factors ``decay``, ``grow`` (N, P, 1)."""
        g, geo = self.g, self.geo
        swing, tau = self.ref["swing"], self.ref["tau"]
        f = np.where(swing >= 0, swing, 0)
        stance = 1 - f
        zmp = np.stack([r.zmp for r in order], axis=1)
        feet = np.stack([r.feet for r in order], axis=1)
        foot = np.take_along_axis(feet[..., :2], stance[..., None, None], axis=2)[:, :, 0]
        om_tau = (np.stack([r.omega for r in order], axis=1) * tau)[..., None]
        return {
            "may_move": (swing >= 0) & (tau > self.sg.freeze), "foot": f,
            "c_hi": np.maximum(foot + geo.hi[stance] - g.margin - zmp, 0.0),
            "minus_c_lo": -np.maximum(zmp - (foot + geo.lo[stance] + g.margin), 0.0),
            "decay": np.exp(-(g.k_dcm - 1.0) * om_tau), "grow": np.exp(om_tau)}

    def _step_data(self, i: int, a: np.ndarray) -> dict[str, np.ndarray]:
        """Sample ``i`` of the step data of episodes ``a``, (b, ...) contiguous copies."""
        u = self.which[a]
        return {k: v[i][u] for k, v in self.ref.items()}

    def replan(self, i: int, a: np.ndarray, r: dict) -> None:
        """Shift the sample's references ``r`` (in place) to the moved footholds (live rows)."""
        live = self.live[a]
        if not live.any():
            return
        sub = _rows(live)
        b = a[sub]
        s = self._step_data(i, b)
        off = self.off[b]
        feet = r["feet"].copy()
        feet[sub, :, :2] += off
        r["feet"] = feet
        if self.sg.replan:
            om = r["omega"][sub][:, None]
            dxi = np.einsum("bf,bfk->bk", s["A"], off)
            dcom = self.dcom[b]
            vel = om * (dxi - dcom)
            zmp = r["zmp"].copy()
            zmp[sub] = zmp[sub] + np.einsum("bf,bfk->bk", s["share"], off)
            com, com_vel = r["com"].copy(), r["com_vel"].copy()
            com[sub, :2] += dcom
            com_vel[sub, :2] += vel
            r["zmp"], r["com"], r["com_vel"] = zmp, com, com_vel
            self.dcom[b] = dcom + self.dt * vel

    def adjust(self, i: int, a: np.ndarray, sel, r: dict, e: np.ndarray, w: np.ndarray) -> None:
        """Move the swinging feet of the active episodes ``a`` by the step law, given the DCM error
        ``e`` (b, 2) against the re-planned reference and the load shares ``w`` (b, 2); ``sel``
        selects their plans in the (N, P, ...) arrays (``which[a]``, or a slice of rows)."""
        qk = self.quick
        cand = qk["may_move"][i, sel]
        if cand.any():  # swinging, not frozen: unloaded, and the plan's landing error (rows not live)
            cand = cand & (np.where(qk["foot"][i, sel] == 0, w[:, 0], w[:, 1]) < self.g.min_load)
            held = np.minimum(np.maximum(e, qk["minus_c_lo"][i, sel]), qk["c_hi"][i, sel])
            e_land = held * qk["decay"][i, sel] + (e - held) * qk["grow"][i, sel]
            cand &= ~(np.abs(e_land) <= self._deadband).all(axis=1)
        full = cand | self.live[a]
        if full.any():
            sub = _rows(full)
            self._law(i, a[sub], {k: r[k][sub] for k in ("feet", "zmp", "omega", "q")}, e[sub], w[sub])
        self.prev_swing[a] = self.ref["swing"][i, sel]

    def _law(self, i: int, a: np.ndarray, r: dict, e: np.ndarray, w: np.ndarray) -> None:
        """The step law on episodes ``a`` (module docstring of :mod:`~zmpwalk.balance.stepping`)."""
        g, sg = self.g, self.sg
        s = self._step_data(i, a)
        sw = s["swing"]
        rows = np.arange(len(a))
        swing = sw >= 0
        f = np.where(swing, sw, 0)
        stance = 1 - f
        off = self.off[a]
        own = off[rows, f]  # (b, 2) the swinging foot's offset
        e_plain = e + (s["A"][rows, f][:, None] * own if sg.replan else 0.0)
        foot = r["feet"][rows, stance, :2]
        c_hi = np.maximum(foot + self.geo.hi[stance] - g.margin - r["zmp"], 0.0)
        c_lo = np.maximum(r["zmp"] - (foot + self.geo.lo[stance] + g.margin), 0.0)
        e_land = st.landing_error(e_plain, c_lo, c_hi, r["omega"], s["tau"], g.k_dcm)
        target = st.target_offset(e_land, s["A_land"], f, sg)
        new = st.rate_limit(own, target, sg.max_speed * self.dt)
        move = swing & (s["tau"] > sg.freeze) & (w[rows, f] < g.min_load)
        # joint ranges: a move that takes a swing-leg hinge within joint_margin of its end is not made
        dq = np.einsum("bjk,bk->bj", s["dq_dxy"][rows, :, f], new - own)
        q = r["q"] + np.einsum("bjfk,bfk->bj", s["dq_dxy"], off) + dq
        lo, hi = self.geo.joint_range[:, 0] + sg.joint_margin, self.geo.joint_range[:, 1] - sg.joint_margin
        bad = (((q < lo) & (dq < 0)) | ((q > hi) & (dq > 0))).any(axis=1)
        move &= ~bad
        off[rows[move], f[move]] = new[move]
        landed = (self.prev_swing[a] >= 0) & (sw != self.prev_swing[a])
        prev = np.maximum(self.prev_swing[a], 0)
        self.adjusted[a] += landed & (np.linalg.norm(off[rows, prev], axis=1) > 1e-3)
        self.off[a] = off
        self.live[a] |= (off != 0.0).any(axis=(1, 2))
        self.max_offset[a] = np.maximum(self.max_offset[a], np.linalg.norm(off, axis=2).max(axis=1))

    def add_joints(self, i: int, a: np.ndarray, r: dict, out: np.ndarray) -> None:
        """Add (in place) to ``out`` (b, J) the hinge offsets realising the live episodes' foot
        offsets and re-planned CoM shift at sample ``i``."""
        live = self.live[a]
        if not live.any():
            return
        sub = _rows(live)
        b = a[sub]
        j = np.einsum("bjfk,bfk->bj", self.ref["dq_dxy"][i][self.which[b]], self.off[b])
        if self.sg.replan:
            j += np.einsum("bjk,bk->bj", r["dq_dcom"][sub], self.dcom[b])
        out[sub] += j
