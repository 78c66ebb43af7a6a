"""The study's comparison of the built-in vehicles with the paper (docs/study.md).

    python3 scripts/vehicle_comparison.py [--docs docs/study.md] STUDY_DIR...

Each STUDY_DIR is an `hevdp study` folder on the Artemis mission (one per
vehicle). Prints markdown: Tables 2 and 3 with the paper's values beside each
vehicle's, and each of the paper's qualitative findings checked with a number:
b) share of engine-on steps in the two most used gears, c) mode shares per
mission phase, d) engine-on steps below 50 km/h, and the fuel cost of each
target. With --docs, also replaces the part of that file between the
`<!-- vehicle-comparison -->` markers.
"""
import argparse
import csv
import datetime
import json
import os
import sys
from collections import Counter

BEGIN = "<!-- vehicle-comparison: begin (scripts/compare-vehicles.sh writes this part) -->"
END = "<!-- vehicle-comparison: end -->"
MODES = ["pure_electric", "pure_thermal", "power_split", "battery_charging"]
ENGINE_OFF_AS_ELECTRIC = {"braking", "standstill"}  # as in the summaries' mode shares
LOW_SPEED_KMH = 50.0
LOW_ENGINE_RPM = 2000.0  # the paper's d) text reads "the low-speed region of the map" (engine speed)
RAD_S_TO_RPM = 30.0 / 3.141592653589793


def load_study(folder):
    with open(os.path.join(folder, "study.json")) as f:
        study = json.load(f)
    for s in study["strategies"]:
        with open(os.path.join(folder, f"trajectory_{s['name']}.csv")) as f:
            s["steps"] = list(csv.DictReader(f))
    return study


def mode_of(step):
    return "pure_electric" if step["mode"] in ENGINE_OFF_AS_ELECTRIC else step["mode"]


def engine_on(step):
    return step["engine_on"] == "1"


def top_two_gears(steps, modes=None):
    """Share of the engine-on steps (of those in `modes`, if given) in the two most used gears, and those gears."""
    gears = Counter(int(s["gear"]) for s in steps if engine_on(s) and (modes is None or s["mode"] in modes))
    on = sum(gears.values())
    top = gears.most_common(2)
    return sum(n for _, n in top) / on if on else 0.0, sorted(g for g, _ in top)


def phase_shares(study, steps):
    """Per phase: the share of its steps in each mode, and the soc at its end."""
    out = []
    for p in study["mission"]["phases"]:
        inside = [s for s in steps if p["start_s"] <= float(s["time_s"]) < p["end_s"]]
        n = len(inside)
        shares = {m: sum(mode_of(s) == m for s in inside) / n for m in MODES}
        out.append((p["name"], shares, float(inside[-1]["soc"])))
    return out


def low_speed_engine_on(steps, modes=None):
    return sum(engine_on(s) and float(s["speed_kmh"]) < LOW_SPEED_KMH and (modes is None or s["mode"] in modes)
               for s in steps)


def low_engine_speed_thermal(steps):
    return sum(s["mode"] == "pure_thermal" and float(s["engine_speed_rad_s"]) * RAD_S_TO_RPM < LOW_ENGINE_RPM
               for s in steps)


def yes_no(condition):
    return "yes" if condition else "no"


def pct(x, digits=1):
    return f"{100 * x:.{digits}f}"


def increase(s, a):
    return s["fuel_g"] / a["fuel_g"] - 1


def header(names, first):
    cols = ["paper"] + names
    return f"| {first} | " + " | ".join(cols) + " |\n|---|" + "---|" * len(cols) + "\n"


def tables(studies):
    names = [s["vehicle"] for s in studies]
    paper = studies[0]["paper"]
    out = [f"Measured {datetime.date.today().isoformat()} (scripts/compare-vehicles.sh). "
           f"Cells: paper / {' / '.join(names)}.\n"]

    out.append("\n**Table 2: performance** (fuel: l/100km for a), the increase over a) for b)-d))\n\n")
    out.append("| strategy | penalty factor g | fuel economy | gear shifts /min | engine starts /min | torque reserve % |\n"
               "|---|---|---|---|---|---|\n")
    factor_key = [None, "gear", "start", "reserve"]
    for i, p in enumerate(paper):
        runs = [st["strategies"][i] for st in studies]
        a_runs = [st["strategies"][0] for st in studies]
        if i == 0:
            fuel = [f"{p['fuel_l_per_100km']:.2f}"] + [f"{r['fuel_l_per_100km']:.2f}" for r in runs]
            factor = " / ".join(["0"] * (len(runs) + 1))
        else:
            fuel = [f"{100 * p['fuel_increase']:+.1f} %"] + [f"{100 * increase(r, a):+.1f} %" for r, a in zip(runs, a_runs)]
            factor = " / ".join(["–"] + [f"{r['penalties'][factor_key[i]]:.4g}" for r in runs])  # not published
        shifts = [f"{p['gear_shifts_per_min']:g}"] + [f"{r['gear_shifts_per_min']:.2f}" for r in runs]
        starts = [f"{p['engine_starts_per_min']:g}"] + [f"{r['engine_starts_per_min']:.2f}" for r in runs]
        reserve = [pct(p["torque_reserve_mean"])] + [pct(r["torque_reserve_mean"]) for r in runs]
        out.append(f"| {p['label']} | {factor} | " + " | ".join(" / ".join(c) for c in (fuel, shifts, starts, reserve)) + " |\n")

    out.append("\n**Table 3: time share of each operating mode, %** (braking and standstill count as pure electric)\n\n")
    out.append("| strategy | pure electric | pure thermal | power split | battery charging |\n|---|---|---|---|---|\n")
    for i, p in enumerate(paper):
        cells = []
        for m in MODES:
            cells.append(" / ".join([pct(p["mode_shares"][m])] + [pct(st["strategies"][i]["mode_shares"][m]) for st in studies]))
        out.append(f"| {p['label']} | " + " | ".join(cells) + " |\n")

    out.append("\n**Findings**, each as a number for a) and the strategy it is about (paper: Fig. 2-4 and the text).\n\n")
    out.append("b) \"pure thermal points are now concentrated ... operated with the third and fourth gear\": share "
               "of the engine-on steps in the two most used gears, and of the pure thermal steps in theirs.\n\n")
    out.append("| vehicle | engine on: a) (gears) | b) (gears) | pure thermal: a) (gears) | b) (gears) | "
               "b) concentrates more: engine on, pure thermal |\n|---|---|---|---|---|---|\n")
    for st in studies:
        cells, shares = [], []
        for modes in (None, {"pure_thermal"}):
            for k in (0, 1):
                share, gears = top_two_gears(st["strategies"][k]["steps"], modes)
                cells.append(f"{pct(share)} % ({', '.join(map(str, gears))})")
                shares.append(share)
        out.append(f"| {st['vehicle']} | " + " | ".join(cells) +
                   f" | {yes_no(shares[1] > shares[0])}, {yes_no(shares[3] > shares[2])} |\n")

    out.append("\nc) \"a wider use of pure electric mode during the Urban phase ... uses the Rural Road phase to charge "
               "the battery\": mode shares per phase, % of the phase's steps (pure electric / charging), and the soc "
               "at the phase's end.\n\n")
    phases = [p["name"] for p in studies[0]["mission"]["phases"]]
    out.append("| vehicle | strategy | " + " | ".join(phases) + " | c) more electric in urban, more charging in rural |\n"
               "|---|---|" + "---|" * len(phases) + "---|\n")
    for st in studies:
        per = {k: phase_shares(st, st["strategies"][k]["steps"]) for k in (0, 2)}
        for k in (0, 2):
            cells = [f"{pct(sh['pure_electric'])} / {pct(sh['battery_charging'])} (soc {soc:.2f})" for _, sh, soc in per[k]]
            verdict = ""
            if k == 2:
                more_ev = per[2][0][1]["pure_electric"] > per[0][0][1]["pure_electric"]
                more_chg = per[2][1][1]["battery_charging"] > per[0][1][1]["battery_charging"]
                verdict = f"{'yes' if more_ev else 'no'}, {'yes' if more_chg else 'no'}"
            out.append(f"| {st['vehicle']} | {st['strategies'][k]['label']} | " + " | ".join(cells) + f" | {verdict} |\n")

    out.append(f"\nd) \"a large number of pure thermal points in the low-speed region of the map\": engine-on steps "
               f"below {LOW_SPEED_KMH:g} km/h vehicle speed (of which pure thermal), and pure thermal steps below "
               f"{LOW_ENGINE_RPM:g} rpm engine speed.\n\n")
    out.append(f"| vehicle | a) < {LOW_SPEED_KMH:g} km/h | d) < {LOW_SPEED_KMH:g} km/h | a) < {LOW_ENGINE_RPM:g} rpm | "
               f"d) < {LOW_ENGINE_RPM:g} rpm | d) adds: engine on, pure thermal, pure thermal < {LOW_ENGINE_RPM:g} rpm "
               "|\n|---|---|---|---|---|---|\n")
    for st in studies:
        n = {k: (low_speed_engine_on(st["strategies"][k]["steps"]),
                 low_speed_engine_on(st["strategies"][k]["steps"], {"pure_thermal"}),
                 low_engine_speed_thermal(st["strategies"][k]["steps"])) for k in (0, 3)}
        out.append(f"| {st['vehicle']} | {n[0][0]} ({n[0][1]}) | {n[3][0]} ({n[3][1]}) | {n[0][2]} | {n[3][2]} | "
                   + ", ".join(yes_no(n[3][i] > n[0][i]) for i in range(3)) + " |\n")

    out.append("\nFuel cost of each target (increase over a)):\n\n")
    out.append(header(names, "target"))
    for i in (1, 2, 3):
        target = studies[0]["strategies"][i]["target"] or studies[0]["strategies"][i]["label"]
        cells = [f"{100 * paper[i]['fuel_increase']:+.1f} %"] + [
            f"{100 * increase(st['strategies'][i], st['strategies'][0]):+.2f} %" for st in studies]
        out.append(f"| {studies[0]['strategies'][i]['label']}: `{target}` | " + " | ".join(cells) + " |\n")
    return "".join(out)


def replace_section(path, text):
    with open(path) as f:
        doc = f.read()
    if BEGIN not in doc or END not in doc:
        sys.exit(f"{path}: no {BEGIN} ... {END} markers")
    head, rest = doc.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    with open(path, "w") as f:
        f.write(head + BEGIN + "\n\n" + text + "\n" + END + tail)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--docs", help="markdown file whose marked section is replaced")
    ap.add_argument("studies", nargs="+")
    args = ap.parse_args()
    studies = [load_study(d) for d in args.studies]
    text = tables(studies)
    sys.stdout.write(text)
    if args.docs:
        replace_section(args.docs, text)


if __name__ == "__main__":
    main()
