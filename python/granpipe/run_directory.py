"""Reading a run directory (README, "Outputs"): its tables, results and scenario.

Tables come as pandas DataFrames when pandas imports, else as numpy structured arrays
(one field per column: ``t["e_kin"]`` works with both). Numbers are read back to the
exact doubles the run wrote (the files hold the shortest text that round-trips).
"""

import glob
import json
import os
import re

import numpy as np

from . import _granpipe

_PANDAS = []  # [module or None] once asked: pandas is imported on first use, not with granpipe


def _pandas():
    """pandas, or None when it does not import (numpy structured arrays instead)."""
    if not _PANDAS:
        try:
            import pandas
        except ImportError:
            pandas = None
        _PANDAS.append(pandas)
    return _PANDAS[0]

# Columns that hold integers; every other column is a float64.
_INTEGER_COLUMNS = {"step", "fixed"}


def read_table(path, use_pandas=None):
    """One CSV table of a run directory: a DataFrame (pandas) or a structured array.

    use_pandas: True, False, or None (pandas when it imports).
    """
    pandas = _pandas() if use_pandas is not False else None
    if use_pandas is None:
        use_pandas = pandas is not None
    if use_pandas:
        if pandas is None:
            raise ImportError("read_table(use_pandas=True): pandas does not import")
        dtypes = {c: "int64" for c in _INTEGER_COLUMNS}
        return pandas.read_csv(path, float_precision="round_trip", dtype=dtypes)
    with open(path) as f:
        names = f.readline().strip().split(",")
    dtype = [(n, np.int64 if n in _INTEGER_COLUMNS else np.float64) for n in names]
    rows = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2, dtype=np.float64)
    table = np.empty(rows.shape[0], dtype=dtype)
    for k, n in enumerate(names):
        table[n] = rows[:, k]
    return table


class Run:
    """A run directory, read lazily: each table is read on first use and kept.

    Attributes (each a DataFrame or structured array):
      energies  energies.csv: step, time, e_kin, e_rot, e_kin_axial, e_kin_transverse (J)
      density   density.csv: step, time, x_com, phi_0 .. phi_{B-1} (area fraction per bin)
      profile   profile.csv: step, time, vx_0..vx_11, n_0..n_11 (across the pipe)
      windows   windows.csv: step, time, count_0..count_3 (grains in four windows)
      final     final.csv: x, y, radius, vx, vy, omega, fixed (grains by id, then walls)
    and
      analysis  analysis.json as a dict (None when the run has none)
      summary   summary.json as a dict (None while the run is incomplete)
      identity  run.json as a dict (run_id, scenario, seed)
      config    config.toml as a Scenario
      snapshots the steps of snapshots/ (snapshot(step) reads one)
    """

    _TABLES = {"energies": "energies.csv", "density": "density.csv",
               "profile": "profile.csv", "windows": "windows.csv", "final": "final.csv"}

    def __init__(self, directory, use_pandas=None):
        self.directory = os.fspath(directory)
        if not os.path.isdir(self.directory):
            raise _granpipe.InputError(f"{self.directory}: not a run directory (no such "
                                       "directory)")
        if not os.path.isfile(self.path("run.json")):
            raise _granpipe.InputError(f"{self.directory}: not a run directory (no run.json)")
        self.use_pandas = use_pandas
        self._cache = {}

    def path(self, name):
        """The path of a file of the run directory."""
        return os.path.join(self.directory, name)

    def table(self, name):
        """A CSV table of the directory by file name (e.g. "energies.csv"), kept."""
        if name not in self._cache:
            path = self.path(name)
            if not os.path.isfile(path):
                raise _granpipe.InputError(f"{path}: no such table in the run directory")
            self._cache[name] = read_table(path, self.use_pandas)
        return self._cache[name]

    def __getattr__(self, attribute):
        files = type(self)._TABLES
        if attribute in files:
            return self.table(files[attribute])
        raise AttributeError(f"Run has no attribute {attribute!r}")

    def _json(self, name):
        path = self.path(name)
        if not os.path.isfile(path):
            return None
        with open(path) as f:
            return json.load(f)

    @property
    def analysis(self):
        """analysis.json as a dict, or None (no analysis made)."""
        return self._json("analysis.json")

    @property
    def summary(self):
        """summary.json as a dict, or None (the run is incomplete or running)."""
        return self._json("summary.json")

    @property
    def identity(self):
        """run.json as a dict: run_id, scenario, seed."""
        return self._json("run.json")

    @property
    def config(self):
        """The run's complete scenario (config.toml) as a Scenario."""
        return _granpipe.load_scenario(self.path("config.toml"))

    @property
    def snapshots(self):
        """The steps of the particle snapshots in snapshots/, ascending."""
        names = glob.glob(os.path.join(self.directory, "snapshots", "step_*.csv"))
        return sorted(int(re.search(r"step_(\d+)\.csv$", n).group(1)) for n in names)

    def snapshot(self, step):
        """The snapshot of `step`: the columns of final.csv and angle."""
        return self.table(os.path.join("snapshots", f"step_{int(step):010d}.csv"))

    def density_matrix(self):
        """(time (s), phi): density.csv's times and its phi columns as a 2D array (rows:
        samples, columns: bins along the pipe), for a space-time diagram."""
        d = self.density
        names = list(d.columns) if hasattr(d, "columns") else list(d.dtype.names)
        phi = [n for n in names if n.startswith("phi_")]
        matrix = np.column_stack([np.asarray(d[n], dtype=np.float64) for n in phi])
        return np.asarray(d["time"], dtype=np.float64), matrix

    def __repr__(self):
        return f"<granpipe.Run {self.directory!r}>"


def open_run(directory, use_pandas=None):
    """A run directory (granpipe run's, granpipe.run's) as a Run: its tables, analysis,
    summary and scenario. use_pandas: None (pandas when it imports), True or False."""
    return Run(directory, use_pandas)
