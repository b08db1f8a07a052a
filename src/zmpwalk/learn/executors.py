"""Executors: evaluate a batch of trials, possibly in parallel, returning results in trial order.

One interface, three implementations:

* :class:`SerialExecutor`: in this process (``--workers 1``).
* :class:`ProcessExecutor`: a pool of ``spawn``-ed local processes (``--workers N``).
* :class:`DaskExecutor`: a Dask distributed cluster (``--scheduler tcp://HOST:PORT``, or a
  ``distributed.Client``).

A batch is cut into contiguous chunks, each evaluated by one call of the evaluator (one
``run_episodes`` call, so per-call overhead is paid per chunk, not per episode); there are about
``CHUNKS_PER_WORKER`` chunks per worker so that a worker done early (falls end episodes early)
takes another. Evaluators are deterministic per trial, so the results, hence everything learned,
do not depend on the executor or the number of workers.

Because of that, every executor keeps the results it has handed out by trial: a trial evaluated
before and repeats within one batch are not planned, solved or simulated again
(:attr:`SerialExecutor.cache_hits` counts them; in one learning run that is the learned gait's
re-evaluation, 1 of 254 episodes).
"""

from __future__ import annotations

import copy
import math
import multiprocessing
import os
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Protocol

from zmpwalk.errors import InvalidParameter
from zmpwalk.learn.evaluators import MUJOCO, Trial, resolve, run_batch, with_feedback
from zmpwalk.limits import WORKERS
from zmpwalk.validate import check_int

CHUNKS_PER_WORKER = 2


def default_workers() -> int:
    """The CPUs this process may use (2 on the reference machine)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def _key(trial: Trial) -> tuple:
    """A hashable identity of a trial: floats as floats, the height as a tuple (or None), a
    model error (a 6th element) as a tuple when there is one, and ``"feedback"`` last for a
    trial walked with the balance feedback (a true 7th element)."""
    robot, step_length, step_period, height, duration = trial[:5]
    h = None if height is None else tuple(float(v) for v in height)
    key = (str(robot), float(step_length), float(step_period), h, float(duration))
    if len(trial) > 5 and trial[5] is not None:
        key += (tuple(float(v) for v in trial[5]),)
    if with_feedback(trial):
        key += ("feedback",)
    return key


def chunks(trials: Sequence[Trial], n_chunks: int) -> list[list[Trial]]:
    """``trials`` cut into at most ``n_chunks`` contiguous, near-equal, non-empty chunks."""
    trials = list(trials)
    if not trials:
        return []
    n = max(1, min(int(n_chunks), len(trials)))
    size = math.ceil(len(trials) / n)
    return [trials[i:i + size] for i in range(0, len(trials), size)]


class Executor(Protocol):
    """``evaluate(trials) -> results`` in trial order; ``close()`` frees the workers."""

    evaluator: str
    workers: int

    def evaluate(self, trials: Sequence[Trial]) -> list[dict]:  # pragma: no cover
        ...

    def close(self) -> None:  # pragma: no cover
        ...

    def describe(self) -> str:  # pragma: no cover
        ...


class SerialExecutor:
    """Evaluates every batch in this process with one evaluator call."""

    def __init__(self, evaluator: str = MUJOCO) -> None:
        resolve(evaluator)
        self.evaluator = evaluator
        self.workers = 1
        self._cache: dict[tuple, dict] = {}
        self.cache_hits = 0

    def evaluate(self, trials: Sequence[Trial]) -> list[dict]:
        """Results of ``trials`` in order; trials seen before (or twice here) run once."""
        keys = [_key(t) for t in trials]
        todo: dict[tuple, Trial] = {}
        for k, t in zip(keys, trials, strict=True):
            if k not in self._cache and k not in todo:
                todo[k] = t
        if todo:
            fresh = self._evaluate(list(todo.values()))
            self._cache.update(zip(todo, fresh, strict=True))
        self.cache_hits += len(trials) - len(todo)
        return [copy.deepcopy(self._cache[k]) for k in keys]

    def _evaluate(self, trials: list[Trial]) -> list[dict]:
        return run_batch(self.evaluator, trials) if trials else []

    def close(self) -> None:
        pass

    def describe(self) -> str:
        return "serial (1 process)"

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class ProcessExecutor(SerialExecutor):
    """A pool of ``workers`` spawned processes, created on the first batch and reused."""

    def __init__(self, workers: int, evaluator: str = MUJOCO) -> None:
        super().__init__(evaluator)
        self.workers = check_int("workers", workers, *WORKERS)
        self._pool = None

    def _evaluate(self, trials: list[Trial]) -> list[dict]:
        if not trials:
            return []
        if self._pool is None:
            self._pool = ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context("spawn"))
        parts = chunks(trials, self.workers * CHUNKS_PER_WORKER)
        out: list[dict] = []
        for res in self._pool.map(run_batch, [self.evaluator] * len(parts), parts):
            out.extend(res)
        return out

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None

    def describe(self) -> str:
        return f"local processes x{self.workers}"


class DaskExecutor(SerialExecutor):
    """Batches on a Dask distributed cluster: ``address`` (``tcp://HOST:PORT``) or a ``Client``."""

    def __init__(self, address, evaluator: str = MUJOCO, connect_timeout_s: float = 20.0) -> None:
        super().__init__(evaluator)
        from distributed import Client  # slow to import (1.9 s measured); only Dask runs need it

        if isinstance(address, Client):
            self.client, self._own = address, False
        else:
            try:
                self.client, self._own = Client(address, timeout=f"{connect_timeout_s}s"), True
            except (OSError, TimeoutError, ValueError) as exc:
                raise InvalidParameter(
                    f"scheduler = {address!r} cannot be reached ({exc}); expected a running "
                    "Dask scheduler at tcp://HOST:PORT"
                ) from None
        self.workers = max(1, self._threads())

    def _threads(self) -> int:
        return sum(self.client.nthreads().values())

    def _evaluate(self, trials: list[Trial]) -> list[dict]:
        if not trials:
            return []
        self.workers = max(1, self._threads())  # workers may join or leave
        parts = chunks(trials, self.workers * CHUNKS_PER_WORKER)
        futures = self.client.map(run_batch, [self.evaluator] * len(parts), parts, pure=False)
        out: list[dict] = []
        for res in self.client.gather(futures):
            out.extend(res)
        return out

    def close(self) -> None:
        if self._own:
            self.client.close()

    def describe(self) -> str:
        return f"dask {self.client.scheduler.address} ({self.workers} threads)"


def make_executor(workers: int | None = None, scheduler: str | None = None,
                  evaluator: str = MUJOCO) -> SerialExecutor:
    """The executor for the CLI flags: Dask if ``scheduler``, else processes, else serial."""
    if scheduler:
        return DaskExecutor(scheduler, evaluator)
    workers = default_workers() if workers is None else workers
    workers = check_int("workers", workers, *WORKERS)
    return SerialExecutor(evaluator) if workers == 1 else ProcessExecutor(workers, evaluator)
