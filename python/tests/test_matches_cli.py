"""The module and the CLI give the same results for the same inputs: the
same bytes for trajectories and vehicles, the same JSON (timings aside)."""
import pathlib

import numpy as np

import hevdp
from conftest import COARSE, cli_arguments, read_json, run_cli, without_timings


def test_solve_writes_the_cli_trajectory_bytes(urban, tmp_path):
    options = dict(COARSE, gear_penalty=0.5, start_penalty=2.0)
    code, _, err = run_cli("solve", "-q", "--cycle", urban, *cli_arguments(options), "--out", tmp_path / "cli")
    assert code == 0, err
    result = hevdp.solve(cycle=str(urban), **options)
    cli = tmp_path / "cli"
    assert result.files["trajectory.csv"].encode() == (cli / "trajectory.csv").read_bytes()
    assert result.files["vehicle.json"].encode() == (cli / "vehicle.json").read_bytes()
    assert without_timings(result.summary) == without_timings(read_json(cli / "summary.json"))
    # save() writes the same folder
    result.save(tmp_path / "py")
    assert sorted(p.name for p in (tmp_path / "py").iterdir()) == sorted(p.name for p in cli.iterdir())
    assert (tmp_path / "py" / "trajectory.csv").read_bytes() == (cli / "trajectory.csv").read_bytes()


def test_a_cycle_object_solves_as_its_file(urban):
    from_file = hevdp.solve(cycle=str(urban), **COARSE)
    from_object = hevdp.solve(cycle=hevdp.load_cycle(str(urban)), **COARSE)
    assert from_object.files["trajectory.csv"] == from_file.files["trajectory.csv"]


def test_study_equals_the_cli_study_json(urban, tmp_path):
    code, _, err = run_cli("study", "-q", "--cycle", urban, *cli_arguments(COARSE), "--out", tmp_path / "cli")
    assert code == 0, err
    result = hevdp.study(cycle=urban, **COARSE)
    assert without_timings(result.data) == without_timings(read_json(tmp_path / "cli" / "study.json"))
    for name in result.summary:
        cli_file = (tmp_path / "cli" / f"trajectory_{name}.csv").read_bytes()
        assert result.files[f"trajectory_{name}.csv"].encode() == cli_file


def test_sweep_and_tune_equal_the_cli(urban, tmp_path):
    sweep_options = dict(COARSE, gear_penalty=[0, 1], start_penalty=[0, 3])
    code, _, err = run_cli("sweep", "-q", "--cycle", urban, *cli_arguments(sweep_options), "--out", tmp_path / "s")
    assert code == 0, err
    sweep = hevdp.sweep(cycle=urban, **sweep_options)
    assert without_timings(sweep.data) == without_timings(read_json(tmp_path / "s" / "sweep.json"))
    assert len(sweep.summary) == 4

    tune_options = dict(COARSE, target="gear_shifts_per_min<2")
    code, _, err = run_cli("tune", "-q", "--cycle", urban, *cli_arguments(tune_options), "--out", tmp_path / "t")
    assert code == 0, err
    tune = hevdp.tune(cycle=urban, **tune_options)
    assert without_timings(tune.data) == without_timings(read_json(tmp_path / "t" / "tune.json"))


def test_vehicle_export_equals_the_cli(tmp_path):
    code, _, err = run_cli("vehicle", "export", "--out", tmp_path / "cli")
    assert code == 0, err
    hevdp.builtin_vehicle().export(str(tmp_path / "py"))
    cli_files = sorted(p.relative_to(tmp_path / "cli") for p in (tmp_path / "cli").rglob("*") if p.is_file())
    py_files = sorted(p.relative_to(tmp_path / "py") for p in (tmp_path / "py").rglob("*") if p.is_file())
    assert py_files == cli_files and len(cli_files) > 2
    for f in cli_files:
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    # and a saved vehicle loads back to the same file
    loaded = hevdp.load_vehicle(str(tmp_path / "cli" / "vehicle.json"))
    assert loaded.to_json().encode() == (tmp_path / "cli" / "vehicle.json").read_bytes()


def test_mission_vehicle_and_constraint_options_equal_the_cli(tmp_path):
    # --mission, --vehicle NAME and the constraint handling's options reach
    # the module through the CLI's definition.
    common = dict(COARSE, mission="artemis_urban", vehicle="p2-table1-parametric", soc_init=0.62)
    for i, extra in enumerate([{"no_brake_blending": True}, {"final_soc_penalty": 50.0, "clip_infeasible": True}]):
        options = dict(common, **extra)
        flags = ["--" + k.replace("_", "-") for k, v in options.items() if v is True]
        cli = tmp_path / f"cli{i}"
        code, _, err = run_cli("solve", "-q", *cli_arguments({k: v for k, v in options.items() if v is not True}),
                               *flags, "--out", cli)
        assert code == 0, err
        result = hevdp.solve(**options)
        assert result.files["trajectory.csv"].encode() == (cli / "trajectory.csv").read_bytes(), extra
        assert result.files["vehicle.json"].encode() == (cli / "vehicle.json").read_bytes()
        assert result.summary["mission"]["name"] == "artemis_urban"
    by_name = hevdp.solve(cycle="artemis_urban", **{k: v for k, v in options.items() if k != "mission"})
    assert by_name.files["trajectory.csv"] == result.files["trajectory.csv"]
