"""Bounds on the work and memory one command may ask for, checked before any work starts.

Each limit has a default and an environment variable that lifts it (``AUVBENCH_MAX_STEPS=1e8``). A request
past a limit is refused in one line that states the estimate, the limit and the variable to set.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

from auvbench.core.errors import AuvbenchError


class LimitError(AuvbenchError):
    """A request for more work or memory than a limit allows (exit 2, like any other mistake)."""


@dataclass(frozen=True)
class Limit:
    default: float
    what: str  # what is counted, as the message says it


LIMITS = {
    "FILE_MB": Limit(1.0, "MB in an input file"),
    "RESULT_MB": Limit(1_024, "MB in a stored result file read back"),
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
    """The limit in force: $AUVBENCH_MAX_<name> if set (a finite positive number), else the default."""
    text = os.environ.get(f"AUVBENCH_MAX_{name}")
    if text is None:
        return LIMITS[name].default
    return positive_number(f"AUVBENCH_MAX_{name}", text)


def positive_number(variable: str, text: str) -> float:
    """An environment variable's value that must be a finite number > 0; a LimitError (exit 2) if not.

    NaN would switch a bound off silently (every comparison with it is false), infinity or 0 is not a bound.
    """
    try:
        v = float(text)
    except ValueError:
        raise LimitError(f"{variable}: expected a finite number > 0, got {text!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise LimitError(f"{variable}: expected a finite number > 0, got {text!r}")
    return v


def word(variable: str, allowed: tuple[str, ...], default: str, text: str | None = None) -> str:
    """An environment variable that must be one of a few words (``AUVBENCH_JIT=0``); default when unset.
    ``text``: its value (default: read from the environment)."""
    text = os.environ.get(variable) if text is None else text
    if text is None or text == "":
        return default
    if text not in allowed:
        raise LimitError(f"{variable}: expected one of {', '.join(allowed)}, got {text!r}")
    return text


def check(name: str, amount: float, where: str) -> None:
    """Refuse ``amount`` if it is past limit ``name``: one line with the estimate and how to lift it."""
    limit = value(name)
    if amount > limit:
        lim = LIMITS[name]
        raise LimitError(
            f"{where}: {amount:.4g} {lim.what}, above the limit of {limit:.4g}; "
            f"set AUVBENCH_MAX_{name}={amount:.4g} to lift it"
        )


#: The environment variables the package reads besides AUVBENCH_MAX_<limit>: name -> what it must be.
VARIABLES = {
    "AUVBENCH_LANES": "an integer from 1 to 256 (lanes per block of the lanes engine)",
    "AUVBENCH_JIT": "0 or 1 (1: compile with numba)",
    "AUVBENCH_PIPELINE": "auvbench or numba (numba: compile with numba's own pipeline, not auvbench.core.jit_pipeline)",
    "AUVBENCH_CACHE_DIR": "a folder for the compiled-code cache",
    "AUVBENCH_SCHEDULER": "a Dask scheduler address (the --scheduler option)",
    "AUVBENCH_PROMISE_ONLY": "0 or 1 (the trust tests: check the promise, not the exact messages)",
}


def lanes_width(text: str | None = None) -> int:
    """$AUVBENCH_LANES (default 8), checked: an integer from 1 to 256. ``text``: its value (default: read
    from the environment)."""
    text = (os.environ.get("AUVBENCH_LANES", "") if text is None else text).strip()
    if not text:
        return 8
    if not text.isdigit() or not 1 <= int(text) <= 256:
        raise LimitError(f"AUVBENCH_LANES: expected an integer from 1 to 256, got {text!r}")
    return int(text)


def check_environment(environ=None) -> None:
    """Every AUVBENCH_* variable checked like an option, before any work: a limit a finite number > 0, a
    switch 0 or 1, the lanes an integer, the cache a folder; an unknown AUVBENCH_* name (a typo) refused."""
    environ = os.environ if environ is None else environ
    for name, text in sorted(environ.items()):
        if not name.startswith("AUVBENCH_"):
            continue
        if name.startswith("AUVBENCH_MAX_"):
            if name[len("AUVBENCH_MAX_") :] not in LIMITS:
                raise LimitError(f"{name}: not a limit (known: {', '.join('AUVBENCH_MAX_' + k for k in LIMITS)})")
            positive_number(name, text)
        elif name == "AUVBENCH_LANES":
            lanes_width(text)
        elif name in ("AUVBENCH_JIT", "AUVBENCH_PROMISE_ONLY"):
            word(name, ("0", "1"), "1", text)
        elif name == "AUVBENCH_PIPELINE":
            word(name, ("auvbench", "numba"), "auvbench", text)
        elif name == "AUVBENCH_CACHE_DIR":
            if text and os.path.exists(text) and not os.path.isdir(text):
                raise LimitError(f"{name}: expected a folder, got a file: {text}")
        elif name not in VARIABLES:
            raise LimitError(f"{name}: not a variable auvbench reads (known: {', '.join(VARIABLES)}, AUVBENCH_MAX_*)")
