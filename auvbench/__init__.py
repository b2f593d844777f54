"""auvbench: a benchmark of 3D path-following methods for underactuated AUVs.

``import auvbench`` is light; the Python API (:mod:`auvbench.api`) loads on first use, so ``auvbench.run``,
``auvbench.load_scenario`` and ``auvbench.api`` all work after a plain ``import auvbench``.
"""

from auvbench._version import __version__

#: What ``auvbench.<name>`` offers from auvbench.api (loaded on first use).
_API = ("load_scenario", "load_method", "load_study", "run", "run_many", "write", "plot", "RunResult")

__all__ = ["__version__", "api", *_API]


def __getattr__(name: str):
    if name != "api" and name not in _API:  # also what `from auvbench import <submodule>` asks first
        raise AttributeError(f"module 'auvbench' has no attribute {name!r}")
    import importlib

    api = importlib.import_module("auvbench.api")
    return api if name == "api" else getattr(api, name)
