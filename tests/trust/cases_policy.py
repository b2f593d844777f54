"""Bad inputs of the learned controller (issue 29): policy method files, weights files, `auvbench train`,
registered in tests.trust.cases.CASES (the same promise: exit 2, one line naming the file and the key, no
traceback, nothing written)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from tests.trust.cases import ROOT, _yaml, case, method

RUN = ["run", "remus-case2", "--set", "remus-case2.duration=2"]


def _policy(sb: Path, arrays: dict | None = None, **controller) -> list[str]:
    """`auvbench run remus-case2` with a policy method whose weights file holds ``arrays``."""
    data = method("policy")
    data["controller"] = {**data["controller"], **controller}
    if arrays is not None:
        np.savez(sb / "w.npz", **arrays)
        data["controller"]["weights"] = "w.npz"
    return [*RUN, "-m", _yaml(sb / "m.yaml", data), "--out", str(sb / "out")]


def _layers(hidden=16, n_in=19, fill=0.0) -> dict:
    return {"W0": np.full((hidden, n_in), fill), "b0": np.zeros(hidden), "W1": np.zeros((3, hidden)), "b1": np.zeros(3)}


@case("policy", "weights-of-the-wrong-shape")
def _wrong_shape(sb):
    return _policy(sb, _layers(n_in=18)), 2, r"m.yaml: controller.weights: .*W0 \(16, 18\).*expected W0 \(16, 19\)"


@case("policy", "weights-with-nan")
def _nan(sb):
    return _policy(sb, _layers(fill=np.nan)), 2, r"m.yaml: controller.weights: .*not finite"


@case("policy", "weights-file-missing")
def _missing(sb):
    return _policy(sb, weights="nowhere.npz"), 2, r"m.yaml: controller.weights: no weights file at"


@case("policy", "weights-file-not-npz")
def _not_npz(sb):
    (sb / "w.npz").write_text("weights")
    return _policy(sb, weights="w.npz"), 2, r"m.yaml: controller.weights: .* is not a readable .npz"


@case("policy", "hidden-layer-of-zero-units")
def _zero_units(sb):
    return _policy(sb, hidden=[0]), 2, r"m.yaml: controller.hidden.0: expected an integer > 0|m.yaml: controller.hidden"


@case("policy", "activation-misspelt")
def _activation(sb):
    return _policy(sb, activation="sigmoid"), 2, r"m.yaml: controller.activation: expected"


@case("policy", "policy-on-continuous-control")
def _continuous(sb):
    args = ["run", "case2", "-m", _yaml(sb / "m.yaml", method("policy")), "--out", str(sb / "out")]
    return args, 2, r"runs under sampled control"


def _study(sb: Path) -> str:
    data = yaml.safe_load((ROOT / "studies" / "tuning-remus-case2.yaml").read_text())
    return _yaml(sb / "st.yaml", {**data, "runs": 2})


@case("policy", "train-budget-below-one-generation")
def _budget(sb):
    args = ["train", "policy", "--study", _study(sb), "--budget", "33", "--out", str(sb / "out")]
    return args, 2, r"--budget: budget 33 is below one generation \(34 simulations"


@case("policy", "train-a-method-that-is-not-a-policy")
def _not_policy(sb):
    args = ["train", "ndo-absc", "--study", _study(sb), "--budget", "100", "--out", str(sb / "out")]
    return args, 2, r"ndo-absc: controller.type is 'backstepping'; `train` trains a 'policy' controller"
