"""Reading and writing files: atomic writes, JSON, and the YAML reader (the only YAML parser of the package).

Every file is written atomically (a temporary file in the same folder, then ``os.replace``), so an interrupted
write leaves either the previous file or the new one, never half of one.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import secrets
from pathlib import Path
from typing import Any

import yaml

from auvbench.errors import ConfigError


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write bytes to path through a temporary file in the same folder and an atomic rename.

    The temporary file is created with the default permissions (the umask applies), unlike mkstemp's 0600.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp")
    try:
        with open(tmp, "xb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def atomic_write_text(path: Path, text: str) -> None:
    """Write text (UTF-8) to path atomically."""
    atomic_write_bytes(path, text.encode("utf-8"))


def write_json(path: Path, obj: Any) -> None:
    """Write an object as indented JSON (no NaN or infinity: they are not JSON), atomically."""
    atomic_write_text(path, json.dumps(obj, indent=2, sort_keys=False, allow_nan=False) + "\n")


# --------------------------------------------------------------------------------------------- YAML


class YamlLoader(yaml.SafeLoader):
    """yaml.SafeLoader that also reads 1e-3 as a number (YAML 1.1 alone would read it as a string)."""


YamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def read_yaml(path: Path) -> Any:
    """Parse one YAML file safely; a syntax error becomes a one-line ConfigError."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read: {exc.strerror}") from None
    try:
        return yaml.load(text, Loader=YamlLoader)  # noqa: S506 - YamlLoader is a SafeLoader
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError(f"{path.name}: not valid YAML{where}: {problem}") from None


def parse_yaml_value(text: str) -> Any:
    """A `--set` value, read as YAML (so 2, 0.5, true, [1, 2] and 'sign' all mean what they look like)."""
    try:
        return yaml.load(text, Loader=YamlLoader)  # noqa: S506
    except yaml.YAMLError:
        return text


def dump_yaml(doc: Any) -> str:
    """YAML text of plain data, keys in their given order (used to write method files)."""
    return yaml.safe_dump(doc, sort_keys=False, default_flow_style=None)


def canonical_hash(*objs: Any) -> str:
    """sha256 of the canonical JSON of plain data (sorted keys, no spaces): what a result is traced back to."""
    text = json.dumps(objs, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()
