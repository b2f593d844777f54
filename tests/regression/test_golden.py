"""Regression of the 8 paper runs' metrics against golden values, and a loose fidelity check to the paper."""

import json
import math

import pytest

from auvbench.core.metrics import METRIC_KEYS
from auvbench.model.paper import INDICATORS, PAPER_METHODS, paper_value
from tests.regression.regen import CASES, GOLDEN, golden_record

GOLD = json.loads(GOLDEN.read_text())


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("method", PAPER_METHODS)
def test_metrics_match_golden(paper_runs, case, method):
    """Drift check: regenerate only with `make regen`, and say why in the commit."""
    got = golden_record(paper_runs[(case, method)])
    want = GOLD["runs"][f"{case}/{method}"]
    assert got["diverged"] is want["diverged"] is False
    assert got["n_samples"] == want["n_samples"]
    assert got["config_hash"] == want["config_hash"], "the bundled configuration changed"
    for key in METRIC_KEYS:
        assert got[key] == pytest.approx(want[key], rel=GOLD["rtol"], abs=GOLD["atol"]), key


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("method", PAPER_METHODS)
def test_fidelity_to_the_paper_is_within_an_order_of_magnitude(paper_runs, case, method):
    """Loose on purpose: it measures reproduction, not drift (docs/model.md §9 expects partial agreement).

    A unit slip, a sign error in a guidance law or a diverging loop would put a cell off by far more than
    a factor of 10; the honest deviations are reported by `auvbench table --paper`.
    """
    m = paper_runs[(case, method)].metrics
    for key, _ in INDICATORS:
        ratio = m[key] / paper_value(case, method, key)
        assert abs(math.log10(ratio)) < 1.0, (key, m[key], ratio)
