"""Tuning and calibration: objectives by hand, determinism, exact budgets, resume, end to end."""

import json
import math
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from auvbench.cli import app
from auvbench.config import ConfigError, load_method, load_scenario, load_study
from auvbench.studies.tuning import (
    POPULATION,
    decode,
    log_ratio_loss,
    objective_value,
    run_search,
    search_bounds,
    tune,
)

ROOT = Path(__file__).resolve().parents[2]
OBJ = {"metrics": ["y_e_rmse", "z_e_rmse"], "divergence_penalty": 10.0, "torque_penalty": 1.0}
LIMITS = {"X": 80.0, "M": 30.0, "N": 30.0}  # hand-made limits of the objective's arithmetic


def test_objective_on_hand_made_metrics():
    ok = {"diverged": False, "y_e_rmse": 0.2, "z_e_rmse": 0.1, "peak_X": 40.0, "peak_M": 10.0, "peak_N": 60.0}
    # 0.3 of errors + (60/30 - 1) = 1.0 of torque excess
    assert objective_value([ok], OBJ, LIMITS) == pytest.approx(1.3)
    assert objective_value([ok], OBJ, None) == pytest.approx(0.3)
    # a failed draw counts the divergence penalty; the mean is over all draws
    assert objective_value([ok, {"diverged": True}], OBJ, LIMITS) == pytest.approx((1.3 + 10.0) / 2)


def test_calibration_loss_on_hand_made_metrics():
    paper = {"y_e_mae": 0.0753, "y_e_rmse": 0.1460, "z_e_mae": 0.0502, "z_e_rmse": 0.1029}  # Table 2, IV
    exact = {"diverged": False, **paper}
    assert log_ratio_loss({"case1": exact}, "ndo-absc") == pytest.approx(0.0, abs=1e-24)
    double = {"diverged": False, **{k: 2 * v for k, v in paper.items()}}
    assert log_ratio_loss({"case1": double}, "ndo-absc") == pytest.approx(4 * math.log(2.0) ** 2)
    assert log_ratio_loss({"case1": {"diverged": True}}, "ndo-absc") == 25.0


def test_search_space_decoding_and_bounds():
    m = load_method("ndo-absc")
    bounds = search_bounds(m)
    assert bounds[0] == pytest.approx((math.log10(0.05), math.log10(5.0)))
    values = decode(m, [b[0] for b in bounds])
    assert values["k_alpha"] == pytest.approx(0.05) and values["h"] == pytest.approx(0.5)
    tied = m.with_params({"h": 7.0})
    assert tied.controller_params["h_1"] == tied.controller_params["h_3"] == 7.0
    assert m.controller_params["h_1"] == 5.0  # the original is unchanged


def _short(tmp_path, duration=3.0):
    """Short copies of case1/case2 (same names, so the paper's values apply) and a tiny training study."""
    for case in ("case1", "case2"):
        data = yaml.safe_load((ROOT / "scenarios" / f"{case}.yaml").read_text())
        data["duration"] = duration
        (tmp_path / f"{case}.yaml").write_text(yaml.safe_dump(data))
    study = yaml.safe_load((ROOT / "scenarios" / "studies" / "tuning-case2.yaml").read_text())
    study.update(scenario=str(tmp_path / "case2.yaml"), runs=2)
    (tmp_path / "train.yaml").write_text(yaml.safe_dump(study))
    return tmp_path / "train.yaml"


def test_same_seed_same_gains_and_exact_budget(tmp_path):
    study = load_study(str(_short(tmp_path)))
    m = load_method("los-ndobs")
    budget = 3 * POPULATION * study.runs + 5  # 3 generations; the 5 left over cannot make a 4th
    a = tune(study, m, budget, 7, tmp_path / "a", jobs=1)
    b = tune(study, m, budget, 7, tmp_path / "b", jobs=2)
    assert a["values"] == b["values"] and a["objective"] == b["objective"]
    assert a["simulations"] == 3 * POPULATION * study.runs <= budget
    assert a["generations"] == 3
    c = tune(study, m, budget, 8, tmp_path / "c", jobs=1)
    assert c["values"] != a["values"]
    with pytest.raises(ValueError, match="below one generation"):
        tune(study, m, POPULATION * study.runs - 1, 7, tmp_path / "d", jobs=1)


class _Bowl:
    """A stand-in objective on lanes: a bowl, recording how many points each call of :meth:`many` gets."""

    engine = "lanes"

    def __init__(self):
        self.calls = []

    def __call__(self, x):
        return self.many([x])[0]

    def many(self, xs):
        self.calls.append(len(xs))
        return [float(sum((v - 1.0) ** 2 for v in x)) for x in xs]


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_generation_on_lanes_is_evaluated_in_whole_shares(tmp_path, jobs):
    # scipy hands the map a wrapper of its own around the objective; the map must still evaluate each worker's
    # share of a generation in one call (on lanes: the runs of its points side by side), not point by point
    bowl = _Bowl()
    run_search(bowl, load_method("los-ndobs"), 3 * POPULATION, 1, 0, tmp_path / "ckpt.json", jobs, "bowl")
    assert sum(bowl.calls) == 3 * POPULATION
    assert bowl.calls == [POPULATION // jobs] * (3 * jobs)


def test_tuning_resumes_from_its_checkpoint(tmp_path):
    study = load_study(str(_short(tmp_path)))
    m = load_method("ilos-ndobs")
    first = tune(study, m, 2 * POPULATION * study.runs, 3, tmp_path, jobs=1)
    ckpt = next((tmp_path / "tuned" / "checkpoints").glob("ilos-ndobs-*.json"))
    cache = json.loads(ckpt.read_text())
    assert len(cache) == 2 * POPULATION
    again = tune(study, m, 2 * POPULATION * study.runs, 3, tmp_path, jobs=1)  # replayed from the cache
    assert again["values"] == first["values"]
    tuned = load_method(first["file"])
    assert tuned.name == "ilos-ndobs-tuned" and tuned.resolved["provenance"]["budget"] == 2 * POPULATION * 2
    assert tuned.guidance_params["sigma_y"] == tuned.guidance_params["sigma_z"]  # tied


def test_tune_and_calibrate_end_to_end(tmp_path):
    train = _short(tmp_path)
    out = tmp_path / "out"
    args = ["tune", "ndo-absc", "alos-bs", "--study", str(train), "--budget", str(POPULATION * 2), "--heldout", "3"]
    res = CliRunner().invoke(app, [*args, "--out", str(out), "--jobs", "2"])
    assert res.exit_code == 0, res.output
    summary = json.loads((out / "tuned" / "summary.json").read_text())
    assert [r["simulations"] for r in summary["tuned"]] == [POPULATION * 2] * 2  # the same budget for both
    assert set(summary["heldout"]["stats"]) == {"ndo-absc", "alos-bs", "ndo-absc-tuned", "alos-bs-tuned"}
    assert "Held-out evaluation: 3 draws" in (out / "tuned" / "summary.md").read_text()
    cases = f"{tmp_path / 'case1.yaml'},{tmp_path / 'case2.yaml'}"
    res = CliRunner().invoke(
        app,
        [
            "calibrate",
            "all",
            "--to",
            "paper",
            "--budget",
            str(POPULATION * 2),
            "--cases",
            cases,
            "--out",
            str(out),
            "--jobs",
            "2",
        ],
    )
    assert res.exit_code == 0, res.output
    cal = json.loads((out / "calibration.json").read_text())
    assert cal["n_cells"] == 32 and len(cal["orderings"]) == 8
    assert sum(cal["within"].values()) >= 0 and cal["within"]["10%"] <= cal["within"]["25%"]
    assert (out / "calibrated" / "ndo-absc.yaml").is_file()
    assert "Within 10 / 15 / 25 %" in (out / "calibration.md").read_text()
    assert "on the lanes engine" in (out / "calibration.md").read_text()  # the default: a search on lanes


@pytest.mark.parametrize(
    "args,message",
    [
        (["calibrate", "ndo-absc", "--to", "table"], "error: --to: expected 'paper', got 'table'"),
        (["calibrate", "open-loop"], "error: open-loop: only the paper's methods have published values"),
        (
            ["tune", "open-loop", "--study", "tuning-case2", "--budget", "64"],
            "error: open-loop: its method file declares no search space",
        ),
        (["tune", "ndo-absc", "--study", "tuning-case3", "--budget", "64"], "error: unknown study 'tuning-case3'"),
    ],
)
def test_tuning_errors(tmp_path, args, message):
    res = CliRunner().invoke(app, [*args, "--out", str(tmp_path)])
    assert res.exit_code == 2 and res.output.startswith(message), res.output


def test_bad_search_spaces(tmp_path):
    data = yaml.safe_load((ROOT / "scenarios" / "methods" / "ndo-absc.yaml").read_text())
    data["search"]["k_alpha"]["keys"] = ["guidance.k_gamma"]
    (tmp_path / "m.yaml").write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match=r"m.yaml: search.k_alpha.keys\[0\]: 'guidance.k_gamma' is not a numeric"):
        load_method(str(tmp_path / "m.yaml"))
    data["search"]["k_alpha"] = {"keys": ["guidance.k_alpha"], "bounds": [0.0, 1.0], "scale": "log"}
    (tmp_path / "m.yaml").write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match="low > 0 on a log scale"):
        load_method(str(tmp_path / "m.yaml"))


def test_vehicle_declares_actuator_limits():
    assert load_scenario("case2").resolved["vehicle"]["actuator_limits"] == {"X": 59.0, "M": 15.0, "N": 15.0}
