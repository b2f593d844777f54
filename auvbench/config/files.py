"""Finding configuration files: bundled names, paths, entry points, and parsed mappings; `--set` overrides.

A scenario, method, vehicle or study is given by name (a file bundled in ``auvbench.scenarios``), by a path
to a file, or (for the API) by an already-parsed mapping. Methods may also come from installed packages,
registered under the entry-point group ``auvbench.methods``.
"""

from __future__ import annotations

import copy
from importlib import resources
from pathlib import Path
from typing import Any

from auvbench.config.messages import did_you_mean
from auvbench.core.errors import ConfigError
from auvbench.core.io import IDENTIFIER, is_identifier, read_yaml
from auvbench.model import plugins

#: Bundled file kinds: folder under auvbench.scenarios ('' is the scenarios themselves).
KINDS = {"scenario": "", "method": "methods", "vehicle": "vehicles", "study": "studies"}


def _bundled(folder: str) -> Path:
    root = resources.files("auvbench.scenarios")
    return Path(str(root / folder)) if folder else Path(str(root))


def bundled_names(folder: str) -> list[str]:
    """Names of the bundled files of one folder: '' (scenarios), 'methods', 'vehicles' or 'studies'."""
    return sorted(p.stem for p in _bundled(folder).glob("*.yaml"))


def _looks_like_path(ref: str) -> bool:
    return ref.endswith((".yaml", ".yml")) or "/" in ref or "\\" in ref


def locate(ref: str, folder: str, what: str) -> Path:
    """The file a name or path refers to; an unknown name fails with the known ones and a hint."""
    from auvbench.core.io import name_length_problem, read_bytes

    shown = ref if len(ref) <= 80 else f"{ref[:60]}... ({len(ref)} characters)"
    problem = name_length_problem(Path(ref)) or name_length_problem(Path(f"{ref}.yaml"))
    if problem:
        raise ConfigError(f"{shown}: not a {what} name or file: {problem}")
    if _looks_like_path(ref):
        path = Path(ref)
        if path.exists() and not path.is_file():
            read_bytes(path)  # says what it is instead (a folder, a named pipe, a device)
        if not path.is_file():
            raise ConfigError(f"{shown}: no such {what} file")
        return path
    path = _bundled(folder) / f"{ref}.yaml"
    if path.is_file():
        return path
    registered = plugins.entry_point_methods() if folder == "methods" else {}
    if ref in registered:
        try:
            return Path(registered[ref].load()())
        except Exception as exc:  # noqa: BLE001 - an installed plugin's failure, in one line
            raise ConfigError(f"method '{ref}' (entry point auvbench.methods): {type(exc).__name__}: {exc}") from None
    known = bundled_names(folder) + sorted(registered)
    raise ConfigError(
        f"unknown {what} '{shown}'{did_you_mean(ref, known)}; known: {', '.join(known)}, or a path to a .yaml file"
    )


def describe(ref: str, folder: str) -> str:
    """The description line of a bundled file, read without full validation (used by `auvbench list`)."""
    data = read_yaml(locate(ref, folder, "file"))
    return str(data.get("description", "")).strip() if isinstance(data, dict) else ""


def read_source(ref: Any, folder: str, what: str) -> tuple[Any, str, Path]:
    """(raw data, source name for messages, path) of a name, a path, or an already-parsed mapping."""
    if isinstance(ref, dict):
        name = ref.get("name", f"custom-{what}")
        source_name = f"<{what} mapping>"
        check_name(name, source_name)
        return copy.deepcopy(ref), source_name, Path(f"{name}.yaml")
    path = locate(str(ref), folder, what)
    return read_yaml(path), path.name, path


def apply_overrides(data: dict[str, Any], overrides: dict[str, Any], source_name: str) -> dict[str, Any]:
    """A copy of raw YAML data with dotted-key overrides applied (`--set name.key.sub=value`)."""
    out = copy.deepcopy(data)
    for dotted, value in overrides.items():
        node = out
        keys = dotted.split(".")
        for k in keys[:-1]:
            if not isinstance(node, dict):
                raise ConfigError(f"{source_name} (--set): {dotted}: '{k}' is not inside a mapping")
            node = node.setdefault(k, {})
        if not isinstance(node, dict):
            raise ConfigError(f"{source_name} (--set): {dotted}: cannot set a key inside a non-mapping")
        node[keys[-1]] = value
    return out


def overridden(data: Any, overrides: dict[str, Any] | None, source_name: str) -> tuple[Any, str]:
    """Raw data with any `--set` overrides applied, and the source name that then says so."""
    if not overrides:
        return data, source_name
    data = apply_overrides(data if isinstance(data, dict) else {}, overrides, source_name)
    return data, f"{source_name} (with --set)"


def check_name(name: str, source: str, from_file: Path | None = None) -> str:
    """A name that becomes a results path, refused unless it is an identifier (io.NAME_PATTERN).

    ``from_file`` names the file a name was taken from (its stem), so the message says to rename it.
    """
    if not is_identifier(name):
        if from_file is not None:
            raise ConfigError(f"{from_file.name}: the file's name gives the name {name!r}: expected {IDENTIFIER}")
        raise ConfigError(f"{source}: name: expected {IDENTIFIER}, got {name!r}")
    return name
