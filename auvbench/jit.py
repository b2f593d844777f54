"""Compilation of the model's equations: one source, compiled by numba or run as plain Python.

Every hot function (each equation, the closed loop, the RK4 stage helpers) is decorated with :func:`kernel`,
and the loop is compiled by :func:`compile_loop`: ``numba.njit(nogil=True)`` without fastmath, so the
compiled code evaluates the same expressions in the same order as the Python source. With ``AUVBENCH_JIT=0`` in the
environment (or numba's own ``NUMBA_DISABLE_JIT=1``) :func:`kernel` returns the function unchanged and
everything runs interpreted: the reference path, used to check the compiled one.

numba's on-disk cache does not notice when a function called by a cached function changes in another
file, so the cache lives in a folder named for a hash of the package's sources: any edit to the model
starts a fresh cache instead of running stale machine code.
"""

from __future__ import annotations

import hashlib
import os
import sys
from pathlib import Path

ENABLED = os.environ.get("AUVBENCH_JIT", "1") != "0" and os.environ.get("NUMBA_DISABLE_JIT", "0") in ("", "0")


def source_hash() -> str:
    """sha256 (first 16 hex digits) of every .py file of the package, in a stable order."""
    root = Path(__file__).resolve().parent
    digest = hashlib.sha256()
    for path in sorted(root.rglob("*.py")):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def cache_dir() -> Path:
    """Where compiled code is cached: $AUVBENCH_CACHE_DIR, else the user cache folder, per source hash."""
    base = os.environ.get("AUVBENCH_CACHE_DIR") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"), "auvbench"
    )
    return Path(base) / f"numba-{source_hash()}"


if ENABLED:
    if "numba" in sys.modules:
        import numba.core.config as _numba_config

        _numba_config.CACHE_DIR = str(cache_dir())
    else:
        os.environ["NUMBA_CACHE_DIR"] = str(cache_dir())
    import numba

    def kernel(fn):
        """Compile an equation with numba (no fastmath, cached on disk), inlined into its callers."""
        return numba.njit(cache=True, nogil=True, inline="always", error_model="numpy")(fn)

    def compile_loop(fn, cache: bool):
        """Compile a loop-level function with numba, not inlined (on-disk cache if ``cache``)."""
        return numba.njit(cache=cache, nogil=True, error_model="numpy")(fn)

else:

    def kernel(fn):
        """Interpreted mode: return fn unchanged."""
        return fn

    def compile_loop(fn, cache: bool):
        """Interpreted mode: return fn unchanged."""
        return fn


#: The compiled loops a first run may need (continuous and sampled control).
LOOPS = ("simulate_closed_loop", "simulate_sampled_loop")


def engine_is_compiled() -> bool:
    """Whether the compiled loops are in the on-disk cache already (else the first runs compile them)."""
    return not ENABLED or all(any(cache_dir().rglob(f"engine.{name}-*.nbi")) for name in LOOPS)
