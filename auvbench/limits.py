"""Bounds on the work and memory one command may ask for, checked before any work starts.

Each limit has a default and an environment variable that lifts it (``AUVBENCH_MAX_STEPS=1e8``). A request
past a limit is refused in one line that states the estimate, the limit and the variable to set.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

from auvbench.errors import AuvbenchError


class LimitError(AuvbenchError):
    """A request for more work or memory than a limit allows (exit 2, like any other mistake)."""


@dataclass(frozen=True)
class Limit:
    default: float
    what: str  # what is counted, as the message says it


LIMITS = {
    "FILE_MB": Limit(1.0, "MB in an input file"),
    "YAML_DEPTH": Limit(64, "levels of nesting"),
    "YAML_NODES": Limit(200_000, "YAML nodes after expanding aliases"),
    "STEPS": Limit(10_000_000, "steps per run"),
    "ROWS": Limit(200_000, "stored trajectory rows per run"),
    "SCHEDULE_POINTS": Limit(10_000_000, "Gauss-Markov grid points per run"),
    "MEMORY_MB": Limit(2_048, "MB of memory per run (estimated)"),
    "RUNS": Limit(100_000, "runs per method and point"),
    "SWEEP_POINTS": Limit(10_000, "sweep points"),
    "SIMULATIONS": Limit(2_000_000, "simulations in one command"),
}


def value(name: str) -> float:
    """The limit in force: $AUVBENCH_MAX_<name> if set (a number), else the default."""
    text = os.environ.get(f"AUVBENCH_MAX_{name}")
    if text is None:
        return LIMITS[name].default
    try:
        v = float(text)
    except ValueError:
        raise LimitError(f"AUVBENCH_MAX_{name}: expected a number, got {text!r}") from None
    return v


def check(name: str, amount: float, where: str) -> None:
    """Refuse ``amount`` if it is past limit ``name``: one line with the estimate and how to lift it."""
    limit = value(name)
    if amount > limit:
        lim = LIMITS[name]
        raise LimitError(
            f"{where}: {amount:.4g} {lim.what}, above the limit of {limit:.4g}; "
            f"set AUVBENCH_MAX_{name}={amount:.4g} to lift it"
        )
