"""Studies: determinism across executors and worker counts, resume after an interruption, validation."""

import json
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml
from typer.testing import CliRunner

from auvbench.cli import app
from auvbench.config import ConfigError, load_study, parse_sweep
from auvbench.studies.execution import Execution
from auvbench.studies.study import draw_conditions, plan, read_chunks, run_chunks, run_study, study_folder
from tests.study.interrupt import kill_part_way

ROOT = Path(__file__).resolve().parents[2]


def _short_study(tmp_path, runs=4, chunk=2, duration=5.0, **changes):
    """robustness-case2 on a short scenario (written next to it), so a study takes seconds."""
    scenario = yaml.safe_load((ROOT / "scenarios" / "case2.yaml").read_text())
    scenario["duration"] = duration
    (tmp_path / "short.yaml").write_text(yaml.safe_dump(scenario))
    study = yaml.safe_load((ROOT / "scenarios" / "studies" / "robustness-case2.yaml").read_text())
    study.update(scenario=str(tmp_path / "short.yaml"), runs=runs, chunk_size=chunk, **changes)
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(study))
    return str(path)


def _runs(folder):
    return read_chunks(folder, plan(load_study(str(folder.parent.parent.parent.parent / "study.yaml")), {}))


def test_conditions_depend_only_on_seed_and_run(tmp_path):
    study = load_study(_short_study(tmp_path))
    a, b = draw_conditions(study, 3), draw_conditions(study, 3)
    assert a == b and draw_conditions(study, 4) != a
    assert {"current.u.amplitude_scale", "plant.m.scale", "initial.psi.offset"} <= set(a)
    assert 0.8 <= a["plant.m.scale"] <= 1.2


@pytest.fixture(scope="module")
def serial_reference(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("serial")
    study = load_study(_short_study(tmp))
    tasks = plan(study, {})
    folder = tmp / "out"
    run_chunks(tasks, folder, Execution(jobs=1))
    return study, read_chunks(folder, tasks)


def test_local_pool_with_two_workers_is_bit_identical(tmp_path, serial_reference):
    study, ref = serial_reference
    tasks = plan(study, {})
    run_chunks(tasks, tmp_path / "pool", Execution(jobs=2))
    pd.testing.assert_frame_equal(read_chunks(tmp_path / "pool", tasks), ref, check_exact=True)


def test_dask_local_cluster_is_bit_identical(tmp_path, serial_reference):
    distributed = pytest.importorskip("dask.distributed")
    study, ref = serial_reference
    tasks = plan(study, {})
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        run_chunks(tasks, tmp_path / "dask", Execution(jobs=1, scheduler=cluster.scheduler_address))
    pd.testing.assert_frame_equal(read_chunks(tmp_path / "dask", tasks), ref, check_exact=True)


def test_every_method_runs_on_the_same_conditions(serial_reference):
    _, ref = serial_reference
    drawn = [c for c in ref.columns if c.endswith(("_scale", "_offset"))]
    per_run = ref.groupby("run")[drawn].nunique()
    assert (per_run == 1).all().all()
    assert sorted(ref["method"].unique()) == ["alos-bs", "ilos-ndobs", "los-ndobs", "ndo-absc"]


def test_resume_after_a_killed_study_equals_an_uninterrupted_one(tmp_path, serial_reference):
    study_path = _short_study(tmp_path, runs=200, chunk=1, duration=20.0)
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "auvbench.cli", "montecarlo", study_path, "--out", str(out), "--jobs", "1"]
    cmd += ["--engine", "scalar"]  # resumed below by the library call, whose default is the scalar engine
    study = load_study(study_path)
    chunks = study_folder(out, study, "montecarlo", {}) / "chunks"
    done = kill_part_way(cmd, lambda: len(list(chunks.glob("*.csv"))))
    assert 3 <= done < 200, "the study should have been killed part-way"
    record = run_study(study, out, "montecarlo", {}, Execution(jobs=1, progress_bar=False)).record
    assert record["chunks_resumed"] == done
    tasks = plan(study, {})
    resumed = read_chunks(study_folder(out, study, "montecarlo", {}), tasks)
    full_out = tmp_path / "full"
    run_chunks(tasks, full_out, Execution(jobs=1))
    pd.testing.assert_frame_equal(resumed, read_chunks(full_out, tasks), check_exact=True)


def test_montecarlo_command_writes_summary_runs_and_figures(tmp_path):
    study_path = _short_study(tmp_path, runs=3, chunk=2)
    res = CliRunner().invoke(
        app, ["montecarlo", study_path, "--out", str(tmp_path / "o"), "--jobs", "1", "--seed", "5"]
    )
    assert res.exit_code == 0, res.output
    folder = next((tmp_path / "o" / "studies" / "study").iterdir())
    record = json.loads((folder / "study.json").read_text())
    assert record["seed"] == 5 and record["runs"] == 3 and record["simulations"] == 12
    summary = pd.read_csv(folder / "summary.csv")
    assert set(summary["method"]) == {"alos-bs", "los-ndobs", "ilos-ndobs", "ndo-absc"}
    assert {"mean", "mean_ci_low", "cvar95", "p95", "failure_rate"} <= set(summary.columns)
    assert set(pd.read_csv(folder / "paired.csv")["other"]) == {"alos-bs", "los-ndobs", "ilos-ndobs"}
    assert (folder / record["runs_table"]).is_file()
    assert sorted(p.name for p in (folder / "figures").iterdir()) == ["boxes.png", "ecdf.png"]
    assert "wins" in (folder / "summary.md").read_text()


def test_sweep_command_grid_and_figure(tmp_path):
    study_path = _short_study(tmp_path, runs=2, chunk=2)
    res = CliRunner().invoke(
        app, ["sweep", study_path, "--param", "current.scale=0.5:1.5:3", "--out", str(tmp_path / "o"), "--jobs", "2"]
    )
    assert res.exit_code == 0, res.output
    folder = next((tmp_path / "o" / "studies" / "study").iterdir())
    assert folder.name.startswith("sweep-")
    record = json.loads((folder / "study.json").read_text())
    assert [p["current.scale"] for p in record["points"]] == [0.5, 1.0, 1.5]
    runs = (
        pd.read_parquet(folder / record["runs_table"])
        if record["runs_table"].endswith("parquet")
        else pd.read_csv(folder / record["runs_table"])
    )
    assert len(runs) == 3 * 2 * 4
    assert (folder / "figures" / "sweep-current.scale.png").is_file()


def test_sweep_scale_changes_the_current(tmp_path):
    from auvbench.runs.runner import prepare

    study = load_study(_short_study(tmp_path))
    m = study.methods[0]
    tab1 = prepare(study.scenario, m, {}, {"current.scale": 1.0}).schedules
    tab2 = prepare(study.scenario, m, {}, {"current.scale": 2.0}).schedules
    assert abs(tab2.term_a).sum() > abs(tab1.term_a).sum()


def _bad_study(tmp_path, **changes):
    path = _short_study(tmp_path)
    data = yaml.safe_load(Path(path).read_text())
    for k, v in changes.items():
        node = data
        *head, last = k.split("/")
        for h in head:
            node = node[h]
        node[last] = v
    Path(path).write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize(
    "changes,message",
    [
        ({"runs": 0}, "study.yaml: runs: expected a number >= 1, got 0"),
        ({"seeds": 3}, "study.yaml: seeds: unknown key (did you mean 'seed'?)"),
        ({"reference": "pid"}, "study.yaml: reference: expected one of the study's methods"),
        ({"methods": ["ndo-absk"]}, "study.yaml: unknown method 'ndo-absk' (did you mean 'ndo-absc'?)"),
        ({"draws/plant/keys": ["mass"]}, "study.yaml: draws.plant.keys[0]: not a Table 1 parameter: 'mass'"),
        ({"draws/initial/q0": {"uniform": [0, 1]}}, "study.yaml: draws.initial.q0: not an initial-state entry"),
        (
            {"draws/current/amplitude_scale": {"uniform": [1.5, 0.5]}},
            "study.yaml: draws.current.amplitude_scale.uniform: expected [low, high] with low <= high",
        ),
        (
            {"draws/current/amplitude_scale": {"uniform": ["a", 1]}},
            "study.yaml: draws.current.amplitude_scale.uniform[0]: expected a number, got 'a'",
        ),
        ({"sweep": {"current.scal": [0.5, 2.0, 4]}}, "study.yaml: sweep: current.scal: not a sweepable parameter"),
    ],
)
def test_bad_study_files(tmp_path, changes, message):
    with pytest.raises(ConfigError) as exc:
        load_study(_bad_study(tmp_path, **changes))
    assert str(exc.value).startswith(message), str(exc.value)
    res = CliRunner().invoke(app, ["montecarlo", _bad_study(tmp_path, **changes), "--out", str(tmp_path / "o")])
    assert res.exit_code == 2 and res.output.startswith("error: " + message)


@pytest.mark.parametrize(
    "text,message",
    [
        ("current.scale=0.5:2", "expected NAME=LO:HI:N"),
        ("current.scale=a:2:3", "expected numbers"),
        ("wind.scale=0:1:3", "not a sweepable parameter"),
        ("current.scale=0:1:1", "N >= 2"),
    ],
)
def test_bad_sweep_params(text, message):
    with pytest.raises(ConfigError) as exc:
        parse_sweep(text)
    assert message in str(exc.value)


def test_unknown_scheduler_is_a_clear_error(tmp_path):
    res = CliRunner().invoke(
        app, ["montecarlo", _short_study(tmp_path), "--out", str(tmp_path / "o"), "--scheduler", "tcp://127.0.0.1:9"]
    )
    assert res.exit_code == 2 and res.output.startswith("error: tcp://127.0.0.1:9:")


@pytest.mark.usefixtures("lanes_compiled")
def test_a_study_on_lanes_is_identical_across_workers_and_close_to_the_scalar_one(tmp_path, serial_reference):
    from auvbench.core import jit

    if not jit.ENABLED:
        pytest.skip("the lanes engine is a compiled engine")
    study, ref = serial_reference
    tasks = plan(study, {}, engine="lanes")
    run_chunks(tasks, tmp_path / "one", Execution(jobs=1))
    run_chunks(tasks, tmp_path / "two", Execution(jobs=2))
    lanes_runs = read_chunks(tmp_path / "one", tasks)
    pd.testing.assert_frame_equal(read_chunks(tmp_path / "two", tasks), lanes_runs, check_exact=True)
    pd.testing.assert_frame_equal(lanes_runs, ref, check_exact=False, rtol=1e-9, atol=0.0)
    assert study_folder(tmp_path, study, "montecarlo", {}, "lanes") != study_folder(tmp_path, study, "montecarlo", {})


def test_montecarlo_on_lanes_from_the_command_line(tmp_path, lanes_compiled):
    study_path = _short_study(tmp_path, runs=8, chunk=8)
    res = CliRunner().invoke(app, ["montecarlo", study_path, "--out", str(tmp_path / "o"), "--engine", "auto"])
    assert res.exit_code == 0, res.output
    assert "engine auto" in res.output
    record = json.loads((next((tmp_path / "o" / "studies" / "study").iterdir()) / "study.json").read_text())
    assert record["engine"] == "auto" and record["simulations"] == 32
