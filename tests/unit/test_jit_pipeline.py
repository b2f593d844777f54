"""auvbench.core.jit_pipeline: our inlining and SSA passes give numba's machine code and numba's SSA form, each
kernel's IR made once per compile; and the compile cache's folder serves auvbench's functions only."""

from __future__ import annotations

import copy
import io
import os
import re
import subprocess
import sys

import pytest

from auvbench.core import jit

pytestmark = pytest.mark.skipif(not jit.ENABLED, reason="the pipeline is numba's: compiled mode only")


def _instructions(fn) -> list[str]:
    """The machine instructions of ``fn``'s one compiled signature (labels and directives dropped, and the
    dispatcher's number in the names it mangles: it differs between two compiles of one function)."""
    asm = fn.inspect_asm(fn.signatures[0]).splitlines()
    return [re.sub(r"B\d+v\d+B", "B", line) for line in asm if re.match(r"\t[a-z]", line)]


def _guide_args():
    from auvbench.model.guidance import GUIDANCE, guidance_record

    gp = guidance_record("alos", GUIDANCE["alos"].spec(type="alos", k_alpha=0.1, k_beta=0.1), 2.0)
    return (gp, *([0.1] * 14))


def _compiled(py_func, ours: bool):
    import numba

    from auvbench.core import jit_pipeline

    return numba.njit(cache=False, **({"pipeline_class": jit_pipeline.Compiler} if ours else {}))(py_func)


@pytest.mark.parametrize("consume", [None, 0])
def test_our_pipeline_generates_the_machine_code_of_numbas(monkeypatch, consume):
    """A tree of kernels (guide: four laws behind branches, each calling its equations, themselves inlined),
    compiled afresh by numba's pipeline and by ours: the same instructions, one for one. ``consume`` 0: every
    kernel's IR placed into its caller without a copy and made again for the next call (the path of the large
    ones) gives the same code too."""
    from auvbench.core import jit_pipeline
    from auvbench.model.guidance import guide

    if consume is not None:
        monkeypatch.setattr(jit_pipeline, "CONSUME", consume)
    theirs, ours = _compiled(guide.py_func, False), _compiled(guide.py_func, True)
    args = _guide_args()
    assert theirs(*args) == ours(*args)
    a, b = _instructions(theirs), _instructions(ours)
    assert len(a) > 1000  # the whole tree, inlined
    assert a == b


def test_a_kernel_is_made_once_per_compile_wherever_it_is_called(monkeypatch):
    from numba.core import inline_closurecall as icc

    from auvbench.core.angles import wrap
    from auvbench.model.guidance import guide

    made = []
    run = icc.InlineWorker.run_untyped_passes

    def counted(self, func, *a, **k):
        made.append(func)
        return run(self, func, *a, **k)

    monkeypatch.setattr(icc.InlineWorker, "run_untyped_passes", counted)
    _compiled(guide.py_func, True)(*_guide_args())
    ours = [f.__qualname__ for f in made]
    made.clear()
    _compiled(guide.py_func, False)(*_guide_args())
    theirs = [f.__qualname__ for f in made]
    assert len(ours) == len(set(ours)) and len(ours) >= 10  # each kernel once
    assert set(ours) == set(theirs) and len(theirs) > len(ours)  # the same kernels; numba's once per call
    assert ours.count(wrap.py_func.__qualname__) == 1 < theirs.count(wrap.py_func.__qualname__)


class _Stop(Exception):
    pass


def _ssa_input(py_func):
    """``py_func``'s untyped IR as the SSA pass receives it (its kernels inlined by our pass)."""
    import numba
    from numba.core import compiler
    from numba.core.compiler_machinery import FunctionPass, PassManager, register_pass

    from auvbench.core import jit_pipeline

    captured = {}

    @register_pass(mutates_CFG=False, analysis_only=True)
    class Capture(FunctionPass):
        _name = "capture_for_the_test"

        def __init__(self):
            FunctionPass.__init__(self)

        def run_pass(self, state):
            captured["ir"] = state.func_ir
            raise _Stop

    class Capturing(compiler.CompilerBase):
        def define_pipelines(self):
            passes = jit_pipeline.untyped_pipeline(self.state).passes
            cut = [cls for cls, _ in passes].index(jit_pipeline.ReconstructSSA)
            pm = PassManager("capture")
            pm.passes.extend(passes[:cut] + [(Capture, "capture")])
            pm.finalize()
            return [pm]

    with pytest.raises(_Stop):
        numba.njit(cache=False, pipeline_class=Capturing)(py_func).compile(_types(py_func))
    return captured["ir"]


def _types(py_func):
    import numba

    from auvbench.model.guidance import guide

    if py_func is guide.py_func:
        return tuple(numba.typeof(a) for a in _guide_args())
    return (numba.float64,) * py_func.__code__.co_argcount


def _dump(blocks) -> str:
    out = io.StringIO()
    for label, blk in blocks.items():
        print(label, file=out)
        blk.dump(file=out)
    return out.getvalue()


def test_our_ssa_reconstruction_is_numbas_statement_for_statement():
    """numba's ``_run_ssa`` and :func:`jit_pipeline.reconstruct_ssa` on the same IR (a tree of kernels with
    loops, branches, conditional expressions and several returns): the same blocks, names and phi nodes."""
    from numba.core import ssa

    from auvbench.core import jit_pipeline
    from auvbench.model.guidance import guide
    from auvbench.sim import vecmath

    for py_func in (guide.py_func, vecmath.atan2.py_func, vecmath.sin.py_func):
        func_ir = _ssa_input(py_func)
        theirs = ssa._run_ssa(copy.deepcopy(func_ir.blocks))
        ours = jit_pipeline.reconstruct_ssa(copy.deepcopy(func_ir.blocks))
        text = _dump(ours)
        assert "phi(" in text
        assert text == _dump(theirs)


_SWITCH = """
from auvbench.core import jit, jit_pipeline
print(jit_pipeline.AVAILABLE, jit.compile_loop(lambda x: x, cache=False)._compiler.pipeline_class.__module__)
"""


def test_auvbench_pipeline_numba_compiles_with_numbas_own_pipeline():
    cases = (("auvbench", ["True", "auvbench.core.jit_pipeline"]), ("numba", ["False", "numba.core.compiler"]))
    for word, expected in cases:
        env = {**os.environ, "AUVBENCH_PIPELINE": word}
        out = subprocess.run([sys.executable, "-c", _SWITCH], env=env, capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
        assert out.stdout.split() == expected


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


def test_the_cache_folder_serves_auvbenchs_functions_only():
    from auvbench.core.jit import _own
    from auvbench.model.guidance import guide

    def theirs():
        pass

    assert _own(guide.py_func) and not _own(theirs) and not _own(print)
