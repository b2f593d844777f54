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


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(items):
    """The tests that need the lanes engine run last, so that its background compile (:class:`_Warmer`)
    overlaps the other tests instead of holding one up."""
    items.sort(key=lambda item: "lanes_compiled" in getattr(item, "fixturenames", ()))


class _Warmer:
    """A background compile of the lanes engine (or nothing, when its cache is there)."""

    def __init__(self):
        import subprocess
        import sys
        import tempfile

        from auvbench import jit, lanes

        self.proc, self.log = None, tempfile.TemporaryFile()  # a file, not a pipe: a full pipe would block it
        if jit.ENABLED and not lanes.is_compiled():
            code = "from auvbench import api; api.warm_up_lanes()"
            self.proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.DEVNULL, stderr=self.log)

    def wait(self) -> None:
        if self.proc is not None and self.proc.wait() != 0:
            self.log.seek(0)
            raise AssertionError("the lanes engine's compile failed: " + self.log.read().decode(errors="replace"))


@pytest.fixture(scope="session", autouse=True)
def lanes_warm_up():
    """Compile the lanes engine in a process of its own while the tests run (minutes on a fresh machine, on
    the second core); its tests wait for it (:func:`lanes_compiled`)."""
    warmer = _Warmer()
    yield warmer
    if warmer.proc is not None and warmer.proc.poll() is None:
        warmer.proc.kill()


@pytest.fixture
def lanes_compiled(lanes_warm_up):
    """Wait for the background compile (if any) to finish; its failure is the test's."""
    lanes_warm_up.wait()
