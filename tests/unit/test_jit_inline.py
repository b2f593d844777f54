"""auvbench.core.jit_inline: numba's inliner with one deepcopy memo per IR copy generates the same code as
numba's own."""

from __future__ import annotations

import os
import re
import subprocess
import sys

import pytest

from auvbench.core import jit

pytestmark = pytest.mark.skipif(not jit.ENABLED, reason="the inliner is numba's: compiled mode only")

# A tree of kernels (guide: four laws behind branches, each calling its equations, themselves inlined) compiled
# afresh (no cache); the script prints whether the patch is in, how many inlinings ran, then the LLVM IR.
_LLVM_OF_GUIDE = """
import numba
from numba.core import inline_closurecall as icc
from auvbench.core import jit_inline
from auvbench.model.guidance import GUIDANCE, guide, guidance_record
calls, inline_ir = [], icc.InlineWorker.inline_ir
def counted(*a, **k):
    calls.append(1)
    return inline_ir(*a, **k)
icc.InlineWorker.inline_ir = counted
gp = guidance_record("alos", GUIDANCE["alos"].spec(type="alos", k_alpha=0.1, k_beta=0.1), 2.0)
fn = numba.njit(cache=False)(guide.py_func)
fn(gp, *([0.1] * 14))
print(jit_inline.install(), len(calls))
print(fn.inspect_llvm(fn.signatures[0]))
"""


def _llvm(copy_on: bool) -> tuple[str, str]:
    env = {**os.environ, "AUVBENCH_INLINE_COPY": "1" if copy_on else "0"}
    out = subprocess.run([sys.executable, "-c", _LLVM_OF_GUIDE], env=env, capture_output=True, text=True, check=True)
    head, _, llvm = out.stdout.partition("\n")
    return head, llvm


def test_the_shared_memo_copy_generates_the_same_llvm_ir_as_numbas_own():
    (on, llvm_on), (off, llvm_off) = _llvm(True), _llvm(False)
    (patched_on, n_on), (patched_off, n_off) = on.split(), off.split()
    assert (patched_on, patched_off) == ("True", "False")  # the switch works both ways
    assert n_on == n_off and int(n_on) >= 10  # the same inlinings, through the patch and without it
    assert re.search(r"define .*guide", llvm_on) and len(llvm_on) > 10_000
    assert llvm_on == llvm_off  # byte for byte


def test_install_is_idempotent_and_swaps_only_deepcopy_of_blocks():
    import copy

    from numba.core import inline_closurecall as icc
    from numba.core import ir

    from auvbench.core import jit_inline

    assert jit_inline.install() and jit_inline.install()
    shim = icc.copy
    assert shim.copy is copy.copy
    scope = ir.Scope(None, ir.Loc("f", 1))
    a, b = ir.Block(scope, ir.Loc("f", 1)), ir.Block(scope, ir.Loc("f", 2))
    assert shim.deepcopy(a).scope is not shim.deepcopy(b).scope  # outside inline_ir: numba's own copy
    shim.memos = {}
    try:
        a2, b2 = shim.deepcopy(a), shim.deepcopy(b)
    finally:
        shim.memos = None
    assert a2.scope is b2.scope is not scope  # inside: the blocks of one scope share one copy of it
    assert shim.deepcopy([1, [2]]) == [1, [2]]


_SCOPE = """
import os, inspect
import numba
from numba.core import caching
from auvbench.core import jit
from auvbench.core.angles import wrap
locator = caching.CacheImpl._locator_classes[0]
def theirs(x):
    return x + 1
mine = locator.from_function(wrap.py_func, inspect.getfile(wrap.py_func))
print(locator.__name__, locator.from_function(theirs, inspect.getfile(os)) is None,
      mine.get_cache_path().startswith(str(jit.cache_dir())), os.environ.get("NUMBA_CACHE_DIR") is None,
      numba.core.config.CACHE_DIR in ("", None))
"""


def test_numbas_cache_folder_is_changed_for_auvbenchs_functions_only():
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    out = subprocess.run([sys.executable, "-c", _SCOPE], env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["AuvbenchCacheLocator", "True", "True", "True", "True"]


def test_the_inliner_patch_serves_auvbenchs_functions_only():
    from auvbench.core.jit import _own
    from auvbench.model.guidance import guide

    def theirs():
        pass

    assert _own(guide.py_func) and not _own(theirs) and not _own(print)
