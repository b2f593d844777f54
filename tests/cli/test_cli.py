"""Every command of the CLI, its files and its error paths (typer's CliRunner)."""

import json
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from auvbench import __version__
from auvbench.cli import app

ROOT = Path(__file__).resolve().parents[2] / "scenarios"
SHORT = ["--set", "case1.duration=4.0", "--set", "case2.duration=4.0"]


def invoke(*args):
    return CliRunner().invoke(app, list(args))


@pytest.fixture(scope="module")
def short_results(tmp_path_factory):
    out = tmp_path_factory.mktemp("results")
    res = invoke("run", "all", "--method", "all", "--out", str(out), *SHORT)
    assert res.exit_code == 0, res.output
    return out


def test_version():
    res = invoke("--version")
    assert res.exit_code == 0 and res.output.strip() == f"auvbench {__version__}"


def test_list_shows_bundled_files_one_line_each():
    res = invoke("list")
    assert res.exit_code == 0
    for name in ("case1", "case2", "alos-bs", "los-ndobs", "ilos-ndobs", "ndo-absc", "open-loop", "table1", "quick"):
        line = next(ln for ln in res.output.splitlines() if ln.strip().startswith(name + " "))
        assert len(line.split()) > 2  # the name and its description


def test_run_writes_every_file_and_the_manifest(short_results):
    for case in ("case1", "case2"):
        for method in ("alos-bs", "los-ndobs", "ilos-ndobs", "ndo-absc"):
            folder = short_results / case / method
            metrics = json.loads((folder / "metrics.json").read_text())
            manifest = json.loads((folder / "manifest.json").read_text())
            head = (folder / "trajectory.csv").read_text().splitlines()[0].split(",")
            assert metrics["diverged"] is False and metrics["n_samples"] == 401
            assert metrics["config_hash"] == manifest["config_hash"]
            assert manifest["scenario_config"]["duration"] == 4.0  # the override is in the resolved config
            assert manifest["overrides"][case] == {"duration": 4.0}
            for col in ("t", "x", "psi", "alpha_hat", "y_e", "psi_d", "tau_hat_q", "tau_q", "N_tau"):
                assert col in head
    assert not list(short_results.rglob("*.tmp"))  # atomic writes leave no temporary files


def test_run_comma_separated_methods_and_paths(tmp_path):
    res = invoke(
        "run",
        str(ROOT / "case1.yaml"),
        "--method",
        "los-ndobs,ilos-ndobs",
        "--out",
        str(tmp_path),
        "--set",
        "case1.duration=1.0",
    )
    assert res.exit_code == 0, res.output
    assert sorted(p.name for p in (tmp_path / "case1").iterdir()) == ["ilos-ndobs", "los-ndobs"]


def test_table_layout_and_files(short_results):
    res = invoke("table", "--out", str(short_results))
    assert res.exit_code == 0, res.output
    lines = res.output.splitlines()
    assert "I ALOS+BS" in lines[0] and "IV NDO-ABSC" in lines[0]
    assert sum(1 for ln in lines[2:] if ln.startswith("| case")) == 8  # 2 cases x 4 indicators
    assert "Metrics over t in [0, 4] s at every step of dt = 0.01 s" in res.output
    for suffix in ("md", "csv", "tex"):
        assert (short_results / f"table.{suffix}").is_file()


def test_table_paper_shows_values_and_deviations(short_results):
    res = invoke("table", "--out", str(short_results), "--paper")
    assert res.exit_code == 0, res.output
    assert "(paper 0.0753, " in res.output and "(paper 0.5055, " in res.output
    assert "Paper's claim 'the proposed method (IV) is best', per cell" in res.output


@pytest.mark.parametrize("fmt,marker", [("csv", "case,indicator,"), ("latex", "\\begin{tabular}")])
def test_table_formats(short_results, fmt, marker):
    res = invoke("table", "--out", str(short_results), "--format", fmt)
    assert res.exit_code == 0 and marker in res.output


def test_failed_run_is_reported_and_exits_1(tmp_path):
    res = invoke(
        "run",
        "case1",
        "--method",
        "open-loop",
        "--out",
        str(tmp_path),
        "--set",
        "case1.duration=30.0",
        "--set",
        "case1.limits.cross_track=1.0",
    )
    assert res.exit_code == 1
    assert "case1/open-loop: FAILED at t =" in res.output
    metrics = json.loads((tmp_path / "case1" / "open-loop" / "metrics.json").read_text())
    assert metrics["diverged"] is True and metrics["t_diverged"] > 0
    table = invoke("table", "--out", str(tmp_path))
    assert table.exit_code == 0 and "failed at" in table.output


def _bad(tmp_path, mutate) -> str:
    data = yaml.safe_load((ROOT / "case2.yaml").read_text())
    mutate(data)
    path = tmp_path / "case2.yaml"
    path.write_text(yaml.safe_dump(data))
    return str(path)


@pytest.mark.parametrize(
    "mutate,message",
    [
        (
            lambda d: d["current"]["u"][1]["terms"][0].update(omega="fast"),
            "case2.yaml: current.u[1].terms[0].omega: expected a number, got 'fast'",
        ),
        (lambda d: d.update(speed=2.0), "case2.yaml: speed: unknown key"),
        (lambda d: d.update(dt=-0.01), "case2.yaml: dt: expected a number > 0.0, got -0.01"),
        (lambda d: d.update(dt=0.03), "case2.yaml: dt: expected a step that divides"),
        (lambda d: d["initial"].update(theta="level"), "case2.yaml: initial.theta: expected a number, got 'level'"),
    ],
)
def test_bad_scenario_is_one_line_exit_2_and_writes_nothing(tmp_path, mutate, message):
    out = tmp_path / "out"
    res = invoke("run", _bad(tmp_path, mutate), "--method", "all", "--out", str(out))
    assert res.exit_code == 2
    assert res.output.startswith(f"error: {message}")
    assert len(res.output.strip().splitlines()) == 1
    assert "Traceback" not in res.output and not out.exists()


@pytest.mark.parametrize(
    "args,message",
    [
        (["run", "case2", "--method", "ndo-absk"], "error: unknown method 'ndo-absk' (did you mean 'ndo-absc'?)"),
        (["run", "case9"], "error: unknown scenario 'case9'"),
        (
            ["run", "case2", "-m", "los-ndobs", "--set", "ndo-absc.guidance.k_alpha=1"],
            "error: --set ndo-absc.guidance.k_alpha=1: 'ndo-absc' is not a selected case or method",
        ),
        (["run", "case2", "-m", "ndo-absc", "--set", "k_alpha=1"], "error: --set k_alpha=1: expected NAME.KEY=VALUE"),
        (
            ["run", "case2", "--method", "ndo-absc", "--set", "ndo-absc.guidance.k_alpha=fast"],
            "error: ndo-absc.yaml (with --set): guidance.k_alpha: expected a number, got 'fast'",
        ),
        (["table", "--format", "html"], "error: --format: expected one of markdown, csv, latex, got 'html'"),
    ],
)
def test_bad_command_lines(tmp_path, args, message):
    res = invoke(*args, "--out", str(tmp_path / "out"))
    assert res.exit_code == 2
    assert res.output.startswith(message), res.output
    assert "Traceback" not in res.output


def test_table_without_results(tmp_path):
    res = invoke("table", "--out", str(tmp_path))
    assert res.exit_code == 2 and res.output.startswith(f"error: {tmp_path}: no results found")


def test_schema_command(tmp_path):
    res = invoke("schema", "--out", str(tmp_path))
    assert res.exit_code == 0
    assert json.loads((tmp_path / "auvbench-scenario.schema.json").read_text())["title"] == "ScenarioFile"
    assert json.loads((tmp_path / "auvbench-suite.schema.json").read_text())["title"] == "SuiteFile"
    assert json.loads((tmp_path / "auvbench-scoreboard.schema.json").read_text())["$id"] == "auvbench-scoreboard/1"


def test_parallel_runs_equal_serial_runs(tmp_path):
    args = ["run", "all", "--method", "all", *SHORT]
    assert invoke(*args, "--out", str(tmp_path / "serial"), "--jobs", "1").exit_code == 0
    assert invoke(*args, "--out", str(tmp_path / "parallel"), "--jobs", "2").exit_code == 0
    for path in sorted((tmp_path / "serial").rglob("*")):
        if path.is_file() and path.name != "manifest.json":  # the manifest records the wall time
            twin = tmp_path / "parallel" / path.relative_to(tmp_path / "serial")
            assert path.read_bytes() == twin.read_bytes(), path
    m1 = json.loads((tmp_path / "serial" / "case2" / "ndo-absc" / "manifest.json").read_text())
    m2 = json.loads((tmp_path / "parallel" / "case2" / "ndo-absc" / "manifest.json").read_text())
    assert m1["config_hash"] == m2["config_hash"] and m1["scenario_config"] == m2["scenario_config"]


@pytest.mark.parametrize("scenario", ["helix-dive", "waypoints-case1", "gauss-markov-case2"])
def test_new_scenarios_pass_through_run_table_plot_and_montecarlo(tmp_path, scenario):
    out = str(tmp_path / "o")
    res = invoke("run", scenario, "--method", "all", "--out", out, "--set", f"{scenario}.duration=8.0")
    assert res.exit_code == 0, res.output
    assert invoke("table", "--out", out).exit_code == 0
    assert invoke("plot", scenario, "--out", out).exit_code == 0
    assert (tmp_path / "o" / scenario / "figures" / "path-3d.png").is_file()
    short = yaml.safe_load((ROOT / f"{scenario}.yaml").read_text())
    short["duration"] = 8.0
    (tmp_path / f"{scenario}.yaml").write_text(yaml.safe_dump(short))
    study = yaml.safe_load((ROOT / "studies" / "robustness-case2.yaml").read_text())
    study.update(scenario=str(tmp_path / f"{scenario}.yaml"), runs=2, chunk_size=2)
    (tmp_path / "study.yaml").write_text(yaml.safe_dump(study))
    res = invoke("montecarlo", str(tmp_path / "study.yaml"), "--out", out, "--jobs", "1")
    assert res.exit_code == 0, res.output


def test_factors_writes_the_attribution_and_its_ideal_row_is_the_ideal_run(tmp_path):
    from auvbench.config import load_method, load_scenario
    from auvbench.runs.runner import run
    from auvbench.studies.factors import configurations

    data = yaml.safe_load((ROOT / "realistic-case2.yaml").read_text())
    data.update(duration=20.0, vehicle=str(ROOT / "vehicles" / "table1.yaml"))
    path = tmp_path / "short-realistic.yaml"
    path.write_text(yaml.safe_dump(data))
    res = invoke("factors", str(path), "-m", "los-ndobs,ndo-absc", "--out", str(tmp_path / "out"))
    assert res.exit_code == 0, res.output
    folder = tmp_path / "out" / "factors" / "short-realistic"
    assert {p.name for p in folder.iterdir()} == {"factors.md", "factors.csv", "factors.json", "factors.png"}
    rows = json.loads((folder / "factors.json").read_text())["rows"]
    sc = load_scenario(str(path))
    assert len(rows) == 2 * len(configurations(sc))
    ideal = load_scenario(str(path), {"actuators": "ideal", "control": None, "sensors": None})
    for m in ("los-ndobs", "ndo-absc"):
        row = next(r for r in rows if r["configuration"] == "ideal" and r["method"] == m)
        assert row["y_e_rmse"] == run(ideal, load_method(m)).metrics["y_e_rmse"]
        everything = next(r for r in rows if r["configuration"].count("+") == 2 and r["method"] == m)
        assert everything["y_e_rmse"] == run(sc, load_method(m)).metrics["y_e_rmse"]  # the scenario as it is
    assert "What breaks which method" in (folder / "factors.md").read_text()
