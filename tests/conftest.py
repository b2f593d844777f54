import contextlib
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


@contextlib.contextmanager
def compile_lock(name: str):
    """An exclusive lock on a file beside the compile cache: of the test processes (pytest-xdist's workers,
    the background compile) one compiles, the others wait for it and then load its cache instead of compiling
    the same code again on the same two cores. No lock where fcntl is missing (each process compiles)."""
    try:
        import fcntl
    except ImportError:  # not POSIX
        yield
        return
    from auvbench.core import jit

    jit.cache_dir().parent.mkdir(parents=True, exist_ok=True)
    with open(jit.cache_dir().parent / f"{jit.cache_dir().name}.{name}.lock", "w") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        yield


def warm_up(lanes: bool = False) -> None:
    """Compile the scalar engine's loops, or with ``lanes`` its ideal loop (which the lanes engine uses: the
    initial state of a run) and then the lanes engine, or load them from the cache, each under its lock: the
    one warm-up of the main process and of the background compile. The ideal loop comes first in both, so the
    lanes engine compiles on the second core while the main process compiles the other scalar loops."""
    from auvbench import api
    from auvbench.config import load_scenario

    with compile_lock("ideal"):
        api.warm_up(scenarios=[load_scenario("case2")])
    if lanes:
        with compile_lock("lanes"):
            api.warm_up_lanes()
        return
    with compile_lock("engine"):
        api.warm_up()


@pytest.fixture(scope="session", autouse=True)
def engine_compiled(lanes_warm_up):
    """The scalar engine compiled (or loaded from the cache) once, by one process at a time (after the lanes
    engine's background compile has started: it waits for this one, then compiles beside the tests)."""
    warm_up()


class _Warmer:
    """A background compile of the lanes engine (or nothing, when its cache is there). It waits for the
    scalar engine's ideal loop (which it uses) and holds the lanes lock while it compiles, so that under
    pytest-xdist one worker's warmer compiles and the other's then finds the cache."""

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
    from auvbench.sim import stepped

    with compile_lock("stepped"):
        if not stepped.is_compiled():
            from auvbench.gym.vector import PathFollowingVectorEnv

            env = PathFollowingVectorEnv(num_envs=1, scenario="remus-case2", threads=1)
            _, info = env.reset(seed=0)
            env.step(info["reference_action"])
