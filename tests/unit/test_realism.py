"""Realism: the vehicle's actuators within their limits, sampled control held between samples, its
continuous limit, and deterministic navigation errors."""

import math

import numpy as np
import pytest
import yaml

from auvbench.config import ConfigError, load_method, load_scenario
from auvbench.runs.runner import prepare, run, sensor_errors

SHORT = {"duration": 40.0, "output_interval": 0.01}


@pytest.fixture(scope="module")
def realistic():
    return {m: run(load_scenario("realistic-case2", SHORT), load_method(m)) for m in ("ndo-absc", "los-ndobs")}


def test_stored_actuators_never_exceed_their_limits(realistic):
    a = load_scenario("realistic-case2").actuators
    for res in realistic.values():
        df = res.to_pandas()
        for col, fin in (("delta_s", "stern_planes"), ("delta_r", "rudder")):
            limit = math.radians(a[fin]["max_deg"])
            assert df[col].abs().max() <= limit and df[f"{col}_cmd"].abs().max() <= limit
            rate = np.abs(np.diff(df[col].to_numpy())) / 0.01
            assert rate.max() <= math.radians(a[fin]["rate_deg_s"]) * (1 + 1e-9)
            assert df[f"{col}_dot"].abs().max() <= math.radians(a[fin]["rate_deg_s"]) * (1 + 1e-12)
        assert df["n_prop"].abs().max() <= a["propeller"]["max_rpm"]
        assert df["n_cmd"].abs().max() <= a["propeller"]["max_rpm"]
        assert set(np.unique(df["sat_stern"])) <= {0.0, 1.0}


def test_commands_are_held_over_each_control_period(realistic):
    df = realistic["los-ndobs"].to_pandas()  # 10 Hz control, a row every 0.01 s step
    period = 10
    for col in ("delta_s_cmd", "delta_r_cmd", "n_cmd", "theta_d", "psi_d", "M_cmd", "meas_x"):
        blocks = df[col].to_numpy()[: len(df) // period * period].reshape(-1, period)
        assert np.all(blocks == blocks[:, :1]), col
        assert not np.all(blocks[1:, 0] == blocks[:-1, 0]), col  # and they do change at the samples


def test_the_realistic_run_stores_its_actuators_and_measurements(realistic):
    res = realistic["ndo-absc"]
    cols = res.columns
    assert {"n_prop", "delta_s", "delta_r", "n_cmd", "delta_s_cmd", "delta_r_cmd", "meas_x", "meas_psi"} <= set(cols)
    assert {"sat_stern", "travel_rudder", "mean_abs_stern"} <= set(res.metrics)
    df = res.to_pandas()
    assert df["meas_x"].to_numpy()[0] != df["x"].to_numpy()[0]  # the navigation solution is not the truth
    ideal = run(load_scenario("case2", {"duration": 2.0}), load_method("ndo-absc"))
    assert "n_prop" not in ideal.columns and "meas_x" not in ideal.columns and "sat_stern" not in ideal.metrics


def test_navigation_errors_are_deterministic_per_seed_and_run():
    sc = load_scenario("realistic-case2")
    a, b, c = sensor_errors(sc, 0), sensor_errors(sc, 0), sensor_errors(sc, 1)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert a.shape == (sc.n_steps // sc.control_every + 1, 10)
    assert abs(a[:, 2].std() - 0.01) < 0.001  # depth: white 1 cm
    assert np.all(a[:, [0, 1]].std(axis=0) > 0.05)  # position: white plus the Gauss-Markov drift
    inp = prepare(sc, load_method("ndo-absc"), run=3)
    assert np.array_equal(inp.sensors, sensor_errors(sc, 3))


def test_the_observer_can_be_told_the_command_instead(tmp_path):
    sc = load_scenario("realistic-case2", {"duration": 20.0})
    achieved = run(sc, load_method("los-ndobs")).metrics
    commanded = run(sc, load_method("los-ndobs", {"variants.observer_input": "commanded"})).metrics
    assert achieved["y_e_rmse"] != commanded["y_e_rmse"]
    assert "observer_input" not in load_method("los-ndobs").resolved["variants"]  # the default is not recorded


def _scenario(tmp_path, **changes):
    data = yaml.safe_load(open(load_scenario("realistic-case2").source))
    data.update(changes)
    for k in [k for k, v in changes.items() if v is None]:
        del data[k]
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(data))
    return str(tmp_path / "s.yaml")


def test_bad_realism_configurations(tmp_path):
    with pytest.raises(ConfigError, match="control.rate_hz: expected a rate that divides 1/dt = 100 Hz"):
        load_scenario(_scenario(tmp_path, control={"rate_hz": 30.0}))
    with pytest.raises(ConfigError, match="sensors: the measurements are taken at the control samples"):
        load_scenario(_scenario(tmp_path, control=None))
    with pytest.raises(ConfigError, match="actuators: 'vehicle' needs a vehicle file with an `actuators:` section"):
        v = yaml.safe_load(open(load_scenario("case2").source.replace("case2.yaml", "vehicles/table1.yaml")))
        del v["actuators"]
        (tmp_path / "v.yaml").write_text(yaml.safe_dump(v))
        load_scenario(_scenario(tmp_path, vehicle=str(tmp_path / "v.yaml")))
