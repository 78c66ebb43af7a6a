"""Optimal operating line against brute-force enumeration."""

import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from hevdp_figures.engine_map import EngineMap  # noqa: E402


def bilinear_ref(ws, ts, f, w, t):
    """Independent scalar bilinear interpolation (pure Python)."""
    i = max(0, min(len(ws) - 2, max(k for k in range(len(ws)) if ws[k] <= w)))
    j = max(0, min(len(ts) - 2, max(k for k in range(len(ts)) if ts[k] <= t)))
    a = (w - ws[i]) / (ws[i + 1] - ws[i])
    b = (t - ts[j]) / (ts[j + 1] - ts[j])
    return ((1 - a) * (1 - b) * f[i][j] + a * (1 - b) * f[i + 1][j] + (1 - a) * b * f[i][j + 1]
            + a * b * f[i + 1][j + 1])


def tmax_ref(tw, tt, w):
    return float(np.interp(w, tw, tt))


def brute_force(ws, ts, f, tw, tt, power, n=4001):
    """Minimum fuel rate at `power` by enumerating speeds on a fine grid (independent code)."""
    best = (math.inf, None, None)
    for k in range(n):
        w = ws[0] + (ws[-1] - ws[0]) * k / (n - 1)
        t = power / w
        if t < ts[0] or t > min(tmax_ref(tw, tt, w), ts[-1]):
            continue
        fr = bilinear_ref(ws, ts, f, w, t)
        if fr < best[0]:
            best = (fr, w, t)
    return best


class TestOptimalOperatingLine(unittest.TestCase):
    def test_analytic_minimum_on_a_grid_speed(self):
        # f = c0 + c1*w*T + c2*|w - w0| is reproduced exactly by bilinear interpolation
        # (w*T is bilinear, |w - w0| has its kink on a grid node), and along w*T = P it is
        # smallest at w = w0 whenever P/w0 is below full load.
        ws = [100.0, 200.0, 300.0, 400.0, 500.0]
        ts = [0.0, 25.0, 50.0, 75.0, 100.0]
        w0 = 300.0
        f = [[0.1 + 1e-4 * w * t + 2e-3 * abs(w - w0) for t in ts] for w in ws]
        m = EngineMap(ws, ts, f, [100.0, 500.0], [100.0, 100.0])
        powers = np.linspace(2000.0, 28000.0, 14)  # P/w0 <= 93 Nm < 100 Nm
        ool = m.optimal_operating_line(powers, n_speed=801)  # speed step 0.5 rad/s
        self.assertEqual(len(ool["power_W"]), len(powers))
        np.testing.assert_allclose(ool["speed_rad_s"], w0, atol=0.5)
        np.testing.assert_allclose(ool["fuel_rate_g_s"], 0.1 + 1e-4 * powers, rtol=1e-9)
        np.testing.assert_allclose(ool["torque_Nm"], powers / w0, rtol=1e-3)

    def test_matches_brute_force_on_irregular_map(self):
        rng = np.random.RandomState(7)
        ws = [100.0, 160.0, 250.0, 330.0, 420.0, 520.0, 600.0]
        ts = [0.0, 15.0, 35.0, 50.0, 70.0, 85.0]
        # increasing in torque (positive increments), otherwise irregular
        f = []
        for w in ws:
            row, acc = [], 0.05 + 1e-4 * w + 0.02 * rng.rand()
            for j in range(len(ts)):
                if j:
                    acc += (ts[j] - ts[j - 1]) * w * (2.2e-5 + 1.5e-5 * rng.rand())
                row.append(acc)
            f.append(row)
        tw, tt = [100.0, 250.0, 450.0, 600.0], [55.0, 85.0, 85.0, 78.0]
        m = EngineMap(ws, ts, f, tw, tt)
        powers = [3000.0, 8000.0, 15000.0, 22000.0, 30000.0, 38000.0, 45000.0]
        ool = m.optimal_operating_line(powers, n_speed=3001)
        self.assertEqual(list(ool["power_W"]), powers)
        for p, w, t, fr in zip(powers, ool["speed_rad_s"], ool["torque_Nm"], ool["fuel_rate_g_s"]):
            bf, bw, _bt = brute_force(ws, ts, f, tw, tt, p)
            self.assertIsNotNone(bw, p)
            # the returned point is feasible, on the power hyperbola, with the map's fuel rate
            self.assertAlmostEqual(w * t, p, delta=1e-6 * p)
            self.assertLessEqual(t, tmax_ref(tw, tt, w) + 1e-6)
            self.assertAlmostEqual(fr, bilinear_ref(ws, ts, f, w, t), places=9)
            # and as good as the brute-force minimum (to the enumeration resolution)
            self.assertLessEqual(fr, bf + 1e-4 * bf, f"P={p}: OOL {fr} worse than brute force {bf} at w={bw}")
            self.assertGreaterEqual(fr, bf - 1e-4 * bf, f"P={p}: OOL {fr} better than brute force {bf}?")

    def test_infeasible_power_is_left_out(self):
        ws, ts = [100.0, 600.0], [0.0, 100.0]
        f = [[0.1, 1.0], [0.5, 3.0]]
        m = EngineMap(ws, ts, f, [100.0, 600.0], [50.0, 50.0])  # max power 30 kW
        ool = m.optimal_operating_line([10000.0, 40000.0])
        self.assertEqual(list(ool["power_W"]), [10000.0])

    def test_interpolation_bsfc_and_contour_mask(self):
        ws, ts = [100.0, 200.0], [0.0, 50.0, 100.0]
        f = [[0.1, 0.5, 1.0], [0.2, 0.9, 2.0]]
        m = EngineMap(ws, ts, f, [100.0, 200.0], [60.0, 90.0])
        self.assertAlmostEqual(float(m.fuel_rate(150.0, 25.0)), bilinear_ref(ws, ts, f, 150.0, 25.0))
        self.assertAlmostEqual(float(m.fuel_rate(200.0, 100.0)), 2.0)
        self.assertTrue(math.isnan(float(m.fuel_rate(250.0, 10.0))))
        # 0.9 g/s at 200 rad/s, 50 N m = 10 kW -> 324 g/kWh
        self.assertAlmostEqual(float(m.bsfc(200.0, 50.0)), 0.9 * 3600 / 10.0)
        rpm, T, b = m.contour_grid(40, 30)
        above = T > np.interp(rpm / (60 / (2 * math.pi)), [100.0, 200.0], [60.0, 90.0]) + 1e-6
        self.assertTrue(np.all(np.isnan(b[above])))
        self.assertTrue(np.any(np.isfinite(b[~above])))


if __name__ == "__main__":
    unittest.main()


class TestBsfcLevels(unittest.TestCase):
    def test_contours_start_just_above_the_vehicles_own_minimum(self):
        from hevdp_figures.figures import bsfc_levels
        # 212 * 1.02 = 216.2 -> 220; 236.5 * 1.02 = 241.2 -> 245 (hand calculation).
        self.assertEqual(bsfc_levels(212.0)[0], 220.0)
        self.assertEqual(bsfc_levels(236.5)[0], 245.0)
        for lo in (212.0, 236.5, 480.0):
            levels = bsfc_levels(lo)
            self.assertEqual(levels, sorted(set(levels)))
            self.assertTrue(all(lv > lo and lv % 5 == 0 for lv in levels))
            self.assertGreaterEqual(levels[-1], 4 * lo)
