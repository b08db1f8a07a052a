"""The fixed height of the baseline walk: the reach rule, lowered until the simulated walk stays up.

The pure reach rule (:func:`zmpwalk.walking.fixed_height`: the highest constant CoM height whose
planned walk keeps both knees flexed by 0.3 rad) is the cheapest height in reach, but it is not
always one that walks: nao-rcss3d at 0.10 m / 0.4 s falls at the rule's 278.6 mm and walks at
every fixed height from 238 to 276 mm. The baseline height is therefore chosen in simulation:

    **the highest of** ``C_rule - k * STEP`` (k = 0, 1, ..., DEPTH / STEP) **whose walk stays up**
    (status ok and no fall over the whole planned walk, the same episode the baseline is measured
    with), STEP = :data:`STEP` (2 mm), DEPTH = :data:`DEPTH` (40 mm, the learning box's reach below
    the rule).

Heights are simulated :data:`BATCH` at a time in one rollout, top down, and the search stops at
the first batch holding a walking height; the answer is the same as a one-by-one scan from the
top (the highest walking height of the first batch that has one). A height whose plan or IK
fails counts as not walking. When no height in the range walks, the rule height is returned with
``walks`` False (the walk's baseline falls at every fixed height tried; callers report it).
Deterministic (the episodes are) and cached per walk description in the process.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace

import numpy as np

#: Height step of the downward scan [m].
STEP = 0.002
#: Deepest height tried below the rule [m].
DEPTH = 0.04
#: Heights simulated per rollout call.
BATCH = 4


@dataclass(frozen=True)
class BaselineHeight:
    """The chosen baseline height of one walk.

    Attributes:
        height: the baseline's fixed CoM height [m].
        rule_height: the reach rule's height [m] (the scan's start).
        walks: whether the walk at ``height`` stays up (False: none in the range did).
        probes: ``(height [m], stays up)`` of every height simulated, top down.
    """

    height: float
    rule_height: float
    walks: bool
    probes: tuple[tuple[float, bool], ...]

    def as_dict(self) -> dict:
        return {"height_m": self.height, "rule_height_m": self.rule_height, "walks": self.walks,
                "probes": [{"height_m": h, "stays_up": w} for h, w in self.probes]}


def _stays_up(specs, nthread: int) -> list[bool]:
    from zmpwalk.sim.episode import run_episodes

    return [r.status == "ok" and not r.terms["fallen"] for r in run_episodes(specs, nthread=nthread)]


@functools.lru_cache(maxsize=256)
def _search(spec, nthread: int) -> BaselineHeight:
    from zmpwalk.walking import fixed_height

    rule = float(fixed_height(spec.robot, spec.step_length, spec.step_period, spec.duration))
    heights = [rule - k * STEP for k in range(int(round(DEPTH / STEP)) + 1)]
    probes: list[tuple[float, bool]] = []
    for start in range(0, len(heights), BATCH):
        batch = heights[start:start + BATCH]
        ok = _stays_up([replace(spec, height=(h, 0.0, 0.0, 0.0, 0.0)) for h in batch], nthread)
        probes += [(float(h), bool(w)) for h, w in zip(batch, ok, strict=True)]
        if any(ok):
            return BaselineHeight(float(batch[int(np.argmax(ok))]), rule, True, tuple(probes))
    return BaselineHeight(rule, rule, False, tuple(probes))


def baseline_height(spec, *, nthread: int = 1) -> BaselineHeight:
    """The baseline fixed height of the walk ``spec`` (a walk description whose ``height`` is
    ignored: robot, speed, duration and any episode options are kept). See the module docstring.

    Raises:
        Infeasible: the walk has no reach rule (no fixed height keeps it in reach).
    """
    return _search(replace(spec, height=None), int(nthread))
