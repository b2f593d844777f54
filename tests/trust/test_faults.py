"""Faults: damaged study chunks, runs killed mid-write, orphan processes, Ctrl-C, a full disk, Dask timeouts."""

from __future__ import annotations

import errno
import os
import random
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml
from typer.testing import CliRunner

from auvbench.cli import app
from auvbench.runs.results import read_run, run_folders

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"


def _study(tmp: Path, runs=6, chunk=2, duration=4.0, methods=None, reference=None) -> Path:
    sc = yaml.safe_load((SCENARIOS / "case2.yaml").read_text())
    sc["duration"] = duration
    (tmp / "short.yaml").write_text(yaml.safe_dump(sc))
    st = yaml.safe_load((SCENARIOS / "studies" / "robustness-case2.yaml").read_text())
    st.update(scenario=str(tmp / "short.yaml"), runs=runs, chunk_size=chunk)
    if methods:
        st["methods"] = methods
        st["reference"] = reference
    (tmp / "study.yaml").write_text(yaml.safe_dump(st))
    return tmp / "study.yaml"


def _cli(*args) -> list[str]:
    return [sys.executable, "-m", "auvbench.cli", *map(str, args)]


def _children(pid: int) -> list[int]:
    """Every live process whose parent is pid (read from /proc)."""
    out = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                out.append(int(entry.name))
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


# ------------------------------------------------------------------------------------ study chunks


def test_damaged_chunks_are_recomputed_and_the_tables_equal_an_uninterrupted_run(tmp_path):
    study = _study(tmp_path)
    out = tmp_path / "out"
    first = CliRunner().invoke(app, ["montecarlo", str(study), "--out", str(out), "--jobs", "1"])
    assert first.exit_code == 0, first.output
    folder = next((out / "studies" / "study").iterdir())
    reference = pd.read_csv(folder / "summary.csv"), (folder / "paired.csv").read_bytes()
    runs_ref = folder / ("runs.parquet" if (folder / "runs.parquet").exists() else "runs.csv")
    runs_ref = runs_ref.read_bytes()
    chunks = sorted((folder / "chunks").glob("*.csv"))
    assert len(chunks) == 3
    text = chunks[0].read_text()
    chunks[0].write_text(text[: len(text) - 25])  # truncated mid-row
    lines = chunks[1].read_text().splitlines(keepends=True)
    chunks[1].write_text("".join(lines[:-2]))  # cut at a row boundary
    chunks[2].write_bytes(b"\x00\xff garbage")
    again = CliRunner().invoke(app, ["montecarlo", str(study), "--out", str(out), "--jobs", "1"])
    assert again.exit_code == 0, again.output
    notes = [ln for ln in again.stderr.splitlines() if "damaged" in ln]
    assert len(notes) == 1 and "recomputed 3 damaged chunk(s)" in notes[0]
    assert "checksum mismatch" in notes[0] and "not UTF-8 text" in notes[0]
    pd.testing.assert_frame_equal(pd.read_csv(folder / "summary.csv"), reference[0], check_exact=True)
    assert (folder / "paired.csv").read_bytes() == reference[1]
    assert (folder / runs_ref_name(folder)).read_bytes() == runs_ref


def runs_ref_name(folder: Path) -> str:
    return "runs.parquet" if (folder / "runs.parquet").exists() else "runs.csv"


def test_an_empty_chunk_is_recomputed(tmp_path):
    study = _study(tmp_path, runs=2, chunk=1)
    out = tmp_path / "out"
    assert CliRunner().invoke(app, ["montecarlo", str(study), "--out", str(out), "--jobs", "1"]).exit_code == 0
    chunk = next((out / "studies" / "study").glob("*/chunks/*.csv"))
    chunk.write_text("")
    res = CliRunner().invoke(app, ["montecarlo", str(study), "--out", str(out), "--jobs", "1"])
    assert res.exit_code == 0 and "recomputed 1 damaged chunk(s)" in res.stderr and "no checksum line" in res.stderr


# ------------------------------------------------------------------------------------ run folders


def test_killed_runs_leave_every_folder_whole_and_consistent(tmp_path):
    """SIGKILL `auvbench run` at random moments while it rewrites the same folders, then check them all."""
    out = tmp_path / "out"
    cmd = _cli(
        "run",
        "case1",
        "case2",
        "-m",
        "all",
        "--set",
        "case1.duration=3.0",
        "--set",
        "case2.duration=3.0",
        "--out",
        out,
        "--jobs",
        "2",
    )
    subprocess.run(cmd, check=True, capture_output=True, cwd=tmp_path)  # a first complete set
    rng = random.Random(7)
    for _ in range(12):
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=tmp_path)
        time.sleep(rng.uniform(0.8, 2.5))
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        folders = run_folders(out)
        assert len(folders) == 8
        for folder in folders:
            read_run(folder)  # each file's schema, the shared config hash, the row count
    assert CliRunner().invoke(app, ["table", "--out", str(out)]).exit_code == 0  # temporaries are ignored
    subprocess.run(cmd, check=True, capture_output=True, cwd=tmp_path)
    left = [p.name for case in out.iterdir() if case.is_dir() for p in case.iterdir() if p.name.startswith(".")]
    assert left == []  # the next run removed what the killed ones left


def test_a_full_disk_is_one_line_exit_1_and_nothing_partial(tmp_path, monkeypatch):
    import auvbench.core.io as aio

    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    out = tmp_path / "out"
    monkeypatch.setattr(aio.os, "replace", full)
    res = CliRunner().invoke(app, ["run", "case2", "-m", "ndo-absc", "--set", "case2.duration=1.0", "--out", str(out)])
    assert res.exit_code == 1
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: cannot write ") and "No space left on device" in lines[0]
    assert run_folders(out) == [] and not [p for p in out.rglob("*") if p.is_file()]
    assert not out.exists() or not any(out.iterdir()), "a failed first write leaves no empty case folder"


def test_an_early_failure_says_the_step_may_be_too_large(tmp_path):
    args = ["run", "case2", "-m", "ndo-absc", "--set", "case2.dt=0.25", "--set", "case2.output_interval=0.25"]
    res = CliRunner().invoke(app, [*args, "--out", str(tmp_path)])
    assert res.exit_code == 1
    assert "in the first 1 % of the run: the step dt = 0.25 s may be too large" in res.output


def test_stale_temporaries_are_ignored_then_removed(tmp_path):
    out = tmp_path / "out"
    args = ["run", "case2", "-m", "ndo-absc", "--set", "case2.duration=1.0", "--out", str(out)]
    assert CliRunner().invoke(app, args).exit_code == 0
    dead = 2**22 + 12345  # a process id no process has
    huge = "1" * 25  # a process id past what os.kill takes (it overflows a C int)
    (out / "case2" / f".ndo-absc.tmp-{huge}-abcd1234").mkdir()
    (out / "case2" / f".ndo-absc.tmp-{dead}-abcd1234").mkdir()
    (out / "case2" / f".ndo-absc.tmp-{dead}-abcd1234" / "metrics.json").write_text("{}")
    (out / f".table.md.{dead}.0badc0de.tmp").write_text("half")
    assert CliRunner().invoke(app, ["table", "--out", str(out)]).exit_code == 0  # the temporary is not a run
    assert not (out / f".table.md.{dead}.0badc0de.tmp").exists()
    assert CliRunner().invoke(app, args).exit_code == 0
    assert [p.name for p in (out / "case2").iterdir()] == ["ndo-absc"]


# ------------------------------------------------------------------------------------ processes


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM])
def test_no_worker_outlives_a_killed_study(tmp_path, sig):
    """A study of a Python law runs on a process pool; killing its main process must take the workers along."""
    (tmp_path / "slowlaw.py").write_text(
        "def make(p, v):\n    def law(t, x, s, z):\n        return 30.0, 0.0, 0.0, ()\n    return law\n"
    )
    (tmp_path / "slow.yaml").write_text(
        yaml.safe_dump(
            {
                "description": "a slow python law",
                "name": "slow",
                "guidance": {"type": "los"},
                "controller": {"type": "python", "entry": "slowlaw:make"},
            }
        )
    )
    study = _study(tmp_path, runs=40, chunk=1, duration=300.0, methods=[str(tmp_path / "slow.yaml")], reference="slow")
    env = {**os.environ, "PYTHONPATH": str(tmp_path)}
    proc = subprocess.Popen(
        _cli("montecarlo", study, "--out", tmp_path / "out", "--jobs", "2"),
        cwd=tmp_path,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        env=env,
    )
    deadline = time.monotonic() + 120
    workers: list[int] = []
    while time.monotonic() < deadline and len(workers) < 2:
        time.sleep(0.2)
        workers = _children(proc.pid)
    assert len(workers) >= 2, "the pool never started"
    proc.send_signal(sig)
    proc.wait(timeout=30)
    time.sleep(10)
    assert [w for w in workers if _alive(w)] == []


#: The command line as a terminal starts it, whatever the test session's own SIGINT disposition: a session
#: started as a background job of a non-interactive shell (`make test &`) ignores SIGINT, its children inherit
#: the SIG_IGN across exec, and Python then installs no KeyboardInterrupt handler (the CLI rightly keeps the
#: shell's choice). This test ran 30 s into its timeout whenever the suite was started that way.
_AS_FROM_A_TERMINAL = (
    "import runpy, signal, sys; signal.signal(signal.SIGINT, signal.default_int_handler); "
    "sys.argv[0] = 'auvbench'; runpy.run_module('auvbench.cli', run_name='__main__')"
)


def test_ctrl_c_exits_130_within_2_s_with_nothing_half_written(tmp_path):
    study = _study(tmp_path, runs=400, chunk=1, duration=300.0)
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-c", _AS_FROM_A_TERMINAL, *map(str, ("montecarlo", study, "--out", out, "--jobs", "2"))],
        cwd=tmp_path,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    chunks = None
    deadline = time.monotonic() + 180
    while time.monotonic() < deadline:
        found = list(out.glob("studies/study/*/chunks/*.csv"))
        if len(found) >= 2:
            chunks = found
            break
        time.sleep(0.1)
    assert chunks, "the study never wrote a chunk"
    start = time.monotonic()
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 130 and time.monotonic() - start < 2.0
    assert err.strip().splitlines()[-1] == "error: interrupted"
    assert not [p for p in out.rglob("*.tmp")]
    from auvbench.config import load_study
    from auvbench.studies.study import _chunk_body, plan, study_folder

    st = load_study(str(study))
    for task in plan(st, {}):
        path = study_folder(out, st, "montecarlo", {}) / "chunks" / f"{task.key}.csv"
        if path.exists():
            assert _chunk_body(path, task)[0] is not None, path


# ------------------------------------------------------------------------------------ Dask


def test_a_scheduler_that_never_answers_times_out_in_one_line(tmp_path):
    pytest.importorskip("dask.distributed")
    silent = socket.socket()
    silent.bind(("127.0.0.1", 0))
    silent.listen(8)  # the kernel accepts connections; nothing ever answers
    address = f"tcp://127.0.0.1:{silent.getsockname()[1]}"
    study = _study(tmp_path, runs=2, chunk=1)
    start = time.monotonic()
    try:
        done = subprocess.run(
            _cli("montecarlo", study, "--out", tmp_path / "out", "--scheduler", address, "--connect-timeout", "2"),
            capture_output=True,
            text=True,
            timeout=60,
        )
    finally:
        silent.close()
    assert done.returncode == 2 and time.monotonic() - start < 30
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: {address}: ") and "Traceback" not in done.stderr


def test_a_refused_port_is_said_at_once(tmp_path):
    pytest.importorskip("dask.distributed")
    study = _study(tmp_path, runs=2, chunk=1)
    start = time.monotonic()
    res = CliRunner().invoke(
        app, ["montecarlo", str(study), "--out", str(tmp_path / "o"), "--scheduler", "tcp://127.0.0.1:9"]
    )
    assert res.exit_code == 2 and time.monotonic() - start < 3.0
    assert res.stderr.startswith("error: tcp://127.0.0.1:9: cannot connect to the scheduler")


def test_a_lost_scheduler_is_one_line_and_the_rerun_resumes(tmp_path):
    pytest.importorskip("dask.distributed")
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    dask = [
        sys.executable,
        "-m",
        "distributed.cli.dask_scheduler",
        "--host",
        "127.0.0.1",
        "--port",
        str(port),
        "--dashboard-address",
        ":0",
        "--no-show",
    ]
    scheduler = subprocess.Popen(dask, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    worker = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "distributed.cli.dask_worker",
            address,
            "--nworkers",
            "1",
            "--nthreads",
            "1",
            "--no-dashboard",
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    try:
        study = _study(tmp_path, runs=60, chunk=1, duration=60.0)
        out = tmp_path / "out"
        proc = subprocess.Popen(
            _cli("montecarlo", study, "--out", out, "--scheduler", address, "--connect-timeout", "20"),
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            text=True,
        )
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and len(list(out.glob("studies/study/*/chunks/*.csv"))) < 2:
            time.sleep(0.2)
        os.killpg(scheduler.pid, signal.SIGKILL)
        _, err = proc.communicate(timeout=120)
    finally:
        for p in (scheduler, worker):
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
    lines = err.strip().splitlines()
    assert proc.returncode == 1 and "Traceback" not in err, err[-2000:]
    assert len(lines) == 1 and lines[0].startswith(f"error: dask {address}: lost the scheduler"), err[-2000:]
    assert "run the same command again to resume" in lines[0]
    kept = len(list(out.glob("studies/study/*/chunks/*.csv")))
    assert kept >= 2
    res = CliRunner().invoke(app, ["montecarlo", str(study), "--out", str(out), "--jobs", "2"])
    assert res.exit_code == 0 and f"{kept} of 60 chunks were already done" in res.output


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]
