"""Training a policy: the search's arithmetic, its budget, determinism and resume, and the command end to end."""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from auvbench.cli import app
from auvbench.config import load_method, load_study
from auvbench.studies.training import POPULATION, PolicyObjective, centred_ranks, generations_of, progress, train

ROOT = Path(__file__).resolve().parents[2]
PER_GENERATION = POPULATION + 1  # the directions both ways, and the mean


def _short(tmp_path, duration=4.0, runs=2):
    """A short copy of remus-case2 and a training study of ``runs`` draws on it (tuning-remus-case2's draws)."""
    data = yaml.safe_load((ROOT / "scenarios" / "remus-case2.yaml").read_text())
    data["duration"] = duration
    (tmp_path / "remus-case2.yaml").write_text(yaml.safe_dump(data))
    study = yaml.safe_load((ROOT / "scenarios" / "studies" / "tuning-remus-case2.yaml").read_text())
    study.update(scenario=str(tmp_path / "remus-case2.yaml"), runs=runs, methods=["ilos-ndobs"], reference="ilos-ndobs")
    (tmp_path / "train.yaml").write_text(yaml.safe_dump(study))
    return tmp_path / "train.yaml"


def test_centred_ranks_by_hand():
    assert centred_ranks(np.array([3.0, 1.0, 2.0])).tolist() == [0.5, -0.5, 0.0]
    assert centred_ranks(np.array([1.0, 1.0])).tolist() == [-0.5, 0.5]  # ties by position


def test_a_budget_buys_whole_generations_of_population_plus_the_mean():
    assert generations_of(3 * PER_GENERATION * 4 + 5, 4) == 3
    with pytest.raises(ValueError, match="below one generation"):
        generations_of(PER_GENERATION * 4 - 1, 4)


def test_progress_is_path_length_over_cruise_speed(tmp_path):
    study = load_study(str(_short(tmp_path)))
    # remus-case2's path is an S-curve in x = s: between s = 0 and a tiny s1 the length is s1 |p'(0)|
    amp, half, slope = 300.0, 300.0, 0.1
    s1 = 1e-3
    speed0 = np.sqrt(1.0 + (amp * np.pi / half) ** 2 + slope**2)
    assert progress(study, 0.0, s1, 1.0) == pytest.approx(s1 * speed0 / 1.8, rel=1e-6)
    assert progress(study, 0.0, 0.0, 10.0) == 0.0
    assert progress(study, 0.0, float("nan"), 10.0) == 0.0


def test_same_seed_same_policy_exact_budget_and_resume(tmp_path):
    study = load_study(str(_short(tmp_path)))
    m = load_method("policy")
    budget = 2 * PER_GENERATION * study.runs + 3
    a = train(study, m, budget, 5, tmp_path / "a", jobs=1, heldout_runs=0, heldout_seed=99)
    b = train(study, m, budget, 5, tmp_path / "b", jobs=2, heldout_runs=0, heldout_seed=99)
    assert a["simulations"] == 2 * PER_GENERATION * study.runs <= budget and a["generations"] == 2
    assert a["training"] == b["training"]
    wa, wb = (load_method(r["file"]).policy.weights for r in (a, b))
    assert wa == wb
    again = train(study, m, budget, 5, tmp_path / "a", jobs=1, heldout_runs=0, heldout_seed=99)  # from the cache
    assert again["training"] == a["training"] and again["curve_rows"] == a["curve_rows"]
    c = train(study, m, budget, 6, tmp_path / "c", jobs=1, heldout_runs=0, heldout_seed=99)
    assert load_method(c["file"]).policy.weights != wa
    # the kept network is the best mean the search evaluated, and its objective is the one recorded
    best = min(r["mean"] for r in a["curve_rows"])
    assert a["training"]["objective"] == best
    trained = load_method(a["file"])
    assert trained.name == "policy-train" and trained.resolved["provenance"]["simulations"] == a["simulations"]
    assert PolicyObjective(study, m)(np.array(trained.policy.weights)) == a["training"]["objective"]


def test_train_end_to_end_and_its_bad_input(tmp_path):
    study = _short(tmp_path)
    out = tmp_path / "out"
    args = ["train", "policy", "--study", str(study), "--budget", str(PER_GENERATION * 2), "--heldout", "2"]
    tuned = ROOT / "results" / "remus" / "tuned" / "ndo-absc.yaml"
    res = CliRunner().invoke(app, [*args, "--out", str(out), "--jobs", "2", "--against", str(tuned)])
    assert res.exit_code == 0, res.output
    folder = out / "learned"
    summary = json.loads((folder / "policy-train-summary.json").read_text())
    assert summary["simulations"] == PER_GENERATION * 2 and set(summary["heldout"]["stats"]) == {
        "ilos-ndobs",
        "ndo-absc-tuned",
        "policy-train",
    }
    markdown = (folder / "policy-train-summary.md").read_text()
    assert "| IV NDO-ABSC, tuned |" in markdown and "; learned policy (remus-case2) stands 1 of 3" in markdown
    files = ("policy-train.yaml", "policy-train.npz", "policy-train-curve.csv", "policy-train-curve.png")
    for name in (*files, "policy-train-summary.md"):
        assert (folder / name).is_file(), name
    assert load_method(folder / "policy-train.yaml").controller_params["weights"] == "policy-train.npz"

    def bad(argv, message):
        target = tmp_path / "never"
        r = CliRunner().invoke(app, [*argv, "--out", str(target)])
        assert r.exit_code == 2, r.output
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and message in lines[0], r.stderr
        assert not target.exists()

    bad(["train", "policy", "--study", str(study), "--budget", str(PER_GENERATION * 2 - 1)], "below one generation")
    bad(["train", "ilos-ndobs", "--study", str(study), "--budget", "100"], "trains a 'policy' controller")
    bad(["train", "policy", "--study", "tuning-case2", "--budget", "1000"], "runs under sampled control")
    bad(["train", "policy", "--study", str(study), "--budget", "100", "--heldout", "1"], "--heldout")
    bad([*args, "--against", "ilos-ndobs"], "already in the held-out study")
    bad([*args, "--against", "no-such-law"], "no-such-law")
    bad([*args[:-1], "0", "--against", str(tuned)], "--against")
