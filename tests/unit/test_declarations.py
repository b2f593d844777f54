"""One declaration per law (issue 26): the method-file schema, the engine record and the lanes engine's packing
are generated from each law's pydantic model, and agree with it."""

from __future__ import annotations

import math
from typing import Annotated, Literal

import numpy as np
import pytest
from pydantic import ValidationError

from auvbench.config import json_schema, load_method
from auvbench.core.spec import GAIN, LawSpec, To, record_of, record_type
from auvbench.model.registry import (
    CONTROLLERS,
    GUIDANCE,
    ControlParams,
    GuidanceParams,
    control_record,
    guidance_record,
)
from auvbench.runs.runner import method_params
from auvbench.sim import lanes
from auvbench.sim.soa import LaneView

LAWS = [("guidance", name, law) for name, law in GUIDANCE.items()] + [
    ("controller", name, law) for name, law in CONTROLLERS.items()
]


def _marked(spec) -> dict[str, To]:
    return {k: next(m for m in f.metadata if isinstance(m, To)) for k, f in spec.model_fields.items()
            if any(isinstance(m, To) for m in f.metadata)}  # fmt: skip


@pytest.mark.parametrize(("section", "name", "law"), LAWS, ids=[f"{s}-{n}" for s, n, _ in LAWS])
def test_the_schema_lists_each_laws_parameters_under_its_type(section, name, law):
    schema = json_schema()["method"]
    member = schema["$defs"][law.spec.__name__]
    assert member["properties"]["type"]["const"] == name
    assert set(member["properties"]) == {"type", *law.defaults}
    assert member.get("additionalProperties") is False  # unknown keys are errors
    tags = schema["properties"][section]["discriminator"]["mapping"]
    assert tags[name].endswith(law.spec.__name__)


@pytest.mark.parametrize(("section", "name", "law"), LAWS, ids=[f"{s}-{n}" for s, n, _ in LAWS])
def test_every_marked_parameter_reaches_the_engine_record_with_its_value(section, name, law):
    """Each gain set to a value of its own arrives in its record field (converted as its mark says)."""
    record, make = (GuidanceParams, guidance_record) if section == "guidance" else (ControlParams, control_record)
    other = "tanh" if section == "controller" else 2.0
    marks = _marked(law.spec)
    given = {k: (True if law.spec.model_fields[k].annotation is bool else mark.choices[-1] if mark.choices
                 else 0.37 + 0.01 * i) for i, (k, mark) in enumerate(marks.items())}  # fmt: skip
    rec = make(name, law.spec(type=name, **given), other)
    assert {mark.name or k for k, mark in marks.items()} <= set(record.marks)
    assert rec._fields[len(rec._fields) - len(record.lanes) :] == record.lanes  # the lanes' gains come last
    for key, mark in marks.items():
        if mark.choices:  # a word of the file: its index among the choices
            assert getattr(rec, mark.name or key) == len(mark.choices) - 1, key
            continue
        value = float(given[key]) * (2.0 if mark.per_length else 1.0) * mark.scale
        got = getattr(rec, mark.name or key)
        assert got == (given[key] if mark.shared else value), key
    assert rec.code == law.code


def test_a_feature_off_and_a_parameter_a_law_lacks_take_their_declared_values():
    rec = guidance_record("alos", GUIDANCE["alos"].spec(type="alos"), 1.71)
    assert rec.alos_bound == math.inf and rec.freeze == 0.0  # projection None: off; freeze False: 0.0
    assert rec.delta == pytest.approx(2.5 * 1.71)  # ALOS has no constant look-ahead: LOS's 2.5 L
    assert guidance_record("los", GUIDANCE["los"].spec(type="los", lookahead=3.0), 2.0).delta == 6.0
    assert control_record("open-loop", CONTROLLERS["open-loop"].spec(type="open-loop"), "sign").observer is False


def test_a_new_gain_is_one_line_of_its_laws_class():
    class Base(LawSpec):
        type: Literal["base"]
        k: Annotated[float, GAIN] = 1.0

    class WithNewGain(Base):
        k_new: Annotated[float, GAIN] = 0.25  # the one line

    rec = record_type("R", ("code",), (), [WithNewGain], module=__name__)
    assert rec._fields == ("code", "k", "k_new") and rec.lanes == ("k", "k_new")
    assert record_of(rec, WithNewGain(type="base"), {"code": 7}) == rec(7, 1.0, 0.25)
    with pytest.raises(ValidationError):
        WithNewGain(type="base", k_other=1.0)  # unknown keys stay errors


def test_two_laws_may_not_store_one_field_two_ways():
    class A(LawSpec):
        type: Literal["a"]
        d: Annotated[float, To(per_length=True)] = 1.0

    class B(LawSpec):
        type: Literal["b"]
        d: Annotated[float, GAIN] = 1.0

    with pytest.raises(TypeError, match="declared two ways"):
        record_type("R", ("code",), (), [A, B], module=__name__)


@pytest.mark.parametrize("method", ["alos-bs", "los-ndobs", "ilos-ndobs", "ndo-absc", "ndo-absc-projected"])
def test_the_lanes_packing_rebuilds_each_record_from_its_column(method):
    """method_gains -> a lane's column -> lane_method gives back the method's records, field for field."""
    from auvbench.config import load_scenario

    mp = method_params(load_method(method), load_scenario("case2").vehicle)
    column = np.array(lanes.method_gains(mp))[:, None]
    rebuilt = getattr(lanes.lane_method, "py_func", lanes.lane_method)(lanes.method_shape(mp), LaneView(column, 0))
    assert rebuilt.guidance == mp.guidance and rebuilt.control == mp.control
    assert len(column) == len(GuidanceParams.lanes) + len(ControlParams.lanes)
