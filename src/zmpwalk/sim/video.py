"""Video of a recorded episode: the physics trajectory resampled to ~30 fps, rendered headless.

The episode records ``qpos`` at every physics step (``sim_dt``, 0.625 ms by default, prelude
included); the video keeps every ``stride``-th of them, ``stride = round(1 / (fps * sim_dt))``,
and plays them at the exact rate ``1 / (stride * sim_dt)`` (30.19 fps for 30 fps asked at
0.625 ms: stride 53) so that the video runs in real time. It starts at the standing keyframe (the prelude is shown) and has
``ceil(T / stride)`` frames for ``T`` recorded physics steps.

Rendering is :func:`zmpwalk.sim.render.render_frames` (a camera tracking the torso from the side);
encoding is :func:`zmpwalk.sim.render.write_mp4` (H.264, written atomically). On a machine without a
GPU, EGL falls back to Mesa's llvmpipe, where the default 4096 px shadow map dominates the cost of
a frame; the video renders with a :data:`SHADOW_SIZE` map instead (about half the time per frame at
640x480, and the foot shadows on the floor still show the contacts).
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from zmpwalk.sim.episode import EpisodeRecord
from zmpwalk.sim.model import load_sim_model
from zmpwalk.sim.render import render_frames, write_mp4
from zmpwalk.validate import check_range
from zmpwalk.validate import check_video_size as check_video_size_pure

#: Default frame rate asked for [1/s] (the one used is the nearest whole physics-step stride).
VIDEO_FPS = 30.0
#: Shadow map size of the video renders [px] (the MJCF's default is 4096).
SHADOW_SIZE = 1024
#: Default frame size [px] (sizes must be multiples of 8, write_mp4's macro block).
VIDEO_SIZE = (640, 480)


@dataclass(frozen=True)
class VideoTiming:
    """Which recorded physics steps become frames.

    Attributes:
        stride: physics steps per frame. fps: playback rate [1/s], ``1 / (stride * sim_dt)``.
        n_frames: number of frames, ``ceil(T / stride)``.
    """

    stride: int
    fps: float
    n_frames: int


def video_timing(n_steps: int, sim_dt: float, fps: float = VIDEO_FPS) -> VideoTiming:
    """Frame stride, exact playback rate and frame count for ``n_steps`` physics steps of ``sim_dt`` [s]."""
    check_range("fps", fps, 1.0, 1.0 / sim_dt, "1/s")
    stride = max(1, int(round(1.0 / (fps * sim_dt))))
    return VideoTiming(stride, 1.0 / (stride * sim_dt), int(math.ceil(n_steps / stride)))


def check_video_size(size: tuple[int, int]) -> tuple[int, int]:
    """``(width, height)`` [px] as ints, or :class:`InvalidParameter` naming the valid sizes."""
    return check_video_size_pure(size)


def render_episode(record: EpisodeRecord, robot: str, *, fps: float = VIDEO_FPS,
                   size: tuple[int, int] = VIDEO_SIZE,
                   shadow_size: int = SHADOW_SIZE) -> tuple[np.ndarray, VideoTiming]:
    """Frames of a recorded episode, a side camera following the torso.

    Args:
        record: the episode's record (``run_episode(spec, record=True).record``).
        robot: the robot the episode ran (its model is rendered).
        fps: frame rate asked for [1/s]. size: (width, height) [px], multiples of 8 within
            16..1280 x 16..720.
        shadow_size: shadow map size [px] of the render.

    Returns:
        ((F, height, width, 3) uint8 frames, the timing used).
    """
    width, height = check_video_size(size)
    timing = video_timing(len(record.qpos_phys), record.sim_dt, fps)
    model = copy.copy(load_sim_model(robot).model)  # do not touch the shared one
    model.vis.quality.shadowsize = int(shadow_size)
    frames = render_frames(model, record.qpos_phys[::timing.stride], width=width, height=height)
    return frames, timing


def write_episode_video(path: str | Path, record: EpisodeRecord, robot: str, *,
                        fps: float = VIDEO_FPS, size: tuple[int, int] = VIDEO_SIZE) -> VideoTiming:
    """Render a recorded episode and write it as MP4 to ``path`` (atomically, parents created)."""
    frames, timing = render_episode(record, robot, fps=fps, size=size)
    write_mp4(path, frames, timing.fps)
    return timing
