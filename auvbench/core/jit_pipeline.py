"""auvbench's numba pipeline: numba's own passes, two of them in versions whose time grows with the size of the IR
rather than with its square (used by :mod:`auvbench.core.jit` for every function it compiles).

Every equation is a kernel inlined into its callers (``inline="always"``), so the lanes engine's step loop
reaches numba as one function of ~1,400 blocks and ~15,000 statements. Two of numba's passes then cost more than
everything else:

- **Inlining** (numba's ``InlineInlinables``): for each of the ~400 call sites of a kernel, numba translates the
  kernel's bytecode and runs its untyped passes again (its own inlinings included), then copies its IR twice,
  block by block, each block's copy with a deepcopy memo of its own, so that each copies the kernel's whole
  variable scope again (numba/numba#8989): blocks × variables. :class:`InlineKernels` runs a kernel's untyped
  passes once per compile (``_MEMO``: sin's IR is made once, then copied to its 53 call sites) and copies it once
  per call site with one memo (one scope copy; a large one, called once, is not copied at all: :data:`CONSUME`).
  The steps after the copy are numba's, through its own helpers: relabel, rename the callee's variables into the
  caller's scope, bind the arguments, split the caller's block, turn returns into jumps.
- **SSA reconstruction** (numba's ``ReconstructSSA``): for each of the ~350 variables assigned more than once
  (loop counters, the phis of conditional expressions, the result of a kernel with several returns), numba
  rewrites every statement of every block twice. :func:`reconstruct_ssa` runs the same two rewrites, with
  numba's own handlers, over the blocks where that variable appears (a rewrite leaves every other block as it
  is) and puts the phi nodes numba would put where numba would put them.

Both end as numba's do, but without the live-variable sets of every block (:func:`postprocess`).

Neither changes what is computed: the same statements in the same order (the inlined variables named
otherwise), the same SSA form; tests/unit/test_jit_pipeline.py compares the machine code of a tree of kernels
compiled by numba's pipeline and by this one, and the SSA form of both reconstructions. Nothing of numba is
patched: the two passes are ours, in a pipeline of ours (``pipeline_class``), built on numba's public pass
machinery and some of its helper functions; a numba without those helpers gets its own pipeline
(:data:`AVAILABLE` False), as does ``AUVBENCH_PIPELINE=numba``.
"""

from __future__ import annotations

import copy
from collections import defaultdict

from numba.core import inline_closurecall as icc
from numba.core import ir, ir_utils, postproc, ssa, transforms
from numba.core import untyped_passes as up
from numba.core.analysis import compute_cfg_from_blocks
from numba.core.compiler import CompilerBase, DefaultPassBuilder
from numba.core.compiler_machinery import FunctionPass, PassManager, register_pass

from auvbench.core.limits import word

_HELPERS = (
    (icc, ("_get_callee_args", "_replace_args_with", "_replace_returns", "_add_definitions", "callee_ir_validator")),
    (icc, ("_created_inlined_var_name", "InlineWorker")),
    (ssa, ("_iterated_domfronts", "_find_defs_violators", "_fresh_vars", "_make_states", "_run_block_rewrite")),
    (ssa, ("_FixSSAVars", "_CacheListVars", "_compute_phi_locations")),
    (ir_utils, ("_the_max_label", "add_offset_to_labels", "simplify_CFG", "replace_vars", "find_topo_order")),
    (ir_utils, ("next_label", "resolve_func_from_module", "build_definitions")),
    (postproc, ("PostProcessor", "VariableLifetime")),
    (transforms, ("canonicalize_cfg",)),
)

#: Whether this numba has the helpers the two passes use, and the pipeline is not switched off.
AVAILABLE = word("AUVBENCH_PIPELINE", ("auvbench", "numba"), "auvbench") == "auvbench" and all(
    hasattr(module, name) for module, names in _HELPERS for name in names
)

_MEMO: dict | None = None  # py_func -> (its untyped IR, its own kernels inlined; its statement count), while a
# top-level compile runs


def _always_inlined(func_ir, expr):
    """The Python function of a call to a dispatcher compiled with ``inline="always"``, else None."""
    try:
        target = func_ir.get_definition(expr.func)
    except Exception:  # a definition numba cannot name (a call of a call): not a kernel
        return None
    if getattr(target, "op", None) == "getattr":
        value = ir_utils.guard(ir_utils.resolve_func_from_module, func_ir, target)
    else:
        value = getattr(target, "value", None) if isinstance(target, (ir.Global, ir.FreeVar)) else None
    options = getattr(value, "targetoptions", None)
    if not isinstance(options, dict) or options.get("inline") != "always":
        return None
    return value.py_func


#: A kernel's IR of at least this many statements is placed into its caller as it is, not copied, and made
#: again if another call needs it: the large ones (a controller, the closed loop) are called once, and their
#: copies were most of the copying.
CONSUME = 1000


def _callee_ir(worker, py_func):
    """The kernel's untyped IR with its own kernels inlined, made once per compile, and whether the caller
    gets it to keep (a large one, dropped from the memo) or must copy it."""
    if py_func not in _MEMO:
        made = worker.run_untyped_passes(py_func)
        icc.callee_ir_validator(made)
        _MEMO[py_func] = made, sum(len(blk.body) for blk in made.blocks.values())
    got, size = _MEMO[py_func]
    if size >= CONSUME:
        del _MEMO[py_func]
        return got, True
    return got, False


def inline_call(caller_ir, block, i, callee_ir, freevars, owned: bool = False):
    """numba's ``InlineWorker.inline_ir`` for an untyped caller, with one copy of the callee made with one memo
    (none if ``owned``: the callee's IR is the caller's to change): the callee's blocks are placed into the
    caller in place of the call at ``block.body[i]``; returns the new (label, block) pairs (the block after
    the call, then the callee's)."""
    # a copy with one memo: the scope all the blocks point to is copied once
    blocks = dict(callee_ir.blocks) if owned else copy.deepcopy(callee_ir.blocks)
    scope, instr = block.scope, block.body[i]
    call_expr = instr.value
    # 1. relabel the callee's blocks after every label in use
    top = max(ir_utils._the_max_label.next(), max(caller_ir.blocks.keys()))
    blocks = ir_utils.simplify_CFG(ir_utils.add_offset_to_labels(blocks, top + 1))
    ir_utils._the_max_label.update(max(blocks))
    # 2. the callee's variables renamed into the caller's scope
    callee_scope = next(iter(blocks.values())).scope
    renamed = {}
    for var in tuple(callee_scope.localvars._con.values()):
        if var.name not in freevars:
            name = icc._created_inlined_var_name(callee_ir.func_id.unique_name, var.name)
            renamed[var.name] = scope.redefine(name, loc=var.loc)
    ir_utils.replace_vars(blocks, renamed)
    # 3. the formal parameters bound to the call's arguments
    args = icc._get_callee_args(call_expr, callee_ir.func_id.func, instr.loc, caller_ir)
    icc._replace_args_with(blocks, args)
    # 4. the caller's block split at the call: a jump into the callee, the rest in a block of its own
    after = ir.Block(scope, block.loc)
    after.body = block.body[i + 1 :]
    after_label = ir_utils.next_label()
    caller_ir.blocks[after_label] = after
    block.body = block.body[:i] + [ir.Jump(min(blocks), instr.loc)]
    # 5. returns become an assignment to the call's target and a jump to the rest
    order = ir_utils.find_topo_order(blocks)
    icc._replace_returns(blocks, instr.target, after_label)
    defs = caller_ir._definitions.get(instr.target.name)
    if defs is not None and call_expr in defs:
        defs.remove(call_expr)
    new = [(after_label, after)]
    for label in order:
        blk = blocks[label]
        blk.scope = scope
        icc._add_definitions(caller_ir, blk)
        caller_ir.blocks[label] = blk
        new.append((label, blk))
    return new


def _inline_kernels(state) -> bool:
    """Every call of a kernel in ``state.func_ir`` replaced by the kernel's IR (numba's work-list order)."""
    worker = icc.InlineWorker(
        state.typingctx, state.targetctx, state.locals, state.pipeline, state.flags, icc.callee_ir_validator
    )
    worker._compiler_pipeline = untyped_pipeline  # a kernel's own kernels: inlined by this pass too
    func_ir, modified = state.func_ir, False
    work = list(func_ir.blocks.items())
    while work:
        _, block = work.pop()
        for i, instr in enumerate(block.body):
            if isinstance(instr, ir.Assign) and isinstance(instr.value, ir.Expr) and instr.value.op == "call":
                py_func = _always_inlined(func_ir, instr.value)
                if py_func is not None:
                    callee, owned = _callee_ir(worker, py_func)
                    work.extend(inline_call(func_ir, block, i, callee, py_func.__code__.co_freevars, owned))
                    modified = True
                    break  # the block was split: its rest is on the work list
    if modified:  # as numba's pass ends
        cfg = compute_cfg_from_blocks(func_ir.blocks)
        for dead in cfg.dead_nodes():
            del func_ir.blocks[dead]
        postprocess(func_ir)
        func_ir.blocks = ir_utils.simplify_CFG(func_ir.blocks)
    return modified


def postprocess(func_ir) -> None:
    """numba's ``PostProcessor.run()`` at the end of a pass (a canonical CFG, the variables' lifetimes, a
    generator's info) without the sets of the variables live at each block's entry, which it computes eagerly
    and which object mode's lowering alone reads: on the lanes engine's step loop that analysis took 4-5 s
    each time. The lifetimes are numba's lazy ones (computed if a pass asks); a generator gets numba's own."""
    if func_ir.is_generator:
        postproc.PostProcessor(func_ir).run()
        return
    func_ir.blocks = transforms.canonicalize_cfg(func_ir.blocks)
    func_ir.variable_lifetime = postproc.VariableLifetime(func_ir.blocks)
    func_ir.generator_info = None


@register_pass(mutates_CFG=True, analysis_only=False)
class InlineKernels(FunctionPass):
    """numba's ``InlineInlinables`` for ``inline="always"``, each kernel's IR made once per compile (numba's own
    pass runs after it, for any other kind of inlining)."""

    _name = "auvbench_inline_kernels"

    def __init__(self):
        FunctionPass.__init__(self)

    def run_pass(self, state):
        global _MEMO
        outer = _MEMO
        if outer is None:
            _MEMO = {}
        try:
            return _inline_kernels(state)
        finally:
            _MEMO = outer


def reconstruct_ssa(blocks: dict) -> dict:
    """numba's ``_run_ssa``: each variable assigned more than once given a fresh name per assignment, its uses
    the reaching one, phi nodes where paths meet; each variable's two rewrites run over the blocks it appears
    in (in numba's block order, so the names and phis are numba's), the other blocks kept as they are."""
    if not blocks:
        return {}
    cfg = compute_cfg_from_blocks(blocks)
    df_plus = ssa._iterated_domfronts(cfg)
    violators = ssa._find_defs_violators(blocks, cfg)
    where: dict[str, set] = {}
    for label, blk in blocks.items():
        for stmt in blk.body:
            for var in stmt.list_vars():
                where.setdefault(var.name, set()).add(label)
    cache = ssa._CacheListVars()
    blocks = dict(blocks)
    for name in violators:
        labels = where.get(name, ())
        part = {label: blk for label, blk in blocks.items() if label in labels}
        part, defmap = ssa._fresh_vars(part, name)
        states = ssa._make_states(part)
        phimap = defaultdict(list)
        states.update(varname=name, defmap=defmap, phimap=phimap, cfg=cfg)
        states["phi_locations"] = ssa._compute_phi_locations(df_plus, defmap)
        part = ssa._run_block_rewrite(part, states, ssa._FixSSAVars(cache))
        blocks.update(part)
        for label, phis in phimap.items():
            blk = blocks[label]
            if label not in part:  # a block the variable did not appear in: a new one, as numba's rewrite makes
                blk = blocks[label] = blk.copy()
            blk.body = phis + blk.body
    if compute_cfg_from_blocks(blocks) != cfg:
        raise RuntimeError("CFG mutated in SSA pass")
    return blocks


@register_pass(mutates_CFG=False, analysis_only=False)
class ReconstructSSA(up.ReconstructSSA):
    """numba's ``ReconstructSSA`` with :func:`reconstruct_ssa`."""

    _name = "auvbench_reconstruct_ssa"

    def run_pass(self, state):
        state.func_ir.blocks = reconstruct_ssa(state.func_ir.blocks)
        self._patch_locals(state)
        state.func_ir._definitions = ir_utils.build_definitions(state.func_ir.blocks)
        postprocess(state.func_ir)
        return True


def _ours(passes: list) -> list:
    """numba's pass list with ours: InlineKernels before numba's inliner, our SSA reconstruction for numba's."""
    out = []
    for cls, what in passes:
        if cls is up.InlineInlinables:
            out.append((InlineKernels, "inline auvbench's kernels"))
        out.append((ReconstructSSA, what) if cls is up.ReconstructSSA else (cls, what))
    return out


def untyped_pipeline(state, name: str = "untyped") -> PassManager:
    """numba's untyped pipeline with our two passes (the pipeline a kernel's IR is made with, to be inlined)."""
    pm = DefaultPassBuilder.define_untyped_pipeline(state, name)
    pm.passes[:] = _ours(pm.passes)
    return pm


class Compiler(CompilerBase):
    """numba's nopython pipeline with our two passes (``numba.njit(pipeline_class=Compiler)``)."""

    def define_pipelines(self):
        if self.state.flags.force_pyobject:
            return [DefaultPassBuilder.define_objectmode_pipeline(self.state)]
        pm = DefaultPassBuilder.define_nopython_pipeline(self.state)
        pm.passes[:] = _ours(pm.passes)
        pm.finalize()
        return [pm]
