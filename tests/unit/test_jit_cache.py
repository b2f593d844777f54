"""The compiled code's cache key: the sources of the layers numba compiles, and only those."""

import shutil
from pathlib import Path

from auvbench.core import jit

PACKAGE = Path(jit.__file__).resolve().parents[1]


def _copy(tmp_path: Path) -> Path:
    root = tmp_path / "auvbench"
    shutil.copytree(PACKAGE, root, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    return root


def test_the_key_is_this_packages_compiled_layers():
    assert jit.source_hash() == jit.source_hash(PACKAGE)
    assert jit.cache_dir().name == f"numba-{jit.source_hash()}"
    assert all((PACKAGE / layer).is_dir() for layer in jit.COMPILED_LAYERS)


def test_an_edit_below_the_runs_layer_changes_the_key_and_one_above_keeps_it(tmp_path):
    root = _copy(tmp_path)
    before = jit.source_hash(root)
    for upper in ("report/tables.py", "studies/study.py", "runs/runner.py", "cli/main.py", "api.py"):
        (root / upper).write_text((root / upper).read_text() + "\n# an edit\n")
    assert jit.source_hash(root) == before
    for lower in ("sim/engine.py", "model/paths.py", "core/angles.py", "config/method.py"):
        edited = _copy(tmp_path / lower.replace("/", "-"))
        (edited / lower).write_text((edited / lower).read_text() + "\n# an edit\n")
        assert jit.source_hash(edited) != before, lower
    renamed = _copy(tmp_path / "renamed")
    (renamed / "sim" / "engine.py").rename(renamed / "sim" / "engine2.py")
    assert jit.source_hash(renamed) != before


def test_a_first_study_compiles_its_loops_side_by_side(monkeypatch):
    """With an empty cache, warm_up names every loop a study needs (the lanes engine first), says they compile
    side by side, and hands them all to one _side_by_side call; with a full cache it compiles nothing."""
    from auvbench import api
    from auvbench.config import load_scenario
    from auvbench.sim import engine, lanes

    asked, told = [], []
    monkeypatch.setattr(api, "_side_by_side", lambda names: asked.append(list(names)))
    monkeypatch.setattr(api, "warm_up_lanes", lambda notify=None: False)
    monkeypatch.setattr(jit, "loop_is_compiled", lambda name: False)
    monkeypatch.setattr(lanes, "is_compiled", lambda: False)
    assert api.warm_up(told.append, [load_scenario("case2"), load_scenario("realistic-case2")], lanes=True)
    assert asked == [[api.LANES, engine.IDEAL_LOOP, engine.CLOSED_LOOP, engine.SAMPLED_LOOP]]
    assert len(told) == 1 and "side by side" in told[0] and "the lanes engine" in told[0]
    monkeypatch.setattr(jit, "loop_is_compiled", lambda name: True)
    monkeypatch.setattr(lanes, "is_compiled", lambda: True)
    asked.clear()
    assert not api.warm_up(told.append, [load_scenario("case2")], lanes=True)
    assert asked == [[]] and len(told) == 1


def test_side_by_side_helpers_load_a_full_cache_and_exit():
    """The helper processes of _side_by_side run and finish (here each finds its loop in the cache, which the
    session's warm-up filled); the loops are then loaded in this process."""
    import subprocess
    import sys

    from auvbench import api
    from auvbench.sim import engine

    api._side_by_side([engine.IDEAL_LOOP, engine.CLOSED_LOOP])
    done = subprocess.run([sys.executable, "-c", api._HELPER, engine.SAMPLED_LOOP], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert all(jit.loop_is_compiled(name) for name in api.LOOP_SCENARIOS)


def test_a_loop_compiles_without_the_initial_state_of_another():
    """prepare(initialise=False) leaves the controller's states at zero (no continuous loop runs for them), so
    that the sampled loop can compile beside the continuous one; the default completes them."""
    from auvbench.config import load_method, load_scenario
    from auvbench.core.layout import ix
    from auvbench.runs.runner import prepare

    sc, method = load_scenario("case2"), load_method("ndo-absc")
    bare, full = prepare(sc, method, initialise=False), prepare(sc, method)
    assert bare.X0[ix.xi_theta] == bare.X0[ix.xi_psi] == 0.0
    assert full.X0[ix.xi_psi] != 0.0
    assert (bare.X0[: ix.xi_theta] == full.X0[: ix.xi_theta]).all()
