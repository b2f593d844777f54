"""The contenders in the engine (issue 28): the 2024 ALOS, whose estimates converge to the crab angles on a
straight line in a constant current (as Fossen & Aguiar 2024 prove), and MSS's LOS observer and fin
autopilots on REMUS 100."""

import copy
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from auvbench import api
from auvbench.core.errors import ConfigError

ROOT = Path(__file__).resolve().parents[2] / "scenarios"


def _straight_in_a_current(duration: float) -> dict:
    return {
        "name": "straight-current",
        "description": "a horizontal line along x, a constant current across it and upwards",
        "path": {"type": "line", "s_range": [0.0, 100.0]},
        "current": {"u": 0.0, "v": 0.3, "w": -0.1},  # earth frame: to starboard of the path, and up
        "initial": {
            "x": 0.0,
            "y": 3.0,
            "z": 2.0,
            "theta": 0.0,
            "psi": 0.0,
            "u_r": 1.5,
            "v_r": 0.0,
            "w_r": 0.0,
            "q": 0.0,
            "r": 0.0,
        },  # fmt: skip
        "duration": duration,
        "dt": 0.01,
        "output_interval": 0.1,
    }


def _crab_angles(df, t: float):
    """(alpha_c, beta_c) at t from the stored positions: the heading off the course over ground, the pitch off
    the flight-path angle (what the 2024 law's estimates converge to: psi = course - beta_c, theta = gamma +
    alpha_c, by its desired angles at zero path error)."""
    i = int(np.searchsorted(df["t"].to_numpy(), t))
    dx, dy, dz = (df[k].iloc[i + 1] - df[k].iloc[i - 1] for k in ("x", "y", "z"))
    course, gamma = math.atan2(dy, dx), -math.atan2(dz, math.hypot(dx, dy))
    return df["theta"].iloc[i] - gamma, course - df["psi"].iloc[i], i


def test_alos3d_estimates_converge_to_the_crab_angles_on_a_line_in_a_current():
    res = api.run(_straight_in_a_current(300.0), "alos3d-bs")
    assert not res.failed
    df = res.to_pandas()
    errors = []
    for t in (150.0, 200.0, 250.0, 299.0):  # after the start-up's overshoot (alpha_hat crosses alpha_c at ~100 s)
        alpha_c, beta_c, i = _crab_angles(df, t)
        errors.append((abs(df["alpha_hat"].iloc[i] - alpha_c), abs(df["beta_hat"].iloc[i] - beta_c)))
    a, b = np.array(errors).T
    assert np.all(np.diff(a) < 0.0) and np.all(np.diff(b) < 0.0)  # the estimation errors shrink
    assert a[-1] < 1e-4 and b[-1] < 1e-4  # to within 1e-4 rad of the crab angles at 300 s (from ~5e-3 at 150 s)
    end = df.iloc[-1]
    assert abs(end["y_e"]) < 1e-3 and abs(end["z_e"]) < 1e-3  # on the path
    # the crab angles are the current's: a 0.3 m/s current across the path takes beta_c ~ asin(0.3/1.8)
    assert abs(end["beta_hat"] - math.asin(0.3 / end["u_r"])) < 0.01 and end["alpha_hat"] < -0.03


def _remus_line(**changes) -> dict:
    """remus-case2 (10 Hz control, DVL-INS errors) on a straight line, no current or disturbance, at speed."""
    data = copy.deepcopy(yaml.safe_load((ROOT / "remus-case2.yaml").read_text()))
    data.update(name="remus-line", path={"type": "line", "s_range": [0.0, 100.0]}, disturbance={},
                current={"u": 0.0, "v": 0.0, "w": 0.0}, duration=200.0)  # fmt: skip
    data["initial"].update(u_r=1.5, psi=0.0, y=5.0, z=2.0)
    data.update(changes)
    return data


@pytest.mark.parametrize("method", ["alos3d-smc", "ilos-smc"])
def test_mss_autopilots_bring_remus_onto_a_line(method):
    res = api.run(_remus_line(), method)
    assert not res.failed
    df = res.to_pandas()
    start, end = df.iloc[0], df.iloc[-1]
    assert abs(start["y_e"]) > 4.0 and abs(end["y_e"]) < 1.0 and abs(end["z_e"]) < 0.2
    assert abs(end["psi"]) < 0.05 and abs(end["r"]) < 0.01
    assert np.max(np.abs(df["delta_r"])) > 0.0 and end["n_prop"] > 1200.0  # the fins and propeller did it


def test_the_observer_and_autopilot_states_move_only_at_the_samples():
    res = api.run(_remus_line(duration=5.0, output_interval=0.01), "alos3d-smc")
    df = res.to_pandas()
    for name in ("los_psi", "los_r", "int_psi", "int_theta"):
        steps = np.flatnonzero(np.diff(df[name].to_numpy()) != 0.0) + 1
        assert len(steps) > 10 and np.all(steps % 10 == 0), name  # rows every step (0.01 s), samples every 10


def test_the_observer_starts_at_the_guidance_angles():
    res = api.run(_remus_line(duration=1.0), "alos3d-smc")
    row = res.to_pandas().iloc[0]
    assert row["los_psi"] == pytest.approx(row["psi_d"]) and row["los_r"] == 0.0
    assert row["psi_d"] == pytest.approx(-math.atan(5.0 / 20.0), abs=0.01)  # the 2024 law's at y_e = 5 m


def test_an_autopilot_needs_the_vehicles_own_actuators():
    with pytest.raises(ConfigError, match="alos3d-smc: controller.type: 'autopilot' commands the rudder"):
        api.run("case2", "alos3d-smc")


def test_an_ideal_run_with_a_los_observer_tracks_the_observers_references():
    """The ideal pieces (the ideal scalar loop and the lanes engine) leave the LOS observer out, so a method
    with one takes the general loop on an ideal problem: its references are the observer's states, not the
    guidance law's angles (what a run that took the ideal loop would silently use)."""
    from auvbench.config import load_method, load_scenario
    from auvbench.core.layout import ix, sx
    from auvbench.runs.runner import prepare
    from auvbench.sim import engine, lanes

    sc = load_scenario("case2", {"duration": 20.0})
    with_los = load_method("alos3d-bs", {"los_observer": {"K_f": 0.5}})
    inp = prepare(sc, with_los)
    assert (
        lanes.unsupported(inp)
        and not lanes.method_supported(with_los)
        and lanes.method_supported(load_method("alos3d-bs"))
    )
    res = engine.simulate(inp)
    n = res.n_stored
    np.testing.assert_array_equal(res.signals[:n, sx.psi_d], res.states[:n, ix.los_psi])
    np.testing.assert_array_equal(res.signals[:n, sx.theta_d], res.states[:n, ix.los_theta])
    plain = engine.simulate(prepare(sc, load_method("alos3d-bs")))
    assert np.abs(plain.signals[1:n, sx.psi_d] - res.signals[1:n, sx.psi_d]).max() > 1e-6
