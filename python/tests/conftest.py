"""Shared set-up of the module's tests: the CLI built beside the module
(HEVDP_BINARY), the shared data (HEVDP_SHARED_DATA) and one cheap problem
that both solve: the first 200 s of Artemis Urban on coarse grids (coarse,
yet fine enough to stay feasible on so short a cycle)."""
import json
import os
import pathlib
import subprocess

import pytest

import hevdp

BINARY = os.environ["HEVDP_BINARY"]
SHARED_DATA = pathlib.Path(os.environ["HEVDP_SHARED_DATA"])
VEHICLES = pathlib.Path(__file__).parents[2] / "model" / "vehicles"
VEHICLE_FILE = VEHICLES / "p2-table1-em4hev.json"  # the default built-in vehicle
URBAN = SHARED_DATA / "cycles" / "artemis_urban.csv"
COARSE = {"soc_grid": "0.5:0.002:0.7", "alpha_grid": "0:0.25:2", "backend": "cpu"}


def cli_arguments(options):
    """The CLI's spelling of keyword options (as hevdp.commands does it)."""
    args = []
    for key, value in options.items():
        for v in value if isinstance(value, list) else [value]:
            args += ["--" + key.replace("_", "-"), str(v)]
    return args


def run_cli(*args):
    """(exit code, stdout, stderr) of the CLI."""
    p = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def without_timings(document):
    """A result document with every solve_seconds (the only run-dependent field) removed."""
    if isinstance(document, dict):
        return {k: without_timings(v) for k, v in document.items() if k != "solve_seconds"}
    if isinstance(document, list):
        return [without_timings(v) for v in document]
    return document


def read_json(path):
    return json.loads(pathlib.Path(path).read_text())


@pytest.fixture(scope="session")
def urban(tmp_path_factory):
    """The first 200 s of Artemis Urban as a CSV (header and 201 samples of the shared file)."""
    assert URBAN.is_file(), f"shared data missing: {URBAN}"
    path = tmp_path_factory.mktemp("cycles") / "urban_200s.csv"
    path.write_text("".join(URBAN.read_text().splitlines(keepends=True)[:202]))
    return path


@pytest.fixture(scope="session")
def full_urban():
    assert URBAN.is_file(), f"shared data missing: {URBAN}"
    return URBAN
