"""Peak resident memory of batched walks and of a shrunk generalisation step, before and after a
change, measured in one run.

Where ``reproduce``'s memory goes: every open-loop walk stepped in one ``mujoco.rollout`` call
holds its state and sensor histories at the physics rate and its servo input, ~27 MB for a 10 s
walk at 8 physics steps per 5 ms control period (~12 MB at 4), and ``run_episodes`` used to plan
and step all its walks at once. The largest such call of a full ``reproduce`` is the
generalisation's leave-one-out (:func:`zmpwalk.generalize.crossval.loo_energy`): the rule, the
learned gait and 6 model specs at each of the 9-10 learned speeds, each at 5 offsets of C, i.e.
360-400 walks in one call in the main process (10.2 GB measured). Since ``SIM_BATCH`` the walks
are planned and stepped 16 at a time.

Workloads, each in a fresh process (``ru_maxrss``, the process's peak resident set):

* ``walks_N``: ``run_episodes`` of N distinct 10 s nao-v5 walks at 0.10 m / 0.6 s (C 0.1 mm
  apart), ``nthread=1`` (``--walks``, default 8 and 48).
* ``loo``: ``loo_energy`` of the shipped nao-v5 table with one spec (``constant``) and two
  offsets, ``nthread=1``: 54 walks, the leave-one-out shrunk (``--loo off`` to skip).
* ``learn_P``: ``zmpwalk learn`` of nao-v5 0.10 m / 0.6 s, one iteration of population P,
  ``--workers 1`` (``--learn``, default 32; 0 to skip): the baseline scan, P trials in one batch
  (as the lockstep grid of ``reproduce`` batches scenarios x population), the best fixed height
  and the re-evaluation; its digest is that of ``results.json`` without the wall times.

Each runs on two source trees: ``before`` (``--before REV``, exported with ``git archive``;
default main before ``SIM_BATCH``) and ``after`` (this checkout). Prints JSON: per tree and
workload the peak RSS [MB], the workload's CPU and wall time [s] and a SHA-256 of the results (every number the workload returns,
``repr``-exact; ``same_results`` says whether before and after agree), and after / before per
workload (memory, CPU, wall; the times are of one run each, on a shared machine). ``ZMPWALK_PHYSICS=euler:0.00125`` measures the 4-substep cost.

Usage: ``python benchmarks/bench_memory.py [--walks 8,48] [--loo on|off] [--learn 32]
[--before REV]``.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
from pathlib import Path

from _before_after import export_src, run_worker

#: main before the walks were batched by SIM_BATCH (branch guard)
BEFORE = "e4c53c1"


def _digest(results) -> str:
    import hashlib

    h = hashlib.sha256()
    for r in results:
        h.update(repr(r).encode())
    return h.hexdigest()


def _no_wall(doc):
    """``doc`` without its wall times (the only numbers that differ between two equal runs)."""
    if isinstance(doc, dict):
        return {k: _no_wall(v) for k, v in doc.items() if "wall" not in k}
    if isinstance(doc, list):
        return [_no_wall(v) for v in doc]
    return doc


def worker(kind: str) -> dict:
    """One workload in this process's source tree: its peak RSS and results digest."""
    import resource
    import time

    base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    t0, c0 = time.perf_counter(), time.process_time()
    if kind.startswith("walks_"):
        from zmpwalk.sim.episode import run_episodes
        from zmpwalk.walking import WalkSpec, fixed_height

        n = int(kind.removeprefix("walks_"))
        C = fixed_height("nao-v5", 0.10, 0.6, 10.0)
        specs = [WalkSpec("nao-v5", 0.10, 0.6, (C - 1e-4 * k, 0.0, 0.0, 0.0, 0.0), 10.0)
                 for k in range(n)]
        res = run_episodes(specs, nthread=1)
        out = [(r.status, r.message, sorted(r.terms.items())) for r in res]
    elif kind == "loo":
        from zmpwalk.generalize.crossval import loo_energy
        from zmpwalk.generalize.table import load_shipped

        loo = loo_energy(load_shipped("nao-v5"), ("constant",), nthread=1, offsets=(0.0, 1e-4))
        out = [json.dumps(loo.as_dict(), sort_keys=True)]
    elif kind.startswith("learn_"):
        from zmpwalk.cli.main import main as cli

        with tempfile.TemporaryDirectory() as tmp:
            rc = cli(["learn", "--robot", "nao-v5", "--step-length", "0.10", "--step-period",
                      "0.6", "--iterations", "1", "--popsize", kind.removeprefix("learn_"),
                      "--workers", "1", "--quiet", "--out", tmp])
            doc = json.loads((Path(tmp) / "results.json").read_text())
        out = [rc, json.dumps(_no_wall(doc), sort_keys=True)]
    else:
        raise SystemExit(f"unknown workload {kind!r}")
    import resource as r2

    return {"peak_rss_mb": r2.getrusage(r2.RUSAGE_SELF).ru_maxrss / 1024,
            "rss_at_start_mb": base, "cpu_s": time.process_time() - c0,
            "wall_s": time.perf_counter() - t0, "results_sha256": _digest(out),
            "n_results": len(out)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--walks", type=lambda s: [int(x) for x in s.split(",")], default=[8, 48])
    ap.add_argument("--loo", choices=("on", "off"), default="on")
    ap.add_argument("--learn", type=int, default=32, metavar="P", help="population (0: skip)")
    ap.add_argument("--before", default=BEFORE, help="git revision of the 'before' tree")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("kind", nargs="?", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        print(json.dumps(worker(args.kind)))
        return
    kinds = ([f"walks_{n}" for n in args.walks] + (["loo"] if args.loo == "on" else [])
             + ([f"learn_{args.learn}"] if args.learn else []))
    script = str(Path(__file__).resolve())
    out: dict = {"before_rev": args.before, "physics": os.environ.get("ZMPWALK_PHYSICS") or
                 "project default", "load_1min_start": os.getloadavg()[0]}
    with tempfile.TemporaryDirectory() as tmp:
        trees = {"before": export_src(args.before, Path(tmp)),
                 "after": Path(__file__).resolve().parents[1] / "src"}
        for name in trees:
            out[name] = {}
        for kind in kinds:  # interleaved: each workload on both trees in turn
            for name, src in trees.items():
                out[name][kind] = run_worker(script, src, [kind])
    out["after_over_before"] = {k: out["after"][k]["peak_rss_mb"] / out["before"][k]["peak_rss_mb"]
                                for k in kinds}
    for t in ("cpu_s", "wall_s"):
        out[f"{t}_after_over_before"] = {k: out["after"][k][t] / out["before"][k][t] for k in kinds}
    out["same_results"] = {k: out["after"][k]["results_sha256"] == out["before"][k]["results_sha256"]
                           for k in kinds}
    out["load_1min_end"] = os.getloadavg()[0]
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
