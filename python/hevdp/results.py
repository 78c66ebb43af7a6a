"""Result: what a solving command produced, as the files the CLI writes into
its --out folder, read as plain dicts (the JSON) and numpy arrays (the
trajectory columns)."""
import io
import json

import numpy as np

from . import _hevdp

# The trajectory columns that hold integers (P2Step's int fields); the mode
# column holds names; every other column is a float64.
INTEGER_COLUMNS = {"gear", "engine_on"}
TEXT_COLUMNS = {"mode"}

_DOCUMENT = {"solve": "summary.json", "study": "study.json", "sweep": "sweep.json", "tune": "tune.json"}


def trajectory_columns(csv_text):
    """A trajectory CSV as {column: numpy array}; the floats are read back
    exactly (the CSV holds each double's shortest round-trip text)."""
    lines = csv_text.splitlines()
    header = lines[0].split(",")
    fields = list(zip(*(line.split(",") for line in lines[1:]))) or [()] * len(header)
    columns = {}
    for name, values in zip(header, fields):
        if name in TEXT_COLUMNS:
            columns[name] = np.array(values, dtype=str)
        elif name in INTEGER_COLUMNS:
            columns[name] = np.array([int(v) for v in values], dtype=np.int64)
        else:
            columns[name] = np.array([float(v) for v in values], dtype=np.float64)
    return columns


class Result:
    """command: solve, study, sweep or tune. files: {file name: text}, the
    result folder the CLI writes (save() writes it). data: its main JSON
    (summary.json, study.json, sweep.json or tune.json) as a dict."""

    def __init__(self, command, files):
        self.command = command
        self.files = dict(files)
        self.data = json.loads(self.files[_DOCUMENT[command]])

    def __repr__(self):
        return f"<hevdp.Result of {self.command}: {', '.join(self.files)}>"

    @property
    def summary(self):
        """solve: the summary; study: {strategy: summary}; sweep: the points'
        summaries; tune: the summary at the tuned factors."""
        if self.command == "study":
            return {s["name"]: s for s in self.data["strategies"]}
        if self.command == "sweep":
            return self.data["points"]
        if self.command == "tune":
            return self.data["summary"]
        return self.data

    @property
    def trajectory(self):
        """solve: the trajectory, {column: numpy array}."""
        if self.command != "solve":
            raise AttributeError(f"a {self.command} has trajectories (study) or none; see .trajectories")
        return trajectory_columns(self.files["trajectory.csv"])

    @property
    def trajectories(self):
        """{strategy or solve name: {column: numpy array}}."""
        out = {}
        for name, text in self.files.items():
            if name == "trajectory.csv":
                out[self.data["name"]] = trajectory_columns(text)
            elif name.startswith("trajectory_") and name.endswith(".csv"):
                out[name[len("trajectory_"):-len(".csv")]] = trajectory_columns(text)
        return out

    def to_pandas(self, strategy=None):
        """A pandas DataFrame: solve: the trajectory; study: one row per
        strategy (flattened summary), or the trajectory of `strategy`; sweep:
        sweep.csv; tune: the history of solves. Needs pandas (python3-pandas)."""
        import pandas as pd

        if self.command == "solve":
            return pd.DataFrame(self.trajectory)
        if self.command == "study":
            if strategy is not None:
                return pd.DataFrame(self.trajectories[strategy])
            return pd.json_normalize(self.data["strategies"]).set_index("name")
        if self.command == "sweep":
            return pd.read_csv(io.StringIO(self.files["sweep.csv"]))
        return pd.json_normalize(self.data["history"])

    def save(self, out_dir):
        """Writes the result folder as the CLI's --out, completely or not at all."""
        _hevdp.write_files(str(out_dir), list(self.files.items()))
