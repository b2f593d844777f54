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
