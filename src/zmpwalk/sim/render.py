"""Headless video of recorded episodes: a camera following the robot from the side, MP4 out.

MuJoCo picks its GL backend from ``MUJOCO_GL`` when it is first imported; zmpwalk sets ``egl``
unless the user chose (``osmesa`` works with Debian's ``libosmesa6``). The video is encoded by
imageio-ffmpeg (H.264, yuv420p so that every player opens it) and written atomically.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402

from zmpwalk.atomic import atomic_path  # noqa: E402
from zmpwalk.errors import RenderError  # noqa: E402


def _no_context(exc: Exception) -> RenderError:
    return RenderError(
        f"cannot create a headless GL context with MUJOCO_GL={os.environ.get('MUJOCO_GL')!r} "
        f"({exc}); install EGL (libegl1) or use MUJOCO_GL=osmesa with libosmesa6")


def check_render_backend() -> None:
    """Create and free a 16 x 16 GL context, so that a broken back-end fails before a simulation.

    Raises:
        RenderError: no context (the message says how to get one).
    """
    try:
        ctx = mujoco.GLContext(16, 16)
    except Exception as exc:  # noqa: BLE001 - any back-end failure has the same remedy
        raise _no_context(exc) from None
    try:
        ctx.make_current()
    except Exception as exc:  # noqa: BLE001
        raise _no_context(exc) from None
    finally:
        ctx.free()


def render_frames(
    model: mujoco.MjModel,
    qpos: np.ndarray,
    *,
    track_body: str = "torso",
    width: int = 640,
    height: int = 480,
    distance: float = 1.2,
    azimuth: float = 90.0,
    elevation: float = -10.0,
    labels: Sequence[str] | None = None,
) -> np.ndarray:
    """Render one frame per row of ``qpos`` (F, nq), the camera tracking ``track_body`` from the side.

    Returns:
        (F, height, width, 3) uint8 frames.
    """
    del labels  # reserved for overlays
    data = mujoco.MjData(model)
    try:
        renderer = mujoco.Renderer(model, height=height, width=width)
    except Exception as exc:  # GL context creation failed: say how to fix it
        raise _no_context(exc) from None
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_TRACKING
    cam.trackbodyid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, track_body)
    cam.distance, cam.azimuth, cam.elevation = distance, azimuth, elevation
    frames = np.empty((len(qpos), height, width, 3), dtype=np.uint8)
    from zmpwalk import progress

    try:
        with progress.bar(len(qpos), desc="render", unit="frame") as bar:
            for i, q in enumerate(qpos):
                data.qpos[:] = q
                mujoco.mj_forward(model, data)
                renderer.update_scene(data, camera=cam)
                frames[i] = renderer.render()
                bar.update(1)
    finally:
        renderer.close()
    return frames


def write_mp4(path: str | Path, frames: np.ndarray, fps: float) -> Path:
    """Write frames (F, H, W, 3) uint8 to an H.264 MP4 atomically; returns the path."""
    import imageio_ffmpeg

    path = Path(path)
    h, w = frames.shape[1:3]
    with atomic_path(path, ".mp4") as tmp:
        writer = imageio_ffmpeg.write_frames(
            tmp, (w, h), fps=fps, codec="libx264", pix_fmt_out="yuv420p", macro_block_size=8,
            ffmpeg_log_level="error",
        )
        writer.send(None)
        try:
            for f in frames:
                writer.send(np.ascontiguousarray(f))
        finally:
            writer.close()
    return path
