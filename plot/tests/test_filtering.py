"""Mode and gear filtering of trajectories, and what the figures actually draw."""

import math
import os
import shutil
import sys
import tempfile
import unittest
from unittest import mock

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)

import synth  # noqa: E402
from hevdp_figures import figures as F  # noqa: E402
from hevdp_figures import results as R  # noqa: E402


class FilteringTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.study = synth.make_study(os.path.join(self.tmp, "study"))
        self.res = R.read_folders([self.study])
        self.rows = synth.trajectory_rows(seed=0, shift_every=7)

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_gear_data_has_only_engine_on_steps(self):
        t = self.res.strategies[0].trajectory
        d = R.gear_data(t)
        on_rows = [r for r in self.rows if r["engine_on"] == 1]
        self.assertGreater(len(on_rows), 10)
        self.assertLess(len(on_rows), len(self.rows))  # the synthetic trajectory has engine-off steps too
        self.assertEqual(len(d["gear"]), len(on_rows))
        self.assertEqual(set(d["mode"]), {"pure_thermal", "power_split", "battery_charging"})
        self.assertEqual(d["gear"].tolist(), [r["gear"] for r in on_rows])
        np.testing.assert_allclose(d["engine_power_kW"],
                                   [r["engine_speed_rad_s"] * r["engine_torque_Nm"] / 1000 for r in on_rows])
        np.testing.assert_allclose(d["speed_kmh"], [r["speed_kmh"] for r in on_rows])

    def test_engine_points_rpm_and_filter(self):
        t = self.res.strategies[0].trajectory
        p = R.engine_points(t)
        on_rows = [r for r in self.rows if r["engine_on"] == 1]
        np.testing.assert_allclose(p["speed_rpm"], [r["engine_speed_rad_s"] * 30 / math.pi for r in on_rows])
        self.assertNotIn("pure_electric", set(p["mode"]))
        self.assertNotIn("braking", set(p["mode"]))

    def _drawn_points(self, fn):
        """Runs a figure function with saving replaced; returns the scatter collections per axis."""
        captured = []

        def fake_save(fig, out_dir, stem):
            captured.append(fig)
            return [stem]

        with mock.patch.object(F, "_save", fake_save):
            fn(self.res, self.tmp)
        fig = captured[0]
        out = []
        for ax in fig.axes:
            if not ax.get_visible():
                continue
            out.append([c for c in ax.collections if (c.get_gid() or "").startswith("points-")])
        F.plt.close(fig)
        return out

    def test_gear_figure_draws_engine_on_steps_coloured_by_gear(self):
        panels = self._drawn_points(F.fig_gears)
        self.assertEqual(len(panels), len(self.res.strategies))
        for colls, s in zip(panels, self.res.strategies):
            on = s.trajectory["engine_on"]
            self.assertEqual(sum(len(c.get_offsets()) for c in colls), int(on.sum()))
            # one colour per gear present, each point's x is a vehicle speed of an engine-on step
            self.assertEqual(len(colls), len(set(s.trajectory["gear"][on].tolist())))
            xs = np.concatenate([c.get_offsets()[:, 0] for c in colls])
            self.assertEqual(sorted(xs.tolist()), sorted(s.trajectory["speed_kmh"][on].tolist()))

    def test_engine_map_figure_draws_engine_on_steps_by_mode(self):
        panels = self._drawn_points(F.fig_engine_map)
        for colls, s in zip(panels, self.res.strategies):
            on = s.trajectory["engine_on"]
            self.assertEqual(sum(len(c.get_offsets()) for c in colls), int(on.sum()))
            self.assertEqual(len(colls), len(set(s.trajectory["mode"][on].tolist())))

    def test_tradeoff_panels_match_varying_penalty(self):
        synth.make_sweep(os.path.join(self.tmp, "sg"), "gear")
        synth.make_sweep(os.path.join(self.tmp, "ss"), "start")
        res = R.read_folders([os.path.join(self.tmp, "sg"), os.path.join(self.tmp, "ss")])
        panels = F.tradeoff_panels(res)
        self.assertEqual([m for m, _ in panels], ["gear_shifts_per_min", "engine_starts_per_min"])
        self.assertEqual([sw.name for sw in panels[0][1]], ["sg"])
        fi, basis = R.sweep_fuel_increase(panels[0][1][0])
        np.testing.assert_allclose(fi, [0.0, 0.02, 0.04])
        self.assertIn("zero-penalty", basis)


class ChecksTest(unittest.TestCase):
    def test_findings_flag_inconsistent_steps(self):
        from hevdp_figures import checks
        from hevdp_figures.engine_map import EngineMap

        tmp = tempfile.mkdtemp()
        try:
            rows = synth.trajectory_rows()
            k = next(i for i, r in enumerate(rows) if r["mode"] == "pure_electric")
            rows[k]["engine_on"] = 1  # engine on in an engine-off mode
            folder = synth.make_solve(os.path.join(tmp, "solve"))
            synth.write_trajectory(os.path.join(folder, "trajectory.csv"), rows)
            res = R.read_folders([folder])
            emap = EngineMap.from_vehicle(res.vehicle)
            found = checks.strategy_findings(res.strategies[0], emap, (0.4, 0.8))
            self.assertTrue(any("1 engine-on steps in an engine-off mode" in f for f in found), found)
            # the synthetic torques exceed the 60 N m full load at 100 rad/s on some steps
            w = res.strategies[0].trajectory["engine_speed_rad_s"]
            T = res.strategies[0].trajectory["engine_torque_Nm"]
            on = res.strategies[0].trajectory["engine_on"]
            n_over = int(np.sum(on & (T > emap.torque_max(w) + 0.5)))
            self.assertGreater(n_over, 0)
            self.assertTrue(any(f"{n_over} engine operating points above the full-load curve" in f for f in found))
        finally:
            shutil.rmtree(tmp)


if __name__ == "__main__":
    unittest.main()
