"""report.md and report.html: our study beside the paper's numbers."""

import html
import os
import shutil

import markdown

from . import InputError
from . import checks
from . import figures as F
from . import results as R

TABLE_FILES = ("table_performance.md", "table_performance.csv", "table_mode_shares.md", "table_mode_shares.csv")

CSS = """
body { font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; max-width: 1150px; margin: 2em auto;
       padding: 0 1.2em; line-height: 1.45; color: #222; }
h1, h2, h3 { line-height: 1.2; }
h2 { border-bottom: 1px solid #ddd; padding-bottom: .2em; margin-top: 1.8em; }
table { border-collapse: collapse; margin: .8em 0 1.2em; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: .3em .6em; text-align: right; }
th { background: #f2f2f2; }
td:first-child, th:first-child { text-align: left; }
tr:nth-child(even) td { background: #fafafa; }
img { max-width: 100%; height: auto; border: 1px solid #eee; }
code { background: #f4f4f4; padding: 0 .2em; border-radius: 3px; }
.small, p em { color: #555; }
"""


def _esc(x):
    return str(x).replace("|", "\\|")


def _table(header, rows):
    lines = ["| " + " | ".join(_esc(h) for h in header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        lines.append("| " + " | ".join(_esc(c) for c in r) + " |")
    return "\n".join(lines) + "\n"


def _pct(x, digits=1):
    return f"{100.0 * x:.{digits}f}"


def _signed_pct(x):
    return f"{100.0 * x:+.1f} %"


def _num(x, digits=2):
    return f"{x:.{digits}f}"


def _factor(x):
    return f"{float(x):g}"


def _paper_fuel(p):
    if p is None:
        return "–"
    if "fuel_l_per_100km" in p:
        return f"{p['fuel_l_per_100km']:.2f} l/100km"
    if "fuel_increase" in p:
        return _signed_pct(p["fuel_increase"])
    return "–"


def _paper(p, key, fmt):
    if p is None or key not in p:
        return "–"
    return fmt(p[key])


PAPER_MISSION_TEXT = ("The paper's Tables 2 and 3 are for its own mission, Artemis Urban + Rural Road + Motorway 130 "
                      "(3143 s, 51.03 km; `--mission artemis`).")


def _paper_shares(p):
    """The paper entry's mode shares that are numbers, by key."""
    pm = p.get("mode_shares") if p else None
    if not isinstance(pm, dict):
        return {}
    return {k: v for k, v in pm.items() if isinstance(v, (int, float))}


def _paper_apart(paper):
    """The paper's Tables 2 and 3 on their own, labelled as another mission's."""
    md = ["## The paper's results, on another mission\n",
          f"{PAPER_MISSION_TEXT} For reference only: these do not compare with the tables above.\n"]
    rows = [[p.get("label", p["name"]), _paper_fuel(p), _paper(p, "gear_shifts_per_min", lambda v: f"{v:g}"),
             _paper(p, "engine_starts_per_min", lambda v: f"{v:g}"),
             _paper(p, "torque_reserve_mean", lambda v: f"{100 * v:.1f}")] for p in paper]
    md.append(_table(["paper strategy (Artemis mission)", "fuel economy", "gear shifts /min", "engine starts /min",
                      "torque reserve %"], rows))
    rows = [[p.get("label", p["name"])] + [_pct(_paper_shares(p)[k]) if k in _paper_shares(p) else "–"
                                           for k in R.MODE_SHARE_KEYS] for p in paper]
    md.append(_table(["paper strategy (Artemis mission)"] + [f"{k.replace('_', ' ')} %" for k in R.MODE_SHARE_KEYS],
                     rows))
    return md


def _label(res, s):
    return F.strategy_label(res, s)


def _study_strategies(res):
    return [s for s in res.strategies if s.folder == res.study_dir]


def _common(values):
    vals = {str(v) for v in values}
    return values[0] if len(vals) == 1 else None


def _grid_text(g):
    if not isinstance(g, dict):
        return str(g)
    parts = []
    if "soc" in g:
        parts.append(f"soc {g['soc']}" + (f" ({g['soc_points']} points)" if "soc_points" in g else ""))
    if "alpha" in g:
        parts.append(f"alpha {g['alpha']}" + (f" ({g['alpha_points']} points)" if "alpha_points" in g else ""))
    extra = [f"{k} {v}" for k, v in g.items() if k not in ("soc", "soc_points", "alpha", "alpha_points")]
    return ", ".join(parts + extra) or "–"


def _solver_text(s):
    sm = s.summary
    parts = [str(sm.get("backend", "?"))]
    if sm.get("device"):
        parts.append(str(sm["device"]))
    if sm.get("precision"):
        parts.append(str(sm["precision"]))
    return ", ".join(parts)


def _compare(v, op, value):
    return {"<": v < value, "<=": v <= value, ">": v > value, ">=": v >= value}[op]


def evaluate_target(resolved, summary):
    """(metric, op, value, met) of a target hevdp resolved (study.json's
    resolved_target, tune.json's resolved_targets: text, metric, op and the
    absolute value, a relative target already added to the fuel-optimal
    run's); None when there is none or it is not of that form. The target's
    syntax is hevdp's to read, not the report's."""
    if not isinstance(resolved, dict):
        return None
    metric, op, value = resolved.get("metric"), resolved.get("op"), resolved.get("value")
    if metric not in summary or op not in ("<", "<=", ">", ">=") or not isinstance(value, (int, float)):
        return None
    return metric, op, float(value), _compare(float(summary[metric]), op, float(value))


def _fmt_metric(metric, v):
    return f"{100 * v:.1f} %" if metric == "torque_reserve_mean" else f"{v:.2f} /min"


def _tuning_cells(t, summary, base_summary):
    """(target, factor found, solves, details) from a strategy's tuning record (hevdp's
    tuning_json: resolved_targets, penalties, fuel_increase, solves, history, ...)."""
    if not isinstance(t, dict):
        return str(t), "–", "–", ""
    details = []
    texts = []
    resolved = t.get("resolved_targets")
    if isinstance(resolved, list) and resolved:
        for r in resolved:
            if not isinstance(r, dict):
                continue
            texts.append(str(r.get("text", r.get("metric", "?"))))
            ev = evaluate_target(r, summary)
            if ev is not None:
                metric, op, value, met = ev
                details.append(f"{metric} {op} {_fmt_metric(metric, float(value))}: "
                               f"{_fmt_metric(metric, float(summary[metric]))}, {'met' if met else 'NOT met'}")
    else:
        target = t.get("target", t.get("targets", "–"))
        texts = [str(x) for x in target] if isinstance(target, list) else [str(target)]
    factor = t.get("factor", t.get("penalty", t.get("penalties", "–")))
    if isinstance(factor, dict):
        nz = {k: v for k, v in factor.items() if isinstance(v, (int, float)) and v != 0} or factor
        factor = ", ".join(f"{k} {_factor(v)} g" if isinstance(v, (int, float)) else f"{k} {v}"
                           for k, v in nz.items())
    elif isinstance(factor, (int, float)) and not isinstance(factor, bool):
        factor = f"{_factor(factor)} g"
    solves = t.get("solves", "–")
    if isinstance(t.get("fuel_increase"), (int, float)):
        details.append(f"fuel {_signed_pct(t['fuel_increase'])} vs fuel-optimal")
    if isinstance(t.get("history"), list):
        details.append(f"{len(t['history'])} points searched")
    used = {"target", "targets", "resolved_targets", "factor", "penalty", "penalties", "solves", "name",
            "strategy", "fuel_increase", "history"}
    for k, v in t.items():
        if k not in used and not isinstance(v, (dict, list)):
            details.append(f"{k}: {v}")
    return "; ".join(texts), str(factor), str(solves), "; ".join(details)


def _tuning_entry(study, s):
    """A strategy's tuning entry: strategies[i].tuning, or study.json's top-level "tuning"
    as {strategy name: entry} or [{"name"/"strategy": ..., ...}]."""
    if "tuning" in s.summary:
        return s.summary["tuning"]
    top = study.get("tuning")
    if isinstance(top, dict):
        return top.get(s.name)
    if isinstance(top, list):
        for t in top:
            if isinstance(t, dict) and s.name in (t.get("name"), t.get("strategy")):
                return t
    return None


def build_markdown(res, figure_names, table_names, notes=()):
    study = res.study
    strategies = _study_strategies(res)
    base = R.baseline_strategy(res)
    if base is not None and base.folder != res.study_dir:
        base = None
    if base is None:
        zero = [s for s in strategies if all(float(s.summary["penalties"][k]) == 0 for k in R.PENALTY_KEYS)]
        base = zero[0] if zero else None
    md = []
    same = res.paper_same_mission
    md.append("# hevdp study report\n")
    md.append("Dynamic-programming energy management of a p2 parallel hybrid under driveability penalties, "
              "reproducing the case study of the paper (Tables 2 and 3, engine-map, state-of-charge and "
              "gear-pattern figures). Paper values are from `study.json` (\"paper\").\n")
    if res.paper and not same:
        md.append(f"**This mission is not the paper's.** {PAPER_MISSION_TEXT} Its numbers are therefore not set "
                  "beside ours; they stand apart at the end (\"The paper's results, on another mission\").\n")

    # ---- setup
    md.append("## Setup\n")
    m = res.mission
    if m is not None:
        md.append(f"- **Mission:** `{m.name}`: {m.distance_km:.2f} km, {m.duration_s:.0f} s "
                  f"({m.duration_s / 60:.1f} min), time step {m.dt_s:g} s")
        if m.phases:
            md.append("- **Phases:** " + "; ".join(
                f"{ph.name} ({ph.start_s:.0f}–{ph.end_s:.0f} s)" for ph in m.phases))
    vname = study.get("vehicle") if isinstance(study.get("vehicle"), str) else None
    if res.vehicle is not None:
        vname = vname or res.vehicle.get("name")
        desc = res.vehicle.get("description")
        md.append(f"- **Vehicle:** `{vname}`" + (f": {desc}" if isinstance(desc, str) else ""))
    elif vname:
        md.append(f"- **Vehicle:** `{vname}`")
    solvers = [_solver_text(s) for s in strategies]
    grids = [_grid_text(s.summary.get("grid", "–")) for s in strategies]
    common_solver, common_grid = _common(solvers), _common(grids)
    if common_solver is not None:
        md.append(f"- **Backend:** {common_solver}")
    if common_grid is not None:
        md.append(f"- **Grid:** {common_grid}")
    soc0 = _common([s.summary.get("soc_initial", "–") for s in strategies])
    if soc0 not in (None, "–"):
        md.append(f"- **Initial state of charge:** {soc0:g}")
    build = study.get("hevdp")
    if isinstance(build, dict) and "version" in build:
        md.append(f"- **Solved by:** hevdp {build['version']} (revision `{build.get('revision', '?')}`)")
    md.append("")

    # ---- penalty factors
    md.append("## Penalty factors\n")
    header = ["strategy", "gear shift φγ (g/shift)", "engine start φε (g/start)",
              "torque reserve φT (g/step at full use)", "total cost (g)", "solve time (s)"]
    if common_solver is None:
        header.append("backend")
    if common_grid is None:
        header.append("grid")
    rows = []
    for s, sv, gr in zip(strategies, solvers, grids):
        p = s.summary["penalties"]
        r = [_label(res, s), _factor(p["gear"]), _factor(p["start"]), _factor(p["reserve"]),
             _num(float(s.summary.get("total_cost_g", s.summary["fuel_g"])), 1),
             _num(float(s.summary["solve_seconds"]), 1) if isinstance(s.summary.get("solve_seconds"),
                                                                      (int, float)) else "–"]
        if common_solver is None:
            r.append(sv)
        if common_grid is None:
            r.append(gr)
        rows.append(r)
    md.append(_table(header, rows))

    # ---- Table 2
    md.append("## Fuel economy and driveability (Table 2 analogue)\n")
    md.append("Fuel economy of the fuel-optimal strategy in l/100km; for the others the increase against it "
              "(ours: from the fuel mass, same mission).\n")
    if same:
        header = ["strategy", "fuel economy (ours)", "fuel economy (paper)", "gear shifts /min (ours)", "(paper)",
                  "engine starts /min (ours)", "(paper)", "torque reserve % (ours)", "(paper)", "final soc (ours)"]
    else:
        header = ["strategy", "fuel economy", "gear shifts /min", "engine starts /min", "torque reserve %",
                  "final soc"]
    rows = []
    for s in strategies:
        sm = s.summary
        p = res.paper_entry(s.name)
        if base is None or s is base:
            fuel = f"{sm['fuel_l_per_100km']:.2f} l/100km"
        else:
            fuel = f"{_signed_pct(R.fuel_increase(sm, base.summary))} ({sm['fuel_l_per_100km']:.2f} l/100km)"
        soc = _num(float(sm["soc_final"]), 3) if isinstance(sm.get("soc_final"), (int, float)) else "–"
        if same:
            rows.append([
                _label(res, s), fuel, _paper_fuel(p),
                _num(sm["gear_shifts_per_min"]), _paper(p, "gear_shifts_per_min", lambda v: f"{v:g}"),
                _num(sm["engine_starts_per_min"]), _paper(p, "engine_starts_per_min", lambda v: f"{v:g}"),
                _pct(sm["torque_reserve_mean"]), _paper(p, "torque_reserve_mean", lambda v: f"{100 * v:.1f}"),
                soc,
            ])
        else:
            rows.append([_label(res, s), fuel, _num(sm["gear_shifts_per_min"]), _num(sm["engine_starts_per_min"]),
                         _pct(sm["torque_reserve_mean"]), soc])
    md.append(_table(header, rows))
    rows = []
    any_own = any(isinstance(s.summary.get("target"), str) and s.summary["target"] for s in strategies)
    for s in strategies:
        # The paper's targets are judged against ours only on the paper's mission.
        metric = next((mm for mm, name in F.METRIC_STRATEGY.items() if name == s.name), None) if same else None
        own = s.summary.get("target") if isinstance(s.summary.get("target"), str) else ""
        if metric is None and not own:
            continue
        r = [_label(res, s)]
        if metric is not None:
            tgt = F.PAPER_TARGETS[metric]
            v = F.metric_value(s.summary, metric)
            if metric == "torque_reserve_mean":
                text, met, unit = f"at least {tgt:g} %", v >= tgt, " %"
            else:
                text, met, unit = f"below {tgt:g} /min", v <= tgt + 1e-9, " /min"
            cell = "yes" if met else "no"
            if base is not None and s is not base:
                vb = F.metric_value(base.summary, metric)
                if (vb >= tgt) if metric == "torque_reserve_mean" else (vb <= tgt + 1e-9):
                    cell += f" (the fuel-optimal strategy already has {vb:.2f}{unit})"
            r += [f"{metric.replace('_', ' ')} {text}", f"{v:.2f}{unit}", cell]
        elif same:
            r += ["–", "–", "–"]
        if any_own:
            ev = evaluate_target(s.summary.get("resolved_target"), s.summary) if own else None
            if ev is None:
                r += [f"`{own}`" if own else "–", "–"]
            else:
                mt, op, value, met = ev
                r += [f"`{own}` ({mt} {op} {_fmt_metric(mt, value)})", "yes" if met else "no"]
        rows.append(r)
    if rows and same:
        md.append("Driveability targets: the paper's, and the one each factor was tuned to (`target` in "
                  "study.json), against our results:\n")
        header = ["strategy", "paper target", "ours", "paper target met"]
        if any_own:
            header += ["our target", "met"]
        md.append(_table(header, rows))
    elif rows:
        md.append("Driveability targets each factor was tuned to (`target` in study.json), against our results "
                  "on this mission:\n")
        md.append(_table(["strategy", "our target", "met on this mission"], rows))

    # ---- Table 3
    md.append("## Time share of each operating mode (Table 3 analogue)\n")
    header = ["strategy"]
    for k in R.MODE_SHARE_KEYS:
        header += [f"{k.replace('_', ' ')} % (ours)", "(paper)"] if same else [f"{k.replace('_', ' ')} %"]
    rows = []
    for s in strategies:
        pm = _paper_shares(res.paper_entry(s.name))
        r = [_label(res, s)]
        for k in R.MODE_SHARE_KEYS:
            r.append(_pct(s.summary["mode_shares"][k]))
            if same:
                r.append(_pct(pm[k]) if k in pm else "–")
        rows.append(r)
    md.append(_table(header, rows))
    note = _common([s.summary.get("mode_shares_note", "") for s in strategies])
    extra = []
    if note:
        extra.append(f"Ours: {note}.")
    br = _common([round(float(s.summary["braking_share"]), 6) for s in strategies if "braking_share" in s.summary])
    st = _common([round(float(s.summary["standstill_share"]), 6) for s in strategies
                  if "standstill_share" in s.summary])
    if br is not None and st is not None:
        extra.append(f"Braking is {_pct(br)} % and standstill {_pct(st)} % of the steps for every strategy.")
    if extra:
        md.append("*" + " ".join(extra) + "*\n")

    if res.paper and not same:
        md.extend(_paper_apart(res.paper))

    # ---- tuning
    tuned = [(s, _tuning_entry(study, s)) for s in strategies]
    tuned = [(s, t) for s, t in tuned if t is not None]
    if tuned:
        md.append("## Penalty tuning\n")
        rows = []
        for s, t in tuned:
            rows.append([_label(res, s), *_tuning_cells(t, s.summary, base.summary if base else None)])
        md.append(_table(["strategy", "target", "factor found", "solves", "details"], rows))

    # ---- sweeps
    if res.sweeps:
        md.append("## Penalty sweeps\n")
        for sw in res.sweeps:
            fi, basis = R.sweep_fuel_increase(sw, res)
            varying = ", ".join(F.PENALTY_LABELS[k] for k in sw.varying) or "no penalty varies"
            md.append(f"### Sweep `{sw.name}` ({varying})\n")
            metric = None
            if len(sw.varying) == 1:
                metric = next(mm for mm, pen in R.METRIC_PENALTY.items() if pen == sw.varying[0])
            header = ["penalties (gear, start, reserve) g", "fuel (l/100km)", "fuel increase", "gear shifts /min",
                      "engine starts /min", "torque reserve %", "final soc"]
            if metric:
                header.append(f"Pareto ({metric.replace('_', ' ')})")
            rows = []
            par = set(sw.pareto.get(metric, [])) if metric else set()
            for i, p in enumerate(sw.points):
                pen = p["penalties"]
                r = [f"{_factor(pen['gear'])}, {_factor(pen['start'])}, {_factor(pen['reserve'])}",
                     _num(p["fuel_l_per_100km"]), _signed_pct(fi[i]) if fi is not None else "–",
                     _num(p["gear_shifts_per_min"]), _num(p["engine_starts_per_min"]),
                     _pct(p["torque_reserve_mean"]),
                     _num(float(p["soc_final"]), 3) if isinstance(p.get("soc_final"), (int, float)) else "–"]
                if metric:
                    r.append("yes" if i in par else "")
                rows.append(r)
            md.append(_table(header, rows))
            if basis:
                md.append(f"*Fuel increase against {basis}.*\n")

    # ---- figures
    captions = {
        "fig_cycle": "The simulated mission: vehicle speed with its phases.",
        "fig_engine_map": "Engine operating points (engine-on steps) on the BSFC map, coloured by operating mode, "
                          "with the full-load curve and the optimal operating line computed from the map.",
        "fig_soc": "Battery state of charge with each strategy; dashed lines mark the phase boundaries, dotted "
                   "lines the bounds of the soc grid.",
        "fig_gears": "Engaged gear against vehicle speed and engine power; only hybrid modes (engine on) are shown.",
        "fig_tradeoff": "Fuel increase against each driveability metric from the penalty sweeps (labels: penalty "
                        "factor in g), with Pareto points, the paper's targets and the paper's own strategies.",
    }
    titles = {"fig_cycle": "Mission", "fig_engine_map": "Engine operating points", "fig_soc": "State of charge",
              "fig_gears": "Gear shifting patterns", "fig_tradeoff": "Fuel vs driveability trade-off"}
    if figure_names:
        md.append("## Figures\n")
        for name in F.FIGURES:
            if name in figure_names:
                md.append(f"### {titles[name]} (`{name}`)\n")
                md.append(f"![{captions[name]}]({name}.png)\n")
                md.append(f"*{captions[name]}* ([SVG]({name}.svg))\n")

    # ---- checks
    findings = checks.all_findings(res, F.soc_window(res))
    md.append("## Data checks\n")
    if findings:
        md.append("Automatic plausibility checks of the trajectories against the summaries and the engine map:\n")
        md.extend(f"- {f}" for f in findings)
        md.append("")
    else:
        md.append("No findings from the automatic plausibility checks (modes vs engine state, full-load curve, "
                  "fuel rate vs map, shift/start counts vs summaries, soc vs grid bounds).\n")
    if notes:
        md.extend(f"- {n}" for n in notes)
        md.append("")

    md.append("## Files\n")
    src = [f"`{f}`" for f in res.folders]
    line = "Made from " + ", ".join(src) + "."
    if table_names:
        line += " Copied tables: " + ", ".join(f"[{t}]({t})" for t in table_names) + "."
    md.append(line + "\n")
    return "\n".join(md)


def to_html(md_text, title="hevdp study report"):
    body = markdown.markdown(md_text, extensions=["tables"], output_format="html")
    return (f"<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            f"<title>{html.escape(title)}</title>\n<style>{CSS}</style>\n</head>\n<body>\n{body}\n</body>\n</html>\n")


def write_report(res, stage, notes=()):
    """Writes figures, copied tables, report.md and report.html into the staging folder."""
    if res.study is None:
        raise InputError(f"{', '.join(res.folders)}: report needs a study folder (with study.json) in --from")
    paths, skipped = F.make_all(res, stage.tmp)
    figure_names = sorted({os.path.splitext(os.path.basename(p))[0] for p in paths})
    tables = []
    for t in TABLE_FILES:
        src = os.path.join(res.study_dir, t)
        if os.path.isfile(src):
            shutil.copyfile(src, stage.path(t))
            tables.append(t)
    md = build_markdown(res, figure_names, tables, notes)
    with open(stage.path("report.md"), "w", encoding="utf-8") as f:
        f.write(md)
    with open(stage.path("report.html"), "w", encoding="utf-8") as f:
        f.write(to_html(md))
    return skipped
