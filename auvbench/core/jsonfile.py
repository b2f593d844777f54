"""The one JSON reader of the package, and the small JSON Schema check every stored record goes through.

A stored JSON file (a scoreboard, a run's metrics or manifest, a tuning or calibration record, a factors
table) is read by :func:`read_json`: a regular file within the size limit (io.read_bytes), UTF-8, nested at
most ``MAX_DEPTH`` levels (counted before parsing, so 200,000 brackets are refused, not a RecursionError), no
NaN or Infinity (they are not JSON), then checked against its schema by :func:`check`. Every problem is one
line naming the file and the field.

:func:`check` understands the part of JSON Schema the package's schemas use: ``type`` (one or a list),
``const``, ``enum``, ``pattern``, ``required``, ``properties``, ``additionalProperties`` (a schema or false),
``items``, ``minItems`` and ``maxItems``. It answers with the first problem, as ``field.path: expected ...``.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

from auvbench.core.errors import AuvbenchError, ResultsError
from auvbench.core.io import read_text

#: Nesting a stored record never needs; deeper is damage or hostility.
MAX_DEPTH = 64

_TYPES: dict[str, tuple[type, ...]] = {
    "object": (dict,),
    "array": (list,),
    "string": (str,),
    "integer": (int,),
    "number": (int, float),
    "boolean": (bool,),
    "null": (type(None),),
}
_STRINGS = re.compile(r'"(?:[^"\\]|\\.)*"', re.DOTALL)


def depth(text: str) -> int:
    """How deep the brackets of a JSON text nest (strings skipped), without parsing it."""
    import numpy as np

    codes = np.frombuffer(_STRINGS.sub("", text).encode(), dtype=np.uint8)
    steps = np.isin(codes, (ord("["), ord("{"))).astype(np.int64) - np.isin(codes, (ord("]"), ord("}")))
    return int(np.cumsum(steps).max()) if steps.size else 0


def _refuse_constant(name: str):
    raise ValueError(f"{name} is not JSON")


def read_json(
    path: Path,
    schema: dict[str, Any] | None = None,
    kind: str = "record",
    error: type[AuvbenchError] = ResultsError,
    allow_nan: bool = False,
) -> Any:
    """Parse one stored JSON file within bounds and check it against ``schema``; one-line ``error`` if not.

    ``allow_nan`` accepts Python's NaN and Infinity (a cache written by json.dumps keeps them)."""
    path = Path(path)

    text = read_text(path, "RESULT_MB", error)
    if depth(text) > MAX_DEPTH:
        raise error(f"{path}: not a {kind} (nested more than {MAX_DEPTH} levels deep)")
    try:
        data = json.loads(text) if allow_nan else json.loads(text, parse_constant=_refuse_constant)
    except (ValueError, RecursionError) as exc:
        raise error(f"{path}: not a {kind} (not JSON: {str(exc).splitlines()[0]})") from None
    if schema is not None:
        problem = check(data, schema)
        if problem:
            raise error(f"{path}: not a {kind}: {problem}")
    return data


def _is(value: Any, name: str) -> bool:
    if isinstance(value, bool) and name not in ("boolean",):
        return False
    return isinstance(value, _TYPES[name])


def _describe(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    text = {dict: "an object", list: "an array", str: "a string", int: "an integer", float: "a number"}
    return text.get(type(value), type(value).__name__)


def check(data: Any, schema: dict[str, Any], where: str = "") -> str | None:
    """The first way ``data`` breaks ``schema`` ("rows[3].family: expected a string, got an array"), or None."""
    stack = [(data, schema, where)]
    while stack:
        value, sch, at = stack.pop()
        here = at or "(the whole file)"
        kinds = sch.get("type")
        if kinds is not None:
            kinds = [kinds] if isinstance(kinds, str) else kinds
            if not any(_is(value, k) for k in kinds):
                return f"{here}: expected {' or '.join(kinds)}, got {_describe(value)}"
        if "const" in sch and value != sch["const"]:
            return f"{here}: expected {json.dumps(sch['const'])}, got {json.dumps(value)[:40]}"
        if "enum" in sch and value not in sch["enum"]:
            return f"{here}: expected one of {', '.join(map(str, sch['enum']))}, got {json.dumps(value)[:40]}"
        if "pattern" in sch and isinstance(value, str) and not re.search(sch["pattern"], value):
            return f"{here}: expected a string matching {sch['pattern']}, got {value[:40]!r}"
        if isinstance(value, dict):
            for key in sch.get("required", ()):
                if key not in value:
                    return f"{here}: no {key!r}"
            props, extra = sch.get("properties", {}), sch.get("additionalProperties", True)
            for key, item in value.items():
                sub = f"{at}.{key}" if at else str(key)
                if key in props:
                    stack.append((item, props[key], sub))
                elif extra is False:
                    return f"{sub}: not a known field"
                elif isinstance(extra, dict):
                    stack.append((item, extra, sub))
        if isinstance(value, list):
            if "minItems" in sch and len(value) < sch["minItems"]:
                return f"{here}: expected at least {sch['minItems']} items, got {len(value)}"
            if "maxItems" in sch and len(value) > sch["maxItems"]:
                return f"{here}: expected at most {sch['maxItems']} items, got {len(value)}"
            if isinstance(sch.get("items"), dict):
                stack.extend((item, sch["items"], f"{at}[{i}]") for i, item in reversed(list(enumerate(value))))
    return None


class reading:  # noqa: N801 - used as `with reading(path, "tuning summary"):`, a context like open()
    """Inside the block, a stored record's missing key or wrong shape (KeyError, TypeError, IndexError,
    ValueError, AttributeError while reading it) is the file's damage: one line naming the file and what
    was not there, instead of a traceback. For records whose every field a schema does not list."""

    def __init__(self, path: Path | str, kind: str):
        self.path, self.kind = path, kind  # the file, or a few named together ("a or b")

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        if kind is not None and issubclass(kind, (KeyError, TypeError, IndexError, ValueError, AttributeError)):
            what = f"no {exc.args[0]!r}" if kind is KeyError and exc.args else f"{kind.__name__}: {exc}"
            raise ResultsError(f"{self.path}: not a {self.kind} ({what.splitlines()[0][:120]})") from None
        return False


def reads(kind: str, *names: str):
    """Decorate a report builder ``fn(out, ...)`` that reads the stored records ``out/<names>``: a missing key
    or wrong shape met while it reads them is those files' damage (see :class:`reading`)."""
    import functools

    def wrap(fn):
        @functools.wraps(fn)
        def builder(out, *args, **kwargs):
            files = " or ".join(str(Path(out) / n) for n in names if (Path(out) / n).exists()) or str(out)
            with reading(files, kind):
                return fn(out, *args, **kwargs)

        return builder

    return wrap
