"""One-line messages for configuration mistakes: pydantic's errors, and "did you mean" hints.

Every message reads ``file: key.path: expected ..., got ...``.
"""

from __future__ import annotations

import difflib
import json
from typing import Any

from pydantic import BaseModel, ValidationError

from auvbench.core.errors import ConfigError


def show(value: Any) -> str:
    """A value as a message shows it: strings quoted, everything else as JSON."""
    return repr(value) if isinstance(value, str) else json.dumps(value, default=str)


def did_you_mean(name: str, known) -> str:
    """' (did you mean 'X'?)' for the closest known name, or ''."""
    hint = difflib.get_close_matches(str(name), list(known), n=1)
    return f" (did you mean '{hint[0]}'?)" if hint else ""


def _keys(loc: tuple[Any, ...], model: type[BaseModel]) -> tuple[tuple[Any, ...], Any]:
    """The keys of a pydantic location, without the tags it adds inside a discriminated union (a law's
    `type`: ``controller.backstepping.k_u`` is the file's ``controller.k_u``), and the model class at its
    end (None where the schema has none)."""
    keys: list[Any] = []
    cls: Any = model
    tagged = None  # {tag: member} of the field just passed, if it is a discriminated union
    for part in loc:
        if tagged is not None and part in tagged:
            cls, tagged = tagged[part], None
            continue
        keys.append(part)
        tagged = None
        if isinstance(part, int) or not (isinstance(cls, type) and issubclass(cls, BaseModel)):
            continue
        field = cls.model_fields.get(part)
        if field is None:
            cls = None
            continue
        if field.discriminator is not None:
            members = getattr(field.annotation, "__args__", ())
            tagged = {_tag(m, field.discriminator): m for m in members}
        cls = _model_in(field.annotation)
    return tuple(keys), cls


def _tag(member: Any, discriminator: str) -> Any:
    return getattr(member.model_fields[discriminator].annotation, "__args__", (None,))[0]


def _loc(parts: tuple[Any, ...]) -> str:
    out = ""
    for p in parts:
        if isinstance(p, str) and p.endswith("Spec") and p[:1].isupper():
            continue  # pydantic names the union member it tried (UniformSpec | NormalSpec): not a key
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


_EXPECTED = {
    "float_type": "a number",
    "int_type": "an integer",
    "bool_type": "true or false",
    "string_type": "a string",
    "list_type": "a list",
    "tuple_type": "a list",
    "dict_type": "a mapping",
    "model_type": "a mapping",
    "finite_number": "a finite number",
}
_OPERATORS = {"greater_than": ">", "greater_than_equal": ">=", "less_than": "<", "less_than_equal": "<="}


def format_error(source: str, err: dict[str, Any], model: type[BaseModel]) -> str:
    """One pydantic error as one line."""
    keys = _keys(err["loc"], model)[0]
    loc, kind, given = _loc(keys), err["type"], err.get("input")
    if kind == "extra_forbidden":
        return f"{source}: {loc}: unknown key{_key_hint(err['loc'], model)}"
    if kind == "missing":
        return f"{source}: {loc}: missing required key"
    if kind in _EXPECTED:
        return f"{source}: {loc}: expected {_EXPECTED[kind]}, got {show(given)}"
    if kind == "literal_error":
        return f"{source}: {loc}: expected {err['ctx']['expected']}, got {show(given)}"
    if kind in _OPERATORS:
        bound = next(iter(err["ctx"].values()))
        return f"{source}: {loc}: expected a number {_OPERATORS[kind]} {bound}, got {show(given)}"
    if kind in ("too_short", "too_long"):
        return f"{source}: {loc}: wrong length: {err['msg']}"
    return f"{source}: {loc}: {err['msg']}"


def _key_hint(loc: tuple[Any, ...], model: type[BaseModel]) -> str:
    """' (did you mean X?)' for a misspelt key, looking up the keys the schema allows at loc."""
    cls = _keys(loc[:-1], model)[1]
    if not (isinstance(cls, type) and issubclass(cls, BaseModel)):
        return ""
    return did_you_mean(str(loc[-1]), cls.model_fields)


def _model_in(annotation: Any) -> Any:
    """The BaseModel class inside an annotation such as list[X], X | None or Annotated[X, ...]."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in getattr(annotation, "__args__", ()) or ():
        found = _model_in(arg)
        if found is not None:
            return found
    origin = getattr(annotation, "__origin__", None)
    return _model_in(origin) if origin is not None and origin is not annotation else None


def validate(model: type[BaseModel], data: Any, source: str) -> Any:
    """Validate raw YAML data against a schema; the first error becomes a one-line ConfigError."""
    if not isinstance(data, dict):
        raise ConfigError(f"{source}: expected a mapping of keys at the top level, got {show(data)}")
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise ConfigError(format_error(source, exc.errors()[0], model)) from None
