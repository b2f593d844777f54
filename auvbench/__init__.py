"""auvbench: a benchmark of 3D path-following methods for underactuated AUVs.

``import auvbench`` is light; the Python API (:mod:`auvbench.api`) loads on first use, so ``auvbench.run``,
``auvbench.load_scenario`` and ``auvbench.api`` all work after a plain ``import auvbench``.
"""

import importlib
import importlib.abc
import importlib.util
import sys

from auvbench._version import __version__

#: What ``auvbench.<name>`` offers from auvbench.api (loaded on first use).
_API = ("load_scenario", "load_method", "load_study", "run", "run_many", "write", "plot", "RunResult")

__all__ = ["__version__", "api", *_API]


def __getattr__(name: str):
    if name != "api" and name not in _API:  # also what `from auvbench import <submodule>` asks first
        raise AttributeError(f"module 'auvbench' has no attribute {name!r}")
    api = importlib.import_module("auvbench.api")
    return api if name == "api" else getattr(api, name)


#: Where the modules of the flat layout (before the folders by layer) now live: ``import auvbench.layout`` or
#: ``from auvbench.plugins import CompiledLaw`` in a user's law keeps working (tests/test_layers.py checks it).
MOVED = {
    **{m: f"core.{m}" for m in ("errors", "limits", "io", "jsonfile", "angles", "metrics", "jit", "layout")},
    **{
        m: f"model.{m}"
        for m in (
            "vehicle",
            "paths",
            "environment",
            "sensors",
            "feasibility",
            "paper",
            "plugins",
            "guidance",
            "control",
            "actuators",
            "plants",
        )
    },
    **{m: f"sim.{m}" for m in ("vecmath", "soa", "closed_loop", "engine", "external", "lanes")},
    **{m: f"runs.{m}" for m in ("results", "runner")},
    **{m: f"studies.{m}" for m in ("batch", "stats", "aggregate", "study", "tuning", "scoreboard", "suite", "factors")},
    "cli_base": "cli.base",
    "cli_suite": "cli.suite",
    "cli_factors": "cli.factors",
    "bench": "cli.bench",
}


class _Moved(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """``auvbench.<old>`` (and its submodules) resolved to the module's new place, the same module object."""

    def find_spec(self, fullname, path=None, target=None):
        head, _, rest = fullname.partition(".")
        if head != "auvbench" or not rest:
            return None
        old, _, sub = rest.partition(".")
        if old not in MOVED:
            return None
        return importlib.util.spec_from_loader(fullname, self)

    def create_module(self, spec):
        old, _, sub = spec.name.removeprefix("auvbench.").partition(".")
        return importlib.import_module(f"auvbench.{MOVED[old]}" + (f".{sub}" if sub else ""))

    def exec_module(self, module):
        pass


sys.meta_path.insert(0, _Moved())  # before the path finders: a moved package's submodule is its own module
