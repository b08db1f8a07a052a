"""The generalisation step of a reproduction: learned table -> package data, leave-one-out,
held-out speeds, and the markdown section of ``report.md``.

:func:`generalize_robot` does it all for one robot from its ``results.json`` document; the pieces
(:func:`loo_table`, :func:`heldout_table`) format what :mod:`~zmpwalk.generalize.crossval` and
:mod:`~zmpwalk.generalize.heldout` return.
"""

from __future__ import annotations

from pathlib import Path

from zmpwalk.atomic import atomic_write_json
from zmpwalk.errors import InvalidParameter
from zmpwalk.generalize.crossval import CV_OFFSETS, LooResult, loo_energy
from zmpwalk.generalize.height_model import fit_height_model
from zmpwalk.generalize.heldout import CMA_TOLERANCE, HELDOUT_SPEEDS, compare, run_cma, summarize
from zmpwalk.generalize.table import from_results, write_table
from zmpwalk.learn.cmaes import CmaConfig

#: Fewest walkable learned speeds the step runs on (leave-one-out fits the linear model to 3).
MIN_SPEEDS = 4


def package_data_dir() -> Path:
    """The ``zmpwalk/data`` folder of this installation (the source tree when editable)."""
    return Path(__file__).parent.parent / "data"


def _f(v, fmt="{:.3f}") -> str:
    return "n/a" if v is None else fmt.format(v)


def _pct(r) -> str:
    return "n/a" if r is None else f"{100 * (r - 1):+.1f} %"


def loo_table(loo: LooResult) -> list[str]:
    """Markdown table of a leave-one-out result, one row per model spec."""
    n = len(loo.rows) // max(len(loo.summary), 1)
    lines = [
        f"Leave-one-out over the {n} learned speeds of {loo.robot}: fitted without the speed, "
        f"walked 10 s there at C + ({', '.join(f'{1e3 * o:+.1f}' for o in CV_OFFSETS)}) mm, "
        "energy = mean sum tau^2 of those walks, against the learned gait and the fixed-height "
        "rule walked the same way. Corners of the grid are extrapolations. Kept: "
        f"**{loo.best}**.",
        "",
        "| model | falls | reach-guarded | median / mean / max vs learned | mean vs fixed-height "
        "rule | cheaper than rule | param RMS [mm] | C RMS [mm] |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for spec, s in loo.summary.items():
        lines.append(
            f"| {spec}{' (kept)' if spec == loo.best else ''} | {s['falls']}/{n} | "
            f"{s['guarded']} | {_pct(s['median_ratio_learned'])} / {_pct(s['mean_ratio_learned'])}"
            f" / {_pct(s['max_ratio_learned'])} | {_pct(s['mean_ratio_rule'])} | "
            f"{s['cheaper_than_rule']}/{s['rule_walked']} | {s['param_rms_mm']:.2f} | "
            f"{s['C_rms_mm']:.2f} |")
    return lines


def heldout_table(robot: str, rows: list[dict], config: dict) -> list[str]:
    """Markdown table of the held-out comparison of one robot."""
    sm = summarize(rows)
    trials = config.get("popsize", 0) * config.get("iterations", 0)
    lines = [
        f"Held-out speeds of {robot} (off the grid, inside the region): the model's heights "
        f"({rows[0]['model'] if rows else '-'}) against the fixed-height rule, fixed height at "
        f"the predicted C, and CMA-ES run at that speed ({config.get('popsize')} x "
        f"{config.get('iterations')} = {trials} trials, seed {config.get('seed')}). Costs: single "
        "10 s walks as commanded (CMA-ES: the cost it reached); the last two columns compare the "
        f"means of five walks at C + ({', '.join(f'{1e3 * o:+.1f}' for o in CV_OFFSETS)}) mm "
        "(CMA-ES's gait walked again). Predicted cheaper than every fixed height that walked: "
        f"{sm['cheaper_than_fixed']}/{sm['speeds']}; within {100 * (CMA_TOLERANCE - 1):.0f} % of "
        f"CMA-ES: {sm['within_cma_tolerance']}/{sm['speeds']}; predicted fell: "
        f"{sm['predicted_fell']}.",
        "",
        "| L [m] | T [s] | predicted C [mm] (guard) | sum tau^2 predicted | rule | fixed at C | "
        "CMA-ES | CMA best fixed | vs rule | vs fixed at C | vs CMA-ES | 5 walks: vs rule | "
        "5 walks: vs CMA-ES |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]

    def cost(r, k):
        return "fell" if r.get(f"fallen_{k}") else _f(r.get(f"sum_tau2_{k}"), "{:.4g}")

    for r in rows:
        g = f" (-{r['guard_lowered_mm']:.4g})" if r["guard_lowered_mm"] else ""
        lines.append(
            f"| {r['step_length_m']:.2f} | {r['step_period_s']:.2f} | "
            f"{1e3 * r['predicted'][0]:.1f}{g} | {cost(r, 'predicted')} | {cost(r, 'rule')} | "
            f"{cost(r, 'fixed_at_C')} | {cost(r, 'cma')} | "
            f"{_f(r.get('sum_tau2_cma_best_fixed'), '{:.4g}')} | {_pct(r['ratio_rule'])} | "
            f"{_pct(r['ratio_fixed_at_C'])} | {_pct(r['ratio_cma'])} | "
            f"{_pct(r['mean_ratio_rule'])} | {_pct(r['mean_ratio_cma'])} |")
    return lines


def generalize_robot(doc: dict, out, *, config=None, executor=None, data_dir=None,
                     speeds=HELDOUT_SPEEDS, results_path: str | None = None,
                     nthread: int = 2, resume: bool = False,
                     heldout: bool = True) -> tuple[dict, list[str]]:
    """The generalisation step for one robot's ``results.json`` document ``doc``.

    Writes ``out/learned_<robot>.json`` and ``.meta.json`` (and into ``data_dir`` too when
    given, e.g. :func:`package_data_dir`), runs the leave-one-out and the held-out CMA-ES
    (checkpoints in ``out/heldout/checkpoints/``; ``resume`` continues or reuses them), writes
    ``out/generalize.json``.

    ``heldout=False`` skips the held-out CMA-ES runs and their comparison (the costliest part:
    one 240-trial CMA-ES run per held-out speed); the document and the section say so.

    With fewer than :data:`MIN_SPEEDS` walkable learned speeds (e.g. ``reproduce --quick``)
    nothing is run or written: the document says ``skipped`` and why, the section one line.

    Returns:
        ``(document, markdown lines of the report section)``.
    """
    out = Path(out)
    config = config or CmaConfig()
    try:
        table = from_results(doc, results_path)
        n = len(table)
    except InvalidParameter:
        n = 0
    if n < MIN_SPEEDS:
        why = (f"{n} walkable learned speed{'s' if n != 1 else ''}; the generalisation step "
               f"needs at least {MIN_SPEEDS}")
        return ({"robot": doc.get("robot"), "skipped": why},
                ["## Generalisation to any speed (issue 7)", "", f"Skipped: {why}.", ""])
    loo = loo_energy(table, nthread=nthread)
    extra = {"loo": {"best": loo.best, "summary": loo.summary, "offsets_m": list(CV_OFFSETS)}}
    for folder in [out, *([data_dir] if data_dir is not None else [])]:
        write_table(table, folder, loo.best, extra)
    model = fit_height_model(table, loo.best)
    inside = [s for s in speeds if model.region.contains(*s)]
    if heldout:
        cma = run_cma(table.robot, inside, out / "heldout", config, executor, resume=resume)
        rows = compare(model, cma, nthread=nthread)
        held = {"config": config.as_dict(), "rows": rows, "summary": summarize(rows),
                "skipped_outside_region": [s for s in speeds if s not in inside]}
        held_lines = heldout_table(table.robot, rows, config.as_dict())
    else:
        why = (f"not run: {len(inside)} CMA-ES runs of {config.trials} trials at the held-out "
               "speeds (zmpwalk reproduce --heldout runs them)")
        held = {"skipped": why, "speeds": [list(s) for s in inside]}
        held_lines = ["### Held-out speeds against CMA-ES", "", f"Held-out CMA-ES {why}.", ""]
    gdoc = {"robot": table.robot, "loo": loo.as_dict(), "heldout": held,
            "region": model.region.describe()}
    atomic_write_json(out / "generalize.json", gdoc)
    lines = ["## Generalisation to any speed (issue 7)", "",
             f"Region of support: {model.region.describe()}.", "", *loo_table(loo), "",
             *held_lines, ""]
    return gdoc, lines
