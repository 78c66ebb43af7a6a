"""Target evaluation and markdown rendering of the report."""

import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

from hevdp_figures import report  # noqa: E402


class TargetTest(unittest.TestCase):
    def test_targets_as_hevdp_resolved_them(self):
        # study.json's resolved_target / tune.json's resolved_targets: hevdp
        # has read the syntax and added a relative offset to the fuel-optimal
        # run's value (0.692 + 0.075); the report only compares.
        ours = {"torque_reserve_mean": 0.718, "gear_shifts_per_min": 0.8}
        relative = {"text": "torque_reserve_mean>=fuel_optimal+0.075", "metric": "torque_reserve_mean",
                    "op": ">=", "value": 0.767}
        self.assertEqual(report.evaluate_target(relative, ours), ("torque_reserve_mean", ">=", 0.767, False))
        below = {"text": "gear_shifts_per_min<1", "metric": "gear_shifts_per_min", "op": "<", "value": 1}
        self.assertTrue(report.evaluate_target(below, ours)[3])
        self.assertFalse(report.evaluate_target(dict(below, value=0.5), ours)[3])
        self.assertIsNone(report.evaluate_target(None, ours))  # an older study.json without it
        self.assertIsNone(report.evaluate_target(dict(below, metric="fuel_g"), ours))
        self.assertIsNone(report.evaluate_target(dict(below, op="=="), ours))

    def test_html_has_tables_and_css(self):
        html = report.to_html("# T\n\n| a | b |\n|---|---|\n| 1 | 2 |\n\n![x](fig_soc.png)\n")
        self.assertIn("<table>", html)
        self.assertIn("<td>1</td>", html)
        self.assertIn('<img alt="x" src="fig_soc.png"', html)
        self.assertIn("<style>", html)


if __name__ == "__main__":
    unittest.main()
