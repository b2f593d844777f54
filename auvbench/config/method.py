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

from auvbench.config import labels
from auvbench.config.files import check_name, overridden, read_source
from auvbench.config.messages import show, validate
from auvbench.config.scenario import dump_schedule, parse_schedule
from auvbench.config.schema import LABEL_CHARS, MethodFile
from auvbench.core.errors import ConfigError, PluginError
from auvbench.core.io import atomic_write_text, dump_yaml
from auvbench.core.spec import LawSpec
from auvbench.model.registry import CONTROLLERS, FIN_CONTROLLERS, GUIDANCE, SCHEDULE_FIELDS, LosObserverSpec

if TYPE_CHECKING:
    from auvbench.model import environment as env


@dataclass(frozen=True)
class Policy:
    """A policy controller's network as loaded: layer widths (inputs first), hidden activation, the flat
    weights (auvbench.model.control.policy.flatten) and their sha256, which the resolved method records."""

    sizes: tuple[int, ...]
    activation: str
    weights: tuple[float, ...]
    digest: str

    @classmethod
    def of(cls, sizes, activation: str, flat) -> Policy:
        import hashlib

        import numpy as np

        flat = np.ascontiguousarray(flat, dtype=np.float64)
        return cls(tuple(int(n) for n in sizes), activation, tuple(flat.tolist()), hashlib.sha256(flat).hexdigest())


@dataclass(frozen=True)
class Method:
    """A validated method: guidance and controller types and their specs, every parameter resolved."""

    name: str
    source: str
    description: str
    guidance: str
    guidance_spec: LawSpec  # the law's declaration (auvbench.model.registry), validated, defaults filled
    controller: str
    controller_spec: LawSpec
    frame: str
    sgn: str
    thrust_limits: dict[str, float | None]
    thrust: dict[str, env.Schedule]  # open-loop thrust channels ("thrust.X", ...), empty otherwise
    schedules: dict[str, Any] = field(default_factory=dict)  # open loop: its schedules as given, for the record
    search: dict[str, dict[str, Any]] = field(default_factory=dict)  # name -> {keys, bounds, scale}
    thrust_rates: dict[str, float | None] = field(default_factory=lambda: {"X": None, "M": None, "N": None})
    label: str = ""  # what reports call it (its file's `label:`, else its name): not part of what is run
    actuator_time_constant: float = 0.05
    law_folder: str | None = None  # a python law: the absolute folder its module is imported from first
    observer_input: str = "achieved"  # variant: what the NDO is told the plant received
    direct: bool = False  # open loop on a fin vehicle: the thrust channels carry rpm and fin angles
    provenance: dict[str, Any] | None = None  # written by tune/calibrate: where the gains came from
    los_observer: LosObserverSpec | None = None  # the LOS observer between guidance and control (None: none)
    policy: Policy | None = None  # a policy controller's network (None: another controller)

    @property
    def fins(self) -> bool:
        """Whether the method commands the vehicle's rpm and fins itself (open-loop commands, an autopilot)."""
        return self.direct or self.controller in FIN_CONTROLLERS

    @property
    def guidance_params(self) -> dict[str, Any]:
        """The guidance law's parameters, {name: value} in declaration order."""
        return _params(self.guidance_spec, ())

    @property
    def controller_params(self) -> dict[str, Any]:
        """The controller's parameters, {name: value} in declaration order (its schedules apart)."""
        return _params(self.controller_spec, SCHEDULE_FIELDS)

    @property
    def resolved(self) -> dict[str, Any]:
        """The method as run, every parameter resolved: what results record and caches are keyed by."""
        variants: dict[str, Any] = {"frame": self.frame, "sgn": self.sgn}
        out: dict[str, Any] = {
            "method": self.name,
            "description": self.description,
            "guidance": {"type": self.guidance, **self.guidance_params},
            "controller": {"type": self.controller, **self.controller_params, **self.schedules},
            "variants": variants,
            "thrust_limits": self.thrust_limits,
        }
        if any(v is not None for v in self.thrust_rates.values()):
            out.update(thrust_rates=self.thrust_rates, actuator_time_constant=self.actuator_time_constant)
        if self.los_observer is not None:
            out["los_observer"] = self.los_observer.model_dump()
        if self.observer_input != "achieved":  # recorded where it differs from the default
            variants["observer_input"] = self.observer_input
        if self.policy is not None:  # what the network is, whatever its file is called
            out["controller"]["weights_sha256"] = self.policy.digest
        if self.provenance:
            out["provenance"] = self.provenance
        return out

    def with_policy(self, flat) -> Method:
        """A copy whose policy network has the flat weights ``flat`` (same layers)."""
        return replace(self, policy=Policy.of(self.policy.sizes, self.policy.activation, flat))

    def with_params(self, values: dict[str, float]) -> Method:
        """A copy with search-space values set ({name: value}; a tied name sets every one of its keys)."""
        g, c = {}, {}
        own = dict(self.controller_spec.params) if self.controller == "python" else None
        for name, value in values.items():
            for key in self.search[name]["keys"]:
                section, param = key.split(".", 1)
                if section == "controller" and param.startswith("params."):
                    own[param.split(".", 1)[1]] = float(value)  # a python law's own gain
                else:
                    (g if section == "guidance" else c)[param] = float(value)
        if own is not None and own != self.controller_spec.params:
            c["params"] = own
        return replace(
            self,
            guidance_spec=self.guidance_spec.model_copy(update=g),
            controller_spec=self.controller_spec.model_copy(update=c),
        )


def _params(spec: LawSpec, skip: tuple[str, ...]) -> dict[str, Any]:
    return {k: getattr(spec, k) for k in type(spec).model_fields if k != "type" and k not in skip}


def _check_law(raw: Any, section: str, registry: dict, source: str) -> None:
    """A guidance or controller section's type and keys against its registry, in one line each (the
    values are checked by the law's declaration next)."""
    if not isinstance(raw, dict):
        return  # pydantic names what a section must be
    if "type" not in raw:
        raise ConfigError(f"{source}: {section}.type: missing required key")
    kind = raw["type"]
    if not isinstance(kind, str) or kind not in registry:
        raise ConfigError(f"{source}: {section}.type: expected one of {', '.join(registry)}, got {show(kind)}")
    allowed = registry[kind].defaults
    known = {k for law in registry.values() for k in law.defaults}  # a key no law takes: pydantic's hint
    for key, value in raw.items():
        if key == "type" or key not in known:
            continue
        if key not in allowed:
            takes = ", ".join(allowed) or "no parameters"
            raise ConfigError(f"{source}: {section}.{key}: not a parameter of '{kind}' (it takes: {takes})")
        if value is None:
            raise ConfigError(f"{source}: {section}.{key}: expected a value, got null")


#: An open-loop `commands:` key -> its schedule channel and the factor to SI (rpm; degrees to radians).
COMMAND_CHANNELS = {
    "rpm": ("thrust.X", 1.0),
    "delta_s_deg": ("thrust.M", math.pi / 180.0),
    "delta_r_deg": ("thrust.N", math.pi / 180.0),
}


def _thrust(spec: LawSpec, gtype: str, source: str):
    """The open-loop controller's schedules (it takes guidance 'none'): forces (`thrust`), or actuator
    commands (`commands`: rpm and fin angles in SI, carried in the same channels), and the schedules as given
    (their record in the resolved configuration) under "thrust" or "commands"."""
    from auvbench.model import environment as env

    tspec, cspec = spec.thrust, spec.commands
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
    if isinstance(data, dict):
        _check_law(data.get("guidance"), "guidance", GUIDANCE, source)
        _check_law(data.get("controller"), "controller", CONTROLLERS, source)
    spec: MethodFile = validate(MethodFile, data, source)

    gtype, ctype = spec.guidance.type, spec.controller.type
    gparams, cparams = _params(spec.guidance, ()), _params(spec.controller, SCHEDULE_FIELDS)
    thrust, record = _thrust(spec.controller, gtype, source) if ctype == "open-loop" else ({}, {})
    law_folder = None
    if ctype == "python":
        law_folder = str((path.parent / cparams["path"]).resolve())
        _check_entry(cparams["entry"], law_folder, source)
    policy = _policy(cparams, path, source) if ctype == "policy" else None
    search = _search(spec, gparams, cparams, ctype, source)
    name = check_name(spec.name, source) if spec.name is not None else check_name(path.stem, source, path)
    labels.register({name: spec.label or name})  # so that a figure drawn from its results shows its label
    return Method(
        name=name,
        source=str(path),
        description=spec.description,
        label=spec.label or name,
        guidance=gtype,
        guidance_spec=spec.guidance,
        controller=ctype,
        controller_spec=spec.controller,
        frame=spec.variants.frame,
        sgn=spec.variants.sgn,
        thrust_limits=spec.thrust_limits.model_dump(),
        thrust=thrust,
        schedules=record,
        search=search,
        thrust_rates=spec.thrust_rates.model_dump(),
        actuator_time_constant=spec.actuator_time_constant,
        law_folder=law_folder,
        observer_input=spec.variants.observer_input,
        direct="commands" in record,
        provenance=spec.provenance,
        los_observer=spec.los_observer,
        policy=policy,
    )


def _policy(cparams: dict[str, Any], path: Path, source: str) -> Policy:
    """A policy controller's network: its weights file (relative to the method file) read and checked
    against the declared layers, or without one its seeded initialisation."""
    from auvbench.model.control.policy import initial_weights, layer_sizes, read_weights

    sizes = layer_sizes(cparams["hidden"])
    if cparams["weights"] is None:
        return Policy.of(sizes, cparams["activation"], initial_weights(sizes, cparams["init_seed"]))
    weights = (Path(path).parent / cparams["weights"]).resolve()
    return Policy.of(sizes, cparams["activation"], read_weights(weights, sizes, f"{source}: controller.weights"))


def write_method_file(
    method: Method, path: Path, name: str, provenance: dict[str, Any], description: str, label: str
) -> Path:
    """Write a method file (loadable by load_method) with the method's resolved gains and a provenance record."""
    g = {"type": method.guidance, **{k: v for k, v in method.guidance_params.items() if v is not None}}
    c = {"type": method.controller, **{k: v for k, v in method.controller_params.items() if v is not None}}
    if method.law_folder is not None:  # the law's module stays where it is: point at it from the new file
        c["path"] = os.path.relpath(method.law_folder, Path(path).resolve().parent)
    doc: dict[str, Any] = {
        "description": description,
        "name": name,
        "label": label if len(label) <= LABEL_CHARS else label[: LABEL_CHARS - 3] + "...",
        "guidance": g,
        "controller": c,
        **({"los_observer": method.los_observer.model_dump()} if method.los_observer is not None else {}),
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
    if method.controller == "policy":
        if not scenario.control_every:
            return (
                f"{method.name}: a policy controller runs under sampled control; {scenario.name} sets no "
                f"control.rate_hz (e.g. --set {scenario.name}.control.rate_hz=10, the rate policies are trained at)"
            )
        if scenario.actuation != "vehicle" and not scenario.resolved["vehicle"].get("actuator_limits"):
            return (
                f"{method.name}: a policy's outputs are fractions of the actuator limits; {scenario.name}'s ideal "
                "vehicle declares no actuator_limits"
            )
    if method.controller in FIN_CONTROLLERS and scenario.actuation != "vehicle":
        return (
            f"{method.name}: controller.type: '{method.controller}' commands the rudder, stern planes and propeller; "
            f"{scenario.name} has ideal actuators (it needs `actuators: vehicle`)"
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
