"""Writing and reading run directories: ``<out>/<case>/<method>/{trajectory.csv, metrics.json, manifest.json}``.

Every file is written atomically (a temporary file in the same folder, then ``os.replace``), so an
interrupted run leaves either the previous file or the new one, never half of one.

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
import os
import secrets
from pathlib import Path
from typing import Any

import numpy as np

from auvbench.runner import RunResult


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write bytes to path through a temporary file in the same folder and an atomic rename.

    The temporary file is created with the default permissions (the umask applies), unlike mkstemp's 0600.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp")
    try:
        with open(tmp, "xb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def atomic_write_text(path: Path, text: str) -> None:
    """Write text (UTF-8) to path atomically."""
    atomic_write_bytes(path, text.encode("utf-8"))


def write_json(path: Path, obj: Any) -> None:
    atomic_write_text(path, json.dumps(obj, indent=2, sort_keys=False, allow_nan=False) + "\n")


def run_dir(out: Path, scenario: str, method: str) -> Path:
    return Path(out) / scenario / method


#: Significant digits of trajectory.csv (the metrics are computed in the engine at full precision).
CSV_DIGITS = 10


def trajectory_csv(result: RunResult) -> str:
    """The stored trajectory as CSV text: a header row, then one row per stored time."""
    buf = io.StringIO()
    np.savetxt(buf, result.table(), fmt=f"%.{CSV_DIGITS}g", delimiter=",", header=",".join(result.columns),
               comments="")  # fmt: skip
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


class ResultsError(Exception):
    """Stored results are missing or unreadable (a user-facing, one-line message)."""
