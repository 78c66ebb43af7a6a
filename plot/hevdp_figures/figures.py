"""The six figures, each saved as .png and .svg.

  fig_cycle       mission speed profile with its phases
  fig_engine_map  engine operating points on the BSFC map, one panel per strategy
  fig_soc         battery state of charge of all strategies
  fig_gears       engaged gear vs vehicle speed and engine power (engine on), per strategy
  fig_tradeoff    fuel increase vs driveability metric from penalty sweeps
  fig_rules       controller rules (hevdp controller fit): gear schedule and engine-on
                  threshold over the DP steps they were fitted on
"""

import math
import os

import numpy as np

from . import results as R
from . import style
from .engine_map import RAD_S_TO_RPM, EngineMap

style.apply_rc()
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

FIGURES = ("fig_cycle", "fig_engine_map", "fig_soc", "fig_gears", "fig_tradeoff", "fig_rules")

PAPER_TARGETS = {"gear_shifts_per_min": 1.0, "engine_starts_per_min": 0.67, "torque_reserve_mean": 65.0}
METRIC_LABELS = {
    "gear_shifts_per_min": "Gear shifts (#/min)",
    "engine_starts_per_min": "Engine starts (#/min)",
    "torque_reserve_mean": "Mean torque reserve (%)",
}
PENALTY_LABELS = {"gear": "gear shift penalty", "start": "engine start penalty", "reserve": "torque reserve penalty"}
# The paper's strategy that targets each metric.
METRIC_STRATEGY = {
    "gear_shifts_per_min": "gear_shift_penalty",
    "engine_starts_per_min": "engine_start_penalty",
    "torque_reserve_mean": "torque_reserve_penalty",
}


def metric_value(summary, metric):
    """Metric as plotted: torque reserve in %, the rest as is."""
    v = float(summary[metric])
    return 100.0 * v if metric == "torque_reserve_mean" else v


def strategy_label(res, s):
    p = res.paper_entry(s.name)
    if isinstance(s.summary.get("label"), str) and s.summary["label"]:
        base = s.summary["label"]
    elif p and isinstance(p.get("label"), str):
        base = p["label"]
    else:
        base = s.name.replace("_", " ")
    if s.key != s.name:
        base += s.key[len(s.name):]
    return base


def _save(fig, out_dir, stem):
    paths = []
    for ext in ("png", "svg"):
        p = os.path.join(out_dir, f"{stem}.{ext}")
        kw = {"metadata": {"Date": None}} if ext == "svg" else {}
        fig.savefig(p, bbox_inches="tight", **kw)
        paths.append(p)
    plt.close(fig)
    return paths


def _grid(n, panel_w=6.4, panel_h=4.8):
    ncols = 1 if n == 1 else 2
    nrows = int(math.ceil(n / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(panel_w * ncols, panel_h * nrows), squeeze=False,
                             sharex=True, sharey=True)
    flat = list(axes.flat)
    for ax in flat[n:]:
        ax.set_visible(False)
    return fig, flat[:n], axes


def _no_points(ax):
    ax.text(0.5, 0.5, "engine never on", transform=ax.transAxes, ha="center", va="center", fontsize=12,
            color="#555555", bbox={"fc": "white", "ec": "#cccccc"})


def _bottom_labels(grid, axes, text):
    """x label and tick labels on the lowest visible panel of each column."""
    nrows, ncols = grid.shape
    for c in range(ncols):
        col = [grid[r, c] for r in range(nrows) if grid[r, c] in axes]
        if col:
            col[-1].set_xlabel(text)
            col[-1].tick_params(labelbottom=True)


def _phase_marks(ax, mission, shade=False, label_y=1.0):
    if mission is None:
        return
    for i, ph in enumerate(mission.phases):
        if shade:
            ax.axvspan(ph.start_s, ph.end_s, color=("#deebf7" if i % 2 == 0 else "#fee6ce"), alpha=0.7, lw=0,
                       zorder=0)
        elif i > 0:
            ax.axvline(ph.start_s, color="#555555", ls="--", lw=1.0, zorder=1)
        ax.text((ph.start_s + ph.end_s) / 2, label_y, style.pretty(ph.name), transform=ax.get_xaxis_transform(),
                ha="center", va="bottom" if label_y >= 1 else "top", fontsize=10)


def _cycle_source(res):
    return res.strategies[0] if res.strategies else None


# ---------------------------------------------------------------- fig_cycle


def fig_cycle(res, out_dir):
    s = _cycle_source(res)
    if s is None:
        return []
    t = s.trajectory
    fig, ax = plt.subplots(figsize=(11, 4.2))
    _phase_marks(ax, res.mission, shade=True, label_y=0.97)
    ax.plot(t["time_s"], t["speed_kmh"], color="#08306b", lw=1.0)
    ax.set_xlabel("Time (s)")
    ax.set_ylabel("Vehicle speed (km/h)")
    ax.set_xlim(t["time_s"][0], t["time_s"][-1])
    ax.set_ylim(0, max(10.0, float(np.max(t["speed_kmh"]))) * 1.15)
    if res.mission is not None:
        m = res.mission
        ax.set_title(f"{style.pretty(m.name)}: {m.distance_km:.1f} km, {m.duration_s / 60:.1f} min, "
                     f"time step {m.dt_s:g} s")
    else:
        ax.set_title("Mission speed profile")
    return _save(fig, out_dir, "fig_cycle")


# ---------------------------------------------------------------- fig_engine_map

# Contours at these multiples of the solved vehicle's own BSFC minimum (rounded
# to 5 g/kWh), so that every engine map gets its island and its low-load rise.
BSFC_LEVEL_FACTORS = (1.02, 1.05, 1.1, 1.2, 1.35, 1.5, 1.75, 2.0, 2.5, 3.0, 4.0)


def bsfc_levels(bsfc_min):
    levels = sorted({5.0 * math.ceil(bsfc_min * f / 5.0) for f in BSFC_LEVEL_FACTORS})
    return [lv for lv in levels if lv > bsfc_min]


def _draw_engine_map(ax, emap, ool):
    rpm, T, b = emap.contour_grid()
    levels = bsfc_levels(float(np.nanmin(b)))
    cs = ax.contour(rpm, T, b, levels=levels, colors="#7f7f7f", linewidths=0.8, zorder=1)
    ax.clabel(cs, fmt="%d", fontsize=8, inline=True)
    w = np.linspace(emap.speed_lo, emap.speed_hi, 300)
    ax.plot(w * RAD_S_TO_RPM, emap.torque_max(w), color="black", lw=2.0, zorder=3)
    ax.plot(ool["speed_rad_s"] * RAD_S_TO_RPM, ool["torque_Nm"], color="black", lw=1.8, ls="--", zorder=3)


def fig_engine_map(res, out_dir):
    if not res.strategies or res.vehicle is None:
        return []
    emap = EngineMap.from_vehicle(res.vehicle)
    ool = emap.optimal_operating_line()
    n = len(res.strategies)
    fig, axes, grid = _grid(n, 6.4, 4.9)
    modes_seen = set()
    for ax, s in zip(axes, res.strategies):
        _draw_engine_map(ax, emap, ool)
        pts = R.engine_points(s.trajectory)
        for mode in style.ordered_modes(pts["mode"]):
            sel = pts["mode"] == mode
            modes_seen.add(mode)
            ax.scatter(pts["speed_rpm"][sel], pts["torque_Nm"][sel], s=9, color=style.mode_color(mode), alpha=0.55,
                       lw=0, zorder=2, rasterized=True, gid=f"points-{mode}")
        ax.set_title(f"{strategy_label(res, s)} ({len(pts['mode'])} engine-on steps)")
        if len(pts["mode"]) == 0:
            _no_points(ax)
    ax0 = axes[0]
    ax0.set_xlim(emap.speed_lo * RAD_S_TO_RPM - 100, emap.speed_hi * RAD_S_TO_RPM + 100)
    ax0.set_ylim(0, float(np.max(emap.torque_max(np.linspace(emap.speed_lo, emap.speed_hi, 200)))) * 1.12)
    _bottom_labels(grid, axes, "Engine speed (rpm)")
    for ax in grid[:, 0]:
        ax.set_ylabel("Engine torque (N m)")
    handles = [Line2D([], [], ls="", marker="o", ms=7, color=style.mode_color(m), label=style.mode_label(m))
               for m in style.ordered_modes(modes_seen)]
    handles += [Line2D([], [], color="black", lw=2.0, label="full-load torque"),
                Line2D([], [], color="black", lw=1.8, ls="--", label="optimal operating line"),
                Line2D([], [], color="#7f7f7f", lw=0.8, label="BSFC (g/kWh)")]
    fig.tight_layout()
    fig.legend(handles=handles, loc="upper center", ncol=min(len(handles), 4), frameon=False,
               bbox_to_anchor=(0.5, 0.0))
    return _save(fig, out_dir, "fig_engine_map")


# ---------------------------------------------------------------- fig_soc


def soc_window(res):
    for s in res.strategies:
        g = s.summary.get("grid", {})
        txt = g.get("soc") if isinstance(g, dict) else None
        if isinstance(txt, str):
            parts = txt.split(":")
            try:
                vals = [float(x) for x in parts]
            except ValueError:
                continue
            if len(vals) == 3:
                return vals[0], vals[2]
            if len(vals) == 2:
                return vals[0], vals[1]
    return None


def fig_soc(res, out_dir):
    if not res.strategies:
        return []
    colors = style.strategy_colors([(s.key, s.name) for s in res.strategies])
    fig, ax = plt.subplots(figsize=(11, 4.8))
    _phase_marks(ax, res.mission, shade=False, label_y=1.0)
    for s in res.strategies:
        t = s.trajectory
        ax.plot(t["time_s"], t["soc"], color=colors[s.key], lw=1.4, label=strategy_label(res, s))
    win = soc_window(res)
    if win is not None:
        for y in win:
            ax.axhline(y, color="#999999", lw=1.0, ls=":")
        ax.text(0.005, win[0], f" soc grid bound {win[0]:g}", transform=ax.get_yaxis_transform(), va="bottom",
                fontsize=9, color="#555555")
        ax.text(0.005, win[1], f" soc grid bound {win[1]:g}", transform=ax.get_yaxis_transform(), va="top",
                fontsize=9, color="#555555")
    ax.set_xlabel("Time (s)")
    ax.set_ylabel("Battery state of charge (-)")
    t0 = min(float(s.trajectory["time_s"][0]) for s in res.strategies)
    t1 = max(float(s.trajectory["time_s"][-1]) for s in res.strategies)
    ax.set_xlim(t0, t1)
    if win is not None:
        lo = min(win[0], min(float(np.min(s.trajectory["soc"])) for s in res.strategies))
        hi = max(win[1], max(float(np.max(s.trajectory["soc"])) for s in res.strategies))
        ax.set_ylim(lo - 0.02, hi + 0.02)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=min(4, len(res.strategies)), frameon=False)
    return _save(fig, out_dir, "fig_soc")


# ---------------------------------------------------------------- fig_gears


def fig_gears(res, out_dir):
    if not res.strategies:
        return []
    n = len(res.strategies)
    fig, axes, grid = _grid(n, 6.4, 4.6)
    gears_seen = set()
    for ax, s in zip(axes, res.strategies):
        d = R.gear_data(s.trajectory)
        for g in sorted(set(d["gear"].tolist())):
            sel = d["gear"] == g
            gears_seen.add(g)
            ax.scatter(d["speed_kmh"][sel], d["engine_power_kW"][sel], s=10, color=style.gear_color(g), alpha=0.6,
                       lw=0, rasterized=True, gid=f"points-gear{g}")
        ax.set_title(f"{strategy_label(res, s)} ({len(d['gear'])} engine-on steps)")
        if len(d["gear"]) == 0:
            _no_points(ax)
    _bottom_labels(grid, axes, "Vehicle speed (km/h)")
    for ax in grid[:, 0]:
        ax.set_ylabel("Engine power (kW)")
    axes[0].set_xlim(left=0)
    axes[0].set_ylim(bottom=0)
    handles = [Line2D([], [], ls="", marker="o", ms=7, color=style.gear_color(g), label=f"gear {g}")
               for g in sorted(gears_seen)]
    fig.suptitle("Engaged gear, hybrid modes only (engine on; pure electric steps not shown)" if n > 1
                 else "Engaged gear, hybrid modes only (engine on)")
    fig.tight_layout()
    fig.legend(handles=handles, loc="upper center", ncol=max(1, len(handles)), frameon=False,
               bbox_to_anchor=(0.5, 0.0))
    return _save(fig, out_dir, "fig_gears")


# ---------------------------------------------------------------- fig_tradeoff


def tradeoff_panels(res):
    """[(metric, [sweep, ...])] for each metric with at least one sweep whose only
    varying penalty is the one that targets it."""
    panels = []
    for metric in R.METRICS:
        pen = R.METRIC_PENALTY[metric]
        sw = [s for s in res.sweeps if s.varying == [pen]]
        if sw:
            panels.append((metric, sw))
    return panels


def _fmt_factor(x):
    return f"{x:g}"


def fig_tradeoff(res, out_dir):
    panels = tradeoff_panels(res)
    if not panels:
        return []
    n = len(panels)
    fig, axes = plt.subplots(1, n, figsize=(5.6 * n, 4.9), squeeze=False, sharey=True)
    axes = list(axes.flat)
    base = R.baseline_strategy(res)
    study_strats = [s for s in res.strategies if base is not None]
    scolors = style.strategy_colors([(s.key, s.name) for s in study_strats])
    sweep_colors = ("#1f77b4", "#9467bd", "#17becf", "#8c564b")
    any_paper = False
    any_study = False
    for ax, (metric, sweeps) in zip(axes, panels):
        pen = R.METRIC_PENALTY[metric]
        xs_all = []
        for k, sw in enumerate(sweeps):
            fi, _basis = R.sweep_fuel_increase(sw, res)
            if fi is None:
                continue
            x = np.array([metric_value(p, metric) for p in sw.points])
            y = 100.0 * np.array(fi)
            order = np.argsort([float(p["penalties"][pen]) for p in sw.points])
            c = sweep_colors[k % len(sweep_colors)]
            ax.plot(x[order], y[order], "-o", color=c, ms=5, lw=1.2, mfc="white", zorder=3,
                    label=f"sweep {sw.name}" if len(sweeps) > 1 else "sweep points")
            par = [i for i in sw.pareto.get(metric, [])]
            if par:
                ax.plot(x[par], y[par], "o", color=c, ms=8, zorder=4,
                        label="Pareto points" if k == 0 else None)
            for i, p in enumerate(sw.points):
                ax.annotate(_fmt_factor(float(p["penalties"][pen])), (x[i], y[i]), textcoords="offset points",
                            xytext=(5, 5), fontsize=8, color=c)
            xs_all.extend(x.tolist())
        # the study's strategies (ours)
        if base is not None:
            target = [s for s in res.strategies if s.name == METRIC_STRATEGY[metric]]
            for s in [base] + target:
                any_study = True
                ax.plot(metric_value(s.summary, metric), 100.0 * R.fuel_increase(s.summary, base.summary), "D",
                        ms=8, color=scolors.get(s.key, "#444444"), mec="black", zorder=5)
                xs_all.append(metric_value(s.summary, metric))
        # the paper's trade-off points: its fuel-optimal strategy and the one targeting this
        # metric, on the paper's mission only (another mission's points would not compare)
        pa = res.paper_entry("fuel_optimal") if res.paper_same_mission else None
        pb = res.paper_entry(METRIC_STRATEGY[metric]) if res.paper_same_mission else None
        for p, marker, ms, fc in ((pa, "s", 9, "white"), (pb, "*", 15, style.PAPER_COLOR)):
            if p is None or metric not in p:
                continue
            any_paper = True
            px, py = metric_value(p, metric), 100.0 * float(p.get("fuel_increase", 0.0))
            ax.plot(px, py, marker, ms=ms, mfc=fc, mec=style.PAPER_COLOR if fc == "white" else "black",
                    mew=1.8 if fc == "white" else 1.0, zorder=6)
            xs_all.append(px)
        tgt = PAPER_TARGETS[metric]
        ax.axvline(tgt, color=style.TARGET_COLOR, ls="--", lw=1.2, zorder=2)
        ax.annotate(f"target {tgt:g}{' %' if metric == 'torque_reserve_mean' else '/min'}",
                    (tgt, 0.0), xycoords=("data", "axes fraction"), xytext=(4, 4), textcoords="offset points",
                    ha="left", va="bottom", fontsize=9, color=style.TARGET_COLOR,
                    bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.8})
        xs_all.append(tgt)
        pos = [v for v in xs_all if v > 0]
        if metric != "torque_reserve_mean" and pos and max(pos) / min(pos) > 15:
            ax.set_xscale("log")
            ax.xaxis.set_major_formatter(plt.FuncFormatter(lambda v, _p: f"{v:g}"))
        ax.set_xlabel(METRIC_LABELS[metric])
        ax.set_title(f"{PENALTY_LABELS[pen].capitalize()} sweep")
    axes[0].set_ylabel("Fuel increase vs zero penalty (%)")
    lo, hi = axes[0].get_ylim()
    axes[0].set_ylim(lo - 0.08 * (hi - lo), hi + 0.06 * (hi - lo))
    handles = [Line2D([], [], ls="-", marker="o", mfc="white", color="#1f77b4", label="sweep point (label: factor, g)"),
               Line2D([], [], ls="", marker="o", ms=8, color="#1f77b4", label="Pareto point")]
    if any_study:
        handles.append(Line2D([], [], ls="", marker="D", ms=8, color="#777777", mec="black",
                              label="study strategy (ours)"))
    if any_paper:
        handles.append(Line2D([], [], ls="", marker="s", ms=9, mfc="white", mec=style.PAPER_COLOR, mew=1.8,
                              label="paper a) fuel-optimal"))
        handles.append(Line2D([], [], ls="", marker="*", ms=15, color=style.PAPER_COLOR, mec="black",
                              label="paper b), c) or d) (Table 2)"))
    handles.append(Line2D([], [], ls="--", color=style.TARGET_COLOR, label="paper target"))
    fig.tight_layout()
    fig.legend(handles=handles, loc="upper center", ncol=min(len(handles), 3), frameon=False,
               bbox_to_anchor=(0.5, 0.0))
    return _save(fig, out_dir, "fig_tradeoff")


# ---------------------------------------------------------------- fig_rules


def _wheel_power_kW(vehicle, speed_kmh, accel):
    """Tractive force x speed, as the controller fit computes it (model/p2/p2_physics.h)."""
    b = vehicle["body"]
    v = speed_kmh / 3.6
    force = np.where(v > 0, b["road_load_f0_N"] + b["road_load_f1_N_per_mps"] * v + b["road_load_f2_N_per_mps2"] * v * v,
                     0.0) + b["mass_kg"] * accel
    return force * v / 1000.0


def _dp_points(res, name):
    """The DP steps a rule set was fitted on, when its folder was given too: speed, wheel power, gear, engine, soc."""
    if res.vehicle is None or not isinstance(res.vehicle.get("body"), dict):
        return None  # the wheel power needs the road load
    for st in res.strategies:
        if st.name == name:
            cols = R.read_csv_columns(st.trajectory_path, ("speed_kmh", "accel_mps2", "gear", "engine_on", "soc"))
            d = {k: np.asarray(v, dtype=float) for k, v in cols.items()}
            d["power_kW"] = _wheel_power_kW(res.vehicle, d["speed_kmh"], d["accel_mps2"])
            return d
    return None


def fig_rules(res, out_dir):
    """Per fitted strategy: the gear schedule over speed x wheel power with the DP's
    steps on it, and the engine-on threshold against speed per soc bin over the DP's
    traction steps (engine on / off)."""
    if res.rules is None:
        return []
    strategies = res.rules["strategies"]
    n = len(strategies)
    fig, axes = plt.subplots(n, 2, figsize=(11.0, 3.8 * n), squeeze=False)
    gears_seen = set()
    for row, rs in zip(axes, strategies):
        gs = rs["gear_schedule"]
        xe, ye = np.array(gs["x"]["edges"]), np.array(gs["y"]["edges"])
        z = np.array(gs["value"], dtype=float)
        gears = sorted(set(z.ravel().astype(int).tolist()))
        gears_seen.update(gears)
        from matplotlib.colors import BoundaryNorm, ListedColormap
        cmap = ListedColormap([style.gear_color(g) for g in range(1, max(gears) + 1)])
        norm = BoundaryNorm(np.arange(0.5, max(gears) + 1.5), cmap.N)
        ax = row[0]
        ax.pcolormesh(xe, ye, z.T, cmap=cmap, norm=norm, alpha=0.35, shading="flat", rasterized=True)
        d = _dp_points(res, rs["name"])
        if d is not None:
            for g in sorted(set(d["gear"].astype(int).tolist())):
                sel = d["gear"] == g
                ax.scatter(d["speed_kmh"][sel], d["power_kW"][sel], s=6, color=style.gear_color(g), lw=0, alpha=0.7,
                           rasterized=True)
        ax.set_xlim(0, max(10.0, float(np.max(d["speed_kmh"])) + 10 if d is not None else xe[-1]))
        if d is not None:
            ax.set_ylim(float(np.min(d["power_kW"])) - 5, float(np.max(d["power_kW"])) + 5)
        ax.set_title(f"{rs['name']}: gear schedule (shaded), DP gears", fontsize=10)
        ax.set_xlabel("Vehicle speed (km/h)")
        ax.set_ylabel("Wheel power (kW)")
        ax = row[1]
        eo = rs["engine_on"]
        sx, socs = np.array(eo["x"]["edges"]), np.array(eo["y"]["edges"])
        thr = np.array(eo["value"], dtype=float)
        centres = (sx[:-1] + sx[1:]) / 2
        if d is not None:
            pull = (d["power_kW"] > 0) & (d["speed_kmh"] > 0)
            on = pull & (d["engine_on"] > 0)
            off = pull & (d["engine_on"] == 0)
            ax.scatter(d["speed_kmh"][off], d["power_kW"][off], s=5, color="0.6", lw=0, alpha=0.6, rasterized=True,
                       label="DP engine off")
            ax.scatter(d["speed_kmh"][on], d["power_kW"][on], s=5, color="tab:red", lw=0, alpha=0.6, rasterized=True,
                       label="DP engine on")
        cmap_soc = plt.get_cmap("viridis")
        for j in range(len(socs) - 1):
            ax.step(sx, np.append(thr[:, j], thr[-1, j]), where="post", color=cmap_soc(j / max(1, len(socs) - 2)), lw=1.4,
                    label=f"threshold, soc {socs[j]:.2f}-{socs[j + 1]:.2f}")
        ax.set_xlim(0, max(10.0, float(np.max(d["speed_kmh"])) + 10) if d is not None else centres[-1])
        ax.set_ylim(bottom=0)
        ax.set_title(f"{rs['name']}: engine on above (+/- {eo.get('hysteresis_kW', 0) / 2:g} kW)", fontsize=10)
        ax.set_xlabel("Vehicle speed (km/h)")
        ax.set_ylabel("Wheel power (kW)")
        ax.legend(fontsize=7, loc="upper left", ncol=2)
    handles = [Line2D([], [], ls="", marker="s", ms=8, color=style.gear_color(g), label=f"gear {g}")
               for g in sorted(gears_seen)]
    fig.suptitle("Rules fitted from the DP (hevdp controller fit)")
    fig.tight_layout(rect=(0, 0, 1, 0.985))
    fig.legend(handles=handles, loc="upper center", ncol=max(1, len(handles)), frameon=False, bbox_to_anchor=(0.5, 0.0))
    return _save(fig, out_dir, "fig_rules")


# ---------------------------------------------------------------- all


def fig_shev(res, out_dir):
    """The series hybrid's soc and battery temperature along each solve (the
    state after the last step included)."""
    if not res.shev_runs:
        return []
    two_state = any("temperature_max_C" in s for _, s, _ in res.shev_runs)
    fig, axes = plt.subplots(2 if two_state else 1, 1, figsize=(11, 7.2 if two_state else 4.8), sharex=True,
                             squeeze=False)
    for label, _s, t in res.shev_runs:
        time = np.append(t["time_s"], t["time_s"][-1] + 1)
        axes[0][0].plot(time, np.append(t["soc"], t["soc_next"][-1]), lw=1.2, label=label)
        if two_state:
            axes[1][0].plot(time, np.append(t["temperature_C"], t["temperature_next_C"][-1]), lw=1.2, label=label)
    axes[0][0].set_ylabel("Battery state of charge (-)")
    if two_state:
        axes[1][0].set_ylabel("Battery temperature (°C)")
        # Each run's temperature grid ends in a state constraint (the data's
        # 20 C ceiling by default): drawn unless it would more than double
        # the axis's span (a grid ended far above the temperatures reached).
        low, high = axes[1][0].get_ylim()
        tops = {float(s["grid"]["temperature_C"].split(":")[2]) for _, s, _ in res.shev_runs
                if "temperature_C" in s.get("grid", {})}
        for top in sorted(tops):
            if top <= high + (high - low):
                axes[1][0].axhline(top, color="#999999", lw=1.0, ls=":")
    axes[-1][0].set_xlabel("Time (s)")
    axes[0][0].legend(loc="best", frameon=False)
    return _save(fig, out_dir, "fig_shev")


def make_all(res, out_dir):
    """Writes every figure the data allows; returns (paths, notes about skipped ones)."""
    paths, notes = [], []
    for name, fn in (("fig_cycle", fig_cycle), ("fig_engine_map", fig_engine_map), ("fig_soc", fig_soc),
                     ("fig_gears", fig_gears), ("fig_tradeoff", fig_tradeoff), ("fig_rules", fig_rules),
                     ("fig_shev", fig_shev)):
        p = fn(res, out_dir)
        if p:
            paths.extend(p)
        else:
            notes.append(f"{name} ({skip_reason(res, name)})")
    return paths, notes


def skip_reason(res, name):
    if name == "fig_shev":
        return "no series-hybrid solve folder (hevdp solve --model shev) given"
    if name == "fig_rules":
        return "no rules folder (hevdp controller fit) given"
    if name == "fig_tradeoff":
        if not res.sweeps:
            return "no sweep folder given"
        return "no sweep varies exactly one penalty"
    if not res.strategies:
        return "no trajectories (only sweep folders given)"
    if name == "fig_engine_map" and res.vehicle is None:
        return "no vehicle.json with the engine map"
    return "no data"
