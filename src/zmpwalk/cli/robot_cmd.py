"""``zmpwalk robot info``: facts about a robot model (pure NumPy; MuJoCo is not imported)."""

from __future__ import annotations

import argparse
import json

from zmpwalk.robot.registry import ROBOT_NAMES

#: Step lengths [m] at which ``info`` reports the static double-support height.
STEPS = (0.06, 0.10, 0.14, 0.18)


def register(subparsers) -> None:
    parser = subparsers.add_parser("robot", help="inspect the robot models")
    sub = parser.add_subparsers(dest="robot_command", metavar="ACTION", parser_class=type(parser))
    sub.required = True
    info = sub.add_parser("info", help="name, model file, mass, actuators, joints, standing CoM height")
    info.add_argument("--robot", choices=ROBOT_NAMES, default="nao-v5", help="model name (default nao-v5)")
    info.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    info.set_defaults(func=run_info)


def robot_info(name: str) -> dict:
    """The ``robot info`` record of robot ``name`` (lengths [m], masses [kg], angles [rad])."""
    from zmpwalk.robot import get_robot, standing_com_height, static_com_height
    from zmpwalk.walking.height_rule import SCAN_START_KNEE

    robot = get_robot(name)
    c = robot.constants
    return {
        "name": robot.name,
        "mjcf": str(robot.mjcf),
        "total_mass_kg": round(robot.total_mass, 6),
        "n_actuators": len(robot.actuator_names),
        "n_joints": len(robot.joint_names),
        "joint_names": list(robot.joint_names),
        "actuator_names": list(robot.actuator_names),
        "shared_hip_yaw_pitch": robot.shared_hip_yaw_pitch,
        "standing_com_height_m": round(standing_com_height(robot), 6),
        "static_com_height_m": {
            f"{s:.2f}": round(float(z), 6)
            for s, z in zip(STEPS, static_com_height(robot, STEPS, SCAN_START_KNEE), strict=True)
        },
        "timestep_s": c.PHYSICS_TIMESTEP,
        "keyframe": c.KEYFRAME,
    }


def run_info(args: argparse.Namespace) -> int:
    info = robot_info(args.robot)
    if args.json:
        print(json.dumps(info))
        return 0
    for key, value in info.items():
        if isinstance(value, list):
            value = ", ".join(map(str, value))
        elif isinstance(value, dict):
            value = ", ".join(f"{k} m: {v}" for k, v in value.items())
        print(f"{key}: {value}")
    return 0
