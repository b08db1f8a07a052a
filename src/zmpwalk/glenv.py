"""The ``MUJOCO_GL`` rendering back-end, checked without importing MuJoCo.

MuJoCo reads ``MUJOCO_GL`` when it is first imported and raises a bare ``RuntimeError`` for a value
it does not know, so an unknown value would break every simulation, not just videos.
:func:`check_mujoco_gl` gives the same verdict first, as a :class:`~zmpwalk.errors.RenderError`
naming the value and the valid ones (exit 2 in the CLI). The lists are MuJoCo 4.0.1's
(``mujoco/rendering/classic/gl_context.py``).
"""

from __future__ import annotations

import os
import platform

from zmpwalk.errors import RenderError

#: Values MuJoCo accepts everywhere ("" = its default, glfw; zmpwalk sets egl when unset).
COMMON = ("glfw", "enable", "enabled", "on", "true", "1", "disable", "disabled", "off", "false", "0")
#: Values MuJoCo accepts per operating system.
PER_SYSTEM = {"Linux": ("egl", "osmesa", "glx"), "Windows": ("wgl",), "Darwin": ("cgl",)}
#: What zmpwalk documents (headless rendering): the first is the default.
RECOMMENDED = {"Linux": ("egl", "osmesa", "glfw", "glx"), "Windows": ("glfw", "wgl"),
               "Darwin": ("cgl", "glfw")}


def valid_values(system: str | None = None) -> tuple[str, ...]:
    system = system or platform.system()
    return (*PER_SYSTEM.get(system, ()), *COMMON)


def check_mujoco_gl(value: str | None = None, system: str | None = None) -> str | None:
    """``MUJOCO_GL`` (or ``value``) normalised as MuJoCo does, if MuJoCo accepts it.

    Raises:
        RenderError: MuJoCo would refuse the value when imported.
    """
    raw = os.environ.get("MUJOCO_GL") if value is None else value
    if raw is None:
        return None
    v = raw.lower().strip()
    system = system or platform.system()
    if v and v not in valid_values(system):
        ok = ", ".join(RECOMMENDED.get(system, ("glfw",)))
        raise RenderError(f"MUJOCO_GL = {raw!r} is not a rendering back-end; expected one of {ok} "
                          "(or unset for egl)")
    return v
