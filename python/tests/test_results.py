"""Results as numpy arrays and dicts, and cycles from arrays; the expected
values are the problem's own definitions (the cycle's samples, the initial
soc, the gear count), not the module's output."""
import json
import pathlib

import numpy as np
import pytest

import hevdp
from conftest import COARSE, VEHICLE_FILE, VEHICLES


def test_trajectory_columns(urban):
    cycle = hevdp.load_cycle(str(urban))
    result = hevdp.solve(cycle=cycle, soc_init=0.55, **COARSE)
    t = result.trajectory
    n = len(cycle) - 1  # one row per 1 s step
    assert t["time_s"].dtype == np.float64 and np.array_equal(t["time_s"], np.arange(n))
    n_gears = len(json.loads(VEHICLE_FILE.read_text())["transmission"]["gear_ratios"])
    assert t["gear"].dtype == np.int64 and t["gear"].min() >= 1 and t["gear"].max() <= n_gears
    assert t["soc"][0] == 0.55
    assert set(t["mode"]) <= {"pure_electric", "pure_thermal", "power_split", "battery_charging", "braking",
                              "standstill"}
    # speeds are stage means of the cycle's samples
    expected = (cycle.speed_kmh[:-1] + cycle.speed_kmh[1:]) / 2
    assert np.allclose(t["speed_kmh"], expected, rtol=0, atol=1e-9)
    frame = result.to_pandas()
    assert list(frame.columns) == list(t) and len(frame) == n


def test_summary_is_a_plain_dict(urban):
    s = hevdp.solve(cycle=str(urban), **COARSE).summary
    assert isinstance(s, dict) and s["feasible"] is True and s["backend"] == "cpu"
    assert s["grid"]["soc_points"] == 101 and s["grid"]["alpha_points"] == 9  # (0.7 - 0.5) / 0.002 + 1, 2 / 0.25 + 1
    assert s["mission"]["name"] == "urban_200s"


def test_cycle_from_arrays_checks_and_resamples_as_a_csv(tmp_path):
    time_s = np.arange(0, 21, 2.0)
    speed = np.array([0, 4, 10, 20, 30, 30, 25, 20, 10, 4, 0], dtype=float)
    path = tmp_path / "two_second.csv"
    path.write_text("time_s,speed_kmh\n" + "".join(f"{t!r},{v!r}\n" for t, v in zip(time_s, speed)))
    from_csv = hevdp.load_cycle(str(path))
    from_arrays = hevdp.cycle_from_arrays("two_second", time_s, speed)
    assert len(from_arrays) == 21 and np.array_equal(from_arrays.speed_kmh, from_csv.speed_kmh)
    assert from_arrays.speed_kmh[1] == pytest.approx(2.0)  # halfway between 0 and 4 km/h
    with pytest.raises(hevdp.InputError, match=r'cycle "bad" sample 2: time 1 s does not increase'):
        hevdp.cycle_from_arrays("bad", [0, 1, 1], [0, 1, 2])


def test_nedc_and_missions():
    nedc = hevdp.nedc()
    assert nedc.duration_s == 1180 and nedc.distance_km == pytest.approx(11.0, abs=0.1)
    twice = hevdp.join_mission([nedc, nedc])
    assert twice.name == "NEDC+NEDC" or twice.name == nedc.name + "+" + nedc.name
    assert twice.duration_s == 2360 and [p["name"] for p in twice.phases] == [nedc.name, nedc.name]


def test_options_are_the_requests_fields_with_the_cli_defaults():
    # the defaults as the CLI states them in its help (README's usage), not as the module reports them
    solve = {o["name"]: o for o in hevdp.options("solve")}
    assert solve["soc_grid"]["default"] == "0.4:0.001:0.8" and solve["alpha_grid"]["default"] == "0:0.05:2"
    assert solve["backend"]["default"] == "auto" and solve["soc_init"]["default"] == 0.6
    assert solve["stored_policy"]["default"] is False and solve["brake_blending"]["default"] is True
    assert "out" not in solve and "quiet" not in solve
    assert {"vehicle", "cycle", "mission", "final_soc_penalty", "clip_infeasible", "gear_penalty"} <= set(solve)
    study = {o["name"]: o for o in hevdp.options("study")}
    # no fixed default: the factors stored for the vehicle solved
    assert study["study_gear_penalty"]["default"] is None and "gear_penalty" not in study
    shev = {o["name"]: o for o in hevdp.options("solve", model="shev")}
    assert shev["experiment"]["default"] == "base" and shev["temperature_grid"]["default"] is None
    assert "alpha_grid" not in shev


def test_backends_and_devices():
    assert hevdp.backends()[:2] == ["reference", "cpu"]
    assert ("opencl" in hevdp.backends()) == any(d["fp64"] for d in hevdp.devices())
    assert sorted(hevdp.builtin_vehicles()) == sorted(p.stem for p in VEHICLES.glob("p2-*.json"))
    assert hevdp.builtin_vehicle().name == json.loads(VEHICLE_FILE.read_text())["name"]


def test_builtin_cycles_and_missions():
    # durations from the committed samples (model/cycles/*.csv: one row per second)
    cycles = pathlib.Path(__file__).parents[2] / "model" / "cycles"
    urban_s = len((cycles / "artemis_urban.csv").read_text().splitlines()) - 2
    assert "artemis_urban" in hevdp.builtin_cycles() and "artemis" in hevdp.builtin_missions()
    assert hevdp.builtin_cycle("artemis_urban").duration_s == urban_s
    paper = hevdp.builtin_mission()
    assert [p["name"] for p in paper.phases] == ["artemis_urban", "artemis_rural_road", "artemis_motorway_130"]
    with pytest.raises(hevdp.InputError, match="artemis_urbn"):
        hevdp.builtin_cycle("artemis_urbn")
