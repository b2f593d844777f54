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
diverged           true if the run failed (non-finite state, pitch limit, error limits; docs/model.md §8)
t_diverged         time of the failure [s], or null
failure            why the run failed, or null
window_start/end   the metrics window [s]; every integration step inside it counts, both ends included
n_samples          number of steps that entered the metrics
dt                 the RK4 step [s]
frame, sgn         the model variants (docs/model.md) the method used
config_hash        sha256 of the resolved scenario and method configuration (see manifest.json)
=================  ==============================================================================
"""

from __future__ import annotations

import io
import os
import secrets
import shutil
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from auvbench.core.errors import ResultsError
from auvbench.core.io import (
    WriteError,
    atomic_write_text,
    inside,
    read_bytes,
    remove_stale_temporaries,
    replace_folder,
    write_json,
)
from auvbench.core.jsonfile import read_json
from auvbench.core.metrics import METRIC_KEYS

__all__ = ["ResultsError", "RunResult", "read_manifest", "read_metrics", "read_run", "read_trajectory", "write_run"]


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
    """``<out>/<scenario>/<method>``, refused if it would lie outside out."""
    return inside(out, scenario, method)


#: Significant digits of trajectory.csv (the metrics are computed in the engine at full precision).
CSV_DIGITS = 10


def trajectory_csv(result: RunResult) -> str:
    """The stored trajectory as CSV text: a header row, then one row per stored time."""
    buf = io.StringIO()
    header = ",".join(result.columns)
    np.savetxt(buf, result.table(), fmt=f"%.{CSV_DIGITS}g", delimiter=",", header=header, comments="")
    return buf.getvalue()


def write_run(out: Path, result: RunResult) -> Path:
    """Write one run's trajectory, metrics and manifest as a unit; returns its folder.

    The three files are written into a temporary sibling folder, which then replaces the run's folder in
    one step (a folder exchange), so a reader sees the old run or the new one, never a mix. The manifest
    records the trajectory's row count and columns, which the readers check.
    """
    folder = run_dir(out, result.scenario, result.method)
    parent = folder.parent
    remove_stale_temporaries(parent)
    tmp = parent / f".{folder.name}.tmp-{os.getpid()}-{secrets.token_hex(4)}"
    made = [d for d in (parent, *parent.parents) if not d.exists()]  # folders this write creates, deepest first
    try:
        try:
            tmp.mkdir(parents=True)
        except OSError as exc:
            raise WriteError(f"cannot write {tmp}: {exc.strerror or exc}") from None
        atomic_write_text(tmp / "trajectory.csv", trajectory_csv(result))
        write_json(tmp / "metrics.json", result.metrics)
        write_json(
            tmp / "manifest.json", {**result.manifest, "rows": int(result.t.shape[0]), "columns": result.columns}
        )
        replace_folder(tmp, folder)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        for d in made:  # a failed first write leaves no empty case folder behind
            try:
                d.rmdir()
            except OSError:
                break
        raise
    return folder


# ------------------------------------------------------------------------------------ reading, checked


def _record_schema(types: dict[str, Any]) -> dict[str, Any]:
    return {"type": "object", "required": list(types), "properties": {k: {"type": t} for k, t in types.items()}}


_NUMBER = ["number", "null"]
#: What a metrics.json holds: every key, each with its JSON types (null: undefined).
METRICS_SCHEMA = _record_schema(
    {
        "scenario": "string",
        "method": "string",
        **{k: _NUMBER for k in METRIC_KEYS},
        "diverged": "boolean",
        "t_diverged": _NUMBER,
        "failure": ["string", "null"],
        "window_start": "number",
        "window_end": "number",
        "n_samples": "integer",
        "dt": "number",
        "frame": "string",
        "sgn": "string",
        "config_hash": "string",
    }
)
#: What a manifest.json holds (the configurations are the resolved files, compared whole).
MANIFEST_SCHEMA = _record_schema(
    {
        "scenario": "string",
        "method": "string",
        "config_hash": "string",
        "scenario_config": "object",
        "method_config": "object",
        "rows": "integer",
        "columns": "array",
    }
)
MANIFEST_SCHEMA["properties"]["columns"]["items"] = {"type": "string", "pattern": "^[A-Za-z0-9_.]+$"}


def _regenerate(folder: Path) -> str:
    return f"regenerate it with `auvbench run {folder.parent.name} --method {folder.name}`"


def _damaged(path: Path, why: str) -> ResultsError:
    return ResultsError(f"{path}: {why}; {_regenerate(path.parent)}")


def _read_record(path: Path, kind: str, schema: dict[str, Any]) -> dict[str, Any]:
    """A JSON object with the keys and types a run folder's file must have (its schema)."""
    if not path.exists() and not path.is_symlink():
        raise _damaged(path, f"missing (the folder has no {kind})")
    try:
        return read_json(path, schema, kind)
    except ResultsError as exc:
        raise _damaged(path, str(exc).removeprefix(f"{path}: ")) from None


def read_run(folder: Path, trajectory: bool = True) -> tuple[dict[str, Any], dict[str, Any]]:
    """The metrics and manifest of one run folder, after checking that its files belong together.

    Checked: each file's schema, the config hash shared by metrics.json and manifest.json, the names against
    the folder, and (with ``trajectory``) trajectory.csv's header and row count against the manifest.
    """
    folder = Path(folder)
    metrics = _read_record(folder / "metrics.json", "metrics record", METRICS_SCHEMA)
    manifest = _read_record(folder / "manifest.json", "run manifest", MANIFEST_SCHEMA)
    if metrics["config_hash"] != manifest["config_hash"]:
        raise _damaged(folder / "metrics.json", "its config hash differs from manifest.json's (a foreign file)")
    for rec, name in ((metrics, "metrics.json"), (manifest, "manifest.json")):
        if (rec["scenario"], rec["method"]) != (folder.parent.name, folder.name):
            raise _damaged(folder / name, f"it belongs to {rec['scenario']}/{rec['method']}, not to this folder")
    if trajectory:
        _check_trajectory(folder / "trajectory.csv", manifest)
    return metrics, manifest


def _check_trajectory(path: Path, manifest: dict[str, Any]) -> bytes:
    """trajectory.csv's bytes, checked against the manifest (header, whole rows, row count)."""
    try:
        raw = read_bytes(path, "RESULT_MB", ResultsError)
    except ResultsError as exc:
        raise _damaged(path, str(exc).removeprefix(f"{path}: ")) from None
    header = ",".join(manifest["columns"]).encode()
    if not raw.startswith(header + b"\n"):
        raise _damaged(path, "its header is not the manifest's columns (empty, damaged or foreign)")
    if not raw.endswith(b"\n"):
        raise _damaged(path, "truncated in the middle of a row")
    rows = raw.count(b"\n") - 1
    if rows != manifest["rows"]:
        raise _damaged(path, f"{rows} rows, but the manifest says {manifest['rows']}")
    return raw


def run_folders(out: Path) -> list[Path]:
    """Every ``<out>/<case>/<method>`` folder holding any run file (temporaries, named .*, are ignored)."""
    found = []
    for case in sorted(Path(out).iterdir()) if Path(out).is_dir() else []:
        if not case.is_dir() or case.name.startswith("."):
            continue
        for folder in sorted(case.iterdir()):
            names = ("metrics.json", "manifest.json", "trajectory.csv")
            if folder.is_dir() and not folder.name.startswith(".") and any((folder / n).exists() for n in names):
                found.append(folder)
    return found


def read_metrics(out: Path) -> list[dict[str, Any]]:
    """Every run's metrics record under out, each folder checked (read_run)."""
    return [read_run(folder)[0] for folder in run_folders(out)]


def read_manifest(out: Path, scenario: str, method: str) -> dict[str, Any]:
    """The manifest of one run (its folder checked)."""
    return read_run(run_dir(out, scenario, method), trajectory=False)[1]


def stored_runs(out: Path) -> dict[str, list[str]]:
    """Cases and, per case, the methods with a stored run under out."""
    runs: dict[str, list[str]] = {}
    for folder in run_folders(out):
        runs.setdefault(folder.parent.name, []).append(folder.name)
    return runs


def read_trajectory(out: Path, scenario: str, method: str):
    """The stored trajectory of one run as a DataFrame (its folder checked first)."""
    import pandas as pd

    folder = run_dir(out, scenario, method)
    if not (folder / "trajectory.csv").is_file():
        raise ResultsError(
            f"{folder / 'trajectory.csv'}: no such trajectory; run `auvbench run {scenario} --method {method}` first"
        )
    _, manifest = read_run(folder, trajectory=False)
    df = pd.read_csv(io.BytesIO(_check_trajectory(folder / "trajectory.csv", manifest)))  # read once, checked
    if not all(pd.api.types.is_numeric_dtype(t) for t in df.dtypes):
        raise _damaged(folder / "trajectory.csv", "a value is not a number")
    return df
