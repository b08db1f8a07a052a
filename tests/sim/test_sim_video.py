"""``zmpwalk.sim.video``: frame timing, and an MP4 that decodes to the expected, changing frames."""

import imageio_ffmpeg
import numpy as np
import pytest

from zmpwalk.errors import InvalidParameter
from zmpwalk.sim.episode import run_episode
from zmpwalk.sim.video import check_video_size, video_timing, write_episode_video
from zmpwalk.walking import WalkSpec


def test_timing_keeps_real_time():
    t = video_timing(3505, 0.001, 30.0)
    assert (t.stride, t.n_frames) == (33, 107)  # ceil(3505 / 33)
    assert t.fps == pytest.approx(1000 / 33)
    assert video_timing(10, 0.001, 1000.0).stride == 1
    with pytest.raises(InvalidParameter, match=r"^fps = 0 1/s is out of range"):
        video_timing(10, 0.001, 0.0)


@pytest.mark.parametrize("size", [(100, 96), (160, 4), (1600, 720)])
def test_bad_sizes_are_rejected(size):
    with pytest.raises(InvalidParameter, match=r"px is invalid; expected multiples of 8"):
        check_video_size(size)


def test_mp4_decodes_with_expected_frames(tmp_path):
    res = run_episode(WalkSpec("nao-v5", 0.06, 0.4, duration=3.0))
    path = tmp_path / "out" / "walk.mp4"
    timing = write_episode_video(path, res.record, "nao-v5", size=(160, 120))
    assert timing.n_frames == int(np.ceil(len(res.record.qpos_phys) / timing.stride))
    gen = imageio_ffmpeg.read_frames(str(path))
    meta = next(gen)
    assert meta["size"] == (160, 120) and meta["fps"] == pytest.approx(timing.fps, abs=0.05)
    frames = np.stack([np.frombuffer(f, np.uint8).reshape(120, 160, 3) for f in gen])
    assert len(frames) == timing.n_frames
    assert frames.std() > 10  # a scene, not a blank buffer
    step = np.abs(np.diff(frames.astype(np.int16), axis=0)).mean(axis=(1, 2, 3))
    assert (step > 0).mean() > 0.9  # the robot and the tracked floor move
    assert np.abs(frames[0].astype(int) - frames[-1]).mean() > 2  # standing straight vs crouched
    assert [p.name for p in path.parent.iterdir()] == ["walk.mp4"]
