"""The vocabulary every file schema builds on, and the engine records generated from a law's declaration.

A law (a guidance law, a controller) declares its parameters once, as a pydantic model per ``type``
(:mod:`auvbench.model.registry`): each field a method file may give, its type, bounds and default. A field
the engine reads is marked ``Annotated[float, To(...)]``; from those marks :func:`record_type` makes the
engine's record (one NamedTuple per kind of law, the union of its laws' fields, which numba compiles) and
:func:`record_of` fills it from a validated spec. The lanes engine packs the fields a record's ``lanes``
names. The path of a gain is then: method file -> its law's spec (validated, defaults filled) -> the record.
"""

from __future__ import annotations

from collections import namedtuple
from dataclasses import dataclass
from typing import Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field


class Strict(BaseModel):
    """A file section: a string is never a number, unknown keys are errors, no NaN or infinity."""

    model_config = ConfigDict(strict=True, extra="forbid", allow_inf_nan=False, frozen=True, validate_default=True)


Positive = Annotated[float, Field(gt=0.0)]
NonNegative = Annotated[float, Field(ge=0.0)]


# ------------------------------------------------------------------------------------------- schedules


def _number_to_schedule(value: Any) -> Any:
    """A plain number as a schedule means a constant for all time."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return [{"start": 0.0, "terms": [{"kind": "const", "a": value}]}]
    return value


class TermSpec(Strict):
    kind: Literal["const", "sin", "cos", "gauss-markov"]
    a: float
    omega: float | None = None
    phi: float | None = None
    tau: Positive | None = None  # gauss-markov: correlation time (s)
    bound: Positive | None = None  # gauss-markov: |value| <= bound
    seed: Annotated[int, Field(ge=0)] | None = None  # gauss-markov
    step: Positive | None = None  # gauss-markov: sampling grid (s), default 0.1


class PieceSpec(Strict):
    start: Annotated[float, Field(ge=0.0)]
    terms: list[TermSpec]


ScheduleSpec = Annotated[list[PieceSpec], BeforeValidator(_number_to_schedule)]


# ------------------------------------------------------------------------------------- engine records


@dataclass(frozen=True)
class To:
    """Marks a law's field as one the engine reads, and how it reaches the record.

    ``name``: the record field (default: the field's own name; laws sharing a meaning share a name);
    ``per_length``: the value is in vehicle lengths, the record holds metres; ``scale``: the record holds the
    value times this (a file's degrees as the engine's radians); ``choices``: a word of the file as its index in
    this tuple (a variant's name as the engine's switch); ``off``: the record's value when the field is
    None (the feature off); ``absent``: its value for a law that does not declare it; ``shared``: a switch
    every lane of a block has alike (not a gain the lanes engine packs per lane).
    """

    name: str | None = None
    per_length: bool = False
    off: float | None = None
    absent: float | bool = 0.0
    shared: bool = False
    scale: float = 1.0
    choices: tuple[str, ...] = ()


GAIN = To()


class LawSpec(Strict):
    """A law's parameters: a ``type`` literal naming it and one field per parameter, with its default."""

    type: str


def _marks(spec: type[LawSpec]) -> dict[str, To]:
    """{field: its To mark} for the fields of a law the engine reads, in declaration order."""
    out = {}
    for name, info in spec.model_fields.items():
        mark = next((m for m in info.metadata if isinstance(m, To)), None)
        if mark is not None:
            out[name] = mark
    return out


def record_fields(specs: list[type[LawSpec]]) -> dict[str, To]:
    """The record's fields (after its header) over every law of a kind: {record name: its mark}. Laws
    naming one field must agree on how it is stored."""
    out: dict[str, To] = {}
    for spec in specs:
        for name, mark in _marks(spec).items():
            key = mark.name or name
            seen = out.setdefault(key, mark)
            if (seen.per_length, seen.off, seen.absent, seen.shared, seen.scale, seen.choices) != (
                mark.per_length,
                mark.off,
                mark.absent,
                mark.shared,
                mark.scale,
                mark.choices,
            ):
                raise TypeError(f"{spec.__name__}.{name}: record field {key!r} is declared two ways")
    return out


def record_type(name: str, header: tuple[str, ...], lane_header: tuple[str, ...], specs, module: str):
    """The engine record of a kind of law: ``header`` (what the engine sets alike for a block: the law's
    code), the shared switches its laws mark, ``lane_header`` (what the engine sets per run: the vehicle's
    length), then the laws' gains (:func:`record_fields`). The per-lane fields come last, so that the lanes
    engine rebuilds a lane's record from its column in one step."""
    marks = record_fields(specs)
    order = sorted(marks, key=lambda k: not marks[k].shared)  # stable: declaration order within each group
    shared = [k for k in order if marks[k].shared]
    cls = namedtuple(name, [*header, *shared, *lane_header, *order[len(shared) :]], module=module)
    cls.marks = {k: marks[k] for k in order}
    cls.lanes = (*lane_header, *order[len(shared) :])  # what may differ between the lanes of a block
    return cls


def record_of(record, spec: LawSpec, header: dict[str, Any], length: float = 1.0):
    """The engine record of one law from its validated spec: its marked fields converted (None -> ``off``,
    lengths -> metres, times ``scale``, bools -> 0/1 floats unless shared), the fields of other laws at their
    ``absent`` value."""
    values = dict(header)
    own = {mark.name or field: field for field, mark in _marks(type(spec)).items()}  # record name -> field
    for key, mark in record.marks.items():
        if key in own:
            value = getattr(spec, own[key])
            value = mark.off if value is None else value * mark.scale if mark.scale != 1.0 else value
            value = mark.choices.index(value) if mark.choices else value
        else:
            value = mark.absent
        if mark.shared:
            values[key] = value
        else:
            value = float(value)
            values[key] = value * length if mark.per_length else value
    return record(**values)
