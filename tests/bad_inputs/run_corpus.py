#!/usr/bin/env python3
"""Runs the bad-input corpus (cases.txt) against the built hevdp binary.

Each case is one line, `KIND | TEXT | ARGUMENTS`:
  refuse | SUBSTRING | ARGS     exit code 2, SUBSTRING in stderr, no output folder left
  same   | CLEAN ARGS | VARIANT ARGS   both exit 0 with byte-identical trajectory.csv
Placeholders in ARGS: {data} the shared cycles folder, {out} a fresh output folder,
{tmp} the case's scratch folder, {csv:TEXT} / {file:TEXT} a file holding TEXT
(Python escapes: \\n, \\r, \\x00, \\ufeff; braces as \\x7b, \\x7d), {vehicle:EDIT;EDIT} the built-in vehicle
with edits (path=JSON value, -path to delete, path+=JSON value to append).
A death by signal fails any case. A killed write is checked at the end: a
solve under a file-size limit leaves neither its folder nor a staging folder.
"""
import argparse
import json
import os
import re
import resource
import shlex
import subprocess
import sys
import tempfile

PLACEHOLDER = re.compile(r"\{(data|out|tmp|csv:[^}]*|file:[^}]*|vehicle:[^}]*)\}")


def edit_vehicle(base, edits):
    v = json.loads(json.dumps(base))
    for edit in filter(None, edits.split(";")):
        if edit.startswith("-"):
            *parents, last = edit[1:].split(".")
            node = v
            for p in parents:
                node = node[p]
            del node[last]
            continue
        append = "+=" in edit
        path, value = edit.split("+=" if append else "=", 1)
        *parents, last = path.split(".")
        node = v
        for p in parents:
            node = node[int(p)] if isinstance(node, list) else node[p]
        parsed = json.loads(value)
        if append:
            node[last].append(parsed)
        elif isinstance(node, list):
            node[int(last)] = parsed
        else:
            node[last] = parsed
    return v


class Case:
    def __init__(self, number, line, scratch, data, vehicle):
        self.number, self.line = number, line
        self.dir = os.path.join(scratch, f"case{number:03d}")
        os.makedirs(self.dir)
        self.data, self.vehicle = data, vehicle
        self.files = 0

    def expand(self, args, out):
        def one(m):
            key = m.group(1)
            if key == "data":
                return self.data
            if key == "out":
                return out
            if key == "tmp":
                return self.dir
            kind, _, text = key.partition(":")
            self.files += 1
            path = os.path.join(self.dir, f"input{self.files}" + {"csv": ".csv", "file": ".txt"}.get(kind, ".json"))
            if kind == "vehicle":
                content = json.dumps(edit_vehicle(self.vehicle, text)).encode()
            else:
                content = text.encode("latin-1", "backslashreplace").decode("unicode_escape").encode("utf-8")
            with open(path, "wb") as f:
                f.write(content)
            return path
        return [PLACEHOLDER.sub(one, word) for word in shlex.split(args)]


def run(hevdp, argv, limit_fsize=None):
    def limit():
        if limit_fsize is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit_fsize, limit_fsize))
    return subprocess.run([hevdp] + argv, capture_output=True, text=True, errors="replace", timeout=120,
                          preexec_fn=limit)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--hevdp", required=True)
    ap.add_argument("--cases", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--vehicle", required=True)
    a = ap.parse_args()
    with open(a.vehicle) as f:
        vehicle = json.load(f)
    failures, counts = [], {"refuse": 0, "same": 0, "crash": 0}
    with tempfile.TemporaryDirectory(prefix="hevdp_corpus_") as scratch:
        with open(a.cases) as f:
            lines = [l.rstrip("\n") for l in f if l.strip() and not l.lstrip().startswith("#")]
        for number, line in enumerate(lines, 1):
            kind, text, args = (part.strip() for part in line.split(" | ", 2))
            case = Case(number, line, scratch, a.data, vehicle)
            if kind == "refuse":
                out = os.path.join(case.dir, "out")
                r = run(a.hevdp, case.expand(args, out))
                problems = []
                if r.returncode < 0:
                    counts["crash"] += 1
                    problems.append(f"killed by signal {-r.returncode}")
                elif r.returncode != 2:
                    problems.append(f"exit {r.returncode}, expected 2")
                if text not in r.stderr:
                    problems.append(f"stderr lacks {text!r}")
                if os.path.exists(out):
                    problems.append("left an output folder")
                if problems:
                    failures.append(f"case {number}: {line}\n  " + "; ".join(problems) + f"\n  stderr: {r.stderr[-400:]}")
                else:
                    counts["refuse"] += 1
            elif kind == "same":
                trajectories = []
                for i, variant in enumerate((text, args)):
                    out = os.path.join(case.dir, f"out{i}")
                    r = run(a.hevdp, case.expand(variant, out))
                    if r.returncode != 0:
                        if r.returncode < 0:
                            counts["crash"] += 1
                        failures.append(f"case {number}: {line}\n  variant {i} exit {r.returncode}: {r.stderr[-400:]}")
                        break
                    with open(os.path.join(out, "trajectory.csv"), "rb") as f:
                        trajectories.append(f.read())
                else:
                    if trajectories[0] != trajectories[1]:
                        failures.append(f"case {number}: {line}\n  trajectories differ")
                    else:
                        counts["same"] += 1
            else:
                failures.append(f"case {number}: unknown kind {kind!r}")

        # A write killed by the file-size limit (SIGXFSZ, which hevdp ignores so
        # that the write fails instead) leaves nothing a rerun trips on.
        killed = os.path.join(scratch, "killed")
        os.makedirs(killed)
        out = os.path.join(killed, "out")
        cycle = os.path.join(scratch, "short.csv")
        with open(cycle, "w") as f:
            f.write("time_s,speed_kmh\n" + "".join(f"{t},{v}\n" for t, v in enumerate([0, 8, 16, 24, 24, 16, 8, 0])))
        argv = ["solve", "-q", "--backend", "cpu", "--cycle", cycle, "--out", out]
        r = run(a.hevdp, argv, limit_fsize=4096)
        left = sorted(os.listdir(killed))
        if r.returncode != 1 or left:
            failures.append(f"killed write: exit {r.returncode} (expected 1), left {left}: {r.stderr[-400:]}")
        r = run(a.hevdp, argv)
        if r.returncode != 0 or sorted(os.listdir(out)) != ["costate.csv", "summary.json", "trajectory.csv", "vehicle.json"]:
            failures.append(f"rerun after the killed write: exit {r.returncode}: {r.stderr[-400:]}")

    print(f"refused with exit 2: {counts['refuse']}; accepted variants equal to the clean file: {counts['same']}; "
          f"crashes: {counts['crash']}; failures: {len(failures)}")
    for f in failures:
        print(f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
