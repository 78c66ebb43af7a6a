"""scripts/vehicle_comparison.py: the findings' numbers on hand-made trajectories."""

import importlib.util
import os
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
_spec = importlib.util.spec_from_file_location("vehicle_comparison",
                                               os.path.join(ROOT, "scripts", "vehicle_comparison.py"))
vc = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(vc)


def step(t, speed, gear, mode, soc=0.6, engine_rad_s=200.0):
    on = mode in ("pure_thermal", "power_split", "battery_charging")
    return {"time_s": str(t), "speed_kmh": str(speed), "gear": str(gear), "mode": mode,
            "engine_on": "1" if on else "0", "soc": str(soc), "engine_speed_rad_s": str(engine_rad_s if on else 0)}


class TestFindings(unittest.TestCase):
    def test_top_two_gears_counts_engine_on_steps_only(self):
        steps = ([step(0, 60, 3, "pure_thermal")] * 5 + [step(0, 60, 4, "power_split")] * 3
                 + [step(0, 60, 5, "battery_charging")] * 2 + [step(0, 10, 1, "pure_electric")] * 20)
        share, gears = vc.top_two_gears(steps)
        self.assertAlmostEqual(share, 8 / 10)  # 3rd and 4th of the 10 engine-on steps
        self.assertEqual(gears, [3, 4])
        self.assertEqual(vc.top_two_gears(steps, {"pure_thermal"}), (1.0, [3]))

    def test_phase_shares_count_braking_and_standstill_as_electric(self):
        study = {"mission": {"phases": [{"name": "u", "start_s": 0.0, "end_s": 4.0},
                                        {"name": "r", "start_s": 4.0, "end_s": 6.0}]}}
        steps = [step(0, 0, 1, "standstill"), step(1, 20, 1, "braking"), step(2, 30, 2, "pure_electric"),
                 step(3, 40, 2, "battery_charging", 0.61), step(4, 70, 4, "battery_charging"),
                 step(5, 80, 4, "pure_thermal", 0.62)]
        (u, su, soc_u), (r, sr, soc_r) = vc.phase_shares(study, steps)
        self.assertEqual((u, r), ("u", "r"))
        self.assertAlmostEqual(su["pure_electric"], 3 / 4)
        self.assertAlmostEqual(su["battery_charging"], 1 / 4)
        self.assertAlmostEqual(sr["battery_charging"], 1 / 2)
        self.assertAlmostEqual(sr["pure_thermal"], 1 / 2)
        self.assertEqual((soc_u, soc_r), (0.61, 0.62))

    def test_low_speed_engine_points_are_below_50_kmh_with_the_engine_on(self):
        steps = [step(0, 49.9, 2, "pure_thermal"), step(1, 50.0, 2, "pure_thermal"),
                 step(2, 20, 1, "pure_electric"), step(3, 30, 2, "power_split")]
        self.assertEqual(vc.low_speed_engine_on(steps), 2)
        self.assertEqual(vc.low_speed_engine_on(steps, {"pure_thermal"}), 1)

    def test_low_engine_speed_thermal_points_are_below_2000_rpm(self):
        # 2000 rpm = 209.44 rad/s
        steps = [step(0, 60, 3, "pure_thermal", engine_rad_s=209.0), step(1, 60, 3, "pure_thermal", engine_rad_s=210.0),
                 step(2, 60, 3, "power_split", engine_rad_s=150.0)]
        self.assertEqual(vc.low_engine_speed_thermal(steps), 1)

    def test_the_marked_section_alone_is_replaced(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "study.md")
            with open(path, "w") as f:
                f.write(f"before\n{vc.BEGIN}\nold tables\n{vc.END}\nafter\n")
            vc.replace_section(path, "new tables\n")
            with open(path) as f:
                self.assertEqual(f.read(), f"before\n{vc.BEGIN}\n\nnew tables\n\n{vc.END}\nafter\n")


if __name__ == "__main__":
    unittest.main()
