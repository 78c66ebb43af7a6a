"""Small synthetic hevdp result folders for the tests (no solver needed)."""

import csv
import json
import math
import os

TRAJ_HEADER = ("time_s,speed_kmh,accel_mps2,gear,alpha,mode,engine_on,engine_speed_rad_s,engine_torque_Nm,"
               "em_speed_rad_s,em_torque_Nm,torque_demand_Nm,friction_brake_torque_Nm,fuel_rate_g_s,"
               "battery_power_W,battery_current_A,soc,powertrain_torque_Nm,powertrain_torque_max_Nm,"
               "gear_penalty_g,start_penalty_g,reserve_penalty_g,stage_cost_g").split(",")

MISSION = {
    "name": "synthetic_a+synthetic_b",
    "distance_km": 1.5,
    "duration_s": 120.0,
    "dt_s": 1.0,
    "phases": [{"name": "synthetic_a", "start_s": 0.0, "end_s": 60.0},
               {"name": "synthetic_b", "start_s": 60.0, "end_s": 120.0}],
}

PAPER = [
    {"name": "fuel_optimal", "label": "a) fuel-optimal", "fuel_l_per_100km": 4.58, "fuel_increase": 0.0,
     "gear_shifts_per_min": 18.0, "engine_starts_per_min": 3.1, "torque_reserve_mean": 0.583,
     "mode_shares": {"pure_electric": 0.428, "pure_thermal": 0.0791, "power_split": 0.262,
                     "battery_charging": 0.231}},
    {"name": "gear_shift_penalty", "label": "b) gear shift penalty", "fuel_increase": 0.016,
     "gear_shifts_per_min": 0.93, "engine_starts_per_min": 2.7, "torque_reserve_mean": 0.607,
     "mode_shares": {"pure_electric": 0.433, "pure_thermal": 0.0664, "power_split": 0.259,
                     "battery_charging": 0.241}},
]


def vehicle():
    ws = [100.0 + 50.0 * i for i in range(11)]  # 100..600 rad/s
    ts = [0.0, 20.0, 40.0, 60.0, 80.0]
    fr = [[0.05 + 0.00032 * w + 2.5e-5 * w * t * (1.0 + 0.0008 * abs(w - 300.0)) for t in ts] for w in ws]
    return {
        "name": "synthetic-p2",
        "description": "synthetic test vehicle",
        "engine": {
            "speed_min_rad_s": 100.0,
            "speed_max_rad_s": 600.0,
            "torque_max": {"speed_rad_s": [100.0, 300.0, 600.0], "torque_Nm": [60.0, 80.0, 75.0]},
            "fuel_rate": {"speed_rad_s": ws, "torque_Nm": ts, "fuel_rate_g_s": fr},
        },
    }


def trajectory_rows(n=120, seed=0, shift_every=7):
    """Synthetic trajectory: engine on in a known pattern of modes."""
    rows = []
    soc = 0.6
    ratios = [3.46, 1.844, 1.258, 1.027, 0.85]
    modes_on = ("pure_thermal", "power_split", "battery_charging")
    for k in range(n):
        v = 50.0 + 40.0 * math.sin(2 * math.pi * k / n + seed)  # km/h
        if k < 5:
            v = 0.0
        gear = 1 + (k // shift_every) % 5
        if v == 0.0:
            mode, on = "standstill", 0
        elif k % 9 == 3:
            mode, on = "braking", 0
        elif k % 4 == 0:
            mode, on = "pure_electric", 0
        else:
            mode, on = modes_on[k % 3], 1
        wheel = v / 3.6 / 0.327
        w = min(max(wheel * ratios[gear - 1] * 3.9, 0.0), 600.0)
        if on and w < 100.0:
            w = 100.0 + k % 50
        T = (20.0 + (k * 7) % 55) if on else 0.0
        em = {"pure_thermal": 0.0, "power_split": 15.0, "battery_charging": -12.0}.get(mode, 30.0 if v else 0.0)
        if mode in ("braking", "standstill"):
            em = -20.0 if mode == "braking" else 0.0
        fuel = (0.05 + 0.00032 * w + 2.5e-5 * w * T) if on else 0.0
        soc += -em * 1e-5
        row = {h: 0.0 for h in TRAJ_HEADER}
        row.update({"time_s": k, "speed_kmh": v, "gear": gear, "alpha": 1.0 if on else 0.0, "mode": mode,
                    "engine_on": on, "engine_speed_rad_s": w if on else 0.0, "engine_torque_Nm": T,
                    "em_speed_rad_s": w, "em_torque_Nm": em, "fuel_rate_g_s": fuel, "soc": soc})
        rows.append(row)
    return rows


def write_trajectory(path, rows, drop=None):
    header = [h for h in TRAJ_HEADER if h != drop]
    with open(path, "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(header)
        for r in rows:
            wr.writerow([r[h] for h in header])


def summary(name, penalties, fuel_g, rows=None, shifts=10.0, starts=2.0, reserve=0.6):
    return {
        "name": name,
        "penalties": dict(zip(("gear", "start", "reserve"), penalties)),
        "feasible": True,
        "fuel_g": fuel_g,
        "fuel_l_per_100km": fuel_g / 745.0 / 1.5 * 100.0,
        "soc_initial": 0.6,
        "soc_final": 0.6,
        "gear_shifts_per_min": shifts,
        "engine_starts_per_min": starts,
        "torque_reserve_mean": reserve,
        "mode_shares": {"pure_electric": 0.5, "pure_thermal": 0.2, "power_split": 0.2, "battery_charging": 0.1},
        "total_cost_g": fuel_g,
        "grid": {"soc": "0.4:0.001:0.8", "soc_points": 401, "alpha": "0:0.05:2", "alpha_points": 41},
        "solve_seconds": 0.5,
        "backend": "cpu",
        "device": "synthetic",
        "precision": "double",
    }


def write_json(path, obj):
    with open(path, "w") as f:
        json.dump(obj, f, indent=2)


def make_study(folder, tuning=False, paper_mission=True):
    """A study; paper_mission: whether its mission stands for the paper's (mission.paper_mission)."""
    os.makedirs(folder, exist_ok=True)
    strategies = [summary("fuel_optimal", (0, 0, 0), 100.0, shifts=20.0),
                  summary("gear_shift_penalty", (0.3, 0, 0), 103.21, shifts=0.8)]
    strategies[0].update({"label": "a) fuel-optimal", "target": ""})
    strategies[1].update({"label": "b) gear shift penalty", "target": "gear_shifts_per_min<1",
                          "resolved_target": {"text": "gear_shifts_per_min<1", "metric": "gear_shifts_per_min",
                                              "op": "<", "value": 1.0}})
    for i, s in enumerate(strategies):
        write_trajectory(os.path.join(folder, f"trajectory_{s['name']}.csv"), trajectory_rows(seed=i,
                                                                                             shift_every=7 + 30 * i))
    mission = dict(MISSION, paper_mission=paper_mission)
    study = {"cycle": MISSION["name"], "vehicle": "synthetic-p2", "mission": mission, "strategies": strategies,
             "hevdp": {"version": "9.8.7", "revision": "abc1234"}}
    if tuning:  # as hevdp study --tune writes it (tuning_json per strategy name)
        study["tuning"] = {"gear_shift_penalty": {
            "resolved_targets": [{"text": "gear_shifts_per_min<1", "metric": "gear_shifts_per_min", "op": "<",
                                  "value": 1.0}],
            "penalties": {"gear": 0.3, "start": 0.0, "reserve": 0.0},
            "fuel_increase": 0.0321,
            "solves": 7,
            "history": [{"penalties": {"gear": 0.1, "start": 0.0, "reserve": 0.0}, "fuel_g": 101.0}] * 3}}
    study["paper"] = PAPER
    write_json(os.path.join(folder, "study.json"), study)
    write_json(os.path.join(folder, "vehicle.json"), vehicle())
    for t in ("table_performance", "table_mode_shares"):
        with open(os.path.join(folder, t + ".md"), "w") as f:
            f.write(f"| {t} |\n|---|\n| x |\n")
        with open(os.path.join(folder, t + ".csv"), "w") as f:
            f.write("strategy\nfuel_optimal\n")
    return folder


def make_solve(folder):
    os.makedirs(folder, exist_ok=True)
    s = summary("solve", (0, 0, 0), 100.0)
    s["mission"] = MISSION
    write_json(os.path.join(folder, "summary.json"), s)
    write_trajectory(os.path.join(folder, "trajectory.csv"), trajectory_rows())
    write_json(os.path.join(folder, "vehicle.json"), vehicle())
    return folder


def make_sweep(folder, key="gear", factors=(0.0, 0.1, 0.4)):
    os.makedirs(folder, exist_ok=True)
    pts = []
    for i, x in enumerate(factors):
        pen = {"gear": (x, 0, 0), "start": (0, x, 0), "reserve": (0, 0, x)}[key]
        pts.append(summary(f"point {i + 1}", pen, 100.0 * (1 + 0.02 * i), shifts=20.0 / (1 + 10 * x),
                           starts=3.0 / (1 + x), reserve=0.6 + 0.05 * x))
    metric = {"gear": "gear_shifts_per_min", "start": "engine_starts_per_min", "reserve": "torque_reserve_mean"}[key]
    write_json(os.path.join(folder, "sweep.json"), {
        "cycle": MISSION["name"], "mission": MISSION, "points": pts,
        "pareto": {metric: list(range(len(pts)))}})
    write_json(os.path.join(folder, "vehicle.json"), vehicle())
    return folder


def make_rules(folder, names=("fuel_optimal",)):
    """A controller rules folder as `hevdp controller fit` writes it (small tables)."""
    os.makedirs(folder, exist_ok=True)

    def table(xe, ye, value):
        return {"x": {"name": "x", "edges": xe}, "y": {"name": "y", "edges": ye},
                "value": [[value(i, j) for j in range(len(ye) - 1)] for i in range(len(xe) - 1)],
                "samples": [[1] * (len(ye) - 1) for _ in range(len(xe) - 1)]}
    strategies = []
    for n in names:
        gs = table([0, 30, 60, 120], [-20, 0, 20, 40], lambda i, j: 1 + i + (j > 1))
        gs["hysteresis_kmh"] = 3
        eo = table([0, 40, 80, 120], [0.4, 0.6, 0.8], lambda i, j: 5.0 + 2 * i - 3 * j)
        eo["hysteresis_kW"] = 2
        strategies.append({"name": n, "penalties": {"gear": 0, "start": 0, "reserve": 0}, "gear_schedule": gs,
                           "engine_on": eo, "split": table([0, 20, 40], [0.4, 0.8], lambda i, j: 1.0)})
    write_json(os.path.join(folder, "rules.json"),
               {"format": "hevdp-controller-rules", "format_version": 1,
                "vehicle": {"name": "synthetic-p2", "hash": "fnv1a64:0"}, "strategies": strategies})
    return folder
