"""hevdp from Python: dynamic programming for the energy management of hybrid
electric vehicles under driveability constraints (docs/python.md).

    import hevdp
    r = hevdp.solve(cycle=[hevdp.load_cycle(p) for p in paths], backend="cpu")
    r.summary["fuel_l_per_100km"], r.trajectory["soc"]

solve, study, sweep and tune take the options of the CLI's commands of the
same name, with the same defaults (hevdp.options("solve") lists them).
"""
from ._hevdp import (
    Cycle,
    InputError,
    Vehicle,
    builtin_vehicle,
    builtin_vehicles,
    cycle_from_arrays,
    join_mission,
    load_cycle,
    load_vehicle,
    nedc,
)
from .commands import backends, devices, options, solve, study, sweep, tune
from .results import Result

__all__ = [
    "Cycle", "InputError", "Result", "Vehicle", "backends", "builtin_vehicle", "builtin_vehicles",
    "cycle_from_arrays", "devices", "join_mission", "load_cycle", "load_vehicle", "nedc", "options",
    "solve", "study", "sweep", "tune",
]
