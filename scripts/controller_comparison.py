#!/usr/bin/env python3
"""The table of docs/controllers.md from the folders scripts/compare-controllers.sh writes.

Fuel is compared with the DP optimum of the same mission and penalties. A run
whose final soc differs from the initial one by more than 0.01 is also given
with its fuel corrected by the strategy's ECMS factor s0 (g per unit soc, the
median DP costate on the training mission): fuel + s0 (soc_final - soc_initial)
subtracted, i.e. the fuel the soc difference is worth at the price the DP put
on soc. The cost (fuel + the driveability penalties the run paid, the DP's
objective) is compared with the DP's likewise: a controller can buy fuel with
starts or shifts, which the fuel alone does not show.
"""
import argparse
import datetime
import json
import os
import re
import sys

TRAINING = "artemis"
GOAL = {"rules": 0.10, "ecms": 0.05, "a-ecms": 0.05}
SOC_BAND = 0.01


def load(path):
    with open(path) as f:
        return json.load(f)


def table(args):
    rules = load(os.path.join(args.out, "rules", "rules.json"))
    s0 = {s["name"]: s["ecms"]["s0_g_per_soc"] for s in rules["strategies"]}
    rows = []
    misses = []
    costly = []
    for m in args.missions:
        dp = {s["name"]: s for s in load(os.path.join(args.out, "dp_" + m, "study.json"))["strategies"]}
        for s in args.strategies:
            d = dp[s]
            rows.append((m, s, "DP", d, None, None))
            for k in args.kinds:
                c = load(os.path.join(args.out, m, k, s, "summary.json"))
                dsoc = c["soc_final"] - c["soc_initial"]
                corrected = c["fuel_g"] - s0[s] * dsoc
                vs = (corrected if abs(dsoc) > SOC_BAND else c["fuel_g"]) / d["fuel_g"] - 1
                cost = c["total_cost_g"] - (s0[s] * dsoc if abs(dsoc) > SOC_BAND else 0)
                rows.append((m, s, k, c, corrected, (vs, cost / d["total_cost_g"] - 1)))
                if m != TRAINING and vs > GOAL[k]:
                    misses.append(f"{k} {s} on {m}: {100 * vs:+.1f} % (goal {100 * GOAL[k]:.0f} %)")
                if m != TRAINING and cost / d["total_cost_g"] - 1 > GOAL[k]:
                    costly.append(f"{k} {s} on {m}: {100 * (cost / d['total_cost_g'] - 1):+.1f} %")
    out = [
        "| mission | strategy | controller | fuel g | vs DP | final soc | fuel corrected g | vs DP, judged | "
        "cost g | cost vs DP, judged | shifts /min | starts /min | reserve % | soc range |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for m, s, k, c, corrected, vs in rows:
        seen = "" if m == TRAINING else " (unseen)"
        raw = "" if k == "DP" else f"{100 * (c['fuel_g'] / dpfuel(rows, m, s) - 1):+.1f} %"
        corr = "" if k == "DP" else (f"{corrected:.1f}" if abs(c["soc_final"] - c["soc_initial"]) > SOC_BAND else "-")
        judged = "" if k == "DP" else f"{100 * vs[0]:+.1f} %"
        cost_judged = "" if k == "DP" else f"{100 * vs[1]:+.1f} %"
        rng = soc_range(args.out, m, k, s)
        out.append(
            f"| {m}{seen} | {s} | {k} | {c['fuel_g']:.1f} | {raw} | {c['soc_final']:.4f} | {corr} | {judged} | "
            f"{c['total_cost_g']:.1f} | {cost_judged} | "
            f"{c['gear_shifts_per_min']:.2f} | {c['engine_starts_per_min']:.2f} | {100 * c['torque_reserve_mean']:.1f} | "
            f"{rng} |"
        )
    return "\n".join(out) + "\n", misses, costly, rules


def dpfuel(rows, m, s):
    for mm, ss, k, c, _, _ in rows:
        if mm == m and ss == s and k == "DP":
            return c["fuel_g"]
    raise KeyError((m, s))


def soc_range(out, m, k, s):
    path = os.path.join(out, m, k, s, "trajectory.csv") if k != "DP" else os.path.join(
        out, "dp_" + m, f"trajectory_{s}.csv")
    with open(path) as f:
        header = f.readline().strip().split(",")
        i = header.index("soc")
        socs = [float(line.split(",")[i]) for line in f if line.strip()]
    return f"{min(socs):.3f}-{max(socs):.3f}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--docs")
    ap.add_argument("--missions", nargs="+", required=True)
    ap.add_argument("--strategies", nargs="+", required=True)
    ap.add_argument("--kinds", nargs="+", required=True)
    args = ap.parse_args()
    text, misses, costly, rules = table(args)
    factors = ["| strategy | penalties (gear, start, reserve) g | s0 g/soc | s0 dimensionless | kp g/soc^2 | "
               "kinetic fraction | start amortized over s (DP median on-run s) |",
               "|---|---|---|---|---|---|---|"]
    for s in rules["strategies"]:
        p, e = s["penalties"], s["ecms"]
        factors.append(f"| {s['name']} | {p['gear']:.4g}, {p['start']:.4g}, {p['reserve']:.4g} | "
                       f"{e['s0_g_per_soc']:.1f} | {e['s0_dimensionless']:.3f} | {e['kp_g_per_soc2']:.0f} | "
                       f"{e['calibration']['kinetic_fraction']:.2f} | "
                       f"{e['start_amortization_s']:.4g} ({e['dp_engine_on_run_median_s']:.4g}) |")
    phases = rules["strategies"][0]["ecms"]["calibration"]["phases"]
    date = datetime.date.today().isoformat()
    body = (f"Measured {date} (scripts/compare-controllers.sh), default vehicle {rules['vehicle']['name']}, "
            "default grid, cpu backend. Fitted on the Artemis mission's four DP solutions (the ECMS kinds "
            f"calibrated on the mission and on each of its {phases} phases):\n\n"
            + "\n".join(factors) + "\n\n" + text + "\n"
            + ("Goals missed on unseen missions:\n\n" + "\n".join("- " + x for x in misses) + "\n" if misses
               else "Every goal is met on the unseen missions.\n")
            + ("\nCost (fuel + penalties, judged alike) above the DP's by more than the goal on unseen missions "
               "(not a goal of the issue; what the fuel does not show):\n\n"
               + "\n".join("- " + x for x in costly) + "\n" if costly else ""))
    print(body)
    if args.docs:
        with open(args.docs) as f:
            doc = f.read()
        begin = "<!-- controller-comparison: begin (scripts/compare-controllers.sh writes this part) -->"
        end = "<!-- controller-comparison: end -->"
        if begin not in doc or end not in doc:
            sys.exit(f"{args.docs}: the controller-comparison markers are missing")
        doc = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda _: begin + "\n\n" + body + "\n" + end, doc,
                     flags=re.S)
        with open(args.docs, "w") as f:
            f.write(doc)


if __name__ == "__main__":
    main()
