"""What the league server sends each cycle, and what the agent sends back (pure NumPy).

Perception (rcsssmj 0.2.1, one message per 20 ms cycle): ``(time (now T))``, the game state
``(GS (t T)(pm MODE)...)``, per sensor of the model ``(quat (n N) (q w x y z))``,
``(pos (n N) (p x y z))``, ``(GYR (n N) (rt x y z))`` [deg/s], ``(ACC (n N) (a x y z))`` [m/s^2],
``(TCH n N val F)`` [N, truncated to an integer], and per joint ``(HJ (n N)(ax A)(vx V))``
[deg, deg/s]. Every 3rd cycle a ``(See ...)`` vision term comes too (ignored here).

Action: one ``(<joint> <q deg> <dq deg/s> <kp> <kd> <tau N m>)`` per joint, and once
``(beam <x> <y> <theta deg>)`` (allowed before kick-off; places the torso, zeroes the joints).
The agent answers every perception with exactly one message: in sync mode the server takes one
message per cycle, so an extra one would queue and delay every later command by a cycle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from zmpwalk.league.sexp import ProtocolError, dumps, parse

_DEG = math.pi / 180.0


@dataclass(frozen=True)
class Perception:
    """One cycle's perception, SI units, joints in the order asked for.

    Attributes:
        time: server time [s]. play_mode: game play mode (e.g. ``BeforeKickOff``).
        quat: (4,) torso orientation w, x, y, z (world). pos: (3,) torso position [m] (world).
        gyro: (3,) [rad/s]. accel: (3,) [m/s^2] (IMU frame).
        q: (J,) joint angles [rad]. dq: (J,) joint speeds [rad/s].
        touch: zone name -> normal force [N] (integer newtons, as sent).
    """

    time: float
    play_mode: str
    quat: np.ndarray
    pos: np.ndarray
    gyro: np.ndarray
    accel: np.ndarray
    q: np.ndarray
    dq: np.ndarray
    touch: dict[str, float]


def _named(expr: list) -> tuple[str, dict[str, list[str]]]:
    """``(TAG (n NAME) (k v ...)...)`` or ``(TCH n NAME val V)`` -> (NAME, {k: [v, ...]})."""
    fields: dict[str, list[str]] = {}
    flat = [x for x in expr[1:] if isinstance(x, str)]
    for k, v in zip(flat[0::2], flat[1::2], strict=False):
        fields[k] = [v]
    for sub in expr[1:]:
        if isinstance(sub, list) and sub and isinstance(sub[0], str):
            fields[sub[0]] = [x for x in sub[1:] if isinstance(x, str)]
    return fields.get("n", [""])[0], fields


def _floats(values: list[str], n: int, what: str) -> np.ndarray:
    if len(values) != n:
        raise ProtocolError(f"{what} has {len(values)} values; expected {n}")
    try:
        return np.array([float(v) for v in values])
    except ValueError:
        raise ProtocolError(f"{what} holds a non-number: {values}") from None


def parse_perception(payload: bytes, joints: tuple[str, ...], quat_sensor: str = "torso_quat",
                     pos_sensor: str = "torso_pos") -> Perception:
    """Read a perception message; raises :class:`ProtocolError` when a needed term is missing."""
    time, mode = None, ""
    quat = pos = gyro = accel = None
    ang: dict[str, tuple[float, float]] = {}
    touch: dict[str, float] = {}
    for e in parse(payload):
        if not e or not isinstance(e[0], str):
            continue
        tag = e[0]
        if tag == "time":
            now = next((x for x in e[1:] if isinstance(x, list) and x and x[0] == "now"), None)
            time = float(_floats(now[1:2] if now else [], 1, "time")[0])
        elif tag == "GS":
            pm = next((x for x in e[1:] if isinstance(x, list) and x and x[0] == "pm"), None)
            mode = pm[1] if pm and len(pm) > 1 else ""
        elif tag in ("quat", "pos", "GYR", "ACC", "TCH", "HJ"):
            name, f = _named(e)
            if tag == "quat" and name == quat_sensor:
                quat = _floats(f.get("q", []), 4, "quat")
            elif tag == "pos" and name == pos_sensor:
                pos = _floats(f.get("p", []), 3, "pos")
            elif tag == "GYR":
                gyro = _floats(f.get("rt", []), 3, "GYR") * _DEG
            elif tag == "ACC":
                accel = _floats(f.get("a", []), 3, "ACC")
            elif tag == "TCH":
                touch[name] = float(_floats(f.get("val", []), 1, "TCH")[0])
            elif tag == "HJ":
                ax = _floats(f.get("ax", []), 1, f"HJ {name} ax")[0]
                vx = _floats(f.get("vx", []), 1, f"HJ {name} vx")[0]
                ang[name] = (ax * _DEG, vx * _DEG)
    missing = [n for n, v in (("time", time), (quat_sensor, quat), (pos_sensor, pos),
                              ("gyro", gyro), ("accelerometer", accel)) if v is None]
    missing += [j for j in joints if j not in ang]
    if missing:
        raise ProtocolError(f"perception lacks {', '.join(missing[:6])}"
                            + (" ..." if len(missing) > 6 else "")
                            + f" (got {payload[:60]!r}...)")
    q = np.array([ang[j][0] for j in joints])
    dq = np.array([ang[j][1] for j in joints])
    return Perception(time, mode, quat, pos, gyro, accel, q, dq, touch)


def init_message(robot: str, team: str, player: int) -> bytes:
    """``(init <robot> <team> <player_no>)``."""
    return dumps(("init", robot, team, int(player)))


def action_message(joints: tuple[str, ...], q: np.ndarray, dq: np.ndarray, kp: np.ndarray,
                   kd: np.ndarray, tau: np.ndarray,
                   beam: tuple[float, float, float] | None = None) -> bytes:
    """One term per joint (angles in rad in, degrees on the wire), and the beam if given
    (x, y [m], theta [rad])."""
    terms = []
    if beam is not None:
        terms.append(("beam", float(beam[0]), float(beam[1]), float(beam[2]) / _DEG))
    for i, j in enumerate(joints):
        terms.append((j, float(q[i]) / _DEG, float(dq[i]) / _DEG, float(kp[i]), float(kd[i]),
                      float(tau[i])))
    return dumps(*terms)
