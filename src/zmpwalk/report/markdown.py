"""``report.md`` of one robot's reproduction: table beside the paper, figures, heat map, notes."""

from __future__ import annotations

from pathlib import Path

from zmpwalk.atomic import atomic_write_bytes
from zmpwalk.learn.bounds import AMPLITUDE_MAX, C_ABOVE, C_BELOW
from zmpwalk.learn.grid import PAPER_FIGURES
from zmpwalk.physics import CTRL_DT
from zmpwalk.report import figures as F


def _pct(v) -> str:
    return "n/a" if v is None else f"{100 * v:+.1f} %"


def _num(v, fmt="{:.4g}") -> str:
    return "n/a" if v is None else fmt.format(v)


def _mm(v) -> str:
    return f"{1e3 * v:.1f}"


def table(doc: dict) -> list[str]:
    rows = [
        "| L [m] | T [s] | C [mm] | b1, b2, a1, a2 [mm] | sum tau^2 learned | at offset C | best fixed "
        "(C [mm]) | reduction vs offset (paper: 25 % mean) | vs best fixed | Joule learned / offset [J] "
        "| Joule reduction vs offset | learned walk 10 s |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    # n/a: the baseline is out of reach at that fixed height, or it fell (no walk to compare with).
    for s in doc["scenarios"]:
        if s.get("status") != "ok":
            rows.append(f"| {s['step_length_m']:.2f} | {s['step_period_s']:.1f} | {s['status']}: "
                        f"{s.get('message', '')} |||||||||")
            continue
        p = s["params"]
        walk = "fell" if s["fallen_learned"] else f"ok, {_num(s.get('distance_learned_m'), '{:.2f}')} m"
        fb = " (feedback)" if s.get("feedback") else ""
        rows.append(
            f"| {s['step_length_m']:.2f} | {s['step_period_s']:.1f}{fb} | {_mm(p['C'])} | "
            f"{', '.join(_mm(p[k]) for k in ('b1', 'b2', 'a1', 'a2'))} | "
            f"{_num(s['sum_tau2_learned'])} | {_num(s['sum_tau2_fixed_offset'])}"
            f"{' (fell)' if s.get('fallen_fixed_offset') and s['sum_tau2_fixed_offset'] is not None else ''} | "
            f"{_num(s['sum_tau2_best_fixed'])} ({_mm(s['best_fixed_height_m'])}) | "
            f"{_pct(s['reduction_vs_offset'])} | {_pct(s['reduction_vs_best_fixed'])} | "
            f"{_num(s['joule_learned_J'])} / {_num(s['joule_fixed_offset_J'])} | "
            f"{_pct(s['joule_reduction_vs_offset'])} | {walk} |"
        )
    return rows


def robustness_lines(doc: dict) -> list[str]:
    """The perturbed re-walks of every learned gait (:mod:`zmpwalk.pipeline.robustness`)."""
    rob = doc.get("robustness")
    if not rob or not rob.get("scenarios"):
        return []
    sm, n = rob["summary"], rob["n"]
    lines = [
        "## Learned gaits on fresh perturbed walks",
        "",
        f"Each learned gait walked {n} more times, each time with a fresh seeded model error "
        f"({rob['perturbation']}; plan and IK nominal), beside the fixed height at the learned offset "
        f"under the same draws. A walk counts when it stays up and covers >= {100 * rob['covered']:.0f} % "
        f"of the commanded distance. Learned: {sm['learned_walks']}/{sm['walks']} walks, "
        f"{sm['learned_all_walked']}/{sm['scenarios']} gaits walked all {n}; offset: "
        f"{sm['offset_walks']}/{sm['walks']}. Mean reduction vs offset over the perturbed pairs that "
        f"both walked: {_pct(sm['mean_reduction_vs_offset'])} (nominal, above: "
        f"{_pct(doc['summary']['mean_reduction_vs_offset'])}).",
        "",
        "| L [m] | T [s] | learned walked | offset walked | min distance ratio (learned) "
        "| reduction vs offset: mean (min .. max) | sum tau^2 spread (CV) learned / offset |",
        "|---|---|---|---|---|---|---|",
    ]
    for key, r in rob["scenarios"].items():
        L, T = key[1:5], key[7:]
        rng = ("n/a" if r["min_reduction_vs_offset"] is None else
               f"{_pct(r['mean_reduction_vs_offset'])} ({_pct(r['min_reduction_vs_offset'])} .. "
               f"{_pct(r['max_reduction_vs_offset'])})")
        lines.append(f"| {L} | {T} | {r['learned']['walked']}/{n} | {r['offset']['walked']}/{n} | "
                     f"{_num(r['learned'].get('min_distance_ratio'), '{:.3f}')} | {rng} | "
                     f"{_num(r['learned'].get('sum_tau2_cv'), '{:.1%}')} / {_num(r['offset'].get('sum_tau2_cv'), '{:.1%}')} |")
    return lines + [""]


def savings_lines(doc: dict) -> list[str]:
    """Where the saving comes from (:mod:`zmpwalk.pipeline.savings`), beside the paper's 25 %."""
    sav = doc.get("savings")
    if not sav or not sav.get("grid"):
        return []
    from zmpwalk.report.per_joint import comparison_table

    def trend(name: str, d: dict) -> list[str]:
        return [f"| {name} | " + " | ".join(d) + " |", "|---|" + "---|" * len(d),
                "| mean reduction vs offset | " + " | ".join(_pct(v) for v in d.values()) + " |", ""]

    return [
        "## Where the saving comes from",
        "",
        f"`sum tau^2` per joint (left + right), summed over the {len(sav['scenarios'])} scenarios whose "
        "offset walk stayed up, learned walks against the fixed height at their learned offset C, "
        "largest saving first (a negative saving: the learned walk costs that joint more). The paper "
        "reports only its 25 % mean, neither per joint nor per speed.",
        "",
        *comparison_table(sav["grid"]),
        "",
        "Mean reduction vs offset per step length and per period (over the other axis):",
        "",
        *trend("step length [m]", sav["by_step_length"]),
        *trend("step period [s]", sav["by_period"]),
    ]


def physics_line(doc: dict) -> str:
    """The physics sentence of the report's first paragraph (the document's ``physics``; a
    document written before it was always recorded had it only with ``ZMPWALK_PHYSICS``)."""
    ph = doc.get("physics")
    if not ph:
        return " Physics: not recorded (a results.json written before it was)."
    src = {"project": "the project's", "given": "given"}.get(ph.get("source"), ph.get("source"))
    ctrl = ph.get("ctrl_dt_s", CTRL_DT)  # documents before the substeps were recorded: derived
    n = ph.get("substeps", round(ctrl / ph["sim_dt_s"]))
    scen = doc.get("scenarios", [])
    n_fb = sum(bool(sc.get("feedback")) for sc in scen)
    mode = ("open loop (no balance feedback)." if n_fb == 0 else
            "with the default balance feedback." if n_fb == len(scen) else
            "open loop, except the scenarios marked *feedback*, with the default balance feedback.")
    cone = f", `{ph['cone']}` friction cone" if ph.get("cone") else ""  # recorded since the cone could change
    return (f" Physics: MuJoCo `{ph['integrator']}`, step {1e3 * ph['sim_dt_s']:g} ms "
            f"({n} substeps per {1e3 * ctrl:g} ms control period{cone}; {src}), {mode}")


def _feedback_line(doc: dict) -> str:
    """Why some scenarios walked with the balance feedback (``auto``: no open-loop start, or one
    that did not walk all its perturbed walks)."""
    scen = doc["scenarios"]
    fb = [sc for sc in scen if sc.get("feedback")]
    if not fb or len(fb) == len(scen):
        return ""
    why = []
    for sc in fb:
        ol = (sc.get("baseline_search") or {}).get("open_loop") or {}
        rob = ol.get("robustness")
        reason = (f"its open-loop start walked {rob['walked']} of {rob['n']} perturbed walks"
                  if ol.get("walks") and rob else "no fixed height stays up open loop")
        why.append(f"{sc['step_length_m']:.2f} m / {sc['step_period_s']:.1f} s ({reason})")
    return (f" Feedback at {', '.join(why)}: that scenario's every walk (start, baselines, trials, "
            "re-evaluation, perturbed re-walks) ran with the default balance feedback "
            "(`--feedback auto`).")


def write_report(doc: dict, folder, extra_lines: list[str] | None = None) -> Path:
    """Write ``folder/report.md`` and its figures in ``folder/figures``; returns the report path.

    ``extra_lines`` (markdown) go before the video section, e.g. the generalisation section.
    """
    folder = Path(folder)
    figdir = folder / "figures"
    sm = doc["summary"]
    cfg = doc["config"]
    lines = [
        f"# Reproduction: {doc['robot']}" + (" (quick demo, reduced budget)" if doc.get("quick") else ""),
        "",
        f"CMA-ES (pycma), population {cfg['popsize']}, {cfg['iterations']} iterations "
        f"({cfg['popsize'] * cfg['iterations']} trials) per scenario, seed {cfg['seed']}, "
        f"sigma0 {cfg['sigma0']} (normalised), cost `{cfg['cost']}`; best fixed height from "
        f"{cfg['fixed_budget']} episodes. Executor: {doc['executor']}. Wall time "
        f"{doc['wall_time_s']:.1f} s ({sm['scenarios_ok']}/{sm['scenarios']} scenarios finished)."
        + physics_line(doc)
        + (f" Each trial scored as the mean `{cfg['cost']}` over {cfg['score_walks']} walks (the nominal "
           f"one and {cfg['score_walks'] - 1} seeded perturbed ones, the same for every trial; a fall in "
           "any walk is a fall); the energies below are those means." if cfg.get("score_walks", 1) > 1
           else "")
        + _feedback_line(doc),
        "",
        "## Headline, measured beside the paper",
        "",
        "| mean reduction | measured | paper |",
        "|---|---|---|",
        f"| sum tau^2 vs fixed height at learned offset C | {_pct(sm['mean_reduction_vs_offset'])} "
        f"| {_pct(sm['paper_mean_reduction_vs_offset'])} |",
        f"| sum tau^2 vs best fixed height | {_pct(sm['mean_reduction_vs_best_fixed'])} | not reported |",
        f"| sum tau^2 vs fixed-height rule (learning start) | {_pct(sm['mean_reduction_vs_rule'])} "
        "| not reported |",
        f"| Joule energy vs offset C | {_pct(sm['mean_joule_reduction_vs_offset'])} | not reported |",
        f"| Joule energy vs best fixed height | {_pct(sm['mean_joule_reduction_vs_best_fixed'])} "
        "| not reported |",
        "",
        f"Learned gaits re-evaluated for 10 s: {sm['scenarios_ok'] - sm['learned_fallen']} walked, "
        f"{sm['learned_fallen']} fell. Reduction = 1 - learned / baseline (positive: the learned walk "
        "is cheaper). The paper reports only the 25 % mean, no per-scenario numbers.",
        "",
        "## Per scenario",
        "",
        *table(doc),
        "",
        *robustness_lines(doc),
        *savings_lines(doc),
    ]
    heat = F.plot_heatmap(doc, figdir / "heatmap_reduction.png")
    if heat:
        lines += ["## Reduction over the grid", "", f"![heat map]({heat.relative_to(folder)})", ""]
    conv = F.plot_convergence_grid(doc, figdir / "convergence_all.png")
    if conv:
        lines += ["## Convergence, all scenarios", "", f"![convergence]({conv.relative_to(folder)})", ""]
    lines += ["## The paper's figure scenarios (Figs. 4-9)", ""]
    for s in doc["scenarios"]:
        key = (round(s["step_length_m"], 3), round(s["step_period_s"], 3))
        if key not in {(round(a, 3), round(b, 3)) for a, b in PAPER_FIGURES} and len(doc["scenarios"]) > 2:
            continue
        figs = F.write_scenario_figures(s, figdir)
        lines.append(f"### step {s['step_length_m']:.2f} m, period {s['step_period_s']:.1f} s")
        lines.append("")
        lines += [f"![{k}]({p.relative_to(folder)})" for k, p in figs.items()]
        lines.append("")
    lines += list(extra_lines or [])
    lines += [
        "## Video",
        "",
        *([f"[{doc['video']['file']}]({doc['video']['file']}): step {doc['video']['step_length_m']:.2f} m, "
           f"period {doc['video']['step_period_s']:.1f} s, learned walk (left) beside the fixed height "
           f"({doc['video']['baseline'].replace('_', ' ')}, right), side view, real time."]
          if doc.get("video") else ["No video (not rendered with --quick, or no learned walk stayed up)."]),
        "",
        "## Method notes",
        "",
        f"- Search box (normalised to [0, 1]^5): C from the lowest fixed height in reach (at most "
        f"{C_BELOW * 100:g} cm below the fixed-height rule) to {C_ABOVE * 1000:g} mm above it, |b1|, |b2|, "
        f"|a1|, |a2| <= {AMPLITUDE_MAX * 1000:g} mm; start = the fixed-height rule walk (zero amplitudes).",
        *[f"- Penalty `{k}`: {v}" for k, v in doc["penalties"].items()],
        "- Baselines: (a) the paper's fixed height at the learned offset C; (b) the best fixed height "
        "over the same C range (two parallel rounds; the rule and learned C count too).",
        "",
    ]
    path = folder / "report.md"
    atomic_write_bytes(path, "\n".join(lines).encode())
    return path
