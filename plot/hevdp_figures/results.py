"""Reading hevdp result folders.

Three kinds of folder are recognised:
  study  study.json (+ trajectory_<strategy>.csv per strategy, tables, vehicle.json)
  solve  summary.json + trajectory.csv (+ vehicle.json)
  sweep  sweep.json (+ sweep.csv, vehicle.json)

Everything is validated while reading; any problem raises InputError with a
message that names the file and the field or column.
"""

import csv
import json
import math
import os
from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np

from . import InputError

PENALTY_KEYS = ("gear", "start", "reserve")
MODE_SHARE_KEYS = ("pure_electric", "pure_thermal", "power_split", "battery_charging")
METRICS = ("gear_shifts_per_min", "engine_starts_per_min", "torque_reserve_mean")
# The penalty whose sweep trades fuel against each metric.
METRIC_PENALTY = {"gear_shifts_per_min": "gear", "engine_starts_per_min": "start", "torque_reserve_mean": "reserve"}

# Trajectory columns the figures use (the file has more; those are not required).
TRAJECTORY_COLUMNS = (
    "time_s",
    "speed_kmh",
    "gear",
    "mode",
    "engine_on",
    "engine_speed_rad_s",
    "engine_torque_Nm",
    "em_speed_rad_s",
    "em_torque_Nm",
    "fuel_rate_g_s",
    "soc",
)
TEXT_COLUMNS = ("mode",)


@dataclass
class Phase:
    name: str
    start_s: float
    end_s: float


@dataclass
class Mission:
    name: str
    distance_km: float
    duration_s: float
    dt_s: float
    phases: List[Phase]


@dataclass
class Strategy:
    key: str  # unique among all folders read
    name: str  # as in the summary
    summary: dict
    trajectory: Dict[str, np.ndarray]
    folder: str
    trajectory_path: str


@dataclass
class Sweep:
    name: str
    folder: str
    path: str
    points: List[dict]
    pareto: Dict[str, List[int]]
    varying: List[str]  # penalty keys whose value changes across the points
    csv_fuel_increase: Optional[List[float]] = None


@dataclass
class Results:
    folders: List[str] = field(default_factory=list)
    mission: Optional[Mission] = None
    mission_source: str = ""
    vehicle: Optional[dict] = None
    vehicle_path: str = ""
    strategies: List[Strategy] = field(default_factory=list)
    sweeps: List[Sweep] = field(default_factory=list)
    study: Optional[dict] = None
    study_dir: str = ""
    study_path: str = ""
    paper: List[dict] = field(default_factory=list)
    # The study drove the paper's mission (its mission.paper_mission): only then
    # do the paper's numbers stand beside ours.
    paper_same_mission: bool = False
    notes: List[str] = field(default_factory=list)
    # A controller rules folder (`hevdp controller fit`): its rules.json.
    rules: Optional[dict] = None
    rules_path: str = ""
    # Series-hybrid solves (`hevdp solve --model shev`): (label, summary, trajectory columns).
    shev_runs: List[tuple] = field(default_factory=list)

    def paper_entry(self, name):
        for p in self.paper:
            if p.get("name") == name:
                return p
        return None


# ---------------------------------------------------------------- JSON helpers


def load_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except json.JSONDecodeError as e:
        raise InputError(f"{path}: malformed JSON: {e.msg} at line {e.lineno} column {e.colno}") from None
    except UnicodeDecodeError as e:
        raise InputError(f"{path}: not UTF-8 text ({e.reason})") from None
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}") from None


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def get_field(obj, key, where, path, kind=None):
    """obj[key], checked. `where` is the JSON path of obj, e.g. 'strategies[2].'."""
    if not isinstance(obj, dict):
        raise InputError(f"{path}: field '{where.rstrip('.') or '(top level)'}' must be an object")
    if key not in obj:
        raise InputError(f"{path}: missing field '{where}{key}'")
    v = obj[key]
    if kind == "number" and not _is_number(v):
        raise InputError(f"{path}: field '{where}{key}' must be a finite number, got {v!r}")
    if kind == "string" and not isinstance(v, str):
        raise InputError(f"{path}: field '{where}{key}' must be a string, got {v!r}")
    if kind == "object" and not isinstance(v, dict):
        raise InputError(f"{path}: field '{where}{key}' must be an object")
    if kind == "array" and not isinstance(v, list):
        raise InputError(f"{path}: field '{where}{key}' must be an array")
    return v


def _number_list(obj, key, where, path, min_len=1):
    v = get_field(obj, key, where, path, "array")
    if len(v) < min_len:
        raise InputError(f"{path}: field '{where}{key}' needs at least {min_len} values, has {len(v)}")
    for i, x in enumerate(v):
        if not _is_number(x):
            raise InputError(f"{path}: field '{where}{key}[{i}]' must be a finite number, got {x!r}")
    return [float(x) for x in v]


def _increasing(values, where, path):
    for i in range(1, len(values)):
        if not values[i] > values[i - 1]:
            raise InputError(f"{path}: field '{where}' must be strictly increasing (index {i})")


# ---------------------------------------------------------------- validation


def check_summary(s, where, path):
    """Validates one strategy/point summary; returns it."""
    if not isinstance(s, dict):
        raise InputError(f"{path}: field '{where.rstrip('.')}' must be an object")
    get_field(s, "name", where, path, "string")
    pen = get_field(s, "penalties", where, path, "object")
    for k in PENALTY_KEYS:
        get_field(pen, k, where + "penalties.", path, "number")
    for k in ("fuel_g", "fuel_l_per_100km") + METRICS:
        get_field(s, k, where, path, "number")
    shares = get_field(s, "mode_shares", where, path, "object")
    for k in MODE_SHARE_KEYS:
        get_field(shares, k, where + "mode_shares.", path, "number")
    return s


def check_mission(m, where, path):
    get_field(m, "name", where, path, "string")
    for k in ("distance_km", "duration_s", "dt_s"):
        get_field(m, k, where, path, "number")
    phases = []
    for i, p in enumerate(get_field(m, "phases", where, path, "array")):
        pw = f"{where}phases[{i}]."
        phases.append(
            Phase(
                get_field(p, "name", pw, path, "string"),
                float(get_field(p, "start_s", pw, path, "number")),
                float(get_field(p, "end_s", pw, path, "number")),
            )
        )
    return Mission(m["name"], float(m["distance_km"]), float(m["duration_s"]), float(m["dt_s"]), phases)


def check_vehicle(v, path):
    """Validates the engine part of vehicle.json (the only part the figures use)."""
    eng = get_field(v, "engine", "", path, "object")
    fr = get_field(eng, "fuel_rate", "engine.", path, "object")
    ws = _number_list(fr, "speed_rad_s", "engine.fuel_rate.", path, 2)
    ts = _number_list(fr, "torque_Nm", "engine.fuel_rate.", path, 2)
    _increasing(ws, "engine.fuel_rate.speed_rad_s", path)
    _increasing(ts, "engine.fuel_rate.torque_Nm", path)
    rows = get_field(fr, "fuel_rate_g_s", "engine.fuel_rate.", path, "array")
    if len(rows) != len(ws):
        raise InputError(
            f"{path}: field 'engine.fuel_rate.fuel_rate_g_s' has {len(rows)} rows, "
            f"expected one per speed ({len(ws)})"
        )
    for i, r in enumerate(rows):
        if not isinstance(r, list) or len(r) != len(ts):
            raise InputError(
                f"{path}: field 'engine.fuel_rate.fuel_rate_g_s[{i}]' must have one value per torque ({len(ts)})"
            )
        for j, x in enumerate(r):
            if not _is_number(x):
                raise InputError(f"{path}: field 'engine.fuel_rate.fuel_rate_g_s[{i}][{j}]' must be a number")
    tm = get_field(eng, "torque_max", "engine.", path, "object")
    tw = _number_list(tm, "speed_rad_s", "engine.torque_max.", path, 2)
    tt = _number_list(tm, "torque_Nm", "engine.torque_max.", path, 2)
    _increasing(tw, "engine.torque_max.speed_rad_s", path)
    if len(tw) != len(tt):
        raise InputError(f"{path}: fields 'engine.torque_max.speed_rad_s' and 'engine.torque_max.torque_Nm' differ in length")
    return v


# ---------------------------------------------------------------- CSV


def read_csv_columns(path, required, text_columns=()):
    """Reads a CSV file into {column: np.ndarray}; required columns must exist and
    be numeric (except text_columns)."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except UnicodeDecodeError as e:
        raise InputError(f"{path}: not UTF-8 text ({e.reason})") from None
    except csv.Error as e:
        raise InputError(f"{path}: malformed CSV: {e}") from None
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}") from None
    if not rows:
        raise InputError(f"{path}: empty file (no header)")
    header = [h.strip() for h in rows[0]]
    for c in required:
        if c not in header:
            raise InputError(f"{path}: missing column '{c}'")
    data_rows = [r for r in rows[1:] if r and any(x.strip() for x in r)]
    if not data_rows:
        raise InputError(f"{path}: no data rows")
    index = {c: header.index(c) for c in required}
    out = {}
    for c in required:
        j = index[c]
        vals = []
        for n, r in enumerate(data_rows):
            line = n + 2
            if j >= len(r):
                raise InputError(f"{path}: line {line}: column '{c}' is missing (row has {len(r)} fields)")
            s = r[j].strip()
            if c in text_columns:
                vals.append(s)
                continue
            try:
                x = float(s)
            except ValueError:
                raise InputError(f"{path}: line {line}, column '{c}': {s!r} is not a number") from None
            if not math.isfinite(x):
                raise InputError(f"{path}: line {line}, column '{c}': {s!r} is not finite")
            vals.append(x)
        out[c] = np.array(vals, dtype=object if c in text_columns else float)
    return out


def read_trajectory(path):
    t = read_csv_columns(path, TRAJECTORY_COLUMNS, TEXT_COLUMNS)
    t["mode"] = np.array([str(m) for m in t["mode"]])
    t["engine_on"] = t["engine_on"] > 0.5
    t["gear"] = np.rint(t["gear"]).astype(int)
    return t


# ---------------------------------------------------------------- folders


def _unique_key(existing, name, folder):
    if name not in existing:
        return name
    base = f"{name} ({os.path.basename(os.path.normpath(folder))})"
    key, n = base, 2
    while key in existing:
        key, n = f"{base} #{n}", n + 1
    return key


def _varying_penalties(points):
    out = []
    for k in PENALTY_KEYS:
        vals = {float(p["penalties"][k]) for p in points}
        if len(vals) > 1:
            out.append(k)
    return out


def _set_mission(res, mission_obj, where, path):
    m = check_mission(mission_obj, where, path)
    if res.mission is None:
        res.mission, res.mission_source = m, path
    elif (m.name, round(m.duration_s, 6)) != (res.mission.name, round(res.mission.duration_s, 6)):
        res.notes.append(
            f"note: {path} is for mission '{m.name}' ({m.duration_s:g} s), "
            f"others for '{res.mission.name}' ({res.mission.duration_s:g} s); figures combine them anyway"
        )


def _read_vehicle(res, folder):
    path = os.path.join(folder, "vehicle.json")
    if not os.path.isfile(path):
        return
    v = check_vehicle(load_json(path), path)
    if res.vehicle is None:
        res.vehicle, res.vehicle_path = v, path
    elif v.get("engine") != res.vehicle.get("engine"):
        res.notes.append(f"note: {path} has a different engine from {res.vehicle_path}; the engine map uses the latter")


def _load_with_entries(path, key):
    """The JSON object in path and its non-empty array `key` (strategies, points)."""
    obj = load_json(path)
    if not isinstance(obj, dict):
        raise InputError(f"{path}: top level must be an object")
    entries = get_field(obj, key, "", path, "array")
    if not entries:
        raise InputError(f"{path}: field '{key}' is empty")
    return obj, entries


def _read_study(res, folder, path):
    study, strategies = _load_with_entries(path, "strategies")
    if "mission" in study:
        _set_mission(res, study["mission"], "mission.", path)
    existing = {s.key for s in res.strategies}
    for i, s in enumerate(strategies):
        check_summary(s, f"strategies[{i}].", path)
        tpath = os.path.join(folder, f"trajectory_{s['name']}.csv")
        if not os.path.isfile(tpath):
            raise InputError(f"{tpath}: missing (study.json lists strategy '{s['name']}')")
        key = _unique_key(existing, s["name"], folder)
        existing.add(key)
        res.strategies.append(Strategy(key, s["name"], s, read_trajectory(tpath), folder, tpath))
    paper = study.get("paper", [])
    if not isinstance(paper, list):
        raise InputError(f"{path}: field 'paper' must be an array")
    for i, p in enumerate(paper):
        get_field(p, "name", f"paper[{i}].", path, "string")
        for k, v in p.items():
            if k in METRICS + ("fuel_l_per_100km", "fuel_increase") and not _is_number(v):
                raise InputError(f"{path}: field 'paper[{i}].{k}' must be a number, got {v!r}")
    if res.study is None:
        res.study, res.study_dir, res.study_path = study, folder, path
        res.paper = paper
        mission = study.get("mission")
        res.paper_same_mission = isinstance(mission, dict) and mission.get("paper_mission") is True
    else:
        res.notes.append(f"note: several study folders given; the report describes {res.study_path}")


SHEV_TRAJECTORY_COLUMNS = ("time_s", "u", "battery_current_A", "soc", "temperature_C", "soc_next",
                           "temperature_next_C")


def _read_shev_solve(res, folder, path, s):
    for key in ("experiment", "fuel_g", "soc_final"):
        get_field(s, key, "", path)
    tpath = os.path.join(folder, "trajectory.csv")
    if not os.path.isfile(tpath):
        raise InputError(f"{tpath}: missing (summary.json needs its trajectory)")
    label = f"{s['experiment']}: {s['fuel_g']:.1f} g ({os.path.basename(os.path.normpath(folder))})"
    res.shev_runs.append((label, s, read_csv_columns(tpath, SHEV_TRAJECTORY_COLUMNS)))


def _read_solve(res, folder, path):
    s = load_json(path)
    if isinstance(s, dict) and s.get("model") == "shev":
        return _read_shev_solve(res, folder, path, s)
    check_summary(s, "", path)
    if "mission" in s:
        _set_mission(res, s["mission"], "mission.", path)
    tpath = os.path.join(folder, "trajectory.csv")
    if not os.path.isfile(tpath):
        raise InputError(f"{tpath}: missing (summary.json needs its trajectory)")
    key = _unique_key({x.key for x in res.strategies}, s["name"], folder)
    res.strategies.append(Strategy(key, s["name"], s, read_trajectory(tpath), folder, tpath))


def _read_sweep(res, folder, path):
    j, points = _load_with_entries(path, "points")
    for i, p in enumerate(points):
        check_summary(p, f"points[{i}].", path)
    if "mission" in j:
        _set_mission(res, j["mission"], "mission.", path)
    pareto = j.get("pareto", {})
    if not isinstance(pareto, dict):
        raise InputError(f"{path}: field 'pareto' must be an object")
    for m, idx in pareto.items():
        if not isinstance(idx, list):
            raise InputError(f"{path}: field 'pareto.{m}' must be an array of indices")
        for k, i in enumerate(idx):
            if not isinstance(i, int) or isinstance(i, bool) or not 0 <= i < len(points):
                raise InputError(f"{path}: field 'pareto.{m}[{k}]' must be an index into points (0..{len(points) - 1})")
    csv_fi = None
    cpath = os.path.join(folder, "sweep.csv")
    if os.path.isfile(cpath):
        cols = read_csv_columns(cpath, ("fuel_increase",))
        if len(cols["fuel_increase"]) == len(points):
            # Empty where undefined: the reference point uses no fuel.
            csv_fi = [float(x) if x else float("nan") for x in cols["fuel_increase"]]
    name = os.path.basename(os.path.normpath(folder))
    res.sweeps.append(Sweep(name, folder, path, points, pareto, _varying_penalties(points), csv_fi))


def _read_rules(res, folder, path):
    rules, strategies = _load_with_entries(path, "strategies")
    if rules.get("format") != "hevdp-controller-rules":
        raise InputError(f"{path}: field 'format' must be \"hevdp-controller-rules\"")
    for i, s in enumerate(strategies):
        get_field(s, "name", f"strategies[{i}].", path, "string")
        for table in ("gear_schedule", "engine_on"):
            t = get_field(s, table, f"strategies[{i}].", path, "object")
            for axis in ("x", "y"):
                a = get_field(t, axis, f"strategies[{i}].{table}.", path, "object")
                _increasing(_number_list(a, "edges", f"strategies[{i}].{table}.{axis}.", path, 2),
                            f"strategies[{i}].{table}.{axis}.edges", path)
            get_field(t, "value", f"strategies[{i}].{table}.", path, "array")
    if res.rules is None:
        res.rules, res.rules_path = rules, path
    else:
        res.notes.append(f"note: several rules folders given; fig_rules draws {res.rules_path}")


def read_folders(folders):
    """Reads and combines result folders; raises InputError on bad input."""
    res = Results()
    for folder in folders:
        if not os.path.exists(folder):
            raise InputError(f"{folder}: no such folder")
        if not os.path.isdir(folder):
            raise InputError(f"{folder}: not a folder")
        res.folders.append(folder)
        found = False
        for fname, reader in (("study.json", _read_study), ("summary.json", _read_solve), ("sweep.json", _read_sweep),
                              ("rules.json", _read_rules)):
            path = os.path.join(folder, fname)
            if os.path.isfile(path):
                reader(res, folder, path)
                found = True
                break
        if not found:
            raise InputError(f"{folder}: no recognizable hevdp result (expected study.json, summary.json, sweep.json "
                             "or rules.json)")
        _read_vehicle(res, folder)
    return res


# ---------------------------------------------------------------- derived data


def baseline_strategy(res):
    """The fuel-optimal strategy (all penalties zero), preferring one named fuel_optimal."""
    zero = [s for s in res.strategies if all(float(s.summary["penalties"][k]) == 0 for k in PENALTY_KEYS)]
    for s in zero:
        if s.name == "fuel_optimal":
            return s
    return zero[0] if zero else None


def fuel_increase(summary, base_summary):
    """NaN where undefined: a base that uses no fuel."""
    base = base_summary["fuel_g"]
    return summary["fuel_g"] / base - 1.0 if base > 0 else float("nan")


def sweep_fuel_increase(sweep, res=None):
    """Fuel increase of each point against the sweep's zero-penalty point, else the
    study's fuel-optimal strategy, else the values in sweep.csv. Returns (list, basis text)."""
    zero = [p for p in sweep.points if all(float(p["penalties"][k]) == 0 for k in PENALTY_KEYS)]
    if zero:
        base = zero[0]
        return [fuel_increase(p, base) for p in sweep.points], "the sweep's zero-penalty point"
    if res is not None:
        b = baseline_strategy(res)
        if b is not None:
            return [fuel_increase(p, b.summary) for p in sweep.points], f"strategy {b.key}"
    if sweep.csv_fuel_increase is not None:
        return list(sweep.csv_fuel_increase), "sweep.csv"
    return None, ""


def engine_on_steps(traj):
    """Boolean mask of the steps where the engine is on (the hybrid modes)."""
    return np.asarray(traj["engine_on"], dtype=bool)


def gear_data(traj):
    """Data of the gear figure: engine-on steps only. Returns dict of speed_kmh,
    engine_power_kW, gear, mode."""
    on = engine_on_steps(traj)
    power = traj["engine_speed_rad_s"] * traj["engine_torque_Nm"] / 1000.0
    return {
        "speed_kmh": traj["speed_kmh"][on],
        "engine_power_kW": power[on],
        "gear": traj["gear"][on],
        "mode": traj["mode"][on],
    }


def engine_points(traj):
    """Engine operating points (engine-on steps only): rpm, torque, mode."""
    on = engine_on_steps(traj)
    return {
        "speed_rpm": traj["engine_speed_rad_s"][on] * 60.0 / (2.0 * math.pi),
        "torque_Nm": traj["engine_torque_Nm"][on],
        "mode": traj["mode"][on],
    }
