"""Step scenario runs in lockstep: one executor batch per round, a checkpoint after every tell.

Each round gathers the current batch of every unfinished run (12 scenarios x 8 candidates make
96 trials) into one :meth:`Executor.evaluate` call, so a pool or a Dask cluster stays busy and the
per-call overhead is paid per chunk; each run's wall time is its share (by trials) of the rounds it
took part in. Runs are independent, so stepping them together changes no result.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Sequence
from pathlib import Path

from zmpwalk.errors import CheckpointError
from zmpwalk.learn.checkpoint import load_checkpoint, save_checkpoint
from zmpwalk.learn.executors import SerialExecutor
from zmpwalk.learn.scenario import ScenarioRun


def open_run(fresh: ScenarioRun, path: Path | None, resume: bool) -> ScenarioRun:
    """``fresh``, or with ``resume`` its checkpoint at ``path`` if one exists.

    Raises:
        CheckpointError: the file is no checkpoint, or one written for another scenario, config
            or box.
    """
    if resume and path is not None and Path(path).exists():
        run = load_checkpoint(path)
        try:
            same = isinstance(run, ScenarioRun) and run.same_setup(fresh)
        except Exception:  # noqa: BLE001 - a ScenarioRun of another zmpwalk version
            same = False
        if not same:
            got = (getattr(run, "scenario", None), getattr(run, "config", None)) \
                if isinstance(run, ScenarioRun) else type(run).__name__
            raise CheckpointError(
                f"{str(path)!r} is not a checkpoint of this run: it was written for {got}; "
                f"expected {(fresh.scenario, fresh.config)} (use another --out or drop --resume)"
            )
        return run
    return fresh


class Progress:
    """tqdm bar over trials (rate = trials/s), with iteration and best cost; silent if disabled."""

    def __init__(self, runs: Sequence[ScenarioRun], enabled: bool | None = None, desc: str = "") -> None:
        from zmpwalk import progress

        enabled = progress.enabled(enabled)
        self.runs = runs
        self.bar = None
        if enabled:
            from tqdm import tqdm

            total = sum(r.total_episodes for r in runs)
            self.bar = tqdm(total=total, initial=sum(r.episodes for r in runs), desc=desc,
                            unit="trial", dynamic_ncols=True, file=sys.stderr)
            self.refresh()

    def refresh(self) -> None:
        if self.bar is None:
            return
        its = [r.search.iteration for r in self.runs if r.space_ok] or [0]
        bests = [r.search.log[-1]["best_so_far"] / r.scale for r in self.runs
                 if r.search.log and r.scale]
        post = {"iter": f"{min(its)}/{self.runs[0].config.iterations}"}
        if len(self.runs) > 1:
            post["done"] = f"{sum(r.done for r in self.runs)}/{len(self.runs)}"
        if len(self.runs) == 1 and self.runs[0].search.log:
            post["best"] = f"{self.runs[0].search.log[-1]['best_so_far']:.4g}"
        if bests:
            post["best/fixed"] = f"{(min(bests) if len(bests) == 1 else sum(bests) / len(bests)):.3f}"
        self.bar.set_postfix(post, refresh=False)

    def update(self, n: int) -> None:
        if self.bar is not None:
            self.refresh()
            self.bar.update(n)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def drive(runs: Sequence[ScenarioRun], executor=None, checkpoints: Sequence[Path | None] | None = None,
          progress: Progress | None = None, stop_after_rounds: int | None = None) -> None:
    """Step ``runs`` until all are done, checkpointing run ``i`` to ``checkpoints[i]`` after each tell.

    ``stop_after_rounds`` returns early (for tests of resuming).
    """
    executor = executor or SerialExecutor()
    checkpoints = list(checkpoints) if checkpoints is not None else [None] * len(runs)
    rounds = 0
    while True:
        active = [(r, c) for r, c in zip(runs, checkpoints, strict=True) if not r.done]
        if not active or (stop_after_rounds is not None and rounds >= stop_after_rounds):
            return
        batches = [(r, c, r.ask()) for r, c in active]
        trials = [t for _, _, ts in batches for t in ts]
        t0 = time.perf_counter()
        results = executor.evaluate(trials)
        dt = time.perf_counter() - t0
        i = 0
        for r, c, ts in batches:
            r.tell(results[i:i + len(ts)], dt * len(ts) / max(1, len(trials)))
            i += len(ts)
            if c is not None:
                save_checkpoint(c, r)
        rounds += 1
        if progress is not None:
            progress.update(len(trials))
