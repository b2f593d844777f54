"""Print the metrics of the paper runs of one case as JSON, with whatever engine the environment selects.

Run with AUVBENCH_JIT=0 by test_compiled_matches_interpreted: `python -m tests.regression.interpreted_metrics case1
120` (the runs' duration in s; the scenario's own without it).
"""

import json
import sys

from auvbench.config import load_method, load_scenario
from auvbench.core import jit
from auvbench.model.paper import PAPER_METHODS
from auvbench.runs.runner import run

if __name__ == "__main__":
    case = sys.argv[1]
    changes = {"duration": float(sys.argv[2])} if len(sys.argv) > 2 else {}
    out = {m: run(load_scenario(case, changes), load_method(m)).metrics for m in PAPER_METHODS}
    print(json.dumps({"jit": jit.ENABLED, "metrics": out}))
