"""Rewrite golden_metrics.json from the code as it is: `make regen` (run from the repository root).

Every change to the golden file must be explained in its commit: it means the numbers moved.
"""

from __future__ import annotations

import json
from pathlib import Path

from auvbench import __version__
from auvbench.config import load_method, load_scenario
from auvbench.core.metrics import METRIC_KEYS
from auvbench.model.paper import PAPER_METHODS
from auvbench.runs.runner import run

GOLDEN = Path(__file__).with_name("golden_metrics.json")
CASES = ("case1", "case2")
#: Tight: the engine is deterministic; this only absorbs last-bit differences of libm across machines.
RTOL, ATOL = 1e-9, 1e-12


def golden_record(result) -> dict:
    return {k: result.metrics[k] for k in (*METRIC_KEYS, "diverged", "n_samples", "config_hash")}


def main() -> None:
    runs = {}
    for case in CASES:
        for method in PAPER_METHODS:
            runs[f"{case}/{method}"] = golden_record(run(load_scenario(case), load_method(method)))
            print(f"{case}/{method}: y_e RMSE {runs[f'{case}/{method}']['y_e_rmse']:.6f}")
    doc = {
        "generated_by": "make regen (python -m tests.regression.regen)",
        "auvbench_version": __version__,
        "rtol": RTOL,
        "atol": ATOL,
        "runs": runs,
    }
    GOLDEN.write_text(json.dumps(doc, indent=2) + "\n")
    print(f"wrote {GOLDEN}")


if __name__ == "__main__":
    main()
