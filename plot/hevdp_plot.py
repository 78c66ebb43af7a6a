#!/usr/bin/env python3
"""hevdp figures and report generator.

  hevdp_plot.py figures --from DIR [--from DIR ...] --out DIR
      fig_cycle, fig_engine_map, fig_soc, fig_gears, fig_tradeoff (.png and .svg),
      those the folders' data allows (solve/study folders: all but the trade-off;
      sweep folders: the trade-off).
  hevdp_plot.py report --from STUDY_DIR [--sweep SWEEP_DIR ...] --out DIR
      the figures, copies of the study's tables, report.md and report.html.

Outputs are written into a temporary folder beside --out and moved in place at
the end, so they appear completely or not at all. Bad input: a message naming the
file (and field or column) on stderr and exit status 2.
Needs Python 3 with matplotlib and markdown (Debian: /usr/bin/python3).
"""

import argparse
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from hevdp_figures import InputError  # noqa: E402

PROG = "hevdp_plot"


def _parser():
    p = argparse.ArgumentParser(prog=PROG, description="Figures and report from hevdp result folders.")
    sub = p.add_subparsers(dest="command", required=True, metavar="{figures,report}")
    f = sub.add_parser("figures", help="write fig_*.png/.svg from result folders")
    f.add_argument("--from", dest="sources", action="append", required=True, metavar="DIR",
                   help="result folder (solve, study or sweep); repeat to combine")
    f.add_argument("--out", required=True, metavar="DIR", help="output folder (created if missing)")
    r = sub.add_parser("report", help="write report.md/.html with figures and tables")
    r.add_argument("--from", dest="sources", action="append", required=True, metavar="STUDY_DIR",
                   help="study folder (repeat to add solve folders)")
    r.add_argument("--sweep", dest="sweeps", action="append", default=[], metavar="SWEEP_DIR",
                   help="sweep folder for the trade-off figure and table; repeatable")
    r.add_argument("--out", required=True, metavar="DIR", help="output folder (created if missing)")
    return p


def _run(args):
    # Imported here so that usage errors need no matplotlib.
    from hevdp_figures import figures, report, results
    from hevdp_figures.output import StagedOutput

    folders = list(args.sources) + list(getattr(args, "sweeps", []))
    res = results.read_folders(folders)
    for n in res.notes:
        print(n, file=sys.stderr)
    if args.command == "report" and res.study is None:
        raise InputError(f"{', '.join(args.sources)}: no study.json; report --from needs a study folder")
    if args.command == "report":
        for d in args.sweeps:
            if not os.path.isfile(os.path.join(d, "sweep.json")):
                raise InputError(f"{d}: --sweep folder has no sweep.json")
    with StagedOutput(args.out) as stage:
        if args.command == "figures":
            _paths, skipped = figures.make_all(res, stage.tmp)
        else:
            skipped = report.write_report(res, stage, res.notes)
        written = stage.commit()
    for p in written:
        print(f"wrote {p}")
    for s in skipped:
        print(f"skipped {s}")
    if args.command == "figures" and not any(p.endswith(".png") for p in written):
        print("no figure could be made from these folders", file=sys.stderr)
    return 0


def main(argv=None):
    args = _parser().parse_args(argv)
    try:
        return _run(args)
    except InputError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        where = f"{e.filename}: " if e.filename else ""
        print(f"{PROG}: error: {where}{e.strerror or e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
