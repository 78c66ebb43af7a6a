"""Plausibility checks of trajectories against the summaries and the engine map.

Each check returns human-readable findings; an empty list means nothing was found.
"""

import numpy as np

from .engine_map import RAD_S_TO_RPM, EngineMap

ENGINE_ON_MODES = {"pure_thermal", "power_split", "battery_charging"}
ENGINE_OFF_MODES = {"pure_electric", "braking", "standstill"}


def strategy_findings(s, emap=None, soc_window=None):
    t = s.trajectory
    name = s.key
    out = []
    on = t["engine_on"]
    mode = t["mode"]
    bad_on = int(np.sum(on & np.isin(mode, list(ENGINE_OFF_MODES))))
    bad_off = int(np.sum(~on & np.isin(mode, list(ENGINE_ON_MODES))))
    if bad_on or bad_off:
        out.append(f"{name}: {bad_on} engine-on steps in an engine-off mode, {bad_off} engine-off steps in a hybrid mode")
    off_fuel = int(np.sum(~on & (t["fuel_rate_g_s"] > 1e-9)))
    if off_fuel:
        out.append(f"{name}: {off_fuel} engine-off steps burn fuel")
    em = t["em_torque_Nm"]
    n = int(np.sum((mode == "pure_thermal") & (np.abs(em) > 0.5)))
    if n:
        out.append(f"{name}: {n} pure-thermal steps with e-machine torque above 0.5 N m")
    n = int(np.sum((mode == "battery_charging") & (em > 0.5)))
    if n:
        out.append(f"{name}: {n} battery-charging steps with motoring e-machine torque")
    n = int(np.sum((mode == "power_split") & (em < -0.5)))
    if n:
        out.append(f"{name}: {n} power-split steps with generating e-machine torque")
    if emap is not None and np.any(on):
        w = t["engine_speed_rad_s"][on]
        T = t["engine_torque_Nm"][on]
        over = int(np.sum(T > emap.torque_max(w) + 0.5))
        if over:
            out.append(f"{name}: {over} engine operating points above the full-load curve")
        outside = int(np.sum((w < emap.speed_lo - 1e-6) | (w > emap.speed_hi + 1e-6)))
        if outside:
            out.append(f"{name}: {outside} engine-on steps outside the engine speed range "
                       f"{emap.speed_lo * RAD_S_TO_RPM:.0f}-{emap.speed_hi * RAD_S_TO_RPM:.0f} rpm")
        f = emap.fuel_rate(w, T)
        dev = np.abs(t["fuel_rate_g_s"][on] - f)
        if np.any(np.isnan(f)) or np.nanmax(dev) > 1e-3:
            out.append(f"{name}: trajectory fuel rate differs from the map by up to {np.nanmax(dev):.3g} g/s")
        low = int(np.sum(T < 5.0))
        if low:
            out.append(f"{name}: {low} engine-on steps deliver less than 5 N m (engine kept running near idle, "
                       f"modes: {', '.join(sorted(set(mode[on][T < 5.0])))})")
    # summary consistency
    g = t["gear"]
    shifts = int(np.sum(g[1:] != g[:-1]))
    if "gear_shifts" in s.summary and shifts != int(s.summary["gear_shifts"]):
        out.append(f"{name}: trajectory has {shifts} gear changes, summary says {s.summary['gear_shifts']}")
    starts = int(np.sum(on[1:] & ~on[:-1]) + int(on[0]))
    if "engine_starts" in s.summary and starts != int(s.summary["engine_starts"]):
        out.append(f"{name}: trajectory has {starts} engine starts, summary says {s.summary['engine_starts']}")
    pe = float(np.mean(np.isin(mode, list(ENGINE_OFF_MODES))))
    if abs(pe - float(s.summary["mode_shares"]["pure_electric"])) > 1e-6:
        out.append(f"{name}: engine-off share in the trajectory {100 * pe:.2f} %, summary pure_electric "
                   f"{100 * s.summary['mode_shares']['pure_electric']:.2f} %")
    if soc_window is not None:
        soc = t["soc"]
        lo, hi = soc_window
        if soc.min() < lo + 0.005:
            out.append(f"{name}: soc reaches {soc.min():.4f}, within 0.005 of the soc grid's lower bound {lo:g}")
        if soc.max() > hi - 0.005:
            out.append(f"{name}: soc reaches {soc.max():.4f}, within 0.005 of the soc grid's upper bound {hi:g}")
    return out


def all_findings(res, soc_window=None):
    emap = EngineMap.from_vehicle(res.vehicle) if res.vehicle is not None else None
    out = []
    for s in res.strategies:
        out.extend(strategy_findings(s, emap, soc_window))
    for sw in res.sweeps:
        bad = [i for i, p in enumerate(sw.points) if p.get("feasible") is False]
        if bad:
            out.append(f"sweep {sw.name}: points {bad} are infeasible")
    return out
