"""One lane of a struct-of-arrays block, as a 1-D array the model's kernels can index.

The lanes engine keeps WIDTH runs side by side, every quantity in a row of WIDTH values (``block[j, l]``:
quantity j of lane l, lanes innermost, so a loop over lanes reads consecutive memory). ``lane(block, l,
row)`` is lane l's column from row ``row`` on, seen as a vector: ``v[j]`` reads and ``v[j] = x`` writes
``block[row + j, l]``, ``v.shape`` is ``(block.shape[0] - row,)``. The closed loop, written for one run's 1-D
state, then runs on a lane unchanged.

Compiled, a view is a raw pointer, a row stride and the lane — no reference counting, nothing the
compiler cannot see through — so a loop over lanes of the closed loop is a loop over consecutive memory.
A view must not outlive its block (the engine makes them inside its loops only).
"""

from __future__ import annotations

import operator

from auvbench.core import jit, limits

#: Lanes per block: every block the lanes engine makes has this many columns, and a view's row stride is this
#: constant, so the compiler knows where each lane's values are (with a stride known only at run time, every
#: access needs its own run-time overlap check, and the loop over lanes is not vectorised).
#: AUVBENCH_LANES sets it (the compiled code is cached per width).
WIDTH = limits.lanes_width()


class LaneView:
    """Interpreted form of a lane view (the compiled one is a struct; see the module docstring)."""

    __slots__ = ("block", "l")

    def __init__(self, block, l: int):  # noqa: E741 (l: the lane, as in the engine's loops)
        self.block, self.l = block, l

    def __getitem__(self, j):
        return self.block[j, self.l]

    def __setitem__(self, j, value):
        self.block[j, self.l] = value

    @property
    def shape(self):
        return (self.block.shape[0],)


def lane(block, l: int, row: int = 0, size: int = -1) -> LaneView:  # noqa: E741
    """Lane l of rows ``row:row + size`` (``size`` -1: to the end) of a C-contiguous 2-D block (rows:
    quantities, columns: WIDTH lanes). ``v.shape[0]`` is the view's length: a loop over it stays inside."""
    return LaneView(block[row:] if size < 0 else block[row : row + size], l)


def values(view, n: int, start: int = 0) -> tuple:
    """The ``n`` values of a lane view from ``start`` on, as a tuple (``n`` a constant the compiler knows), to
    build a record from a lane's column: ``Record(*values(v, len(Record._fields)))``."""
    return tuple(view[start + j] for j in range(n))


def flat(block):
    """A C-contiguous array as one flat vector, without a copy (a loop over it vectorises where a loop nest over
    (rows, WIDTH) does not: WIDTH iterations are too few for the compiler's run-time overlap checks). Compiled,
    it is made in place, not by numba's reshape, which calls into its C helpers every time."""
    return block.reshape(-1)


if jit.ENABLED:
    from llvmlite import ir
    from numba.core import types
    from numba.extending import (
        intrinsic,
        make_attribute_wrapper,
        models,
        overload,
        overload_attribute,
        register_model,
    )

    class LaneViewType(types.Type):
        def __init__(self, dtype):
            self.dtype = dtype
            super().__init__(name=f"LaneView({dtype})")

    @register_model(LaneViewType)
    class _LaneViewModel(models.StructModel):
        def __init__(self, dmm, fe_type):
            members = [("data", types.CPointer(fe_type.dtype)), ("stride", types.intp), ("l", types.intp),
                       ("n", types.intp)]  # fmt: skip
            super().__init__(dmm, fe_type, members)

    for _name in ("data", "stride", "l", "n"):
        make_attribute_wrapper(LaneViewType, _name, _name)

    @intrinsic
    def _lane(typingctx, block, l, row, size):  # noqa: E741
        if not (isinstance(block, types.Array) and block.ndim == 2 and block.layout == "C"):
            return None
        view_type = LaneViewType(block.dtype)

        def codegen(context, builder, signature, args):
            # values, not stack slots: nothing is left in the loop for the optimiser to clean up
            model = context.data_model_manager[signature.args[0]]
            data = builder.extract_value(args[0], model.get_field_position("data"))
            rows = builder.extract_value(builder.extract_value(args[0], model.get_field_position("shape")), 0)
            stride = context.get_constant(types.intp, WIDTH)  # C order, WIDTH columns: the next row
            row = context.cast(builder, args[2], signature.args[2], types.intp)
            lane_index = context.cast(builder, args[1], signature.args[1], types.intp)
            view = ir.Constant(context.get_value_type(view_type), ir.Undefined)
            view = builder.insert_value(view, builder.gep(data, [builder.mul(row, stride)]), 0)
            view = builder.insert_value(view, stride, 1)
            view = builder.insert_value(view, lane_index, 2)
            size = context.cast(builder, args[3], signature.args[3], types.intp)
            rest = builder.sub(rows, row)
            return builder.insert_value(
                view, builder.select(builder.icmp_signed("<", size, size.type(0)), rest, size), 3
            )

        return view_type(block, l, row, size), codegen

    @overload(lane)
    def _lane_overload(block, l, row=0, size=-1):  # noqa: E741
        return lambda block, l, row=0, size=-1: _lane(block, l, row, size)

    @intrinsic
    def _values(typingctx, view, n, start):
        if not (isinstance(view, LaneViewType) and isinstance(n, types.IntegerLiteral)):
            return None
        size = int(n.literal_value)
        tuple_type = types.UniTuple(view.dtype, size)

        def codegen(context, builder, signature, args):
            # one load per value, as v[j] would (the loads stay plain, so a loop over lanes still vectorises)
            model = context.data_model_manager[signature.args[0]]
            data = builder.extract_value(args[0], model.get_field_position("data"))
            stride = builder.extract_value(args[0], model.get_field_position("stride"))
            lane_index = builder.extract_value(args[0], model.get_field_position("l"))
            begin = context.cast(builder, args[2], signature.args[2], types.intp)
            out = context.get_constant_undef(tuple_type)
            for j in range(size):
                row = builder.add(begin, context.get_constant(types.intp, j))
                where = builder.add(builder.mul(row, stride), lane_index)
                out = builder.insert_value(out, builder.load(builder.gep(data, [where])), j)
            return out

        return tuple_type(view, n, start), codegen

    @overload(values)
    def _values_overload(view, n, start=0):
        return lambda view, n, start=0: _values(view, n, start)

    @intrinsic
    def _flat(typingctx, block):
        if not (isinstance(block, types.Array) and block.layout == "C"):
            return None
        flat_type = block.copy(ndim=1, layout="C")

        def codegen(context, builder, signature, args):
            from numba.np.arrayobj import make_array, populate_array

            src = make_array(signature.args[0])(context, builder, args[0])
            out = make_array(flat_type)(context, builder)
            populate_array(
                out, data=src.data, shape=[src.nitems], strides=[src.itemsize], itemsize=src.itemsize,
                meminfo=src.meminfo, parent=src.parent,
            )  # fmt: skip
            value = out._getvalue()
            if context.enable_nrt:  # a new reference to the block's memory, as a view would be
                context.nrt.incref(builder, flat_type, value)
            return value

        return flat_type(block), codegen

    flat = _flat  # noqa: F811  (called as it is: an overload's wrapper may not return a view without counting)

    @overload(operator.getitem)
    def _getitem(view, j):
        if isinstance(view, LaneViewType) and isinstance(j, types.Integer):
            return lambda view, j: view.data[j * view.stride + view.l]
        return None

    @overload(operator.setitem)
    def _setitem(view, j, value):
        if isinstance(view, LaneViewType) and isinstance(j, types.Integer):

            def impl(view, j, value):
                view.data[j * view.stride + view.l] = value

            return impl
        return None

    @overload_attribute(LaneViewType, "shape")
    def _shape(view):
        return lambda view: (view.n,)
