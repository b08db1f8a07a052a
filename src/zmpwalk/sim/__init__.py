"""MuJoCo shell: model loading, open-loop episodes through ``mujoco.rollout``, measurements,
rendering. The only package of zmpwalk that imports MuJoCo (it sets ``MUJOCO_GL=egl`` first
unless the user chose a backend).
"""

import os

from zmpwalk.glenv import check_mujoco_gl

os.environ.setdefault("MUJOCO_GL", "egl")
check_mujoco_gl()  # an unknown value: one clear RenderError, not MuJoCo's RuntimeError at import
