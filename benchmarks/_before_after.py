"""Before/after timing in one run: a revision's ``src`` exported beside the working tree's, and the
same worker script run on both in interleaved rounds (best time per key). Shared by
``bench_episode.py`` and ``bench_stepping_cost.py``; run from their folder (a script's folder is
on ``sys.path``)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def export_src(rev: str, into: Path) -> Path:
    """The ``src`` folder of revision ``rev`` exported into ``into``."""
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", rev, "src"], check=True,
                             capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(into)], input=archive, check=True)
    return into / "src"


def run_worker(script: str, src: Path, worker_args: list[str], env: dict | None = None) -> dict:
    """``script --worker *worker_args`` in a fresh process importing zmpwalk from ``src``; the
    JSON object its last stdout line prints."""
    env = {**os.environ, "PYTHONPATH": str(src), **(env or {})}
    out = subprocess.run([sys.executable, script, "--worker", *worker_args], env=env, check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def best_of_rounds(before_rev: str, repeats: int, one_round) -> dict[str, dict]:
    """``{"before": {key: best}, "after": {key: best}}``: ``one_round(src)`` (a {key: seconds}
    dict) on ``before_rev``'s tree and on the working tree's, ``repeats`` interleaved rounds,
    the minimum per key."""
    with tempfile.TemporaryDirectory() as tmp:
        trees = {"before": export_src(before_rev, Path(tmp)), "after": ROOT / "src"}
        best: dict[str, dict] = {k: {} for k in trees}
        for _ in range(repeats):
            for name, src in trees.items():
                for key, t in one_round(src).items():
                    best[name][key] = min(best[name].get(key, float("inf")), t)
    return best
