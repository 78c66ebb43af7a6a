"""hevdp solve --export-dp read back with h5py (Debian's python3-h5py): the
grids against the command line and the cycle file, one stage's cost-to-go,
violation and policy against the solver's own arrays (dp_export_dump, bit for
bit), the attributes against summary.json, and the stored policy replayed
along trajectory.csv; a series-hybrid export's grids, stage inputs, terminal
rows and attributes. Run by ctest (dp_export_h5py) with HEVDP_BINARY,
DP_EXPORT_DUMP and HEVDP_SOURCE_DIR set; a missing h5py fails it."""
import csv
import json
import os
import subprocess
import tempfile
import unittest

import h5py
import numpy as np

HEVDP = os.environ["HEVDP_BINARY"]
DUMP = os.environ["DP_EXPORT_DUMP"]
SOURCE = os.environ["HEVDP_SOURCE_DIR"]
SOC_LO, SOC_STEP, SOC_HI = 0.4, 0.005, 0.8
ALPHA_STEP, ALPHA_HI = 0.1, 2.0
ARGS = ["--mission", "artemis_urban", "--soc-grid", "0.4:0.005:0.8", "--alpha-grid", "0:0.1:2",
        "--backend", "cpu", "--gear-penalty", "0.5", "--start-penalty", "1", "--stored-policy", "-q"]
STAGE = 400  # mid-cycle, where every state dimension matters


def nodes(lo, step, hi):
    n = int(np.floor((hi - lo) / step + 1e-9)) + 1
    return np.array([lo + i * step for i in range(n)])  # docs/dp_engine.md: node value lo + i step


class ExportReadBack(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="hevdp_dp_export_")
        d = cls.tmp.name
        cls.out = os.path.join(d, "out")
        cls.h5 = os.path.join(d, "dp.h5")
        subprocess.run([HEVDP, "solve", *ARGS, "--export-dp", cls.h5, "--out", cls.out], check=True)
        cls.raw_prefix = os.path.join(d, "stage")
        subprocess.run([DUMP, str(STAGE), cls.raw_prefix, "solve", *ARGS, "--out", os.path.join(d, "unused")], check=True)
        cls.f = h5py.File(cls.h5, "r")
        with open(os.path.join(cls.out, "summary.json")) as s:
            cls.summary = json.load(s)
        with open(os.path.join(cls.out, "vehicle.json")) as v:
            cls.n_gears = len(json.load(v)["transmission"]["gear_ratios"])
        with open(os.path.join(cls.out, "trajectory.csv")) as t:
            cls.rows = list(csv.DictReader(t))

    @classmethod
    def tearDownClass(cls):
        cls.f.close()
        cls.tmp.cleanup()

    def raw(self, name, dtype):
        return np.fromfile(f"{self.raw_prefix}.{name}", dtype=dtype)

    def test_grids(self):
        f = self.f
        self.assertTrue(np.array_equal(f["states/soc"][()], nodes(SOC_LO, SOC_STEP, SOC_HI)))
        self.assertTrue(np.array_equal(f["states/previous_gear"][()], np.arange(self.n_gears)))
        self.assertTrue(np.array_equal(f["states/previous_engine_on"][()], [0, 1]))
        self.assertTrue(np.array_equal(f["controls/alpha"][()], nodes(0.0, ALPHA_STEP, ALPHA_HI)))
        self.assertTrue(np.array_equal(f["controls/gear"][()], np.arange(self.n_gears)))
        self.assertEqual(f.attrs["state_dims"], "soc,previous_gear,previous_engine_on")
        self.assertEqual(f.attrs["control_dims"], "alpha,gear")
        self.assertEqual(f["states/soc"].attrs["kind"], "continuous")
        self.assertEqual(f["states/soc"].attrs["step"], SOC_STEP)
        self.assertEqual(f["states/soc"].attrs["edge_weight"], 1.0)

    def test_stage_inputs_from_the_cycle_file(self):
        data = np.loadtxt(os.path.join(SOURCE, "model/cycles/artemis_urban.csv"), delimiter=",", skiprows=1)
        v = data[:, 1] / 3.6
        speed = self.f["stage_inputs/speed_m_per_s"][()]
        accel = self.f["stage_inputs/acceleration_m_per_s2"][()]
        self.assertEqual(len(speed), len(v) - 1)
        np.testing.assert_allclose(speed, (v[:-1] + v[1:]) / 2, rtol=0, atol=1e-12)
        np.testing.assert_allclose(accel, v[1:] - v[:-1], rtol=0, atol=1e-12)

    def test_shapes_and_types(self):
        n = len(self.rows)
        states = (len(nodes(SOC_LO, SOC_STEP, SOC_HI)), self.n_gears, 2)
        self.assertEqual(self.f.attrs["n_stages"], n)
        self.assertEqual(self.f["cost_to_go"].shape, (n + 1, *states))
        self.assertEqual(self.f["violation"].shape, (n + 1, *states))
        self.assertEqual(self.f["policy"].shape, (n, *states))
        self.assertEqual(self.f["cost_to_go"].dtype, np.float64)
        n_controls = len(nodes(0.0, ALPHA_STEP, ALPHA_HI)) * self.n_gears
        self.assertLessEqual(n_controls, 256)
        self.assertEqual(self.f["policy"].dtype, np.uint8)  # the smallest type that holds the control count
        self.assertEqual(self.f["policy"].attrs["n_controls"], n_controls)
        for name in ("cost_to_go", "violation", "policy"):
            ds = self.f[name]
            self.assertIsNotNone(ds.chunks, name)
            self.assertEqual(ds.compression, "gzip", name)
            self.assertTrue(ds.shuffle, name)
            self.assertEqual(ds.attrs["dims"], "stage,soc,previous_gear,previous_engine_on")

    def test_one_stage_is_the_solvers_bits(self):
        for name, dtype in (("cost_to_go", "<f8"), ("violation", "<f8"), ("policy", "<u1")):
            stored = self.f[name][STAGE]
            self.assertEqual(stored.astype(dtype).tobytes(), self.raw(name, dtype).tobytes(), name)

    def test_terminal_rows(self):
        soc = self.f["states/soc"][()]
        # Charge-sustaining by default: the window is [soc_init, top of the grid].
        distance = np.maximum(0.6 - soc, soc - SOC_HI)
        np.testing.assert_allclose(self.f["violation"][-1], np.broadcast_to(distance[:, None, None],
                                                                            self.f["violation"].shape[1:]),
                                   rtol=0, atol=1e-9)
        self.assertTrue(np.all(self.f["cost_to_go"][-1] == 0))

    def test_attributes_name_the_run(self):
        a, s = self.f.attrs, self.summary
        self.assertEqual(a["format"], "hevdp-dp-export")
        self.assertEqual(a["hevdp_version"], s["hevdp"]["version"])
        self.assertEqual(a["hevdp_revision"], s["hevdp"]["revision"])
        self.assertEqual(a["vehicle"], "p2-table1-em4hev")
        self.assertEqual(a["mission"], s["mission"]["name"])
        self.assertEqual(json.loads(a["mission_json"]), s["mission"])
        self.assertEqual(a["gear_penalty_g"], 0.5)
        self.assertEqual(a["start_penalty_g"], 1.0)
        self.assertEqual(a["reserve_penalty_g"], 0.0)
        self.assertEqual(a["soc_grid"], s["grid"]["soc"])
        self.assertEqual(a["alpha_grid"], s["grid"]["alpha"])
        self.assertEqual(a["backend"], s["backend"])
        self.assertEqual(a["device"], s["device"])
        self.assertEqual(a["forward_pass"], "stored_policy")
        self.assertEqual(a["stage_inputs"], "speed_m_per_s,acceleration_m_per_s2")

    def test_policy_replays_the_trajectory(self):
        # The stored-policy forward pass takes the control of the nearest soc
        # node and the previous stage's gear and engine state; trajectory.csv
        # prints every double exactly (shortest round trip).
        policy = self.f["policy"][()]
        alphas = self.f["controls/alpha"][()]
        prev_gear, prev_engine = 0, 0  # --initial-gear 1, engine off
        for k, row in enumerate(self.rows):
            i = int(np.clip(np.floor((float(row["soc"]) - SOC_LO) / SOC_STEP + 0.5), 0, policy.shape[1] - 1))
            c = int(policy[k, i, prev_gear, prev_engine])
            self.assertEqual(float(row["alpha"]), alphas[c // self.n_gears], f"step {k}")
            self.assertEqual(int(row["gear"]), c % self.n_gears + 1, f"step {k}")
            prev_gear, prev_engine = int(row["gear"]) - 1, int(row["engine_on"])


class ShevExportReadBack(unittest.TestCase):
    """A series-hybrid export (two states, its initial state, final window and
    ambient given in place of the data's): grids, stage inputs, shapes,
    terminal rows and attributes against the command line, trajectory.csv
    and summary.json."""
    SOC = (0.4, 0.004, 0.8)
    TEMPERATURE = (-10.0, 2.0, 20.0)
    U = (0.0, 0.1, 1.0)
    ARGS = ["--model", "shev", "--experiment", "two-state", "--soc-grid", "0.4:0.004:0.8", "--temperature-grid",
            "-10:2:20", "--u-grid", "0:0.1:1", "--soc-init", "0.58", "--soc-final-max", "0.584",
            "--temperature-init", "-4", "--ambient-temperature", "5", "--backend", "cpu", "-q"]

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="hevdp_shev_export_")
        out, h5 = os.path.join(cls.tmp.name, "out"), os.path.join(cls.tmp.name, "dp.h5")
        subprocess.run([HEVDP, "solve", *cls.ARGS, "--export-dp", h5, "--out", out], check=True)
        cls.f = h5py.File(h5, "r")
        with open(os.path.join(out, "summary.json")) as s:
            cls.summary = json.load(s)
        with open(os.path.join(out, "trajectory.csv")) as t:
            cls.rows = list(csv.DictReader(t))

    @classmethod
    def tearDownClass(cls):
        cls.f.close()
        cls.tmp.cleanup()

    def test_grids_shapes_and_stage_inputs(self):
        f, n = self.f, len(self.rows)
        soc, temperature = nodes(*self.SOC), nodes(*self.TEMPERATURE)
        self.assertTrue(np.array_equal(f["states/soc"][()], soc))
        self.assertTrue(np.array_equal(f["states/battery_temperature_C"][()], temperature))
        self.assertTrue(np.array_equal(f["controls/u"][()], nodes(*self.U)))
        self.assertEqual(f.attrs["state_dims"], "soc,battery_temperature_C")
        # a step past the temperature grid's edges counts as a soc step (docs/shev.md)
        self.assertEqual(f["states/battery_temperature_C"].attrs["edge_weight"], self.SOC[1] / self.TEMPERATURE[1])
        self.assertEqual(f["states/soc"].attrs["edge_weight"], 1.0)
        self.assertEqual(f["cost_to_go"].shape, (n + 1, len(soc), len(temperature)))
        self.assertEqual(f["policy"].shape, (n, len(soc), len(temperature)))
        motor = f["stage_inputs/motor_electric_power_W"][()]
        self.assertTrue(np.array_equal(motor, [float(r["motor_power_W"]) for r in self.rows]))

    def test_terminal_rows_are_the_given_window(self):
        soc = self.f["states/soc"][()]
        distance = np.maximum(0.58 - soc, soc - 0.584)  # the window's signed distance, over every temperature
        np.testing.assert_allclose(self.f["violation"][-1], np.broadcast_to(distance[:, None],
                                                                            self.f["violation"].shape[1:]),
                                   rtol=0, atol=1e-9)
        self.assertTrue(np.all(self.f["cost_to_go"][-1] == 0))

    def test_attributes_name_the_run_and_its_conditions(self):
        a, s = self.f.attrs, self.summary
        self.assertEqual((a["model"], a["experiment"], a["mission"]), ("shev", "two-state", "wltp3"))
        self.assertEqual((a["soc_grid"], a["u_grid"], a["temperature_grid"]), ("0.4:0.004:0.8", "0:0.1:1", "-10:2:20"))
        self.assertEqual(a["current_limits"], 0)
        self.assertEqual((a["soc_init"], a["soc_final_min"], a["soc_final_max"]), (0.58, 0.58, 0.584))
        self.assertEqual((a["temperature_init_C"], a["ambient_temperature_C"]), (-4.0, 5.0))
        self.assertEqual([a["soc_final_min"], a["soc_final_max"]], s["soc_final_window"])
        self.assertEqual(a["ambient_temperature_C"], s["ambient_temperature_C"])
        self.assertEqual(a["soc_init"], float(self.rows[0]["soc"]))
        self.assertEqual(a["temperature_init_C"], float(self.rows[0]["temperature_C"]))


if __name__ == "__main__":
    unittest.main()
