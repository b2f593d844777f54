"""The compiled engine and the interpreted one (the same source, AUVBENCH_JIT=0) give the same metrics."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from auvbench.config import load_method, load_scenario
from auvbench.core import jit
from auvbench.core.metrics import METRIC_KEYS
from auvbench.model.paper import PAPER_METHODS
from auvbench.runs.runner import run

ROOT = Path(__file__).resolve().parents[2]
#: s: the first 120 s of each case (case 2's current and disturbances switch at 100 s), so that the interpreted
#: runs take about 40 s of CPU per case instead of 100; the full 300 s are the golden metrics' (test_golden).
DURATION = 120.0


@pytest.fixture(scope="module")
def interpreted():
    """The 8 paper runs over DURATION interpreted, one subprocess per case, both at once."""
    env = {**os.environ, "AUVBENCH_JIT": "0"}
    procs = {
        case: subprocess.Popen(
            [sys.executable, "-m", "tests.regression.interpreted_metrics", case, str(DURATION)],
            cwd=ROOT,
            env=env,
            stdout=subprocess.PIPE,
            text=True,
        )
        for case in ("case1", "case2")
    }
    out = {}
    for case, proc in procs.items():
        stdout, _ = proc.communicate(timeout=900)
        assert proc.returncode == 0
        doc = json.loads(stdout)
        assert doc["jit"] is False
        out[case] = doc["metrics"]
    return out


@pytest.mark.skipif(not jit.ENABLED, reason="this session runs interpreted already")
@pytest.mark.parametrize("case", ["case1", "case2"])
@pytest.mark.parametrize("method", PAPER_METHODS)
def test_compiled_matches_interpreted(interpreted, case, method):
    compiled = run(load_scenario(case, {"duration": DURATION}), load_method(method)).metrics
    ref = interpreted[case][method]
    assert compiled["n_samples"] == ref["n_samples"] and compiled["diverged"] is ref["diverged"] is False
    for key in METRIC_KEYS:
        assert compiled[key] == pytest.approx(ref[key], rel=1e-9, abs=0.0), key
