"""Target evaluation and markdown rendering of the report."""

import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

from hevdp_figures import report  # noqa: E402


class TargetTest(unittest.TestCase):
    def test_relative_and_absolute_targets(self):
        base = {"torque_reserve_mean": 0.692, "gear_shifts_per_min": 20.0}
        ours = {"torque_reserve_mean": 0.718, "gear_shifts_per_min": 0.8}
        metric, op, value, met = report.evaluate_target("torque_reserve_mean>=fuel_optimal+0.075", ours, base)
        self.assertEqual((metric, op), ("torque_reserve_mean", ">="))
        self.assertAlmostEqual(value, 0.767)
        self.assertFalse(met)  # 71.8 % < 69.2 % + 7.5 points
        self.assertTrue(report.evaluate_target("gear_shifts_per_min<1", ours, base)[3])
        self.assertFalse(report.evaluate_target("gear_shifts_per_min<0.5", ours, base)[3])
        self.assertIsNone(report.evaluate_target("nonsense", ours, base))
        self.assertIsNone(report.evaluate_target("torque_reserve_mean>=fuel_optimal+0.1", ours, None))

    def test_html_has_tables_and_css(self):
        html = report.to_html("# T\n\n| a | b |\n|---|---|\n| 1 | 2 |\n\n![x](fig_soc.png)\n")
        self.assertIn("<table>", html)
        self.assertIn("<td>1</td>", html)
        self.assertIn('<img alt="x" src="fig_soc.png"', html)
        self.assertIn("<style>", html)


if __name__ == "__main__":
    unittest.main()
