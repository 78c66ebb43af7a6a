"""Engine fuel map: bilinear interpolation, BSFC and the optimal operating line.

The map in vehicle.json is engine.fuel_rate.fuel_rate_g_s[i][j] at speed
engine.fuel_rate.speed_rad_s[i] and torque engine.fuel_rate.torque_Nm[j]; the
full-load curve is engine.torque_max (speed_rad_s, torque_Nm), linearly
interpolated as the solver does.
"""

import math

import numpy as np

RAD_S_TO_RPM = 60.0 / (2.0 * math.pi)


class EngineMap:
    def __init__(self, speeds_rad_s, torques_Nm, fuel_rate_g_s, tmax_speed_rad_s, tmax_torque_Nm,
                 speed_min_rad_s=None, speed_max_rad_s=None):
        self.w = np.asarray(speeds_rad_s, dtype=float)
        self.t = np.asarray(torques_Nm, dtype=float)
        self.f = np.asarray(fuel_rate_g_s, dtype=float)  # shape (len(w), len(t))
        if self.f.shape != (len(self.w), len(self.t)):
            raise ValueError(f"fuel map shape {self.f.shape} does not match grids ({len(self.w)}, {len(self.t)})")
        self.tmax_w = np.asarray(tmax_speed_rad_s, dtype=float)
        self.tmax_t = np.asarray(tmax_torque_Nm, dtype=float)
        lo = self.w[0] if speed_min_rad_s is None else max(self.w[0], speed_min_rad_s)
        hi = self.w[-1] if speed_max_rad_s is None else min(self.w[-1], speed_max_rad_s)
        self.speed_lo, self.speed_hi = float(lo), float(hi)

    @classmethod
    def from_vehicle(cls, vehicle):
        e = vehicle["engine"]
        fr, tm = e["fuel_rate"], e["torque_max"]
        return cls(fr["speed_rad_s"], fr["torque_Nm"], fr["fuel_rate_g_s"], tm["speed_rad_s"], tm["torque_Nm"],
                   e.get("speed_min_rad_s"), e.get("speed_max_rad_s"))

    def torque_max(self, w):
        """Full-load torque at speed w (rad/s), capped by the map's torque range."""
        return np.minimum(np.interp(w, self.tmax_w, self.tmax_t), self.t[-1])

    def fuel_rate(self, w, T):
        """Bilinear interpolation of the fuel rate (g/s); NaN outside the map grid."""
        w = np.asarray(w, dtype=float)
        T = np.asarray(T, dtype=float)
        w, T = np.broadcast_arrays(w, T)
        i = np.clip(np.searchsorted(self.w, w, side="right") - 1, 0, len(self.w) - 2)
        j = np.clip(np.searchsorted(self.t, T, side="right") - 1, 0, len(self.t) - 2)
        a = (w - self.w[i]) / (self.w[i + 1] - self.w[i])
        b = (T - self.t[j]) / (self.t[j + 1] - self.t[j])
        f = self.f
        out = ((1 - a) * (1 - b) * f[i, j] + a * (1 - b) * f[i + 1, j]
               + (1 - a) * b * f[i, j + 1] + a * b * f[i + 1, j + 1])
        eps = 1e-9
        outside = (w < self.w[0] - eps) | (w > self.w[-1] + eps) | (T < self.t[0] - eps) | (T > self.t[-1] + eps)
        return np.where(outside, np.nan, out)

    def bsfc(self, w, T):
        """Brake-specific fuel consumption in g/kWh; NaN where the power is not positive."""
        w = np.asarray(w, dtype=float)
        T = np.asarray(T, dtype=float)
        p_kw = w * T / 1000.0
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(p_kw > 1e-9, self.fuel_rate(w, T) * 3600.0 / p_kw, np.nan)

    def max_power_W(self, n=2000):
        w = np.linspace(self.speed_lo, self.speed_hi, n)
        return float(np.max(w * self.torque_max(w)))

    def optimal_operating_line(self, powers_W=None, n_speed=1500, n_power=120):
        """For each engine power, the speed/torque on the map (speed in the engine's range,
        0 < torque <= full load) that minimises the fuel rate, by enumeration over
        n_speed speeds along the constant-power hyperbola.

        Returns a dict of arrays power_W, speed_rad_s, torque_Nm, fuel_rate_g_s
        (powers with no feasible point are left out)."""
        if powers_W is None:
            pmax = self.max_power_W()
            powers_W = np.linspace(0.01 * pmax, pmax, n_power)
        P = np.asarray(powers_W, dtype=float)
        w = np.linspace(self.speed_lo, self.speed_hi, n_speed)
        T = P[:, None] / w[None, :]
        feasible = (T <= self.torque_max(w)[None, :] + 1e-9) & (T >= self.t[0])
        fuel = np.where(feasible, self.fuel_rate(np.broadcast_to(w, T.shape), T), np.inf)
        fuel = np.where(np.isnan(fuel), np.inf, fuel)
        k = np.argmin(fuel, axis=1)
        rows = np.arange(len(P))
        best = fuel[rows, k]
        ok = np.isfinite(best)
        return {
            "power_W": P[ok],
            "speed_rad_s": w[k][ok],
            "torque_Nm": T[rows, k][ok],
            "fuel_rate_g_s": best[ok],
        }

    def contour_grid(self, n_speed=300, n_torque=200):
        """Fine grid (rpm, torque, bsfc) for contour plots; points above full load are NaN."""
        w = np.linspace(self.speed_lo, self.speed_hi, n_speed)
        T = np.linspace(max(self.t[0], 0.0), float(np.max(self.torque_max(w))), n_torque)
        W, TT = np.meshgrid(w, T)
        b = self.bsfc(W, TT)
        b = np.where(TT <= self.torque_max(W) + 1e-9, b, np.nan)
        return W * RAD_S_TO_RPM, TT, b
