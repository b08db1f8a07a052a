"""Physically meaningful ranges of the numeric inputs, shared by the parameter objects and the CLI.

One table, so that ``--help``, the CLI's messages and the Python API's ``__post_init__`` checks
say the same thing (the messages come from :mod:`zmpwalk.validate`). Pure Python, no NumPy, so
that the CLI's ``--help`` stays instant. Each entry is ``(lo, hi)`` inclusive, with its unit.

Why these numbers:

* **Heights.** The CoM of a walking NAO is 0.2-0.33 m above the ground; ``C`` may be anything
  above the ground up to 1 m (a robot-agnostic planner, but nothing this package walks is
  taller), and every harmonic amplitude at most 0.5 m, half of that (the CMA-ES box is 15 mm;
  larger amplitudes that the planner can still solve are rejected by its own ``z > 0`` and
  ``g + zdd > 0`` checks, which name the time). ``1e308`` used to overflow NumPy into NaN rows.
* **Durations.** An episode or a transition walk: 2-120 s (the episode runner's range); a planned
  walk (``plan``, pure NumPy): up to 600 s.
* **Counts.** Trials, threads and workers: more than the machine can ever use in one run
  would only run for hours without telling (1000 transition trials of 3 methods are ~1 h here).
* **Seeds.** Integers ``0 <= seed <= 2**31 - 1`` (NumPy's legacy ``RandomState`` limit is
  ``2**32 - 1``; pycma wants a 32-bit signed value).
"""

from __future__ import annotations

#: Mean CoM height C of the Fourier series [m]: > 0 (checked as infeasible) and at most this.
HEIGHT_C_MAX = 1.0
#: Bound of each harmonic amplitude |b1|, |b2|, |a1|, |a2| [m].
HEIGHT_AMPLITUDE_MAX = 0.5
#: Planned walk of ``zmpwalk plan`` [s].
PLAN_DURATION = (1.0, 600.0)
#: Simulated walk of ``walk``/``transition`` [s] (the episode runner's range).
EPISODE_DURATION = (2.0, 120.0)
#: Perturbed trials per method of ``transition``.
TRIALS = (1, 1000)
#: Simulation threads of ``transition`` (results do not depend on it).
THREADS = (1, 256)
#: Local worker processes of ``learn``/``reproduce``.
WORKERS = (1, 256)
#: Seeds (CMA-ES, perturbations).
SEED = (0, 2**31 - 1)
#: CMA-ES generations and candidates per generation.
ITERATIONS = (1, 10000)
POPSIZE = (2, 1000)
#: Walks that score each learning trial (1 = the nominal walk alone; each more walk is one more
#: episode per trial, so 16 is already 16x the physics of a run).
SCORE_WALKS = (1, 16)
#: Which learning scenarios walk with the balance feedback (a choice, not a range:
#: :attr:`zmpwalk.learn.cmaes.CmaConfig.feedback`).
LEARN_FEEDBACK = ("auto", "on", "off")
#: Video frame width and height [px] (multiples of 8; the offscreen buffer is 1280 x 720).
VIDEO_WIDTH = (16, 1280)
VIDEO_HEIGHT = (16, 720)


def describe(rng: tuple[float, float], unit: str = "") -> str:
    """``"1..1000"`` or ``"2..120 s"`` for ``--help`` texts."""
    lo, hi = rng
    text = f"{lo:g}..{hi:g}" if isinstance(lo, float) or isinstance(hi, float) else f"{lo}..{hi}"
    return f"{text} {unit}".rstrip()
#: MuJoCo integrators a walk can be simulated with (``zmpwalk.sim.model.INTEGRATORS``; here so that
#: the CLI's choices need no MuJoCo import).
INTEGRATORS = ("implicitfast", "euler")
#: MuJoCo contact friction cones (``opt.cone``) a walk can be simulated with (``ZMPWALK_PHYSICS``).
CONES = ("pyramidal", "elliptic")
