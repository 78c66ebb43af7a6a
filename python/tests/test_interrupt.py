"""Ctrl-C stops a long solve within a second on every backend, mid-way
through its backward pass (the cpu backend's is one parallel region, the
OpenCL backend's runs in batches of stages), with nothing written.

Each solve runs in a child process, which is told SIGINT once its backward
pass has run for a while; it reports how far the pass had come and whether
its result folder exists. Nothing here skips: a machine without a usable
OpenCL device fails the opencl case, as the C++ OpenCL tests do."""
import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

# Long stages on a short cycle: 801 soc nodes x 10 memory states, 5005
# controls (alpha step 0.002), 40 million pairs a stage: 20-30 ms a stage on
# cpu and PoCL on two idle cores (each of Artemis Urban's 993 stages), a fifth
# of a second on the reference backend; the value arrays need about 160 MB.
# OpenCL stops within two stages (host/opencl_stage.cpp), so a machine loaded
# many times over still has room within the second.
FINE = {"soc_grid": "0.4:0.0005:0.8", "alpha_grid": "0:0.002:2"}

CHILD = textwrap.dedent("""
    import json, os, sys, time, hevdp
    backend, cycle, out = sys.argv[1:4]
    seen = {"done": 0, "total": 0}
    def progress(solve, done, total):
        if done == 0:
            print("started", flush=True)
        seen["done"], seen["total"] = done, total
    try:
        hevdp.solve(cycle=cycle, backend=backend, progress=progress, soc_grid=sys.argv[4],
                    alpha_grid=sys.argv[5]).save(out)
        print(json.dumps({"finished": True}), flush=True)
    except KeyboardInterrupt:
        print(json.dumps({"interrupted_at": time.monotonic(), "done": seen["done"], "total": seen["total"],
                          "out_exists": os.path.exists(out),
                          "left": sorted(os.listdir(os.path.dirname(out)))}), flush=True)
""")


@pytest.mark.parametrize("backend", ["cpu", "opencl", "reference"])
def test_ctrl_c_stops_a_fine_grid_solve_within_a_second(backend, full_urban, tmp_path):
    import json

    out = tmp_path / "result"
    child = subprocess.Popen(
        [sys.executable, "-c", CHILD, backend, str(full_urban), str(out), FINE["soc_grid"], FINE["alpha_grid"]],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=os.environ)
    try:
        assert child.stdout.readline().strip() == "started", child.stderr.read()
        # Into the backward pass: the cpu backend's single parallel region, a
        # reference stage, the OpenCL backend's first batch of stages.
        time.sleep(2.0)
        assert child.poll() is None, "the solve ended before it could be interrupted"
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        line = child.stdout.readline()
        report = json.loads(line) if line.strip() else {}
        child.wait(timeout=60)
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    assert "interrupted_at" in report, (line, child.stderr.read())
    # time.monotonic() is CLOCK_MONOTONIC, one clock for both processes.
    latency = report["interrupted_at"] - sent
    assert latency < 1.0, f"{backend}: KeyboardInterrupt {latency:.2f} s after SIGINT"
    assert report["done"] < report["total"] or report["total"] == 0  # mid-way, not at the end
    assert not report["out_exists"] and report["left"] == [], report
    assert child.returncode == 0


def test_ctrl_c_ends_the_cli_at_once_leaving_nothing(full_urban, tmp_path):
    # The CLI does not catch SIGINT: the default action ends it, before any file is written.
    from conftest import BINARY

    out = tmp_path / "result"
    child = subprocess.Popen([BINARY, "solve", "--backend", "cpu", "--cycle", str(full_urban), "--soc-grid",
                              FINE["soc_grid"], "--alpha-grid", FINE["alpha_grid"], "--out", str(out)],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        time.sleep(3.0)
        assert child.poll() is None, "the solve ended before it could be interrupted"
        child.send_signal(signal.SIGINT)
        child.wait(timeout=10)
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    assert child.returncode == -signal.SIGINT
    assert sorted(os.listdir(tmp_path)) == []
