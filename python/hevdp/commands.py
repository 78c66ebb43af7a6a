"""solve, study, sweep and tune: the CLI's commands, with its options as
keyword arguments (soc_grid="0.4:0.002:0.8" for --soc-grid 0.4:0.002:0.8).

The options are parsed by the CLI's own definition (cli/command_line.cpp), so
their defaults, checks and error messages are the CLI's. Lists repeat an
option (target=[...], gear_penalty=[0, 1, 2] for a sweep); True sets a flag.
"""
import os

from . import _hevdp
from .results import Result

# CLI options that are not keyword options: Result.save writes the folder, and
# quiet is an argument of its own (True by default: a library prints nothing).
_NOT_FROM_PYTHON = {"out", "quiet"}


def options(command):
    """The options of `command` (solve, study, sweep or tune) as the CLI
    defines them: a list of dicts with name, default, description and flag."""
    return [o for o in _hevdp.command_options(command) if o["name"] not in _NOT_FROM_PYTHON]


def devices():
    """OpenCL devices (index as --device takes it, platform, name, fp64, ...)."""
    return _hevdp.opencl_devices()


def backends():
    """The backends that can run here: reference and cpu always, opencl when
    a device with double precision is present."""
    usable = ["reference", "cpu"]
    if any(d["fp64"] for d in devices()):
        usable.append("opencl")
    return usable


def _text(value):
    if isinstance(value, float):
        return repr(value)  # the shortest text that reads back as the same double
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if hasattr(value, "item"):  # numpy scalars
        return _text(value.item())
    return str(value)


def _arguments(command, kwargs):
    known = {o["name"] for o in options(command)}
    args = []
    for key, value in kwargs.items():
        name = key.replace("_", "-")
        if name in _NOT_FROM_PYTHON or name not in known:
            raise TypeError(f"{command}() got an unexpected option '{key}' (hevdp.options('{command}') lists them)")
        if value is None or value is False:
            continue
        if value is True:
            args.append("--" + name)
            continue
        values = value if isinstance(value, (list, tuple)) else [value]
        for v in values:
            args += ["--" + name, _text(v)]
    return args


def _is_path(x):
    return isinstance(x, (str, os.PathLike))


def _cycle_object(part):
    """A Cycle from a Cycle, a built-in cycle's name (which wins over a file of
    that name, as on the command line) or a CSV path."""
    if not _is_path(part):
        return part
    if isinstance(part, str) and part in _hevdp.builtin_cycles():
        return _hevdp.builtin_cycle(part)
    return _hevdp.load_cycle(_text(part))


def _inputs(vehicle, cycle):
    """(CLI arguments, vehicle object or None, list of cycles or None): names
    and paths go to --vehicle and --cycle, so that their checks and messages
    are the CLI's."""
    args = []
    if _is_path(vehicle):
        args += ["--vehicle", _text(vehicle)]
        vehicle = None
    cycles = None
    if cycle is not None:
        parts = list(cycle) if isinstance(cycle, (list, tuple)) else [cycle]
        if all(_is_path(p) for p in parts):
            for p in parts:
                args += ["--cycle", _text(p)]
        else:
            cycles = [_cycle_object(p) for p in parts]
    return args, vehicle, cycles


def _run(command, vehicle, cycle, progress, quiet, kwargs):
    args, vehicle, cycles = _inputs(vehicle, cycle)
    args += _arguments(command, kwargs)
    if quiet:
        args.append("--quiet")
    return Result(command, _hevdp.run_command(command, args, vehicle, cycles, progress))


def solve(vehicle=None, cycle=None, *, progress=None, quiet=True, **options):
    """One strategy, as `hevdp solve`. vehicle: a Vehicle, a built-in's name,
    a JSON path or None (the default built-in); cycle: a Cycle, a built-in
    cycle's name, a CSV path or a list of them driven back to back, or None
    (mission=NAME, by default the paper's Artemis mission, as on the command
    line). progress(solve, stages_done, stages_total) is
    called on this thread; quiet=False prints the CLI's notices and progress
    bar on stderr. Returns a Result (summary, trajectory)."""
    return _run("solve", vehicle, cycle, progress, quiet, options)


def study(vehicle=None, cycle=None, *, progress=None, quiet=True, **options):
    """The paper's four strategies, as `hevdp study` (tune_penalties=True to
    tune b-d first). Returns a Result (data: study.json, summary, trajectories)."""
    return _run("study", vehicle, cycle, progress, quiet, options)


def sweep(vehicle=None, cycle=None, *, progress=None, quiet=True, **options):
    """Every combination of gear_penalty, start_penalty and reserve_penalty
    (lists), as `hevdp sweep`. Returns a Result (data: sweep.json)."""
    return _run("sweep", vehicle, cycle, progress, quiet, options)


def tune(vehicle=None, cycle=None, *, progress=None, quiet=True, **options):
    """The smallest factors meeting target=[...], as `hevdp tune`. Returns a
    Result (data: tune.json)."""
    return _run("tune", vehicle, cycle, progress, quiet, options)
