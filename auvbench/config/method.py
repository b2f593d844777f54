"""Method files: a guidance law and a controller from their registries, gains resolved, search spaces checked.

The parameters a law takes and their defaults come from the registries (:mod:`auvbench.model.registry`:
GUIDANCE, CONTROLLERS, plain data read at import); this module only checks a file against them.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pydantic import BaseModel

from auvbench.config.files import check_name, overridden, read_source
from auvbench.config.messages import validate
from auvbench.config.scenario import dump_schedule, parse_schedule
from auvbench.config.schema import MethodFile
from auvbench.core.errors import ConfigError, PluginError
from auvbench.core.io import atomic_write_text, dump_yaml
from auvbench.model.registry import CONTROLLERS, GUIDANCE

if TYPE_CHECKING:
    from auvbench.model import environment as env


@dataclass(frozen=True)
class Method:
    """A validated method: guidance and controller types, every parameter resolved to its value."""

    name: str
    source: str
    description: str
    guidance: str
    guidance_params: dict[str, float]
    controller: str
    controller_params: dict[str, Any]
    frame: str
    sgn: str
    thrust_limits: dict[str, float | None]
    thrust: dict[str, env.Schedule]  # open-loop thrust channels ("thrust.X", ...), empty otherwise
    resolved: dict[str, Any]
    search: dict[str, dict[str, Any]] = field(default_factory=dict)  # name -> {keys, bounds, scale}
    thrust_rates: dict[str, float | None] = field(default_factory=lambda: {"X": None, "M": None, "N": None})
    actuator_time_constant: float = 0.05
    law_folder: str | None = None  # a python law: the absolute folder its module is imported from first
    observer_input: str = "achieved"  # variant: what the NDO is told the plant received
    direct: bool = False  # open loop on a fin vehicle: the thrust channels carry rpm and fin angles

    def with_params(self, values: dict[str, float]) -> Method:
        """A copy with search-space values set ({name: value}; a tied name sets every one of its keys)."""
        g, c = dict(self.guidance_params), dict(self.controller_params)
        if isinstance(c.get("params"), dict):
            c["params"] = dict(c["params"])
        for name, value in values.items():
            for key in self.search[name]["keys"]:
                section, param = key.split(".", 1)
                if section == "controller" and param.startswith("params."):
                    c["params"][param.split(".", 1)[1]] = float(value)  # a python law's own gain
                else:
                    (g if section == "guidance" else c)[param] = float(value)
        resolved = {
            **self.resolved,
            "guidance": {**self.resolved["guidance"], **g},
            "controller": {**self.resolved["controller"], **c},
        }
        return replace(self, guidance_params=g, controller_params=c, resolved=resolved)


def _resolve_params(spec: BaseModel, allowed: dict[str, Any], source: str, section: str, kind: str):
    """The parameters of one section: those given, checked against the type's list, and the defaults."""
    out = dict(allowed)
    for key in spec.model_fields_set - {"type"}:
        if key not in allowed:
            takes = ", ".join(allowed) or "no parameters"
            raise ConfigError(f"{source}: {section}.{key}: not a parameter of '{kind}' (it takes: {takes})")
        value = getattr(spec, key)
        if value is None:
            raise ConfigError(f"{source}: {section}.{key}: expected a value, got null")
        out[key] = value
    return out


#: An open-loop `commands:` key -> its schedule channel and the factor to SI (rpm; degrees to radians).
COMMAND_CHANNELS = {
    "rpm": ("thrust.X", 1.0),
    "delta_s_deg": ("thrust.M", math.pi / 180.0),
    "delta_r_deg": ("thrust.N", math.pi / 180.0),
}


def _thrust(cparams: dict[str, Any], gtype: str, source: str):
    """The open-loop controller's schedules (it takes guidance 'none'): forces (`thrust`), or actuator
    commands (`commands`: rpm and fin angles in SI, carried in the same channels), and the schedules as given
    (their record in the resolved configuration) under "thrust" or "commands"."""
    from auvbench.model import environment as env

    tspec, cspec = cparams.pop("thrust"), cparams.pop("commands")
    if (tspec is None) == (cspec is None):
        raise ConfigError(
            f"{source}: controller: an 'open-loop' controller takes one of `thrust` (forces) or `commands` "
            "(rpm and fin angles)"
        )
    if gtype != "none":
        raise ConfigError(f"{source}: guidance.type: an 'open-loop' controller takes guidance 'none'")
    if tspec is not None:
        thrust = {f"thrust.{ch}": parse_schedule(p, source, f"controller.thrust.{ch}") for ch, p in tspec}
        return thrust, {"thrust": {k: dump_schedule(v) for k, v in thrust.items()}}
    out, given = {}, {}
    for key, pieces in cspec:
        channel, factor = COMMAND_CHANNELS[key]
        sched = parse_schedule(pieces, source, f"controller.commands.{key}")
        out[channel], given[key] = env.scaled(sched, factor), dump_schedule(sched)
    return out, {"commands": given}


def _check_entry(entry: Any, folder: str, source: str) -> None:
    """A python controller's entry: the form 'package.module:factory', importable now (before any run)."""
    if not isinstance(entry, str) or not re.fullmatch(r"[A-Za-z_][\w.]*:[A-Za-z_]\w*", entry):
        raise ConfigError(f"{source}: controller.entry: expected 'package.module:factory', got {entry!r}")
    from auvbench.model.plugins import resolve_entry

    try:
        resolve_entry(entry, folder)
    except PluginError as exc:
        raise ConfigError(f"{source}: controller.entry: {exc}") from None


def _search(spec: MethodFile, gparams: dict, cparams: dict, ctype: str, source: str) -> dict[str, dict[str, Any]]:
    """The declared search space: bounds in order (positive on a log scale), keys naming numeric gains."""
    search = {}
    for sname, sp in spec.search.items():
        lo, hi = sp.bounds
        if not lo < hi or (sp.scale == "log" and lo <= 0.0):
            raise ConfigError(
                f"{source}: search.{sname}.bounds: expected [low, high] with low < high "
                f"(and low > 0 on a log scale), got [{lo}, {hi}]"
            )
        for i, key in enumerate(sp.keys):
            section, _, param = key.partition(".")
            pool = {"guidance": gparams, "controller": cparams}.get(section)
            if section == "controller" and ctype == "python" and param.startswith("params."):
                pool, param = cparams["params"], param.split(".", 1)[1]
            numeric = pool is not None and param in pool and not isinstance(pool[param], bool)
            if not numeric or not isinstance(pool[param], (int, float)):
                raise ConfigError(
                    f"{source}: search.{sname}.keys[{i}]: {key!r} is not a numeric guidance.* or "
                    f"controller.* parameter of this method"
                )
        search[sname] = {"keys": list(sp.keys), "bounds": [lo, hi], "scale": sp.scale}
    return search


def load_method(ref, overrides: dict[str, Any] | None = None) -> Method:
    """Load and validate a method (bundled name, path, entry-point name, or a mapping), with `--set` overrides."""

    data, source_name, path = read_source(ref, "methods", "method")
    data, source = overridden(data, overrides, source_name)
    spec: MethodFile = validate(MethodFile, data, source)

    gtype = spec.guidance.type
    if gtype not in GUIDANCE:
        raise ConfigError(f"{source}: guidance.type: expected one of {', '.join(GUIDANCE)}, got {gtype!r}")
    gparams = _resolve_params(spec.guidance, GUIDANCE[gtype].defaults, source, "guidance", gtype)
    ctype = spec.controller.type
    if ctype not in CONTROLLERS:
        raise ConfigError(f"{source}: controller.type: expected one of {', '.join(CONTROLLERS)}, got {ctype!r}")
    cparams = _resolve_params(spec.controller, CONTROLLERS[ctype].defaults, source, "controller", ctype)
    thrust, record = _thrust(cparams, gtype, source) if ctype == "open-loop" else ({}, {})
    law_folder = None
    if ctype == "python":
        law_folder = str((path.parent / cparams["path"]).resolve())
        _check_entry(cparams["entry"], law_folder, source)
    search = _search(spec, gparams, cparams, ctype, source)
    limits = spec.thrust_limits.model_dump()
    rates = spec.thrust_rates.model_dump()
    name = check_name(spec.name, source) if spec.name is not None else check_name(path.stem, source, path)
    controller = {"type": ctype, **cparams}
    controller.update(record)
    resolved = {
        "method": name,
        "description": spec.description,
        "guidance": {"type": gtype, **gparams},
        "controller": controller,
        "variants": spec.variants.model_dump(exclude={"observer_input"}),
        "thrust_limits": limits,
    }
    if any(v is not None for v in rates.values()):
        resolved.update(thrust_rates=rates, actuator_time_constant=spec.actuator_time_constant)
    if spec.variants.observer_input != "achieved":  # recorded where it differs from the default
        resolved["variants"]["observer_input"] = spec.variants.observer_input
    if spec.provenance:
        resolved["provenance"] = spec.provenance
    return Method(
        name=name,
        source=str(path),
        description=spec.description,
        guidance=gtype,
        guidance_params=gparams,
        controller=ctype,
        controller_params=cparams,
        frame=spec.variants.frame,
        sgn=spec.variants.sgn,
        thrust_limits=limits,
        thrust=thrust,
        resolved=resolved,
        search=search,
        thrust_rates=rates,
        actuator_time_constant=spec.actuator_time_constant,
        law_folder=law_folder,
        observer_input=spec.variants.observer_input,
        direct="commands" in record,
    )


def write_method_file(method: Method, path: Path, name: str, provenance: dict[str, Any], description: str) -> Path:
    """Write a method file (loadable by load_method) with the method's resolved gains and a provenance record."""
    g = {"type": method.guidance, **{k: v for k, v in method.guidance_params.items() if v is not None}}
    c = {"type": method.controller, **{k: v for k, v in method.controller_params.items() if v is not None}}
    if method.law_folder is not None:  # the law's module stays where it is: point at it from the new file
        c["path"] = os.path.relpath(method.law_folder, Path(path).resolve().parent)
    doc: dict[str, Any] = {
        "description": description,
        "name": name,
        "guidance": g,
        "controller": c,
        "variants": {"frame": method.frame, "sgn": method.sgn, "observer_input": method.observer_input},
        "thrust_limits": method.thrust_limits,
        "thrust_rates": method.thrust_rates,
        "actuator_time_constant": method.actuator_time_constant,
        "search": method.search,
        "provenance": provenance,
    }
    text = "# Written by auvbench; the provenance section says how these gains were found.\n"
    atomic_write_text(Path(path), text + dump_yaml(doc))
    return Path(path)


def incompatibility(scenario, method: Method) -> str:
    """Why a method cannot run a scenario (a config.Scenario) at all ('' if it can): the one check that
    `prepare` and the suite share."""
    if scenario.control_every and method.controller == "python":
        return (
            f"{method.name}: a python controller runs under continuous control only; "
            f"{scenario.name} sets control.rate_hz"
        )
    if method.direct and scenario.actuation != "vehicle":
        return (
            f"{method.name}: controller.commands: rpm and fin commands need a scenario with `actuators: vehicle`; "
            f"{scenario.name} has ideal actuators (give `thrust:` forces instead)"
        )
    from auvbench.config.scenario import is_multiple

    key = "commands" if method.direct else "thrust"
    for channel, sched in method.thrust.items():
        for i, piece in enumerate(sched):
            if piece.start > 0.0 and not is_multiple(piece.start, scenario.dt):
                name = (
                    next((k for k, (ch, _) in COMMAND_CHANNELS.items() if ch == channel), channel)
                    if method.direct
                    else channel
                )
                return (
                    f"{method.name}: controller.{key}.{name.removeprefix('thrust.')}[{i}].start = {piece.start}: "
                    f"expected a multiple of {scenario.name}'s dt = {scenario.dt} (every switch time is one)"
                )
    return ""
