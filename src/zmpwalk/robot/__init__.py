"""NAO robot models (MJCF, the source of truth), their constants, leg IK and whole-body CoM.

Pure NumPy: nothing in this package imports MuJoCo. Entry point: :func:`get_robot`.

>>> robot = get_robot("nao-v5")
>>> robot.mjcf.name
'nao_v5.xml'
"""

from zmpwalk.robot.height import keyframe, standing_com_height, static_com_height
from zmpwalk.robot.ik import JointLimitError, LegSolution, solve_leg
from zmpwalk.robot.kinematics import forward_kinematics, rot_z, whole_body_com
from zmpwalk.robot.registry import ROBOT_NAMES, Robot, get_robot
from zmpwalk.robot.whole_body import ComPlacement, LegsSolution, place_com, solve_legs

__all__ = [
    "ROBOT_NAMES",
    "ComPlacement",
    "JointLimitError",
    "LegSolution",
    "LegsSolution",
    "Robot",
    "forward_kinematics",
    "get_robot",
    "keyframe",
    "place_com",
    "rot_z",
    "solve_leg",
    "solve_legs",
    "standing_com_height",
    "static_com_height",
    "whole_body_com",
]
