import matplotlib

matplotlib.use("Agg")

import pytest  # noqa: E402

from auvbench.config import load_method, load_scenario  # noqa: E402
from auvbench.paper import PAPER_METHODS  # noqa: E402
from auvbench.runner import run  # noqa: E402

PAPER_CASES = ("case1", "case2")


@pytest.fixture(scope="session")
def paper_runs():
    """The 8 runs of the paper's study with the bundled files (computed once per test session)."""
    return {(c, m): run(load_scenario(c), load_method(m)) for c in PAPER_CASES for m in PAPER_METHODS}


@pytest.fixture
def table1():
    return load_scenario("case1").vehicle
