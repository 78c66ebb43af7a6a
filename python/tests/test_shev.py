"""The series-hybrid model from Python (model='shev'): the CLI process's
files for the same request, read independently of the module, and the
module's errors for options of the other model."""
import csv
import json

import numpy as np
import pytest

import hevdp
from conftest import run_cli, without_timings

COARSE_SHEV = {"soc_grid": "0.4:0.004:0.8", "u_grid": "0:0.05:1", "backend": "cpu"}


def _csv_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {name: np.array([float(r[name]) for r in rows]) for name in rows[0]}


@pytest.mark.parametrize("experiment,extra", [
    ("base", {}),
    ("two-state", {"temperature_grid": "-10:2:20"}),
    # the initial state, window and environment in place of the data's
    ("two-state", {"temperature_grid": "-10:2:20", "soc_init": 0.55, "soc_final_max": 0.56,
                   "temperature_init": 0.0, "ambient_temperature": -5.0}),
])
def test_solve_equals_the_cli_process(tmp_path, experiment, extra):
    options = dict(COARSE_SHEV, **extra)
    args = [a for k, v in options.items() for a in ("--" + k.replace("_", "-"), v)]
    code, _, err = run_cli("solve", "-q", "--model", "shev", "--experiment", experiment, *args, "--out", tmp_path)
    assert code == 0, err
    result = hevdp.solve(model="shev", experiment=experiment, **options)
    cli = _csv_columns(tmp_path / "trajectory.csv")
    for name, column in cli.items():
        assert np.array_equal(result.trajectory[name], column), name  # bit for bit: shortest round-trip text
    assert without_timings(result.summary) == without_timings(json.loads((tmp_path / "summary.json").read_text()))
    assert result.summary["model"] == "shev" and result.summary["experiment"] == experiment
    assert result.summary["soc_initial"] == extra.get("soc_init", 0.6)
    assert result.summary["soc_final_window"] == [extra.get("soc_init", 0.6), extra.get("soc_final_max", 0.601)]
    assert result.summary["ambient_temperature_C"] == extra.get("ambient_temperature", 20.0)
    # The fuel is the sum of the steps' (the summary does not carry another number).
    assert result.summary["fuel_g"] == pytest.approx(float(np.sum(cli["fuel_g"])), rel=1e-12)


def test_p2_options_are_refused_for_shev():
    with pytest.raises(TypeError, match="alpha_grid"):
        hevdp.solve(model="shev", alpha_grid="0:0.5:2")


def test_a_cycle_is_named_or_given_as_objects():
    named = hevdp.solve(model="shev", cycle=["udds", "artemis_urban"], **COARSE_SHEV)
    given = hevdp.solve(model="shev", cycle=[hevdp.builtin_cycle("udds"), hevdp.builtin_cycle("artemis_urban")],
                        **COARSE_SHEV)
    assert named.summary["cycle"] == given.summary["cycle"] == "udds+artemis_urban"
    joined = hevdp.join_mission([hevdp.builtin_cycle("udds"), hevdp.builtin_cycle("artemis_urban")])
    assert len(named.trajectory["soc"]) == joined.duration_s  # 1 s steps
    for name in named.trajectory:
        assert np.array_equal(named.trajectory[name], given.trajectory[name]), name
    with pytest.raises(hevdp.InputError, match="one or the other"):
        hevdp.solve(model="shev", cycle="udds", mission="artemis", **COARSE_SHEV)


def test_conditions_outside_their_grids_name_the_keywords():
    with pytest.raises(hevdp.InputError, match=r"^soc_init 0.3 lies outside soc_grid 0.4:0.004:0.8$"):
        hevdp.solve(model="shev", soc_init=0.3, **COARSE_SHEV)
    with pytest.raises(hevdp.InputError, match=r"temperature_init: only the two-state experiment .* ambient_temperature"):
        hevdp.solve(model="shev", temperature_init=0.0, **COARSE_SHEV)
    with pytest.raises(hevdp.InputError, match=r"soc_final_max 0.55 lies below its low edge 0.6"):
        hevdp.solve(model="shev", soc_final_max=0.55, **COARSE_SHEV)
