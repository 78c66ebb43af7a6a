"""Writes model/vehicles/study_factors.json from `hevdp study --tune-penalties` folders.

    python3 scripts/store_study_factors.py OUT_JSON STUDY_DIR...

Each folder's study.json names its vehicle and holds the tuning of b)-d); the
factors are copied to the bit (Python's float repr reads back exactly).
"""
import json
import sys

STRATEGY_FACTOR = {"gear_shift_penalty": "gear", "engine_start_penalty": "start", "torque_reserve_penalty": "reserve"}


def factors(study_dir):
    with open(f"{study_dir}/study.json") as f:
        study = json.load(f)
    if "tuning" not in study:
        sys.exit(f"{study_dir}/study.json: no tuning (run hevdp study --tune-penalties)")
    tuned = {key: study["tuning"][name]["penalties"][key] for name, key in STRATEGY_FACTOR.items()}
    targets = {s["name"]: s["target"] for s in study["strategies"] if s["target"]}
    return study["vehicle"], study["mission"]["name"], dict(tuned, targets=targets)


def main(out_path, study_dirs):
    vehicles, missions = {}, set()
    for d in study_dirs:
        name, mission, entry = factors(d)
        vehicles[name] = entry
        missions.add(mission)
    doc = {
        "about": "penalty factors of the study's strategies b)-d) per built-in vehicle: what "
                 "`hevdp study --tune-penalties` finds at the default grid; written by scripts/tune-vehicles.sh",
        "mission": " / ".join(sorted(missions)),
        "vehicles": vehicles,
    }
    with open(out_path, "w") as f:
        json.dump(doc, f, indent=2)
        f.write("\n")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
