"""Run results and their folders: ``<out>/<case>/<method>/{trajectory.csv, metrics.json, manifest.json}``.

Every file is written atomically (a temporary file in the same folder, then ``os.replace``), so an
interrupted run leaves either the previous file or the new one, never half of one. This module knows files
and columns only (it imports nothing of the engine): writing a result or reading one back is cheap.

metrics.json is a flat object other tools can read:

=================  ==============================================================================
key                meaning
=================  ==============================================================================
scenario, method   names of the run's scenario and method
x_e_mae ...        MAE and RMSE of x_e, y_e, z_e [m] over the window (null if the run failed)
peak_X/M/N         peak |X_tau| [N], |M_tau|, |N_tau| [N m] over the window (null if failed)
diverged           true if the run failed (non-finite state, pitch limit, error limits; SPEC §8)
t_diverged         time of the failure [s], or null
failure            why the run failed, or null
window_start/end   the metrics window [s]; every integration step inside it counts, both ends included
n_samples          number of steps that entered the metrics
dt                 the RK4 step [s]
frame, sgn         the SPEC variants the method used
config_hash        sha256 of the resolved scenario and method configuration (see manifest.json)
=================  ==============================================================================
"""

from __future__ import annotations

import io
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from auvbench.errors import ResultsError
from auvbench.io import atomic_write_text, write_json

__all__ = ["ResultsError", "RunResult", "read_manifest", "read_metrics", "read_trajectory", "write_run"]


@dataclass
class RunResult:
    """One finished (or failed) run: the stored trajectory with its column names, metrics and provenance."""

    scenario: str
    method: str
    t: np.ndarray  # (rows,) s
    states: np.ndarray  # (rows, len(state_names))
    signals: np.ndarray  # (rows, len(signal_names))
    metrics: dict[str, Any]
    manifest: dict[str, Any] = field(default_factory=dict)
    state_names: tuple[str, ...] = ()
    signal_names: tuple[str, ...] = ()
    law_names: tuple[str, ...] = ()  # a user law's own states (columns "law.<name>")
    law_states: np.ndarray | None = None  # (rows, len(law_names))

    @property
    def failed(self) -> bool:
        return bool(self.metrics["diverged"])

    @property
    def columns(self) -> list[str]:
        """Column names of the stored trajectory: time, every state, every signal, then a law's states."""
        return ["t", *self.state_names, *self.signal_names, *(f"law.{n}" for n in self.law_names)]

    def table(self) -> np.ndarray:
        """The stored trajectory as one (rows, columns) array, in the order of :attr:`columns`."""
        parts = [self.t, self.states, self.signals] + ([self.law_states] if self.law_names else [])
        return np.column_stack(parts)

    def column(self, name: str) -> np.ndarray:
        """One stored column by name."""
        return self.table()[:, self.columns.index(name)]

    def to_pandas(self):
        """The stored trajectory as a DataFrame with :attr:`columns`."""
        import pandas as pd

        return pd.DataFrame(self.table(), columns=self.columns)


def run_dir(out: Path, scenario: str, method: str) -> Path:
    return Path(out) / scenario / method


#: Significant digits of trajectory.csv (the metrics are computed in the engine at full precision).
CSV_DIGITS = 10


def trajectory_csv(result: RunResult) -> str:
    """The stored trajectory as CSV text: a header row, then one row per stored time."""
    buf = io.StringIO()
    header = ",".join(result.columns)
    np.savetxt(buf, result.table(), fmt=f"%.{CSV_DIGITS}g", delimiter=",", header=header, comments="")
    return buf.getvalue()


def write_run(out: Path, result: RunResult) -> Path:
    """Write one run's trajectory, metrics and manifest; returns its folder."""
    folder = run_dir(out, result.scenario, result.method)
    atomic_write_text(folder / "trajectory.csv", trajectory_csv(result))
    write_json(folder / "metrics.json", result.metrics)
    write_json(folder / "manifest.json", result.manifest)
    return folder


def read_metrics(out: Path) -> list[dict[str, Any]]:
    """Every metrics.json under out (``<out>/<case>/<method>/metrics.json``)."""
    records = []
    for path in sorted(Path(out).glob("*/*/metrics.json")):
        try:
            records.append(json.loads(path.read_text(encoding="utf-8")))
        except (OSError, json.JSONDecodeError) as exc:
            raise ResultsError(f"{path}: not a readable metrics file ({exc})") from None
    return records


def read_manifest(out: Path, scenario: str, method: str) -> dict[str, Any]:
    """The manifest of one run."""
    path = run_dir(out, scenario, method) / "manifest.json"
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as exc:
        raise ResultsError(f"{path}: not a readable manifest ({exc})") from None


def stored_runs(out: Path) -> dict[str, list[str]]:
    """Cases and, per case, the methods with a stored trajectory under out."""
    runs: dict[str, list[str]] = {}
    for path in sorted(Path(out).glob("*/*/trajectory.csv")):
        runs.setdefault(path.parent.parent.name, []).append(path.parent.name)
    return runs


def read_trajectory(out: Path, scenario: str, method: str):
    """The stored trajectory of one run as a DataFrame."""
    import pandas as pd

    path = run_dir(out, scenario, method) / "trajectory.csv"
    if not path.is_file():
        raise ResultsError(f"{path}: no such trajectory; run `auvbench run {scenario} --method {method}` first")
    return pd.read_csv(path)
