"""Colours, labels and matplotlib settings shared by the figures."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

MODE_ORDER = ("pure_electric", "pure_thermal", "power_split", "battery_charging", "braking", "standstill")
MODE_COLORS = {
    "pure_electric": "#2ca02c",
    "pure_thermal": "#d62728",
    "power_split": "#1f77b4",
    "battery_charging": "#9467bd",
    "braking": "#7f7f7f",
    "standstill": "#bcbd22",
}
MODE_LABELS = {
    "pure_electric": "pure electric",
    "pure_thermal": "pure thermal",
    "power_split": "power split",
    "battery_charging": "battery charging",
    "braking": "braking",
    "standstill": "standstill",
}
_EXTRA_MODE_COLORS = ("#17becf", "#e377c2", "#8c564b", "#ff7f0e")

STRATEGY_COLORS = {
    "fuel_optimal": "#000000",
    "gear_shift_penalty": "#1f77b4",
    "engine_start_penalty": "#ff7f0e",
    "torque_reserve_penalty": "#2ca02c",
}
_EXTRA_STRATEGY_COLORS = ("#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf")

GEAR_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f")

PAPER_COLOR = "#e6550d"
TARGET_COLOR = "#636363"


def apply_rc():
    plt.rcParams.update({
        "font.size": 11,
        "axes.titlesize": 12,
        "axes.labelsize": 11,
        "legend.fontsize": 10,
        "xtick.labelsize": 10,
        "ytick.labelsize": 10,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "figure.dpi": 100,
        "savefig.dpi": 150,
        "svg.fonttype": "none",
        "svg.hashsalt": "hevdp",
    })


def mode_color(mode):
    if mode in MODE_COLORS:
        return MODE_COLORS[mode]
    return _EXTRA_MODE_COLORS[sum(map(ord, mode)) % len(_EXTRA_MODE_COLORS)]


def mode_label(mode):
    return MODE_LABELS.get(mode, mode.replace("_", " "))


def ordered_modes(modes):
    present = set(modes)
    known = [m for m in MODE_ORDER if m in present]
    return known + sorted(present - set(MODE_ORDER))


def gear_color(gear):
    return GEAR_COLORS[(int(gear) - 1) % len(GEAR_COLORS)]


def strategy_colors(keys_and_names):
    """{key: colour} for a list of (key, name): known names keep their colour,
    the others (and repeats) take the next free one."""
    out, used, extra = {}, set(), list(_EXTRA_STRATEGY_COLORS)
    for key, name in keys_and_names:
        c = STRATEGY_COLORS.get(name)
        if c is None or c in used:
            c = next((x for x in extra if x not in used), None) or "#444444"
        used.add(c)
        out[key] = c
    return out


def pretty(name):
    s = name.replace("_", " ").replace("+", " + ")
    return s[:1].upper() + s[1:]
