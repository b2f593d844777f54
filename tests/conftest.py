from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import pytest  # noqa: E402
from hypothesis import settings  # noqa: E402

# No deadline on any property test: speed is measured by `make bench`, never asserted in a test, and the first
# example of a compiled kernel pays its load from the cache (0.4-0.5 s beside another worker).
settings.register_profile("auvbench", deadline=None)
settings.load_profile("auvbench")

from auvbench.config import load_method, load_scenario  # noqa: E402
from auvbench.model.paper import PAPER_METHODS  # noqa: E402
from auvbench.runs.runner import run  # noqa: E402

PAPER_CASES = ("case1", "case2")


@pytest.fixture(scope="session")
def paper_runs():
    """The 8 runs of the paper's study with the bundled files (computed once per test session)."""
    return {(c, m): run(load_scenario(c), load_method(m)) for c in PAPER_CASES for m in PAPER_METHODS}


@pytest.fixture
def table1():
    return load_scenario("case1").vehicle


#: The fast tier (`make test-fast`): the unit and property tests of the equations, the layers and the readers.
#: Everything else is marked ``slow``: end-to-end runs through the CLI, reports and figures, studies,
#: suites, tuning, the trust sets, the regression of the golden metrics, and the lanes engine (its compile).
SLOW_FILES = ("test_report", "test_figures", "test_lanes", "test_engine", "test_stepper", "test_gym")
FAST_FOLDERS = ("unit", "property")


def _slow(item) -> bool:
    path = Path(str(item.fspath))
    folder = path.parent.name
    if path.name == "test_layers.py":
        return False
    return folder not in FAST_FOLDERS or path.stem.startswith(SLOW_FILES) or "lanes_compiled" in item.fixturenames


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(items):
    """Mark the slow tier (first, so that `-m "not slow"` sees the marks), then run the tests that need the
    lanes engine last, so that its background compile (:class:`_Warmer`) overlaps the other tests instead of
    holding one up."""
    for item in items:
        if _slow(item):
            item.add_marker(pytest.mark.slow)
    items.sort(key=lambda item: "lanes_compiled" in getattr(item, "fixturenames", ()))


def warm_up(lanes: bool = False) -> None:
    """Compile the scalar engine's loops, or with ``lanes`` the lanes engine, or load them from the cache:
    the one warm-up of the test processes and of the background compile. Each loop compiles under its own
    lock (jit.compile_lock: one process compiles, the others wait for its cache), no loop waits for another
    (api.warm_up_loop), and the two pytest-xdist workers take the scalar loops in opposite orders, so that
    on two cores they compile side by side beside the lanes engine's background compile."""
    import os

    from auvbench import api

    if lanes:
        api.warm_up_lanes()
        return
    names = list(api.LOOP_SCENARIOS)
    if int(os.environ.get("PYTEST_XDIST_WORKER", "gw0")[2:] or 0) % 2:
        names.reverse()
    for name in names:
        api.warm_up_loop(name)


@pytest.fixture(scope="session", autouse=True)
def engine_compiled(lanes_warm_up):
    """The scalar engine's loops compiled (or loaded from the cache), each by one process at a time, after the
    lanes engine's background compile has started (it compiles beside them, then beside the tests)."""
    warm_up()


class _Warmer:
    """A background compile of the lanes engine (or nothing, when its cache is there). It holds the lanes
    lock while it compiles, so that under pytest-xdist one worker's warmer compiles and the other's then
    finds the cache."""

    CODE = "from tests.conftest import warm_up; warm_up(lanes=True)"

    def __init__(self):
        import subprocess
        import sys
        import tempfile

        from auvbench.core import jit
        from auvbench.sim import lanes

        self.proc, self.log = None, tempfile.TemporaryFile()  # a file, not a pipe: a full pipe would block it
        if jit.ENABLED and not lanes.is_compiled():
            root = str(Path(__file__).resolve().parents[1])
            self.proc = subprocess.Popen(
                [sys.executable, "-c", self.CODE], stdout=subprocess.DEVNULL, stderr=self.log, cwd=root
            )

    def wait(self) -> None:
        if self.proc is not None and self.proc.wait() != 0:
            self.log.seek(0)
            raise AssertionError("the lanes engine's compile failed: " + self.log.read().decode(errors="replace"))


@pytest.fixture(scope="session", autouse=True)
def lanes_warm_up(request):
    """Compile the lanes engine in a process of its own while the tests run (a minute or two on a fresh
    machine, on the second core); its tests wait for it (:func:`lanes_compiled`). Not started when no test
    of the session needs it (the fast tier)."""
    if not any("lanes_compiled" in getattr(item, "fixturenames", ()) for item in request.session.items):
        yield None
        return
    warmer = _Warmer()
    yield warmer
    if warmer.proc is not None and warmer.proc.poll() is None:
        warmer.proc.kill()


@pytest.fixture(scope="session")
def lanes_on_demand(lanes_warm_up):
    """A callable that makes sure the lanes engine is compiled, before a test times a command that may use
    it (so that the compile is not what it times): it waits for the background compile, or compiles here
    when the session started none. Unlike :func:`lanes_compiled` it does not move the test to the end."""

    def ready() -> None:
        if lanes_warm_up is not None:
            lanes_warm_up.wait()
        else:
            warm_up(lanes=True)

    return ready


@pytest.fixture
def lanes_compiled(lanes_warm_up):
    """Wait for the background compile (if any) to finish; its failure is the test's."""
    lanes_warm_up.wait()


@pytest.fixture(scope="session")
def vector_env_compiled():
    """The vector environment's compiled step (auvbench.sim.stepped), compiled by one test process at a time
    (the others then load its cache) before a test uses it."""
    from auvbench.core import jit
    from auvbench.sim import stepped

    with jit.compile_lock("stepped"):
        if not stepped.is_compiled():
            from auvbench.gym.vector import PathFollowingVectorEnv

            env = PathFollowingVectorEnv(num_envs=1, scenario="remus-case2", threads=1)
            _, info = env.reset(seed=0)
            env.step(info["reference_action"])
