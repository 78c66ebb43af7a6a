"""The command line: figure files, report contents, bad input, all-or-nothing output."""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
PLOT_DIR = os.path.dirname(HERE)
SCRIPT = os.path.join(PLOT_DIR, "hevdp_plot.py")
sys.path.insert(0, PLOT_DIR)
sys.path.insert(0, HERE)

import synth  # noqa: E402

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
FIGS = ("fig_cycle", "fig_engine_map", "fig_soc", "fig_gears", "fig_tradeoff")


def run(*args):
    p = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True,
                       env=dict(os.environ, MPLBACKEND="Agg"))
    return p.returncode, p.stdout, p.stderr


class CliTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def p(self, *parts):
        return os.path.join(self.tmp, *parts)

    def assert_valid_figures(self, out, names):
        for n in names:
            png, svg = os.path.join(out, n + ".png"), os.path.join(out, n + ".svg")
            self.assertTrue(os.path.isfile(png), png)
            with open(png, "rb") as f:
                self.assertEqual(f.read(8), PNG_SIGNATURE, png)
            self.assertGreater(os.path.getsize(png), 5000, png)  # not an empty canvas
            root = ET.parse(svg).getroot()
            self.assertTrue(root.tag.endswith("svg"), svg)

    def assert_bad_input(self, args, *must_mention):
        rc, out, err = run(*args)
        self.assertEqual(rc, 2, err)
        self.assertNotIn("Traceback", err)
        for m in must_mention:
            self.assertIn(m, err)
        return err

    def no_temp_left(self, parent):
        return [n for n in os.listdir(parent) if ".tmp-" in n]

    # ------------------------------------------------------------ figures

    def test_figures_from_study_and_sweeps(self):
        study = synth.make_study(self.p("study"))
        sg = synth.make_sweep(self.p("sweep_gear"), "gear")
        ss = synth.make_sweep(self.p("sweep_start"), "start")
        out = self.p("figs")
        rc, stdout, err = run("figures", "--from", study, "--from", sg, "--from", ss, "--out", out)
        self.assertEqual(rc, 0, err)
        self.assert_valid_figures(out, FIGS)
        self.assertEqual(sorted(os.listdir(out)), sorted(f"{n}.{e}" for n in FIGS for e in ("png", "svg")))
        for n in FIGS:
            self.assertIn(os.path.join(out, n + ".png"), stdout)
        self.assertEqual(self.no_temp_left(self.tmp), [])

    def test_rules_folder_gives_fig_rules_over_the_dp_points(self):
        rules = synth.make_rules(self.p("rules"), ("fuel_optimal", "gear_shift_penalty"))
        study = synth.make_study(self.p("study"))
        out = self.p("figs")
        rc, stdout, err = run("figures", "--from", rules, "--from", study, "--out", out)
        self.assertEqual(rc, 0, err)
        self.assert_valid_figures(out, ("fig_rules",) + FIGS[:4])
        rc, stdout, err = run("figures", "--from", rules, "--out", self.p("alone"))
        self.assertEqual(rc, 0, err)
        self.assert_valid_figures(self.p("alone"), ("fig_rules",))

    def test_bad_rules_file_names_the_field(self):
        rules = synth.make_rules(self.p("rules"))
        path = os.path.join(rules, "rules.json")
        with open(path) as f:
            j = json.load(f)
        j["strategies"][0]["gear_schedule"]["x"]["edges"] = [0, 30, 20]
        with open(path, "w") as f:
            json.dump(j, f)
        self.assert_bad_input(("figures", "--from", rules, "--out", self.p("o")),
                              "strategies[0].gear_schedule.x.edges", "strictly increasing")

    def test_solve_folder_has_no_tradeoff_and_sweep_only_tradeoff(self):
        solve = synth.make_solve(self.p("solve"))
        rc, stdout, err = run("figures", "--from", solve, "--out", self.p("a"))
        self.assertEqual(rc, 0, err)
        self.assert_valid_figures(self.p("a"), FIGS[:4])
        self.assertFalse(os.path.exists(self.p("a", "fig_tradeoff.png")))
        self.assertIn("fig_tradeoff", stdout)  # reported as skipped
        sw = synth.make_sweep(self.p("sw"), "reserve")
        rc, stdout, err = run("figures", "--from", sw, "--out", self.p("b"))
        self.assertEqual(rc, 0, err)
        self.assertEqual(sorted(os.listdir(self.p("b"))), ["fig_tradeoff.png", "fig_tradeoff.svg"])

    # ------------------------------------------------------------ report

    def test_on_another_mission_the_papers_numbers_stand_apart(self):
        study = synth.make_study(self.p("study"), tuning=True, paper_mission=False)
        out = self.p("rep")
        rc, stdout, err = run("report", "--from", study, "--out", out)
        self.assertEqual(rc, 0, err)
        with open(os.path.join(out, "report.md"), encoding="utf-8") as f:
            md = f.read()
        self.assertIn("This mission is not the paper's", md)
        ours, apart = md.split("## The paper's results, on another mission")
        # ours: no paper column, no paper target judged against our numbers
        self.assertNotIn("(paper)", ours)
        self.assertNotIn("paper target", ours)
        self.assertNotIn("4.58 l/100km", ours)
        self.assertNotIn("42.8", ours)
        self.assertIn("| b) gear shift penalty | `gear_shifts_per_min<1`", ours)  # our own target, on this mission
        self.assertIn("met on this mission", ours)
        # the paper's: both tables, labelled as the Artemis mission's
        self.assertIn("| a) fuel-optimal | 4.58 l/100km |", apart)
        self.assertIn("| b) gear shift penalty | +1.6 % |", apart)
        self.assertIn("| a) fuel-optimal | 42.8 |", apart)
        self.assertIn("paper strategy (Artemis mission)", apart)

    def test_report_has_ours_and_papers_numbers(self):
        study = synth.make_study(self.p("study"), tuning=True)
        sg = synth.make_sweep(self.p("sweep_gear"), "gear", factors=(0.0, 0.1, 0.4))
        out = self.p("rep")
        rc, stdout, err = run("report", "--from", study, "--sweep", sg, "--out", out)
        self.assertEqual(rc, 0, err)
        with open(os.path.join(out, "report.md"), encoding="utf-8") as f:
            md = f.read()
        with open(os.path.join(out, "report.html"), encoding="utf-8") as f:
            html = f.read()
        with open(os.path.join(study, "study.json")) as f:
            st = json.load(f)
        a, b = st["strategies"]
        ours = b["fuel_g"] / a["fuel_g"] - 1  # 3.21 %
        self.assertIn(f"+{100 * ours:.1f} %", md)
        self.assertIn("+3.2 %", md)
        self.assertIn(f"{a['fuel_l_per_100km']:.2f} l/100km", md)  # ours, fuel-optimal
        self.assertIn("4.58 l/100km", md)  # the paper's
        self.assertIn("+1.6 %", md)  # the paper's b)
        # Table 3: our 50.0 % pure electric next to the paper's 42.8 % on the fuel-optimal row
        row = next(line for line in md.splitlines() if line.startswith("| a) fuel-optimal | 50.0 |"))
        self.assertIn("| 42.8 |", row)
        # penalties, mission, vehicle, backend, grid, tuning
        self.assertIn("| b) gear shift penalty | 0.3 | 0 | 0 |", md)
        self.assertIn(synth.MISSION["name"], md)
        self.assertIn("synthetic-p2", md)
        self.assertIn("cpu", md)
        self.assertIn("0.4:0.001:0.8", md)
        self.assertIn("hevdp 9.8.7 (revision `abc1234`)", md)
        self.assertNotIn("not the paper's", md)
        tuning_row = next(line for line in md.splitlines() if line.startswith("| b) gear shift penalty | gear_shifts"))
        self.assertIn("| gear 0.3 g | 7 |", tuning_row)
        self.assertIn("0.80 /min, met", tuning_row)  # 0.8 shifts/min against the target < 1
        self.assertIn("+3.2 % vs fuel-optimal", tuning_row)
        # sweep table: 2 % increase of the second point
        self.assertIn("| 0.1, 0, 0 |", md)
        self.assertIn("+2.0 %", md)
        # html: tables rendered, figures linked relatively and present
        self.assertIn("<table>", html)
        self.assertIn("<style>", html)
        for n in FIGS:
            self.assertIn(f'src="{n}.png"', html)
        self.assert_valid_figures(out, FIGS)
        for t in ("table_performance.md", "table_performance.csv", "table_mode_shares.md", "table_mode_shares.csv"):
            self.assertTrue(os.path.isfile(os.path.join(out, t)), t)

    def test_report_needs_a_study(self):
        solve = synth.make_solve(self.p("solve"))
        self.assert_bad_input(["report", "--from", solve, "--out", self.p("r")], "study")
        self.assertFalse(os.path.exists(self.p("r")))

    # ------------------------------------------------------------ bad input

    def test_malformed_json_names_the_file(self):
        study = synth.make_study(self.p("study"))
        path = os.path.join(study, "study.json")
        with open(path, "w") as f:
            f.write('{"strategies": [ {"name": "x", ')
        self.assert_bad_input(["figures", "--from", study, "--out", self.p("o")], path, "malformed JSON")
        self.assertFalse(os.path.exists(self.p("o")))
        self.assertEqual(self.no_temp_left(self.tmp), [])

    def test_missing_field_names_file_and_field(self):
        study = synth.make_study(self.p("study"))
        path = os.path.join(study, "study.json")
        with open(path) as f:
            st = json.load(f)
        del st["strategies"][1]["fuel_g"]
        synth.write_json(path, st)
        self.assert_bad_input(["report", "--from", study, "--out", self.p("o")], path, "strategies[1].fuel_g")

    def test_missing_column_names_file_and_column(self):
        solve = synth.make_solve(self.p("solve"))
        tpath = os.path.join(solve, "trajectory.csv")
        synth.write_trajectory(tpath, synth.trajectory_rows(), drop="soc")
        self.assert_bad_input(["figures", "--from", solve, "--out", self.p("o")], tpath, "'soc'")

    def test_non_numeric_value_names_line_and_column(self):
        solve = synth.make_solve(self.p("solve"))
        tpath = os.path.join(solve, "trajectory.csv")
        with open(tpath) as f:
            lines = f.readlines()
        header = lines[0].strip().split(",")
        cells = lines[5].strip().split(",")
        cells[header.index("engine_torque_Nm")] = "abc"
        lines[5] = ",".join(cells) + "\n"
        with open(tpath, "w") as f:
            f.writelines(lines)
        self.assert_bad_input(["figures", "--from", solve, "--out", self.p("o")], tpath, "line 6",
                              "engine_torque_Nm")

    def test_missing_folder_and_unrecognized_folder(self):
        self.assert_bad_input(["figures", "--from", self.p("nope"), "--out", self.p("o")], self.p("nope"))
        os.makedirs(self.p("empty"))
        self.assert_bad_input(["figures", "--from", self.p("empty"), "--out", self.p("o")], self.p("empty"),
                              "no recognizable")

    def test_bad_vehicle_map_names_field(self):
        solve = synth.make_solve(self.p("solve"))
        vpath = os.path.join(solve, "vehicle.json")
        with open(vpath) as f:
            v = json.load(f)
        v["engine"]["fuel_rate"]["fuel_rate_g_s"][2] = v["engine"]["fuel_rate"]["fuel_rate_g_s"][2][:-1]
        synth.write_json(vpath, v)
        self.assert_bad_input(["figures", "--from", solve, "--out", self.p("o")], vpath,
                              "engine.fuel_rate.fuel_rate_g_s[2]")

    def test_failure_leaves_existing_output_untouched(self):
        out = self.p("out")
        os.makedirs(out)
        with open(os.path.join(out, "fig_cycle.png"), "w") as f:
            f.write("old")
        good = synth.make_solve(self.p("good"))
        bad = synth.make_sweep(self.p("bad"), "gear")
        with open(os.path.join(bad, "sweep.json"), "w") as f:
            f.write("[1, 2")
        self.assert_bad_input(["figures", "--from", good, "--from", bad, "--out", out], "sweep.json")
        self.assertEqual(os.listdir(out), ["fig_cycle.png"])
        with open(os.path.join(out, "fig_cycle.png")) as f:
            self.assertEqual(f.read(), "old")
        self.assertEqual(self.no_temp_left(self.tmp), [])
        # a good run then replaces it and keeps unrelated files
        with open(os.path.join(out, "notes.txt"), "w") as f:
            f.write("keep")
        rc, _, err = run("figures", "--from", good, "--out", out)
        self.assertEqual(rc, 0, err)
        with open(os.path.join(out, "fig_cycle.png"), "rb") as f:
            self.assertEqual(f.read(8), PNG_SIGNATURE)
        self.assertTrue(os.path.isfile(os.path.join(out, "notes.txt")))

    def test_usage_error_exit_2(self):
        rc, _, err = run("figures", "--out", self.p("o"))
        self.assertEqual(rc, 2)
        self.assertIn("--from", err)


if __name__ == "__main__":
    unittest.main()
