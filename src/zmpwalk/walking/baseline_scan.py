"""The baseline fixed height's search order: the reach rule, then 2 mm steps down (pure NumPy).

The reach rule (:func:`zmpwalk.walking.fixed_height`) is the cheapest height in reach but not
always one that walks (nao-rcss3d at 0.10 m / 0.4 s fell at the rule's 278.6 mm and walked at
every fixed height from 238 to 276 mm). The baseline height is

    **the highest of** ``C_rule - k * STEP`` (k = 0, 1, ..., DEPTH / STEP) **whose walk stays up**,

STEP = :data:`STEP` (2 mm), DEPTH = :data:`DEPTH` (40 mm, the learning box's reach below the
rule). :func:`scan_baseline` asks a ``stays_up`` callback about :data:`BATCH` heights at a time,
top down, and stops at the first batch holding a walking height, so the answer is that of a
one-by-one scan from the top. What "stays up" means, and the simulation behind it, is the
caller's: :func:`zmpwalk.sim.baseline_height.baseline_height` (MuJoCo episodes) and
:func:`zmpwalk.learn.baselines.walking_start` (the learning executor). When no height in the range
walks, the rule height is returned with ``walks`` False.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

#: Height step of the downward scan [m].
STEP = 0.002
#: Deepest height tried below the rule [m].
DEPTH = 0.04
#: Heights asked per ``stays_up`` call (one rollout / one executor batch).
BATCH = 4


@dataclass(frozen=True)
class BaselineHeight:
    """The chosen baseline height of one walk.

    Attributes:
        height: the baseline's fixed CoM height [m].
        rule_height: the reach rule's height [m] (the scan's start).
        walks: whether the walk at ``height`` stays up (False: none in the range did).
        probes: ``(height [m], stays up)`` of every height tried, top down.
    """

    height: float
    rule_height: float
    walks: bool
    probes: tuple[tuple[float, bool], ...]

    def as_dict(self) -> dict:
        return {"height_m": self.height, "rule_height_m": self.rule_height, "walks": self.walks,
                "probes": [{"height_m": h, "stays_up": w} for h, w in self.probes]}


def scan_heights(rule: float) -> list[float]:
    """The heights tried [m], top down: ``rule - k STEP`` for k = 0 .. DEPTH / STEP."""
    return [float(rule) - k * STEP for k in range(int(round(DEPTH / STEP)) + 1)]


def scan_baseline(rule: float, stays_up: Callable[[Sequence[float]], Sequence[bool]]) -> BaselineHeight:
    """Scan :func:`scan_heights` with ``stays_up(heights) -> [bool]`` (module docstring)."""
    heights = scan_heights(rule)
    probes: list[tuple[float, bool]] = []
    for start in range(0, len(heights), BATCH):
        batch = heights[start:start + BATCH]
        ok = [bool(w) for w in stays_up(batch)]
        probes += list(zip(batch, ok, strict=True))
        if any(ok):
            return BaselineHeight(batch[ok.index(True)], float(rule), True, tuple(probes))
    return BaselineHeight(float(rule), float(rule), False, tuple(probes))
