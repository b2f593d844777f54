"""numba's inliner with its IR copy made linear (installed by :mod:`auvbench.core.jit` before anything compiles).

Every equation is a kernel inlined into its callers (``inline="always"``), so the closed loop reaches numba's
lowering as one function of thousands of blocks and variables. numba's ``InlineWorker.inline_ir`` copies a
callee's IR block by block, each block with a ``deepcopy`` memo of its own (numba/numba#8989): every block's
copy copies the callee's scope — all its variables — again, and the scope comparisons that follow compare them
variable by variable. The cost grows as blocks × variables; it was 70 % of the lanes engine's 7-minute compile
(a py-spy profile of ``api.warm_up_lanes()``, all of it in ``copy_ir``).

:func:`install` gives each IR copy one memo shared by its blocks: the scope is copied once and every copied block
points to that one copy, as every block of the IR being copied points to its one scope. Nothing else changes —
the same statements are copied in the same order, and the scope copy that numba then renames is discarded after
inlining either way — so numba generates the same code (tests/unit/test_jit_inline.py compares the LLVM IR of a
tree of kernels with and without it). Set ``AUVBENCH_INLINE_COPY=0`` to keep numba's own copy; a numba whose
inliner is not the one described here is left alone (:func:`install` returns False).
"""

from __future__ import annotations

import copy


class _SharedMemoCopy:
    """Stands for the ``copy`` module inside numba's inliner: while :func:`install`'s ``inline_ir`` runs, the
    blocks of one scope are deep-copied with one memo (one per scope: the callee's, then its copy's)."""

    def __init__(self, block_type):
        self.block_type = block_type
        self.memos = None  # scope id -> memo, while an inline_ir runs
        self.copy = copy.copy

    def deepcopy(self, x, memo=None):
        if memo is None and self.memos is not None and isinstance(x, self.block_type):
            memo = self.memos.setdefault(id(x.scope), {})
        return copy.deepcopy(x, memo)


def install(own=None) -> bool:
    """Patch numba's inliner (once); returns whether the patch is in place. With ``own`` (py_func -> bool),
    the shared memo is used only while inlining into a function ``own`` accepts (auvbench's), so another
    library's compiles in the same process get numba's own copy."""
    from auvbench.core.limits import word

    if word("AUVBENCH_INLINE_COPY", ("0", "1"), "1") == "0":
        return False
    from numba.core import inline_closurecall as icc
    from numba.core import ir

    if isinstance(icc.__dict__.get("copy"), _SharedMemoCopy):
        return True  # installed already
    worker = getattr(icc, "InlineWorker", None)
    inline_ir = getattr(worker, "inline_ir", None)
    if inline_ir is None or icc.__dict__.get("copy") is not copy:
        return False  # another numba: its inliner is not the one this module knows
    shim = _SharedMemoCopy(ir.Block)

    def shared_memo_inline_ir(self, *args, **kwargs):
        caller_ir = args[0] if args else kwargs.get("caller_ir")
        caller = getattr(getattr(caller_ir, "func_id", None), "func", None)
        if own is not None and caller is not None and not own(caller):
            return inline_ir(self, *args, **kwargs)  # not auvbench's: numba's own copy (shim.memos stays None)
        outer, shim.memos = shim.memos, {}
        try:
            return inline_ir(self, *args, **kwargs)
        finally:
            shim.memos = outer

    shared_memo_inline_ir.__doc__ = inline_ir.__doc__
    icc.copy = shim
    worker.inline_ir = shared_memo_inline_ir
    return True
