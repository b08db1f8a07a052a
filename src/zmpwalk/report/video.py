"""The reproduction's comparison video: a learned walk beside its fixed-height walk.

Both walks run again (10 s, recorded), each is rendered by :func:`zmpwalk.sim.video.render_episode`
at half size, and the two are put side by side with a caption (label, sum of squared torques) in
one real-time MP4. The scenario shown is the one with the largest reduction against the fixed
height at the learned offset C (the paper's baseline) or, where that baseline is out of reach,
against the best fixed height.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from zmpwalk.sim.episode import run_episode
from zmpwalk.sim.render import write_mp4
from zmpwalk.sim.video import render_episode
from zmpwalk.walking import WalkSpec

#: Size of each half of the video [px].
HALF_SIZE = (320, 240)


def pick_scenario(scenarios: list[dict]) -> tuple[dict, str] | None:
    """The scenario to show and its baseline (``"fixed_offset"`` or ``"best_fixed"``): the largest
    saving among the open-loop scenarios (the video renders open-loop walks, so a scenario
    learned with the feedback is not shown)."""
    best = None
    for s in scenarios:
        if s.get("status") != "ok" or s.get("fallen_learned") or s.get("feedback"):
            continue
        for key, base in (("reduction_vs_offset", "fixed_offset"), ("reduction_vs_best_fixed", "best_fixed")):
            r = s.get(key)
            if r is not None and np.isfinite(r) and (best is None or r > best[0]):
                best = (r, s, base)
                break
    return None if best is None else (best[1], best[2])


def _caption(frames: np.ndarray, text: str) -> np.ndarray:
    out = np.empty_like(frames)
    for i, f in enumerate(frames):
        img = Image.fromarray(f)
        ImageDraw.Draw(img).text((6, 4), text, fill=(255, 255, 255))
        out[i] = np.asarray(img)
    return out


def write_comparison_video(scenario: dict, baseline: str, path: str | Path) -> Path:
    """Render ``scenario``'s learned walk beside its ``baseline`` walk into ``path`` (MP4)."""
    robot, L, T = scenario["robot"], scenario["step_length_m"], scenario["step_period_s"]
    p = scenario["params"]
    learned = (p["C"], p["b1"], p["b2"], p["a1"], p["a2"])
    C = p["C"] if baseline == "fixed_offset" else scenario["best_fixed_height_m"]
    halves = []
    for label, height in (("learned", learned), (f"fixed {C * 1000:.1f} mm", (C, 0, 0, 0, 0))):
        res = run_episode(WalkSpec(robot, L, T, height=height, duration=scenario["duration_s"]))
        frames, timing = render_episode(res.record, robot, size=HALF_SIZE)
        tau2 = res.terms.get("sum_tau2", float("nan"))
        halves.append(_caption(frames, f"{label}: sum tau^2 = {tau2:.4g}"))
    n = min(len(h) for h in halves)
    return write_mp4(path, np.concatenate([halves[0][:n], halves[1][:n]], axis=2), timing.fps)
