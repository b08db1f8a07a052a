"""The walking pattern generator: footsteps -> ZMP -> height -> horizontal CoM (receding window).

At the start of every planning interval ``k`` (the start phase, each step, the closing step and the
stop; see :mod:`zmpwalk.gait.footsteps`) the CoM is re-solved over a window from the start of
interval ``k - window_back_steps`` to the end of interval ``k + window_ahead_steps`` (past the end
of the walk the window runs on with the robot standing), and only interval ``k`` is executed.

Boundary handling (DESIGN 3.2). The far end is the paper's: the CoM is pinned at the midpoint of
the ZMP points of the two feet at the window's planned end. The near end is *tied to the executed
trajectory*: the first window sample is pinned to the CoM already executed there (at ``t = 0``, to
the standing CoM), and the past part of the window uses the heights already executed. The paper's
literal choice (feet midpoint two steps back) leaves re-solve jumps of about 0.2 mm, i.e. ZMP
spikes of decimetres at 5 ms; with the tie, old and new solutions differ only by the homogeneous
response to the far-end change, attenuated by ``exp(-(window ahead) / sqrt(z/g))``. The jumps are
measured at every re-solve and returned in :attr:`WalkPlan.resolves`.
"""

from __future__ import annotations

import math

import numpy as np

from zmpwalk.errors import InvalidParameter
from zmpwalk.gait.footsteps import build_timeline
from zmpwalk.gait.height import HeightSource, check_height
from zmpwalk.gait.params import GaitParams, StepSequence
from zmpwalk.gait.pendulum import solve_com
from zmpwalk.gait.walkplan import ResolveLog, WalkPlan, WalkSamples, plan_foot_motion
from zmpwalk.gait.zmp import zmp_reference
from zmpwalk.validate import check_choice, check_range

#: Longest walk accepted [s].
MAX_DURATION = 3600.0


def plan_walk(
    gait: GaitParams | StepSequence,
    height: HeightSource,
    duration: float,
    *,
    near_boundary: str = "executed",
) -> WalkPlan:
    """Plan a straight walk from standing to standing within ``duration``.

    A :class:`GaitParams` walks as many steps of its command as fit (see
    :meth:`GaitParams.steps_for`); a :class:`StepSequence` walks exactly its steps and must fit.
    The walk always ends with a clean stop (feet together, ZMP between them), then stands until
    ``duration``. With the defaults a 10 s walk at 0.4 s per step walks 18 steps, from 1.3 s to 8.8 s.

    Args:
        gait: constant gait or per-step commands.
        height: vertical CoM source, e.g. :class:`~zmpwalk.gait.height.FourierHeight`.
        duration: length of the walk [s].
        near_boundary: ``"executed"`` (default) pins the window start to the executed CoM;
            ``"feet_midpoint"`` is the paper's literal choice, kept to measure its re-solve jumps.

    Raises:
        InvalidParameter: bad parameters, or steps that do not fit in ``duration``.
        Infeasible: a height with ``z <= 0`` or ``g + zdd <= 0`` anywhere in a window.
    """
    check_choice("near_boundary", near_boundary, ("executed", "feet_midpoint"))
    duration = check_range("duration", duration, 0.0, MAX_DURATION, "s", lo_open=True)
    seq = gait.steps_for(duration) if isinstance(gait, GaitParams) else gait
    if not isinstance(seq, StepSequence):
        raise InvalidParameter(f"gait = {gait!r} is neither GaitParams nor StepSequence")
    p = seq.params
    tl = build_timeline(seq, duration)
    dt, g = p.dt, p.g

    def sample(t):
        return int(math.ceil(t / dt - 1e-9))

    B = tl.boundaries
    M = len(B)
    ends = np.concatenate([B[1:], [duration],
                           duration + tl.tail_period * np.arange(1, p.window_ahead_steps + 1)])
    n_out = int(round(duration / dt)) + 1
    n_tot = sample(ends[-1]) + 1
    t_all = np.arange(n_tot) * dt
    P = zmp_reference(tl, t_all)
    motion = {s: plan_foot_motion(tl, s, t_all) for s in ("left", "right")}
    feet = {s: m.pos for s, m in motion.items()}
    mid = 0.5 * (feet["left"][:, :2] + feet["right"][:, :2]) + np.array([p.zmp_offset_x, 0.0])

    X = np.empty((n_tot, 2))
    H = np.empty((n_tot, 3))  # executed z, zd, zdd
    X[0] = P[0]
    starts = [sample(b) for b in B]
    res_t, res_dx, res_dv = [], [], []
    prev_x = prev_a = None
    for k in range(M):
        a = starts[max(k - p.window_back_steps, 0)]
        e = min(sample(ends[min(k + p.window_ahead_steps, len(ends) - 1)]), n_tot - 1)
        s0 = starts[k]
        s1 = starts[k + 1] if k + 1 < M else e + 1
        zf, zdf, zddf = _predict(height, t_all[s0], t_all[s0:e + 1])
        check_height(zf, zddf, t_all[s0:e + 1], g)
        z = np.concatenate([H[a:s0, 0], zf])
        zdd = np.concatenate([H[a:s0, 2], zddf])
        x_first = X[a] if near_boundary == "executed" or k == 0 else mid[a]
        x = solve_com(P[a:e + 1], z, zdd, dt, x_first, mid[e], g).x
        if prev_x is not None:
            i_new, i_old = s0 - a, s0 - prev_a
            res_t.append(t_all[s0])
            res_dx.append(x[i_new] - prev_x[i_old])
            res_dv.append(((x[i_new + 1] - x[i_new - 1]) - (prev_x[i_old + 1] - prev_x[i_old - 1]))
                          / (2 * dt))
        X[s0:s1] = x[s0 - a:s1 - a]
        H[s0:s1] = np.stack([zf, zdf, zddf], axis=1)[:s1 - s0]
        prev_x, prev_a = x, a

    # Samples 0..n_out-1; sample n_out (past the end) only feeds the differences.
    Xp = np.concatenate([X[:1], X[:n_out + 1]])  # standing still before t = 0
    vel = (Xp[2:] - Xp[:-2]) / (2 * dt)
    acc = (Xp[2:] - 2 * Xp[1:-1] + Xp[:-2]) / (dt * dt)
    Ho = H[:n_out]
    samples = WalkSamples(
        t=t_all[:n_out],
        com_pos=np.column_stack([X[:n_out], Ho[:, 0]]),
        com_vel=np.column_stack([vel, Ho[:, 1]]),
        com_acc=np.column_stack([acc, Ho[:, 2]]),
        zmp=P[:n_out],
        left_pos=feet["left"][:n_out],
        right_pos=feet["right"][:n_out],
        left_yaw=np.zeros(n_out),
        right_yaw=np.zeros(n_out),
        support=tl.support.code[tl.support.locate(t_all[:n_out])[0]],
        left_pitch=motion["left"].pitch[:n_out],
        right_pitch=motion["right"].pitch[:n_out],
    )
    log = ResolveLog(np.asarray(res_t), np.reshape(res_dx, (-1, 2)), np.reshape(res_dv, (-1, 2)))
    return WalkPlan(seq, tl, samples, log)


def _predict(height: HeightSource, t_now: float, t: np.ndarray):
    """``(z, zd, zdd)`` of the source (the :class:`HeightSource` protocol), as float arrays."""
    out = tuple(np.asarray(v, float) for v in height.predict(t_now, t))
    if len(out) != 3:
        raise InvalidParameter(f"height.predict returned {len(out)} arrays; expected (z, zd, zdd)")
    return out
