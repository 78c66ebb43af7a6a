"""Long solves release the GIL, report progress to a callback on the calling
thread, and stop cleanly on Ctrl-C."""
import os
import signal
import subprocess
import sys
import textwrap
import threading

import pytest

import hevdp
from conftest import COARSE


def test_progress_reaches_the_callback_on_the_calling_thread(urban):
    calls = []
    caller = threading.get_ident()

    def progress(solve, done, total):
        calls.append((solve, done, total, threading.get_ident()))

    hevdp.study(cycle=str(urban), progress=progress, **dict(COARSE, backend="reference"))
    assert {c[3] for c in calls} == {caller}
    solves = [c[0] for c in calls if c[1] == 0]
    assert solves == ["fuel_optimal", "gear_shift_penalty", "engine_start_penalty", "torque_reserve_penalty"]
    total = calls[0][2]
    assert total == len(hevdp.load_cycle(str(urban))) - 1  # one stage per step
    assert (calls[-1][1], calls[-1][2]) == (total, total)
    assert all(a[1] <= b[1] for a, b in zip(calls, calls[1:]) if a[0] == b[0])


def test_the_gil_is_released_while_solving(urban):
    ticks = 0
    solving = True

    def other_thread():
        nonlocal ticks
        while solving:
            ticks += 1
            threading.Event().wait(0.001)

    t = threading.Thread(target=other_thread)
    t.start()
    try:
        hevdp.solve(cycle=str(urban), **dict(COARSE, backend="reference"))
    finally:
        solving = False
        t.join()
    assert ticks > 20


def test_an_exception_in_the_callback_stops_the_solve(urban):
    class Enough(Exception):
        pass

    seen = []

    def progress(solve, done, total):
        seen.append(done)
        if done >= 10:
            raise Enough()

    with pytest.raises(Enough):
        hevdp.solve(cycle=str(urban), progress=progress, **dict(COARSE, backend="reference"))
    assert seen[-1] >= 10


CHILD = textwrap.dedent("""
    import sys, hevdp
    def progress(solve, done, total):
        if done == 1:
            print("started", flush=True)
    try:
        hevdp.solve(cycle=sys.argv[1], backend="reference", progress=progress)
        print("finished")
    except KeyboardInterrupt:
        print("interrupted")
""")


def test_ctrl_c_stops_a_solve_cleanly(full_urban):
    # The default grid on the reference backend runs for many seconds; Ctrl-C must end it at once.
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(full_urban)], stdout=subprocess.PIPE, text=True,
                             env=os.environ)
    assert child.stdout.readline().strip() == "started"
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=60)
    assert out.strip() == "interrupted" and child.returncode == 0
