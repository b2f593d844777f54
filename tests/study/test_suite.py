"""Suites: validation, paired draws per family, bit-identical scoreboards across executors, resume after a kill,
methods that cannot run a family, the suite command and --compare."""

import json
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml
from typer.testing import CliRunner

from auvbench.cli import app
from auvbench.config import ConfigError, load_method, load_suite
from auvbench.config.suite import family_seed
from auvbench.studies.execution import Execution
from auvbench.studies.suite import run_suite
from tests.study.interrupt import kill_part_way

ROOT = Path(__file__).resolve().parents[2]
PID = ROOT / "tests" / "fixtures" / "auvbench_pid" / "auvbench_pid" / "pid.yaml"
DRAWS = {
    "current": {"amplitude_scale": {"uniform": [0.5, 1.5]}, "phase_offset": {"uniform": [-3.0, 3.0]}},
    "initial": {"y": {"normal": [0.0, 1.0]}},
}


def _short(tmp_path, name, duration=5.0):
    scenario = yaml.safe_load((ROOT / "scenarios" / f"{name}.yaml").read_text())
    scenario["duration"] = duration
    path = tmp_path / f"short-{name}.yaml"
    path.write_text(yaml.safe_dump(scenario))
    return str(path)


def _suite(tmp_path, runs=3, chunk=1, families=None, **changes):
    """A two-family suite on 5 s scenarios, so it runs in seconds."""
    fams = (
        families
        if families is not None
        else [
            {"name": "c2", "group": "paper", "scenario": _short(tmp_path, "case2"), "runs": runs, "draws": DRAWS},
            {"name": "hx", "group": "paths", "scenario": _short(tmp_path, "helix-dive"), "runs": runs, "draws": DRAWS},
        ]
    )
    doc = {"description": "a short test suite", "seed": 7, "chunk_size": chunk, "families": fams, **changes}
    path = tmp_path / "mini.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return str(path)


def _board_bytes(out):
    return (Path(out) / "suites" / "mini" / "scoreboard.json").read_bytes()


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("suite")
    suite = load_suite(_suite(tmp))
    result = run_suite(suite, tmp / "serial", Execution(jobs=1, progress_bar=False))
    return tmp, suite, result


def test_families_draw_from_their_own_seeds_and_pair_the_methods(serial):
    _, suite, result = serial
    assert [f.study.seed for f in suite.families] == [family_seed(7, "c2"), family_seed(7, "hx")]
    assert family_seed(7, "c2") != family_seed(7, "hx") and family_seed(7, "c2") == family_seed(7, "c2")
    assert all([m.name for m in fam.study.methods] == list(suite.baselines) for fam in suite.families)
    more = load_suite(suite.source, [load_method("ndo-absc-projected")])
    assert more.draws_hash == suite.draws_hash and more.hash != suite.hash  # a method more: the same draws
    assert load_suite(suite.source, seed=8).draws_hash != suite.draws_hash
    runs = pd.read_csv(Path(result.record["families"]["c2"]) / "runs.csv")
    drawn = [c for c in runs.columns if c.endswith(("_scale", "_offset"))]
    assert (runs.groupby("run")[drawn].nunique() == 1).all().all()  # same conditions for every method
    assert result.board["families"][0]["runs"] == 3 and len(result.board["rows"]) == 2 * 4


def test_scoreboard_is_bit_identical_across_workers_and_executors(tmp_path, serial):
    tmp, suite, _ = serial
    reference = _board_bytes(tmp / "serial")
    run_suite(suite, tmp_path / "pool", Execution(jobs=2, progress_bar=False))
    assert _board_bytes(tmp_path / "pool") == reference
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        run_suite(suite, tmp_path / "dask", Execution(jobs=1, scheduler=cluster.scheduler_address, progress_bar=False))
    assert _board_bytes(tmp_path / "dask") == reference


def test_scoreboard_json_follows_its_schema(serial):
    jsonschema = pytest.importorskip("jsonschema")
    from auvbench.studies.scoreboard import json_schema

    tmp, _, _ = serial
    jsonschema.validate(json.loads(_board_bytes(tmp / "serial")), json_schema())
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({"schema": "auvbench-scoreboard/1"}, json_schema())


def test_a_killed_suite_resumes_to_the_same_scoreboard(tmp_path, serial):
    tmp, _, _ = serial
    path = _suite(tmp_path, runs=60, chunk=1, families=None)
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "auvbench.cli", "suite", path, "--out", str(out), "--jobs", "1", "--engine", "scalar"]
    root = out / "suites" / "mini" / "studies"
    done = kill_part_way(cmd, lambda: len(list(root.glob("*/*/chunks/*.csv"))))
    assert 3 <= done < 120, "the suite should have been killed part-way"
    assert not (out / "suites" / "mini" / "scoreboard.json").exists()
    suite = load_suite(path)
    record = run_suite(suite, out, Execution(jobs=1, progress_bar=False)).record
    assert record["chunks_resumed"] == done
    run_suite(suite, tmp_path / "full", Execution(jobs=2, progress_bar=False))
    assert (out / "suites" / "mini" / "scoreboard.json").read_bytes() == _board_bytes(tmp_path / "full")


def test_a_law_that_cannot_run_a_family_is_left_out_of_it_and_of_the_aggregate(tmp_path, monkeypatch):
    monkeypatch.syspath_prepend(str(PID.parent.parent))
    fams = [
        {"name": "c2", "group": "paper", "scenario": _short(tmp_path, "case2"), "runs": 2, "draws": DRAWS},
        {"name": "real", "group": "realism", "scenario": _short(tmp_path, "realistic-case2"), "runs": 2},
    ]
    law = load_method(str(PID))
    suite = load_suite(_suite(tmp_path, families=fams), [law])
    real = suite.families[1]
    assert [m.name for m in real.study.methods] == list(suite.baselines)
    assert real.excluded[0][0] == "pid" and "continuous control only" in real.excluded[0][1]
    board = run_suite(suite, tmp_path / "out", Execution(jobs=1, progress_bar=False)).board
    assert board["common_families"] == ["c2"]
    assert {r["method"] for r in board["rows"] if r["family"] == "real"} == set(suite.baselines)
    assert [a["families"] for a in board["aggregate"]] == [1] * 5


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"colour": 1}, "colour"),
        ({"families": []}, "families"),
        ({"baselines": ["nope"]}, "baselines: unknown method 'nope'"),
        ({"seed": -1}, "seed"),
    ],
)
def test_bad_suite_files_are_one_line_errors(tmp_path, change, message):
    path = _suite(tmp_path, **change)
    with pytest.raises(ConfigError, match=message.replace("(", r"\(")) as info:
        load_suite(path)
    assert "\n" not in str(info.value) and "mini.yaml" in str(info.value)


def test_bad_families_are_named(tmp_path):
    c2 = {"name": "c2", "group": "paper", "scenario": _short(tmp_path, "case2"), "runs": 2}
    with pytest.raises(ConfigError, match=r"families\[1\]: name: the family 'c2' is listed twice"):
        load_suite(_suite(tmp_path, families=[c2, c2]))
    with pytest.raises(ConfigError, match=r"families\[0\] \(c2\): scenario: unknown scenario 'nope'"):
        load_suite(_suite(tmp_path, families=[{**c2, "scenario": "nope"}]))
    with pytest.raises(ConfigError, match=r"families\[0\] \(c2\): draws.initial.bogus: not an initial-state entry"):
        load_suite(_suite(tmp_path, families=[{**c2, "draws": {"initial": {"bogus": {"normal": [0, 1]}}}}]))
    with pytest.raises(ConfigError, match=r"families\[0\].*runs"):
        load_suite(_suite(tmp_path, families=[{**c2, "runs": 0}]))


def test_bundled_suites_load():
    for name in ("standard", "quick"):
        suite = load_suite(name)
        assert len(suite.families) == 9 and {f.group for f in suite.families} >= {"paper", "realism", "remus"}
    assert load_suite("quick").families[0].study.runs == 2


def test_suite_command_writes_the_scoreboard_and_compares(tmp_path):
    path = _suite(tmp_path, runs=2, chunk=2)
    runner = CliRunner()
    res = runner.invoke(app, ["suite", path, "--out", str(tmp_path / "a"), "--jobs", "1"])
    assert res.exit_code == 0, res.output
    assert "best mean score first" in res.output and "IQM [CI] (its rank)" in res.output  # the standing, both ways
    folder = tmp_path / "a" / "suites" / "mini"
    for name in ("scoreboard.md", "scoreboard.csv", "scoreboard.json", "aggregates.png", "scores.png", "profiles.png",
                 "ecdf.png", "poi.png"):  # fmt: skip
        assert (folder / name).is_file(), name
    same = runner.invoke(app, ["suite", "--compare", str(folder), str(folder / "scoreboard.json")])
    assert same.exit_code == 0 and "0 significant difference(s)" in same.output
    board = json.loads((folder / "scoreboard.json").read_text())
    row = board["rows"][0]
    row["score_iqm"], row["score_iqm_low"], row["score_iqm_high"] = 9.0, 8.5, 9.5  # far outside its interval
    (tmp_path / "b.json").write_text(json.dumps(board))
    diff = runner.invoke(app, ["suite", "--compare", str(folder), str(tmp_path / "b.json")])
    assert diff.exit_code == 0 and "1 significant difference(s)" in diff.output
    assert f"significant: c2 / {row['method']} / IQM normalised score" in diff.output


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["suite"], "expected a suite"),
        (["suite", "nope"], "unknown suite 'nope'"),
        (["suite", "quick", "--n", "0"], "--n: expected an integer >= 1"),
        (["suite", "quick", "--method", "nope"], "unknown method 'nope'"),
        (["suite", "quick", "--compare", "a.json", "b.json"], "not both"),
        (["suite", "--compare", "missing.json", "b.json"], "missing.json"),
    ],
)
def test_suite_command_errors_are_one_line(tmp_path, args, message):
    res = CliRunner().invoke(app, [*args, "--out", str(tmp_path)] if "--compare" not in args else args)
    assert res.exit_code == 2, res.output
    assert message in res.output and "Traceback" not in res.output


def test_compare_refuses_what_is_not_a_scoreboard(tmp_path):
    (tmp_path / "x.json").write_text('{"a": 1}')
    (tmp_path / "y.json").write_text("not json")
    runner = CliRunner()
    res = runner.invoke(app, ["suite", "--compare", str(tmp_path / "x.json"), str(tmp_path / "x.json")])
    assert res.exit_code == 2 and "not a scoreboard" in res.output
    res = runner.invoke(app, ["suite", "--compare", str(tmp_path / "y.json"), str(tmp_path / "x.json")])
    assert res.exit_code == 2 and "not a scoreboard (not JSON" in res.output
