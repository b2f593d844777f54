"""Compilation of the model's equations: one source, compiled by numba or run as plain Python.

Every hot function (each equation, the closed loop, the RK4 stage helpers) is decorated with :func:`kernel`,
and the loop is compiled by :func:`compile_loop`: ``numba.njit(nogil=True)`` without fastmath, so the
compiled code evaluates the same expressions in the same order as the Python source (the lanes engine alone
lets products fuse with their sums, :data:`FUSED`). With ``AUVBENCH_JIT=0`` in the
environment (or numba's own ``NUMBA_DISABLE_JIT=1``) :func:`kernel` returns the function unchanged and
everything runs interpreted: the reference path, used to check the compiled one.

numba's on-disk cache does not notice when a function called by a cached function changes in another
file, so the cache lives in a folder named for a hash of the sources of the layers it compiles
(:data:`COMPILED_LAYERS`): any edit to the model starts a fresh cache instead of running stale machine code.
"""

from __future__ import annotations

import contextlib
import hashlib
import math
import os
import types
from pathlib import Path

from auvbench.core.limits import word  # the one reader of the AUVBENCH_* switches

#: The one fast-math flag a loop may be compiled with (``fused=True``, the lanes engine only): LLVM may fuse a
#: product and the sum it feeds into one fused multiply-add (FMA), which rounds once instead of twice. Nothing
#: else of fast math: no reordering, no approximate division, NaN and infinity kept (the failure checks see
#: them). The scalar engine, the reference, is compiled without it: each operation rounds as written.
FUSED = ("contract",)

ENABLED = word("AUVBENCH_JIT", ("0", "1"), "1") == "1" and os.environ.get("NUMBA_DISABLE_JIT", "0") in ("", "0")


#: The layers whose code numba compiles (tests/test_layers.py: nothing in them imports runs, studies, report,
#: api or cli), so an edit to those upper layers keeps the compiled code's cache.
COMPILED_LAYERS = ("core", "model", "config", "sim")


def source_hash(root: Path | None = None) -> str:
    """sha256 (first 16 hex digits) of every .py file of the compiled layers (COMPILED_LAYERS) of the package
    (default: this one), in a stable order."""
    root = root or Path(__file__).resolve().parents[1]  # the package, not this folder
    digest = hashlib.sha256()
    for path in sorted(p for layer in COMPILED_LAYERS for p in (root / layer).rglob("*.py")):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def cache_dir() -> Path:
    """Where compiled code is cached: $AUVBENCH_CACHE_DIR, else the user cache folder, per source hash."""
    base = os.environ.get("AUVBENCH_CACHE_DIR") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"), "auvbench"
    )
    return Path(base) / f"numba-{source_hash()}"


def _own(py_func) -> bool:
    """Whether numba is compiling one of auvbench's functions (not a user's or another library's)."""
    module = getattr(py_func, "__module__", None) or ""
    return module == "auvbench" or module.startswith("auvbench.")


def _install_cache_locator(folder: str) -> None:
    """auvbench's compiled code cached in ``folder``, everyone else's where numba would put it: a locator
    that answers for auvbench's functions only, ahead of numba's own (NUMBA_CACHE_DIR stays untouched)."""
    from numba.core import caching

    class AuvbenchCacheLocator(caching.UserProvidedCacheLocator):
        def __init__(self, py_func, py_file):
            self._py_file = py_file
            self._lineno = py_func.__code__.co_firstlineno
            self._cache_path = os.path.join(folder, self.get_suitable_cache_subpath(py_file))

        @classmethod
        def from_function(cls, py_func, py_file):
            if not _own(py_func):
                return None
            return caching._SourceFileBackedLocatorMixin.from_function.__func__(cls, py_func, py_file)

    impl = getattr(caching, "CacheImpl", None) or getattr(caching, "_CacheImpl", None)
    locators = getattr(impl, "_locator_classes", None)
    if not isinstance(locators, list):  # a numba without this hook: its cache folder for every user, as before
        import numba.core.config

        numba.core.config.CACHE_DIR = folder
        return
    locators[:] = [c for c in locators if c.__name__ != "AuvbenchCacheLocator"]
    locators.insert(0, AuvbenchCacheLocator)


if ENABLED:
    import numba

    from auvbench.core import jit_pipeline

    _install_cache_locator(str(cache_dir()))

    def _njit(**options):
        """numba.njit with auvbench's pipeline (its inlining and SSA passes linear in the IR's size,
        :mod:`auvbench.core.jit_pipeline`) where this numba has what it needs."""
        if jit_pipeline.AVAILABLE:
            options["pipeline_class"] = jit_pipeline.Compiler
        return numba.njit(**options)

    def kernel(fn):
        """Compile an equation with numba (no fastmath, cached on disk), inlined into its callers."""
        return _njit(cache=True, nogil=True, inline="always", error_model="numpy")(fn)

    def compile_loop(fn, cache: bool, fused: bool = False):
        """Compile a loop-level function with numba, not inlined (on-disk cache if ``cache``; ``fused``: see
        :data:`FUSED`)."""
        return _njit(cache=cache, nogil=True, error_model="numpy", **_fused(fused))(fn)

    def compile_march(fn, cache: bool, fused: bool = False):
        """Compile a step loop (:func:`auvbench.sim.engine.march` with its hooks) without numba's reference
        counting: it allocates nothing and only borrows its arrays, and with counting on, every array handed
        down its inlined calls costs an atomic increment and decrement (~140 per RK4 step of the scalar engine,
        ~160 per step of a block of lanes), each a barrier to the processor's reordering of memory accesses."""
        return _njit(cache=cache, nogil=True, error_model="numpy", _nrt=False, **_fused(fused))(fn)

    def _fused(fused: bool) -> dict:
        return {"fastmath": set(FUSED)} if fused else {}

    from numba.core import types as _nbt
    from numba.extending import intrinsic

    @intrinsic
    def _float_of_bits(typingctx, bits):
        """The float64 whose IEEE bits are the int64 ``bits`` (one LLVM bitcast, which vectorises)."""

        def codegen(context, builder, signature, args):
            return builder.bitcast(args[0], context.get_value_type(_nbt.float64))

        return _nbt.float64(_nbt.int64), codegen

    @kernel
    def pow2(k: int) -> float:
        """2.0**k for an integer -1022 <= k <= 1023, from its exponent bits."""
        return _float_of_bits((k + 1023) << 52)

else:

    def kernel(fn):
        """Interpreted mode: return fn unchanged."""
        return fn

    def compile_loop(fn, cache: bool, fused: bool = False):
        """Interpreted mode: return fn unchanged."""
        return fn

    def compile_march(fn, cache: bool, fused: bool = False):
        """Interpreted mode: return fn unchanged."""
        return fn

    def pow2(k: int) -> float:
        """2.0**k for an integer -1022 <= k <= 1023."""
        return math.ldexp(1.0, k)


def _is_kernel(value) -> bool:
    """A function of this package compiled (or, interpreted, meant to be compiled) by :func:`kernel`."""
    fn = getattr(value, "py_func", value)
    return isinstance(fn, types.FunctionType) and fn.__module__.startswith("auvbench.")


def _recompiled(original, copy):
    """``copy`` compiled as ``original`` was: inlined (a kernel), or a function of its own with the same options
    (a step loop of :func:`compile_march`), cached on disk."""
    options = dict(getattr(original, "targetoptions", {}))
    if options.get("inline", "never") == "always":
        return kernel(copy)
    options.pop("nopython", None)
    return _njit(cache=True, **options)(copy)


def variant(fn, replace: dict, suffix: str, compiled: bool = True, _memo: dict | None = None):
    """A copy of ``fn`` and of every kernel it calls, down the tree, with the globals in ``replace`` swapped.

    ``replace`` maps objects — a module (``math``), a kernel (``angles.wrap``) — to their stand-ins; a module
    of this package that ``fn`` reads attributes of (``env.evaluate_pieces``) is copied with its kernels
    copied the same way. The copies are new functions named ``<qualname><suffix>`` (so numba's on-disk cache
    keeps them apart from the originals); the equations stay written once. A stand-in compiled by
    :func:`compile_loop` is used as it is (a function of its own, not inlined). ``fn`` itself is returned as
    a plain function for :func:`compile_loop` (``compiled`` False: its kernels are plain functions too).
    """
    memo = {} if _memo is None else _memo

    def swap(value):
        if id(value) in memo:
            return memo[id(value)]
        for original, stand_in in replace.items():
            if value is original:  # a stand-in kernel is itself copied (it may read the replaced math), a
                inline = getattr(stand_in, "targetoptions", {}).get("inline", "always")  # compiled loop is not
                copy = _is_kernel(stand_in) and stand_in is not value and inline == "always"
                return swap(stand_in) if copy else stand_in
        if isinstance(value, types.ModuleType) and value.__name__.startswith("auvbench."):
            proxy = types.ModuleType(value.__name__ + suffix)
            memo[id(value)] = proxy
            proxy.__dict__.update({k: swap(v) if _is_kernel(v) else v for k, v in vars(value).items()})
            return proxy
        if _is_kernel(value) and (hasattr(value, "py_func") or not (compiled and ENABLED)):
            out = variant(value, replace, suffix, compiled, memo)
            out = _recompiled(value, out) if compiled and ENABLED else out
            memo[id(value)] = out
            return out
        return value

    py = getattr(fn, "py_func", fn)
    names = set()
    stack = [py.__code__]
    while stack:  # the names of fn's code and of any code nested in it (comprehensions)
        code = stack.pop()
        names.update(code.co_names)
        stack.extend(c for c in code.co_consts if isinstance(c, types.CodeType))
    glb = dict(py.__globals__)
    for name in names & set(glb):
        glb[name] = swap(glb[name])
    new = types.FunctionType(py.__code__, glb, py.__name__, py.__defaults__, py.__closure__)
    new.__qualname__ = py.__qualname__ + suffix
    new.__module__ = py.__module__
    new.__doc__ = py.__doc__
    return new


@contextlib.contextmanager
def compile_lock(name: str):
    """An exclusive lock on a file beside the compile cache, for compiling the loop ``name``: of several
    processes that would compile it at once (two commands started together, the test suite's workers and
    its background compile) one compiles and the others wait, then load its cache instead of compiling the
    same code again on the same cores. No lock where fcntl is missing (each process compiles)."""
    try:
        import fcntl
    except ImportError:  # not POSIX
        yield
        return
    cache_dir().parent.mkdir(parents=True, exist_ok=True)
    with open(cache_dir().parent / f"{cache_dir().name}.{name}.lock", "w") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        yield


def loop_is_compiled(name: str) -> bool:
    """Whether the engine's compiled loop ``name`` (auvbench.sim.engine: CLOSED_LOOP, IDEAL_LOOP,
    SAMPLED_LOOP) is in the on-disk cache already (else its first run compiles it)."""
    return not ENABLED or any(cache_dir().rglob(f"engine.{name}-*.nbi"))
