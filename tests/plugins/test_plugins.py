"""User laws: the example PID plugin through the API and the CLI, entry points, and contract errors."""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from auvbench import api
from auvbench.cli import app
from auvbench.config import ConfigError, load_method

FIXTURE = Path(__file__).resolve().parents[1] / "fixtures" / "auvbench_pid"
PID_FILE = FIXTURE / "auvbench_pid" / "pid.yaml"


@pytest.fixture(autouse=True)
def _pid_importable(monkeypatch):
    monkeypatch.syspath_prepend(str(FIXTURE))


def _short(case="case2", duration=20.0):
    return api.load_scenario(case, {"duration": duration})


def test_pid_runs_through_the_api_with_its_states():
    res = api.run(_short(), str(PID_FILE))
    assert res.method == "pid" and not res.failed
    df = res.to_pandas()
    assert {"law.int_u", "law.int_theta", "law.int_psi", "y_e", "N_tau"} <= set(df.columns)
    # the law's surge integrator integrates u_d - u_r: it grows while the vehicle accelerates from 0.15 m/s
    assert df["law.int_u"].iloc[50] > 0.0
    assert res.metrics["y_e_rmse"] > 0.0 and res.metrics["peak_N"] > 0.0
    fig = api.plot(res, "errors")
    assert len(fig.axes) == 3


def test_pid_inputs_are_what_the_law_computes():
    from auvbench_pid.law import make

    res = api.run(_short(duration=2.0), str(PID_FILE))
    df = res.to_pandas()
    law = make(load_method(str(PID_FILE)).controller_params["params"], None)
    row = df.iloc[7]
    x = row[["x", "y", "z", "theta", "psi", "u_r", "v_r", "w_r", "q", "r"]].to_numpy(dtype=float)
    X, M, N, _ = law(row["t"], x, row.to_dict(), [row["law.int_u"], row["law.int_theta"], row["law.int_psi"]])
    assert (row["X_tau"], row["M_tau"], row["N_tau"]) == pytest.approx((X, M, N), rel=1e-8, abs=1e-6)


def test_thrust_limits_apply_to_a_user_law(tmp_path):
    data = yaml.safe_load(PID_FILE.read_text())
    data["thrust_limits"] = {"X": 20.0, "M": 2.0, "N": 5.0}
    res = api.run(_short(duration=10.0), data)
    assert res.metrics["peak_X"] <= 20.0 + 1e-12 and res.metrics["peak_N"] <= 5.0 + 1e-12
    assert res.metrics["peak_X"] == pytest.approx(20.0)  # the start-up surge command is clipped


def test_cli_compares_the_plugin_with_the_four(tmp_path):
    res = CliRunner().invoke(
        app, ["run", "case2", "--method", f"all,{PID_FILE}", "--out", str(tmp_path), "--set", "case2.duration=10.0"]
    )
    assert res.exit_code == 0, res.output
    assert json.loads((tmp_path / "case2" / "pid" / "metrics.json").read_text())["diverged"] is False
    table = CliRunner().invoke(app, ["table", "--out", str(tmp_path), "--paper"])
    assert table.exit_code == 0 and "pid" in table.output.splitlines()[0]
    plot = CliRunner().invoke(app, ["plot", "case2", "--out", str(tmp_path)])
    assert plot.exit_code == 0, plot.output


def test_entry_point_registration(monkeypatch):
    import auvbench.model.plugins as plugins

    class EP:
        name = "pid"

        def load(self):
            from auvbench_pid import method_file

            return method_file

    monkeypatch.setattr(plugins, "entry_point_methods", lambda: {"pid": EP()})
    assert load_method("pid").name == "pid"
    with pytest.raises(ConfigError, match="known: .*pid"):
        load_method("pdi")


@pytest.mark.parametrize(
    "entry,message",
    [
        ("nowhere.law:make", "controller.entry: cannot import 'nowhere.law'"),
        ("auvbench_pid.law:nothing", "controller.entry: 'auvbench_pid.law' has no callable 'nothing'"),
        ("not an entry", "controller.entry: expected 'package.module:factory'"),
    ],
)
def test_bad_entries_fail_at_load(tmp_path, entry, message):
    data = yaml.safe_load(PID_FILE.read_text())
    data["controller"]["entry"] = entry
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError) as exc:
        load_method(str(path))
    assert message in str(exc.value)


def test_a_factory_that_rejects_its_params_is_a_clear_error():
    from auvbench.model.plugins import PluginError

    data = yaml.safe_load(PID_FILE.read_text())
    del data["controller"]["params"]["ki_psi"]
    with pytest.raises(PluginError, match="the factory failed: ValueError: missing gains"):
        api.run(_short(duration=1.0), data)


def test_api_accepts_mappings_and_run_many_keeps_order():
    sc = {
        "name": "straight",
        "description": "a line",
        "path": {"type": "line", "s_range": [0.0, 100.0]},
        "initial": {
            "x": 0.0,
            "y": 2.0,
            "z": 1.0,
            "theta": 0.0,
            "psi": 0.1,
            "u_r": 1.0,
            "v_r": 0.0,
            "w_r": 0.0,
            "q": 0.0,
            "r": 0.0,
        },
        "duration": 20.0,
        "dt": 0.01,
    }
    results = api.run_many(sc, ["los-ndobs", "ndo-absc"], jobs=2)
    assert [r.method for r in results] == ["los-ndobs", "ndo-absc"] and results[0].scenario == "straight"
    assert api.run(sc, "los-ndobs").metrics == results[0].metrics


def test_a_law_under_the_compiled_contract_runs_compiled_and_matches_the_interpreted_one():
    from auvbench.model.plugins import CompiledLaw, load_law

    compiled_file = PID_FILE.with_name("pid-compiled.yaml")
    method = load_method(str(compiled_file))
    from auvbench.model.vehicle import make_vehicle, table1_of

    vehicle = make_vehicle(**table1_of(api.load_scenario("case2").vehicle))
    assert isinstance(
        load_law(method.controller_params["entry"], method.controller_params["params"], vehicle), CompiledLaw
    )
    sc = _short(duration=30.0)
    fast, slow = api.run(sc, str(compiled_file)), api.run(sc, str(PID_FILE))
    assert fast.method == "pid-compiled"
    for key in ("x_e_rmse", "y_e_rmse", "z_e_rmse", "y_e_mae", "peak_X", "peak_N"):
        assert fast.metrics[key] == pytest.approx(slow.metrics[key], rel=1e-9), key
    np.testing.assert_allclose(fast.to_pandas()["law.int_psi"], slow.to_pandas()["law.int_psi"], rtol=1e-7, atol=1e-9)


def test_montecarlo_and_tune_work_on_a_user_law(tmp_path):
    from auvbench.studies.tuning import POPULATION

    root = Path(__file__).resolve().parents[2] / "scenarios"
    short = yaml.safe_load((root / "case2.yaml").read_text())
    short["duration"] = 3.0
    (tmp_path / "case2.yaml").write_text(yaml.safe_dump(short))
    study = yaml.safe_load((root / "studies" / "tuning-case2.yaml").read_text())
    study.update(scenario=str(tmp_path / "case2.yaml"), methods=["ndo-absc", str(PID_FILE)], runs=2, chunk_size=1)
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(study))
    out = tmp_path / "o"
    res = CliRunner().invoke(app, ["montecarlo", str(tmp_path / "s.yaml"), "--out", str(out), "--jobs", "1"])
    assert res.exit_code == 0, res.output
    args = ["tune", str(PID_FILE), "--study", str(tmp_path / "s.yaml"), "--budget", str(POPULATION * 2)]
    res = CliRunner().invoke(app, [*args, "--heldout", "0", "--out", str(out), "--jobs", "1"])
    assert res.exit_code == 0, res.output
    tuned = load_method(str(out / "tuned" / "pid.yaml"))
    assert tuned.name == "pid-tuned" and tuned.controller_params["entry"] == "auvbench_pid.law:make"
    assert tuned.controller_params["params"]["kp_psi"] != 20.0  # the law's own gain was searched


def test_user_law_errors_are_one_line_exit_2(tmp_path):
    data = yaml.safe_load(PID_FILE.read_text())
    del data["controller"]["params"]["ki_psi"]
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump(data))
    res = CliRunner().invoke(app, ["run", "case2", "-m", str(tmp_path / "bad.yaml"), "--out", str(tmp_path / "o")])
    assert res.exit_code == 2 and res.output.startswith("error: pid: auvbench_pid.law:make: the factory failed")
    assert not (tmp_path / "o").exists()  # stopped before any run
    (tmp_path / "raising.py").write_text(
        "def make(params, vehicle):\n"
        "    def law(t, x, s, z):\n"
        "        if t > 0.5:\n"
        "            raise ZeroDivisionError('oops')\n"
        "        return 0.0, 0.0, 0.0, ()\n"
        "    return law\n"
    )
    data = {
        "description": "raises",
        "name": "raiser",
        "guidance": {"type": "los"},
        "controller": {"type": "python", "entry": "raising:make"},
    }
    (tmp_path / "raiser.yaml").write_text(yaml.safe_dump(data))
    import sys

    sys.path.insert(0, str(tmp_path))
    try:
        res = CliRunner().invoke(
            app,
            [
                "run",
                "case2",
                "-m",
                str(tmp_path / "raiser.yaml"),
                "--out",
                str(tmp_path / "o2"),
                "--set",
                "case2.duration=2.0",
            ],
        )
    finally:
        sys.path.remove(str(tmp_path))
    assert res.exit_code == 2
    assert "error: raiser (raising:make): the law raised ZeroDivisionError: oops (at t = 0.5" in res.output
    assert "Traceback" not in res.output
