"""Errors arrive as Python exceptions with the CLI's messages in Python's
words: where the CLI names a flag (--soc-grid) the module names the keyword
(soc_grid); a keyword the command does not take, or a value of the wrong
type, is a TypeError naming it; none crashes the interpreter."""
import re

import pytest

import hevdp
from conftest import COARSE, cli_arguments, run_cli


def cli_error(*args):
    code, _, err = run_cli(*args)
    assert code == 2, err
    return err.strip().splitlines()[0]


def test_a_malformed_cycle_raises_the_cli_message(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,speed_kmh\n0,0\n1,abc\n2,0\n")
    message = cli_error("solve", "-q", "--cycle", bad, "--out", tmp_path / "out")
    with pytest.raises(hevdp.InputError) as caught:
        hevdp.solve(cycle=str(bad))
    assert message == "hevdp: error: " + str(caught.value)
    assert 'line 3: malformed number "abc" in column speed_kmh' in message
    with pytest.raises(hevdp.InputError, match="malformed number"):
        hevdp.load_cycle(str(bad))


def test_a_missing_file_and_bad_options_raise_the_cli_messages(tmp_path):
    missing = tmp_path / "none.csv"
    message = cli_error("solve", "--cycle", missing, "--out", tmp_path / "out")
    with pytest.raises(hevdp.InputError, match="no such file") as caught:
        hevdp.solve(cycle=str(missing))
    what = f"{missing}: no such file, and no built-in cycle of that name"
    assert message == f"hevdp: error: --cycle {what} (`hevdp cycle list`)"
    assert str(caught.value) == f"cycle {what} (hevdp.builtin_cycles())"
    message = cli_error("solve", "--backend", "gpu", "--out", tmp_path / "out")
    with pytest.raises(hevdp.InputError) as caught:
        hevdp.solve(backend="gpu")
    assert message == "hevdp: error: --backend gpu: expected auto, opencl, cpu or reference"
    assert str(caught.value) == "backend gpu: expected auto, opencl, cpu or reference"
    message = cli_error("solve", "--soc-grid", "0.8:0.1:0.4", "--out", tmp_path / "out")
    with pytest.raises(hevdp.InputError) as caught:
        hevdp.solve(soc_grid="0.8:0.1:0.4")
    assert message == "hevdp: error: --soc-grid: HI must exceed LO (an empty grid), got '0.8:0.1:0.4'"
    assert str(caught.value) == "soc_grid: HI must exceed LO (an empty grid), got '0.8:0.1:0.4'"
    with pytest.raises(TypeError, match="soc_grd"):
        hevdp.solve(soc_grd="0.4:0.1:0.8")
    with pytest.raises(TypeError, match="soc_init: expected float"):
        hevdp.solve(soc_init="0.6")
    with pytest.raises(hevdp.InputError, match=r"^soc_init: 'nan' is not a number within \[0, 1\]$"):
        hevdp.solve(soc_init=float("nan"))
    # a grid as numbers is checked as its text is
    with pytest.raises(hevdp.InputError, match="^soc_grid: HI must exceed LO"):
        hevdp.solve(soc_grid=(0.8, 0.1, 0.4))


def test_an_unreachable_final_window_raises(urban, tmp_path):
    # From soc 0.41 to at least 0.79 in 15 s no strategy gets (tests/cli_test.cpp,
    # AnUnreachableFinalWindowIsBadInputThatSaysWhy): exit 2 there, InputError here.
    short = tmp_path / "short.csv"
    speeds = [0, 5, 12, 20, 28, 35, 40, 40, 40, 38, 30, 20, 10, 3, 0, 0]
    short.write_text("time_s,speed_kmh\n" + "".join(f"{t},{v}\n" for t, v in enumerate(speeds)))
    options = dict(COARSE, soc_grid="0.4:0.01:0.8", soc_init=0.41, soc_final_min=0.79)
    message = cli_error("solve", "-q", "--cycle", short, *cli_arguments(options), "--out", tmp_path / "out")
    with pytest.raises(hevdp.InputError, match=r"final soc window \[0.79, 0.8\]") as caught:
        hevdp.solve(cycle=str(short), **options)
    # the same text, each front end naming the fields its way
    assert "lower soc_final_min, raise soc_init or widen soc_grid" in str(caught.value)
    in_cli_words = str(caught.value)
    for keyword in ("soc_final_min", "soc_init", "soc_grid"):
        in_cli_words = in_cli_words.replace(keyword, "--" + keyword.replace("_", "-"))
    assert message == "hevdp: error: " + in_cli_words
    message = cli_error("solve", "-q", "--cycle", urban, *cli_arguments(COARSE), "--initial-gear", "9",
                        "--out", tmp_path / "gear")
    assert re.fullmatch(r"hevdp: error: --initial-gear 9: the vehicle has gears 1 to \d", message), message
    with pytest.raises(hevdp.InputError, match=r"^initial_gear 9: the vehicle has gears 1 to \d$"):
        hevdp.solve(cycle=str(urban), initial_gear=9, **COARSE)
    with pytest.raises(hevdp.InputError, match=r"^soc_init 0.3 lies outside soc_grid 0.5:0.002:0.7$"):
        hevdp.solve(cycle=str(urban), soc_init=0.3, **COARSE)
    with pytest.raises(hevdp.InputError, match=r"^target 'shifts<1': "):
        hevdp.tune(cycle=str(urban), target="shifts<1", **COARSE)
