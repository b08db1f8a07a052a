"""MuJoCo shell: model loading, open-loop episodes through ``mujoco.rollout``, measurements,
rendering. The only package of zmpwalk that imports MuJoCo (it sets ``MUJOCO_GL=egl`` first
unless the user chose a backend).
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
