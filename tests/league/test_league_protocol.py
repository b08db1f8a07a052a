"""Framing, S-expression parsing and the perception/action messages of the league protocol."""

import math
import struct

import numpy as np
import pytest

from zmpwalk.league.messages import action_message, init_message, parse_perception
from zmpwalk.league.sexp import MAX_MESSAGE, ProtocolError, dumps, frame, frame_length, parse

JOINTS = ("LKneePitch", "RKneePitch")


def perception(extra: str = "") -> bytes:
    # the layout rcsssmj 0.2.1's perceptions.py writes (to_sexp of each perception, concatenated)
    return (
        "(time (now 12.34))(GS (t 0.0)(pm BeforeKickOff)(tl zmpwalk)(sl 0)(sr 0))"
        "(quat (n torso_quat) (q 0.999 0.0 0.044 0.0))(pos (n torso_pos) (p -6.0 -4.0 0.362))"
        "(GYR (n imu_gyro) (rt 1.5 -2.0 0.0))(ACC (n imu_accel) (a 0.12 -0.3 9.79))"
        "(TCH n l_touch_fl val 7)(TCH n r_touch_rr val 0)"
        "(HJ (n LKneePitch)(ax 20.05)(vx -3.1))(HJ (n RKneePitch)(ax 19.5)(vx 0.0))" + extra
    ).encode()


def test_frame_is_four_byte_big_endian_length():
    f = frame(b"(syn)")
    assert f[:4] == struct.pack(">I", 5) == b"\x00\x00\x00\x05" and f[4:] == b"(syn)"
    assert frame_length(f[:4]) == 5
    with pytest.raises(ProtocolError, match="expected at most"):
        frame_length(struct.pack(">I", MAX_MESSAGE + 1))
    with pytest.raises(ProtocolError, match="expected 4"):
        frame_length(b"\x00\x01")


def test_parse_nested_and_errors():
    assert parse(b"(a (b 1 2) c)(d)") == [["a", ["b", "1", "2"], "c"], ["d"]]
    assert parse(b"") == []
    with pytest.raises(ProtocolError, match="unclosed"):
        parse(b"(a (b)")
    with pytest.raises(ProtocolError, match="unbalanced"):
        parse(b"(a))")


def test_dumps_round_trip_and_rejects_bad_atoms():
    msg = dumps(("LKneePitch", 12.5, -3.0, 100.0, 0.3, 0.0), ("beam", -6.0, -4.0, 0.0))
    assert msg == b"(LKneePitch 12.5 -3 100 0.3 0)(beam -6 -4 0)"
    assert parse(msg)[0][0] == "LKneePitch"
    with pytest.raises(ProtocolError, match="non-finite"):
        dumps(("x", math.nan))
    with pytest.raises(ProtocolError, match="parentheses"):
        dumps(("a b",))


def test_perception_in_si_units():
    p = parse_perception(perception("(See (B (pol 1 2 3)))"), JOINTS)
    assert p.time == 12.34 and p.play_mode == "BeforeKickOff"
    assert np.allclose(p.quat, [0.999, 0, 0.044, 0]) and np.allclose(p.pos, [-6, -4, 0.362])
    assert np.allclose(p.gyro, np.radians([1.5, -2.0, 0.0]))  # deg/s on the wire
    assert np.allclose(p.accel, [0.12, -0.3, 9.79])
    assert np.allclose(p.q, np.radians([20.05, 19.5])) and np.allclose(p.dq, np.radians([-3.1, 0]))
    assert p.touch == {"l_touch_fl": 7.0, "r_touch_rr": 0.0}


def test_perception_missing_joint_is_a_protocol_error():
    with pytest.raises(ProtocolError, match="LHipPitch"):
        parse_perception(perception(), JOINTS + ("LHipPitch",))
    with pytest.raises(ProtocolError, match="torso_quat"):
        parse_perception(b"(time (now 1.0))", ())


def test_action_message_degrees_gains_and_beam():
    msg = action_message(JOINTS, np.radians([30.0, 10.0]), np.radians([5.0, 0.0]),
                         np.array([100.0, 100.0]), np.array([0.3, 0.3]), np.array([1.5, 0.0]),
                         beam=(-6.0, -4.0, math.pi / 2))
    terms = parse(msg)
    assert terms[0] == ["beam", "-6", "-4", "90"]
    assert [float(v) for v in terms[1][1:]] == pytest.approx([30.0, 5.0, 100.0, 0.3, 1.5])
    assert terms[2][0] == "RKneePitch" and len(terms[2]) == 6  # the server's 6-element joint term
    assert init_message("nao-rcss3d", "zmpwalk", 7) == b"(init nao-rcss3d zmpwalk 7)"
