"""The paper's four-strategy study from Python, and its soc figure.

    python examples/python/paper_study.py --out out/py_study CYCLE.csv...

With the three Artemis cycles (urban, rural road, motorway 130) this is the
paper's mission; without cycles, the built-in one. Prints Table 2's
analogue, saves the study folder (as `hevdp study --out`) and fig_soc.png.
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt

import hevdp


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("cycles", nargs="*", help="cycle CSVs or built-in cycle names, driven back to back (default: the paper's mission)")
    parser.add_argument("--out", required=True, type=pathlib.Path)
    parser.add_argument("--backend", default="auto")
    args = parser.parse_args()

    if args.cycles:
        mission = hevdp.join_mission([hevdp.builtin_cycle(c) if c in hevdp.builtin_cycles() else hevdp.load_cycle(c)
                                      for c in args.cycles])
    else:
        mission = hevdp.builtin_mission()
    print(f"{mission.name}: {mission.duration_s:.0f} s, {mission.distance_km:.2f} km")

    def progress(solve, done, total):
        if done == total:
            print(f"  {solve} solved")

    study = hevdp.study(cycle=mission, backend=args.backend, progress=progress)
    print(f"{'strategy':24} {'l/100km':>8} {'shifts/min':>10} {'starts/min':>10} {'reserve':>8}")
    for name, s in study.summary.items():
        print(f"{name:24} {s['fuel_l_per_100km']:8.3f} {s['gear_shifts_per_min']:10.2f} "
              f"{s['engine_starts_per_min']:10.2f} {s['torque_reserve_mean']:8.3f}")
    study.save(args.out)

    fig, ax = plt.subplots(figsize=(8, 3.5))
    for name, t in study.trajectories.items():
        ax.plot(t["time_s"], t["soc"], label=name, linewidth=0.9)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("battery soc")
    ax.set_title(f"State of charge on {mission.name}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out / "fig_soc.png", dpi=120)
    print(f"wrote {args.out}/ and {args.out / 'fig_soc.png'}")


if __name__ == "__main__":
    main()
