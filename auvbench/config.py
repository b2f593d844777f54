"""The only module that reads YAML: scenario, method and vehicle files, validated once, at load.

Validation has two layers. pydantic checks structure and types (strict: a string is never a number, unknown
keys are errors); then :func:`load_scenario` and :func:`load_method` check what depends on registries and
on several keys at once (path parameters, guidance parameters per type, dt against the switch times). Every
failure is a :class:`ConfigError` whose text is one line: ``file: key.path: expected ..., got ...``.

A scenario or method is given by name (a file bundled in ``auvbench.scenarios``) or by a path to a file.
"""

from __future__ import annotations

import copy
import difflib
import hashlib
import json
import math
import re
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Literal

import yaml
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError

# The model modules are compiled with numba when first imported; this module imports them only where a file
# is turned into model objects, so that reading descriptions (`auvbench list`) stays instant.
if TYPE_CHECKING:
    from auvbench import environment as env
    from auvbench.vehicle import Vehicle


class ConfigError(Exception):
    """A user's configuration mistake: the message is one line naming the file and the key."""


# --------------------------------------------------------------------------------------------- YAML


class _Loader(yaml.SafeLoader):
    """yaml.SafeLoader that also reads 1e-3 as a number (YAML 1.1 alone would read it as a string)."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def read_yaml(path: Path) -> Any:
    """Parse one YAML file safely; a syntax error becomes a one-line ConfigError."""
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read: {exc.strerror}") from None
    try:
        return yaml.load(text, Loader=_Loader)  # noqa: S506 - _Loader is a SafeLoader
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError(f"{path.name}: not valid YAML{where}: {problem}") from None


def parse_value(text: str) -> Any:
    """A `--set` value, read as YAML (so 2, 0.5, true, [1, 2] and 'sign' all mean what they look like)."""
    try:
        return yaml.load(text, Loader=_Loader)  # noqa: S506
    except yaml.YAMLError:
        return text


# ------------------------------------------------------------------------------------------ schema


class _Strict(BaseModel):
    model_config = ConfigDict(strict=True, extra="forbid", allow_inf_nan=False, frozen=True, validate_default=True)


def _number_to_schedule(value: Any) -> Any:
    """A plain number as a schedule means a constant for all time."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return [{"start": 0.0, "terms": [{"kind": "const", "a": value}]}]
    return value


class TermSpec(_Strict):
    kind: Literal["const", "sin", "cos", "gauss-markov"]
    a: float
    omega: float | None = None
    phi: float | None = None
    tau: Annotated[float, Field(gt=0.0)] | None = None  # gauss-markov: correlation time (s)
    bound: Annotated[float, Field(gt=0.0)] | None = None  # gauss-markov: |value| <= bound
    seed: Annotated[int, Field(ge=0)] | None = None  # gauss-markov
    step: Annotated[float, Field(gt=0.0)] | None = None  # gauss-markov: sampling grid (s), default 0.1


class PieceSpec(_Strict):
    start: Annotated[float, Field(ge=0.0)]
    terms: list[TermSpec]


ScheduleSpec = Annotated[list[PieceSpec], BeforeValidator(_number_to_schedule)]


class CurrentSpec(_Strict):
    u: ScheduleSpec = 0.0
    v: ScheduleSpec = 0.0
    w: ScheduleSpec = 0.0


class DisturbanceSpec(_Strict):
    u: ScheduleSpec = 0.0
    v: ScheduleSpec = 0.0
    w: ScheduleSpec = 0.0
    q: ScheduleSpec = 0.0
    r: ScheduleSpec = 0.0


class ThrustSpec(_Strict):
    X: ScheduleSpec = 0.0
    M: ScheduleSpec = 0.0
    N: ScheduleSpec = 0.0


class InitialSpec(_Strict):
    x: float
    y: float
    z: float
    theta: float
    psi: float
    u_r: float
    v_r: float
    w_r: float
    q: float
    r: float


class PathSpec(BaseModel):
    # Type-specific parameters are checked against paths.PATH_TYPES after this layer.
    model_config = ConfigDict(strict=True, extra="allow", allow_inf_nan=False, frozen=True)
    type: str
    s_range: Annotated[list[float], Field(min_length=2, max_length=2)]


class PlantSpec(_Strict):
    scale: dict[str, float] = {}
    set: dict[str, float] = {}


class MetricsSpec(_Strict):
    window_start: Annotated[float, Field(ge=0.0)] = 0.0


class LimitsSpec(_Strict):
    cross_track: Annotated[float, Field(gt=0.0)] = 50.0
    vertical: Annotated[float, Field(gt=0.0)] = 50.0
    pitch_deg: Annotated[float, Field(gt=0.0, lt=90.0)] = 85.0


class ScenarioFile(_Strict):
    description: str
    vehicle: str = "table1"
    plant: PlantSpec = PlantSpec()
    path: PathSpec
    current: CurrentSpec = CurrentSpec()
    disturbance: DisturbanceSpec = DisturbanceSpec()
    initial: InitialSpec
    duration: Annotated[float, Field(gt=0.0)]
    dt: Annotated[float, Field(gt=0.0)]
    output_interval: Annotated[float, Field(gt=0.0)] | None = None
    metrics: MetricsSpec = MetricsSpec()
    limits: LimitsSpec = LimitsSpec()


class GuidanceSpec(_Strict):
    type: str
    k_alpha: float | None = None
    k_beta: float | None = None
    k_ct: float | None = None
    k_cu: float | None = None
    projection: Annotated[float, Field(gt=0.0)] | None = None
    lookahead: Annotated[float, Field(gt=0.0)] | None = None
    sigma_y: float | None = None
    sigma_z: float | None = None


class ControllerSpec(_Strict):
    type: str
    observer: bool | None = None
    k_b: float | None = None
    k_1: float | None = None
    k_theta: float | None = None
    k_psi: float | None = None
    k_u: float | None = None
    k_q: float | None = None
    k_r: float | None = None
    h_1: float | None = None
    h_2: float | None = None
    h_3: float | None = None
    k_delta_1: float | None = None
    k_delta_2: float | None = None
    k_delta_3: float | None = None
    epsilon: Annotated[float, Field(gt=0.0)] | None = None
    T_f: Annotated[float, Field(gt=0.0)] | None = None
    u_d: float | None = None
    thrust: ThrustSpec | None = None
    entry: str | None = None  # python controllers: "package.module:factory"
    params: dict[str, float | int | bool | str | list[float]] | None = None  # passed to the factory


class VariantsSpec(_Strict):
    frame: Literal["standard", "paper-eq8"] = "standard"
    sgn: Literal["tanh", "sign"] = "tanh"


class ThrustLimitsSpec(_Strict):
    X: Annotated[float, Field(gt=0.0)] | None = None
    M: Annotated[float, Field(gt=0.0)] | None = None
    N: Annotated[float, Field(gt=0.0)] | None = None


class SearchParam(_Strict):
    """One tunable gain (or several tied to one value): where it lives, its bounds and its scale."""

    keys: Annotated[list[str], Field(min_length=1)]  # e.g. [controller.h_1, controller.h_2, controller.h_3]
    bounds: Annotated[list[float], Field(min_length=2, max_length=2)]
    scale: Literal["linear", "log"] = "linear"


class MethodFile(_Strict):
    description: str
    name: str | None = None  # defaults to the file's stem
    guidance: GuidanceSpec
    controller: ControllerSpec
    variants: VariantsSpec = VariantsSpec()
    thrust_limits: ThrustLimitsSpec = ThrustLimitsSpec()
    thrust_rates: ThrustLimitsSpec = ThrustLimitsSpec()  # N/s, N m/s: rate limits of the applied inputs
    actuator_time_constant: Annotated[float, Field(gt=0.0)] = 0.05  # s, of a rate-limited actuator
    search: dict[str, SearchParam] = {}  # the search space of `auvbench tune` and `auvbench calibrate`
    provenance: dict[str, Any] | None = None  # written by tune/calibrate: where the gains came from


class ActuatorLimitsSpec(_Strict):
    X: Annotated[float, Field(gt=0.0)]
    M: Annotated[float, Field(gt=0.0)]
    N: Annotated[float, Field(gt=0.0)]


class VehicleFile(_Strict):
    description: str
    actuator_limits: ActuatorLimitsSpec | None = None  # what the vehicle can deliver (N, N m); not a saturation
    m: float
    L: float
    z_g: float
    G: float
    X_u: float
    Y_v: float
    Z_w: float
    M_q: float
    N_r: float
    X_udot: float
    Y_vdot: float
    Z_wdot: float
    M_qdot: float
    N_rdot: float
    X_uu: float
    Y_vv: float
    Z_ww: float
    M_qq: float
    N_rr: float
    I_yy: float
    I_zz: float


# ------------------------------------------------------------------------- registries of the methods

#: Parameters each guidance type takes, with SPEC §6's defaults.
GUIDANCE_PARAMS: dict[str, dict[str, float]] = {
    "none": {},
    "los": {"lookahead": 2.5},
    "ilos": {"lookahead": 2.5, "sigma_y": 0.3, "sigma_z": 0.3},
    # projection: bound (rad) of the ALOS estimates, off (inf) by default so the paper's law stays as printed
    "alos": {"k_alpha": 0.5, "k_beta": 0.5, "k_ct": 1.0, "k_cu": 1.0, "projection": None},
}

#: SPEC §6: gains shared by the four methods (a faithful, untuned baseline; the paper gives none).
BACKSTEPPING_DEFAULTS: dict[str, float | bool] = {
    "observer": True,
    "k_b": 1.0, "k_1": 1.0, "k_theta": 2.0, "k_psi": 4.0,
    "k_u": 1.0, "k_q": 1.0, "k_r": 2.0,
    "h_1": 5.0, "h_2": 5.0, "h_3": 5.0,
    "k_delta_1": 0.01, "k_delta_2": 0.01, "k_delta_3": 0.01,
    "epsilon": 0.05, "T_f": 0.05, "u_d": 1.8,
}  # fmt: skip

#: Parameters each controller type takes (open-loop applies a thrust schedule and needs T_f for its filters).
CONTROLLER_PARAMS: dict[str, dict[str, Any]] = {
    "backstepping": BACKSTEPPING_DEFAULTS,
    "open-loop": {"thrust": None, "T_f": 0.05, "k_b": 1.0, "k_1": 1.0},
    # a user's law (auvbench.plugins): the benchmark still moves the virtual target (k_b, k_1 of eq 15) and
    # runs the chosen guidance and command filters (T_f); the law turns them into X, M, N
    "python": {"entry": None, "params": {}, "T_f": 0.05, "k_b": 1.0, "k_1": 1.0},
}


# ------------------------------------------------------------------------------- resolved objects


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: everything the engine needs, in plain values."""

    name: str
    source: str
    description: str
    vehicle: Vehicle  # the controller's nominal model
    plant: Vehicle  # the simulated vehicle (differs from `vehicle` under model uncertainty)
    path_type: str
    path_params: dict[str, Any]  # the type's numbers; a waypoint path also has "points"
    s_range: Annotated[list[float], Field(min_length=2, max_length=2)]
    schedules: dict[str, env.Schedule]
    initial: dict[str, float]
    duration: float
    dt: float
    output_interval: float
    window_start: float
    limits: dict[str, float]
    resolved: dict[str, Any]  # the fully resolved configuration, as recorded in the manifest

    @property
    def n_steps(self) -> int:
        return round(self.duration / self.dt)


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
        resolved = {**self.resolved, "guidance": {**self.resolved["guidance"], **g},
                    "controller": {**self.resolved["controller"], **c}}  # fmt: skip
        return replace(self, guidance_params=g, controller_params=c, resolved=resolved)


def config_hash(*resolved: dict[str, Any]) -> str:
    """sha256 of the canonical JSON of resolved configurations (what a result is traced back to)."""
    text = json.dumps(resolved, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


# ------------------------------------------------------------------------------------ locating files


def _bundled(kind: str) -> Path:
    root = resources.files("auvbench.scenarios")
    return Path(str(root / kind)) if kind else Path(str(root))


def bundled_names(kind: str) -> list[str]:
    """Names of the bundled files of one kind: '' (scenarios), 'methods' or 'vehicles'."""
    return sorted(p.stem for p in _bundled(kind).glob("*.yaml"))


def _looks_like_path(ref: str) -> bool:
    return ref.endswith((".yaml", ".yml")) or "/" in ref or "\\" in ref


def locate(ref: str, kind: str, what: str) -> Path:
    """The file a name or path refers to; an unknown name fails with the known ones and a hint."""
    if _looks_like_path(ref):
        path = Path(ref)
        if not path.is_file():
            raise ConfigError(f"{ref}: no such {what} file")
        return path
    path = _bundled(kind) / f"{ref}.yaml"
    if path.is_file():
        return path
    if kind == "methods":
        from auvbench.plugins import entry_point_methods

        registered = entry_point_methods()
        if ref in registered:
            try:
                return Path(registered[ref].load()())
            except Exception as exc:  # noqa: BLE001 - an installed plugin's failure, in one line
                raise ConfigError(
                    f"method '{ref}' (entry point auvbench.methods): {type(exc).__name__}: {exc}"
                ) from None
    known = bundled_names(kind) + (sorted(_registered_names()) if kind == "methods" else [])
    hint = difflib.get_close_matches(ref, known, n=1)
    did = f" (did you mean '{hint[0]}'?)" if hint else ""
    raise ConfigError(f"unknown {what} '{ref}'{did}; known: {', '.join(known)}, or a path to a .yaml file")


def _registered_names() -> list[str]:
    from auvbench.plugins import entry_point_methods

    return list(entry_point_methods())


def describe(ref: str, kind: str) -> str:
    """The description line of a bundled file, read without full validation (used by `auvbench list`)."""
    data = read_yaml(locate(ref, kind, "file"))
    return str(data.get("description", "")).strip() if isinstance(data, dict) else ""


# ----------------------------------------------------------------------------------------- errors


def _loc(parts: tuple[Any, ...]) -> str:
    out = ""
    for p in parts:
        if isinstance(p, str) and p.endswith("Spec") and p[:1].isupper():
            continue  # pydantic names the union member it tried (UniformSpec | NormalSpec): not a key
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _show(value: Any) -> str:
    return repr(value) if isinstance(value, str) else json.dumps(value, default=str)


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


def _format_error(source: str, err: dict[str, Any], model: type[BaseModel]) -> str:
    loc, kind, given = _loc(err["loc"]), err["type"], err.get("input")
    if kind == "extra_forbidden":
        return f"{source}: {loc}: unknown key{_key_hint(err['loc'], model)}"
    if kind == "missing":
        return f"{source}: {loc}: missing required key"
    if kind in _EXPECTED:
        return f"{source}: {loc}: expected {_EXPECTED[kind]}, got {_show(given)}"
    if kind == "literal_error":
        return f"{source}: {loc}: expected {err['ctx']['expected']}, got {_show(given)}"
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        op = {"greater_than": ">", "greater_than_equal": ">=", "less_than": "<", "less_than_equal": "<="}[kind]
        bound = next(iter(err["ctx"].values()))
        return f"{source}: {loc}: expected a number {op} {bound}, got {_show(given)}"
    if kind in ("too_short", "too_long"):
        return f"{source}: {loc}: wrong length: {err['msg']}"
    return f"{source}: {loc}: {err['msg']}"


def _key_hint(loc: tuple[Any, ...], model: type[BaseModel]) -> str:
    """' (did you mean X?)' for a misspelt key, looking up the keys the schema allows at loc."""
    cls: Any = model
    for part in loc[:-1]:
        if isinstance(part, int) or not (isinstance(cls, type) and issubclass(cls, BaseModel)):
            continue
        field = cls.model_fields.get(part)
        if field is None:
            return ""
        cls = _model_in(field.annotation)
    if not (isinstance(cls, type) and issubclass(cls, BaseModel)):
        return ""
    hint = difflib.get_close_matches(str(loc[-1]), list(cls.model_fields), n=1)
    return f" (did you mean '{hint[0]}'?)" if hint else ""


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


def _validate(model: type[BaseModel], data: Any, source: str) -> Any:
    if not isinstance(data, dict):
        raise ConfigError(f"{source}: expected a mapping of keys at the top level, got {_show(data)}")
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise ConfigError(_format_error(source, exc.errors()[0], model)) from None


# ------------------------------------------------------------------------------------- overrides


def apply_overrides(data: dict[str, Any], overrides: dict[str, Any], source: str) -> dict[str, Any]:
    """A copy of raw YAML data with dotted-key overrides applied (`--set name.key.sub=value`)."""
    out = copy.deepcopy(data)
    for dotted, value in overrides.items():
        node = out
        keys = dotted.split(".")
        for k in keys[:-1]:
            if not isinstance(node, dict):
                raise ConfigError(f"{source} (--set): {dotted}: '{k}' is not inside a mapping")
            node = node.setdefault(k, {})
        if not isinstance(node, dict):
            raise ConfigError(f"{source} (--set): {dotted}: cannot set a key inside a non-mapping")
        node[keys[-1]] = value
    return out


# -------------------------------------------------------------------------------------- vehicles


def load_vehicle(ref: str) -> tuple[Vehicle, dict[str, Any]]:
    """A vehicle file (name or path) as a Vehicle and its resolved entries."""
    from auvbench.vehicle import TABLE1_FIELDS, make_vehicle

    path = locate(ref, "vehicles", "vehicle")
    spec = _validate(VehicleFile, read_yaml(path), path.name)
    table = {k: getattr(spec, k) for k in TABLE1_FIELDS}
    limits = spec.actuator_limits.model_dump() if spec.actuator_limits else None
    return make_vehicle(**table), {"name": path.stem, **table, "actuator_limits": limits}


# ---------------------------------------------------------------------------------------- schedules


def _schedule(pieces: list[PieceSpec], source: str, key: str) -> env.Schedule:
    from auvbench import environment as env

    if not pieces:
        raise ConfigError(f"{source}: {key}: expected at least one piece")
    if pieces[0].start != 0.0:
        raise ConfigError(f"{source}: {key}[0].start: the first piece must start at 0, got {pieces[0].start}")
    out = []
    for i, piece in enumerate(pieces):
        if i and piece.start <= pieces[i - 1].start:
            raise ConfigError(
                f"{source}: {key}[{i}].start: pieces must start in increasing order, got {piece.start} "
                f"after {pieces[i - 1].start}"
            )
        terms = []
        for j, t in enumerate(piece.terms):
            where = f"{source}: {key}[{i}].terms[{j}]"
            gm_keys = [k for k in ("tau", "bound", "seed", "step") if getattr(t, k) is not None]
            if t.kind == "const" and (t.omega is not None or t.phi is not None or gm_keys):
                raise ConfigError(f"{where}: a 'const' term takes only 'a'")
            if t.kind in ("sin", "cos"):
                if t.omega is None:
                    raise ConfigError(f"{where}.omega: missing required key")
                if gm_keys:
                    raise ConfigError(f"{where}.{gm_keys[0]}: only a 'gauss-markov' term takes it")
            if t.kind == "gauss-markov":
                if t.omega is not None or t.phi is not None:
                    raise ConfigError(f"{where}: a 'gauss-markov' term takes a, tau, bound, seed, step")
                if t.tau is None:
                    raise ConfigError(f"{where}.tau: missing required key")
                if t.a <= 0.0:
                    raise ConfigError(f"{where}.a: expected the process's standard deviation > 0, got {t.a}")
                terms.append(env.Term(t.kind, t.a, 0.0, 0.0, t.tau, t.bound if t.bound is not None else math.inf,
                                      t.seed or 0, t.step or 0.1))  # fmt: skip
                continue
            terms.append(env.Term(t.kind, t.a, t.omega or 0.0, t.phi or 0.0))
        out.append(env.Piece(piece.start, tuple(terms)))
    return tuple(out)


def _schedule_dump(sched: env.Schedule) -> list[dict[str, Any]]:
    def term(t):
        if t.kind == "gauss-markov":
            bound = None if math.isinf(t.bound) else t.bound
            return {"kind": t.kind, "a": t.a, "tau": t.tau, "bound": bound, "seed": t.seed, "step": t.step}
        return {"kind": t.kind, "a": t.a, "omega": t.omega, "phi": t.phi}

    return [{"start": p.start, "terms": [term(t) for t in p.terms]} for p in sched]


def _is_multiple(value: float, step: float) -> bool:
    k = round(value / step)
    return k >= 1 and abs(k * step - value) <= 1e-9 * max(1.0, abs(value))


# ---------------------------------------------------------------------------------------- scenarios


def _source(ref: Any, kind: str, what: str) -> tuple[Any, str, Path]:
    """(raw data, source name for messages, path) of a name, a path, or an already-parsed mapping."""
    if isinstance(ref, dict):
        name = str(ref.get("name", f"custom-{what}"))
        return copy.deepcopy(ref), f"<{what} mapping>", Path(f"{name}.yaml")
    path = locate(str(ref), kind, what)
    return read_yaml(path), path.name, path


def load_scenario(ref: str | Path | dict, overrides: dict[str, Any] | None = None) -> Scenario:
    """Load and validate a scenario (bundled name, path, or a mapping), with optional `--set` overrides."""
    data, source, path = _source(ref, "", "scenario")
    if isinstance(ref, dict):
        data.pop("name", None)  # a mapping may carry its name (the results folder); files take their stem
    if overrides:
        data = apply_overrides(data if isinstance(data, dict) else {}, overrides, source)
        source = f"{source} (with --set)"
    spec: ScenarioFile = _validate(ScenarioFile, data, source)
    from auvbench.paths import PATH_TYPES
    from auvbench.vehicle import table1_of

    vehicle, vehicle_resolved = load_vehicle(spec.vehicle)
    plant = _perturbed(vehicle, spec.plant, source)

    ptype = PATH_TYPES.get(spec.path.type)
    if ptype is None:
        known = ", ".join(PATH_TYPES)
        raise ConfigError(f"{source}: path.type: expected one of {known}, got {_show(spec.path.type)}")
    params = dict(ptype.defaults)
    extra = dict(spec.path.model_extra or {})
    points = extra.pop("points", None) if spec.path.type == "waypoints" else None
    if spec.path.type == "waypoints":
        ok = isinstance(points, list) and len(points) >= 3 and all(
            isinstance(p, list) and len(p) == 3 and all(isinstance(v, (int, float)) and not isinstance(v, bool)
                                                        for v in p) for p in points)  # fmt: skip
        if not ok:
            raise ConfigError(f"{source}: path.points: expected at least 3 waypoints [x, y, z], got {_show(points)}")
        if any(a == b for a, b in zip(points, points[1:], strict=False)):
            raise ConfigError(f"{source}: path.points: two consecutive waypoints are the same")
    for key, value in extra.items():
        if key not in ptype.params:
            hint = difflib.get_close_matches(key, ptype.params, n=1)
            did = f" (did you mean '{hint[0]}'?)" if hint else ""
            raise ConfigError(f"{source}: path.{key}: unknown key for a '{spec.path.type}' path{did}")
        if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
            raise ConfigError(f"{source}: path.{key}: expected a number, got {_show(value)}")
        params[key] = float(value)
    if spec.path.type == "s-curve" and params["half_period"] == 0.0:
        raise ConfigError(f"{source}: path.half_period: expected a non-zero number, got 0")
    if spec.path.type == "helix" and params["radius"] <= 0.0:
        raise ConfigError(f"{source}: path.radius: expected a number > 0, got {params['radius']}")
    s0, s1 = spec.path.s_range
    if not s1 > s0:
        raise ConfigError(f"{source}: path.s_range: expected [start, end] with end > start, got [{s0}, {s1}]")

    schedules = {}
    for group in ("current", "disturbance"):
        for ch, pieces in getattr(spec, group):
            schedules[f"{group}.{ch}"] = _schedule(pieces, source, f"{group}.{ch}")

    dt = spec.dt
    if not _is_multiple(spec.duration, dt):
        raise ConfigError(f"{source}: dt: expected a step that divides duration {spec.duration}, got {dt}")
    for name, sched in schedules.items():
        for i, piece in enumerate(sched):
            if piece.start > 0.0 and not _is_multiple(piece.start, dt):
                raise ConfigError(
                    f"{source}: dt: expected a step that divides every switch time, but {name}[{i}].start "
                    f"= {piece.start} is not a multiple of {dt}"
                )
    out_dt = spec.output_interval if spec.output_interval is not None else default_output_interval(spec)
    if not _is_multiple(out_dt, dt):
        raise ConfigError(f"{source}: output_interval: expected a multiple of dt = {dt}, got {out_dt}")
    if spec.metrics.window_start >= spec.duration:
        raise ConfigError(
            f"{source}: metrics.window_start: expected a time before the end ({spec.duration}), "
            f"got {spec.metrics.window_start}"
        )
    if spec.metrics.window_start > 0 and not _is_multiple(spec.metrics.window_start, dt):
        raise ConfigError(
            f"{source}: metrics.window_start: expected a multiple of dt = {dt}, got {spec.metrics.window_start}"
        )

    limits = spec.limits.model_dump()
    resolved = {
        "scenario": path.stem,
        "description": spec.description,
        "vehicle": vehicle_resolved,
        "plant": table1_of(plant),
        "path": {"type": spec.path.type, **params, **({"points": points} if points else {}), "s_range": [s0, s1]},
        "schedules": {k: _schedule_dump(v) for k, v in schedules.items()},
        "initial": spec.initial.model_dump(),
        "duration": spec.duration,
        "dt": dt,
        "output_interval": out_dt,
        "metrics": {"window_start": spec.metrics.window_start},
        "limits": limits,
    }
    return Scenario(
        name=path.stem, source=str(path), description=spec.description, vehicle=vehicle, plant=plant,
        path_type=spec.path.type, path_params={**params, **({"points": points} if points else {})},
        s_range=(s0, s1), schedules=schedules,
        initial=spec.initial.model_dump(), duration=spec.duration, dt=dt, output_interval=out_dt,
        window_start=spec.metrics.window_start, limits=limits, resolved=resolved,
    )  # fmt: skip


def default_output_interval(spec: ScenarioFile) -> float:
    """Store about 3,000 rows per run whatever its length: the largest multiple of dt not above T/3000."""
    k = max(1, math.floor(spec.duration / 3000.0 / spec.dt + 1e-9))
    return k * spec.dt


def _perturbed(vehicle: Vehicle, spec: PlantSpec, source: str) -> Vehicle:
    from auvbench.vehicle import make_vehicle, table1_of

    table = table1_of(vehicle)
    for group, values in (("scale", spec.scale), ("set", spec.set)):
        for key, value in values.items():
            if key not in table:
                hint = difflib.get_close_matches(key, list(table), n=1)
                did = f" (did you mean '{hint[0]}'?)" if hint else ""
                raise ConfigError(f"{source}: plant.{group}.{key}: not a Table 1 parameter{did}")
            table[key] = table[key] * value if group == "scale" else value
    return make_vehicle(**table)


# ------------------------------------------------------------------------------------------ methods


def load_method(ref: str | Path | dict, overrides: dict[str, Any] | None = None) -> Method:
    """Load and validate a method (bundled name, path, entry-point name, or a mapping), with `--set` overrides."""
    data, source, path = _source(ref, "methods", "method")
    if overrides:
        data = apply_overrides(data if isinstance(data, dict) else {}, overrides, source)
        source = f"{source} (with --set)"
    spec: MethodFile = _validate(MethodFile, data, source)

    gtype = spec.guidance.type
    if gtype not in GUIDANCE_PARAMS:
        raise ConfigError(f"{source}: guidance.type: expected one of {', '.join(GUIDANCE_PARAMS)}, got {gtype!r}")
    gparams = _resolve_params(spec.guidance, GUIDANCE_PARAMS[gtype], source, "guidance", gtype)

    ctype = spec.controller.type
    if ctype not in CONTROLLER_PARAMS:
        raise ConfigError(f"{source}: controller.type: expected one of {', '.join(CONTROLLER_PARAMS)}, got {ctype!r}")
    cparams = _resolve_params(spec.controller, CONTROLLER_PARAMS[ctype], source, "controller", ctype)
    thrust: dict[str, env.Schedule] = {}
    if ctype == "open-loop":
        tspec = cparams.pop("thrust")
        if tspec is None:
            raise ConfigError(f"{source}: controller.thrust: missing required key for an 'open-loop' controller")
        for ch, pieces in tspec:
            thrust[f"thrust.{ch}"] = _schedule(pieces, source, f"controller.thrust.{ch}")
        if gtype != "none":
            raise ConfigError(f"{source}: guidance.type: an 'open-loop' controller takes guidance 'none'")
    if ctype == "python":
        entry = cparams["entry"]
        if not isinstance(entry, str) or not re.fullmatch(r"[A-Za-z_][\w.]*:[A-Za-z_]\w*", entry):
            raise ConfigError(f"{source}: controller.entry: expected 'package.module:factory', got {entry!r}")
        from auvbench.plugins import PluginError, resolve_entry

        try:
            resolve_entry(entry)  # import it here, at load, so a broken plugin fails before any run
        except PluginError as exc:
            raise ConfigError(f"{source}: controller.entry: {exc}") from None

    limits = spec.thrust_limits.model_dump()
    search = {}
    for sname, sp in spec.search.items():
        lo, hi = sp.bounds
        if not lo < hi or (sp.scale == "log" and lo <= 0.0):
            raise ConfigError(f"{source}: search.{sname}.bounds: expected [low, high] with low < high "
                              f"(and low > 0 on a log scale), got [{lo}, {hi}]")  # fmt: skip
        for i, key in enumerate(sp.keys):
            section, _, param = key.partition(".")
            pool = {"guidance": gparams, "controller": cparams}.get(section)
            if section == "controller" and ctype == "python" and param.startswith("params."):
                pool, param = cparams["params"], param.split(".", 1)[1]
            if (
                pool is None
                or param not in pool
                or isinstance(pool[param], bool)
                or not isinstance(pool[param], (int, float))
            ):
                raise ConfigError(f"{source}: search.{sname}.keys[{i}]: {key!r} is not a numeric guidance.* or "
                                  f"controller.* parameter of this method")  # fmt: skip
        search[sname] = {"keys": list(sp.keys), "bounds": [lo, hi], "scale": sp.scale}
    name = spec.name or path.stem
    resolved = {
        "method": name,
        "description": spec.description,
        "guidance": {"type": gtype, **gparams},
        "controller": {
            "type": ctype,
            **cparams,
            **({"thrust": {k: _schedule_dump(v) for k, v in thrust.items()}} if thrust else {}),
        },
        "variants": spec.variants.model_dump(),
        "thrust_limits": limits,
        **(
            {"thrust_rates": spec.thrust_rates.model_dump(), "actuator_time_constant": spec.actuator_time_constant}
            if any(v is not None for v in spec.thrust_rates.model_dump().values())
            else {}
        ),
        **({"provenance": spec.provenance} if spec.provenance else {}),
    }
    return Method(
        name=name, source=str(path), description=spec.description, guidance=gtype, guidance_params=gparams,
        controller=ctype, controller_params=cparams, frame=spec.variants.frame, sgn=spec.variants.sgn,
        thrust_limits=limits, thrust=thrust, resolved=resolved, search=search,
        thrust_rates=spec.thrust_rates.model_dump(), actuator_time_constant=spec.actuator_time_constant,
    )  # fmt: skip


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


def json_schema() -> dict[str, Any]:
    """JSON Schemas of the three file kinds, for editors that check YAML against a schema."""
    return {
        "scenario": ScenarioFile.model_json_schema(),
        "method": MethodFile.model_json_schema(),
        "vehicle": VehicleFile.model_json_schema(),
    }


# ------------------------------------------------------------------------------------------- studies


class UniformSpec(_Strict):
    uniform: Annotated[list[float], Field(min_length=2, max_length=2)]


class NormalSpec(_Strict):
    normal: Annotated[list[float], Field(min_length=2, max_length=2)]  # [mean, std]


Distribution = UniformSpec | NormalSpec


class ChannelDraws(_Strict):
    """Per-run random factors of one group of schedule channels, drawn independently per channel."""

    amplitude_scale: Distribution | None = None  # multiplies every term's a
    omega_scale: Distribution | None = None  # multiplies every sinusoid's omega
    phase_offset: Distribution | None = None  # rad, added to every sinusoid's phi
    channels: list[str] | None = None  # which channels (default: every channel with terms)


class PlantDraws(_Strict):
    scale: Distribution  # one independent factor per listed Table 1 entry
    keys: list[str] | None = None  # default: hydrodynamic coefficients, mass and inertia


class DrawsSpec(_Strict):
    current: ChannelDraws | None = None
    disturbance: ChannelDraws | None = None
    plant: PlantDraws | None = None
    initial: dict[str, Distribution] = {}  # additive offsets of initial-state entries


class ObjectiveSpec(_Strict):
    """The tuning objective: mean over the training draws of the sum of `metrics`, plus penalties."""

    metrics: Annotated[list[str], Field(min_length=1)] = ["y_e_rmse", "z_e_rmse"]
    divergence_penalty: Annotated[float, Field(ge=0.0)] = 10.0  # added per failed draw (its metrics count as 0)
    torque_penalty: Annotated[float, Field(ge=0.0)] = 1.0  # per unit of relative excess of a peak over the limit


class StudyFile(_Strict):
    description: str
    scenario: str
    methods: Annotated[list[str], Field(min_length=1)]
    reference: str = "ndo-absc"
    runs: Annotated[int, Field(ge=1)]
    seed: Annotated[int, Field(ge=0)]
    chunk_size: Annotated[int, Field(ge=1)] = 10
    draws: DrawsSpec = DrawsSpec()
    sweep: dict[str, Annotated[list[float], Field(min_length=3, max_length=3)]] = {}  # name: [lo, hi, n]
    objective: ObjectiveSpec = ObjectiveSpec()  # for `auvbench tune`


#: Sweepable knobs of `auvbench sweep --param NAME=lo:hi:n` and a study's `sweep:` section.
SWEEP_PARAMS = {
    "current.scale": "multiplies every current amplitude",
    "current.omega_scale": "multiplies every current frequency",
    "disturbance.scale": "multiplies every disturbance amplitude",
    "plant.scale": "multiplies every drawn plant entry (hydrodynamics, mass, inertia) of the plant",
}

#: Table 1 entries a plant draw perturbs by default: hydrodynamic coefficients, mass and inertia.
PLANT_DRAW_KEYS = (
    "m", "X_u", "Y_v", "Z_w", "M_q", "N_r", "X_udot", "Y_vdot", "Z_wdot", "M_qdot", "N_rdot",
    "X_uu", "Y_vv", "Z_ww", "M_qq", "N_rr", "I_yy", "I_zz",
)  # fmt: skip


@dataclass(frozen=True)
class Study:
    """A validated study: base scenario, methods, and the per-run random conditions."""

    name: str
    source: str
    description: str
    scenario: Scenario
    methods: tuple[Method, ...]
    reference: str
    runs: int
    seed: int
    chunk_size: int
    draws: dict[str, Any]  # the resolved `draws` section (plain data)
    sweep: dict[str, tuple[float, float, int]]
    resolved: dict[str, Any]
    objective: dict[str, Any] = field(default_factory=dict)


def parse_sweep(text: str, source: str = "--param") -> tuple[str, tuple[float, float, int]]:
    """`current.scale=0.5:2.0:7` -> ("current.scale", (0.5, 2.0, 7)), checked against SWEEP_PARAMS."""
    name, sep, rng = text.partition("=")
    parts = rng.split(":")
    if not sep or len(parts) != 3:
        raise ConfigError(f"{source} {text}: expected NAME=LO:HI:N, e.g. current.scale=0.5:2.0:7")
    _check_sweep_name(name, source)
    try:
        lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
    except ValueError:
        raise ConfigError(f"{source} {text}: expected numbers LO:HI and an integer N") from None
    if n < 2 or not (math.isfinite(lo) and math.isfinite(hi)):
        raise ConfigError(f"{source} {text}: expected finite LO, HI and N >= 2")
    return name, (lo, hi, n)


def _check_sweep_name(name: str, source: str) -> None:
    if name not in SWEEP_PARAMS:
        hint = difflib.get_close_matches(name, list(SWEEP_PARAMS), n=1)
        did = f" (did you mean '{hint[0]}'?)" if hint else ""
        raise ConfigError(f"{source}: {name}: not a sweepable parameter{did}; known: {', '.join(SWEEP_PARAMS)}")


def load_study(ref: str, runs: int | None = None, seed: int | None = None) -> Study:
    """Load and validate a study file (bundled name in scenarios/studies/ or a path)."""
    from auvbench import environment as env
    from auvbench.vehicle import TABLE1_FIELDS

    path = locate(ref, "studies", "study")
    source = path.name
    spec: StudyFile = _validate(StudyFile, read_yaml(path), source)
    try:
        scenario = load_scenario(spec.scenario)
        methods = tuple(load_method(m) for m in spec.methods)
    except ConfigError as exc:
        raise ConfigError(f"{source}: {exc}") from None
    names = [m.name for m in methods]
    if len(set(names)) != len(names):
        raise ConfigError(f"{source}: methods: a method is listed twice")
    if spec.reference not in names:
        raise ConfigError(f"{source}: reference: expected one of the study's methods ({', '.join(names)}), "
                          f"got {spec.reference!r}")  # fmt: skip
    draws = spec.draws.model_dump(exclude_none=True)
    for group, prefix in (("current", "current"), ("disturbance", "disturbance")):
        chans = draws.get(group, {}).get("channels")
        for i, ch in enumerate(chans or []):
            if f"{prefix}.{ch}" not in env.CHANNELS:
                raise ConfigError(f"{source}: draws.{group}.channels[{i}]: unknown channel {ch!r}")
    if "plant" in draws:
        for i, key in enumerate(draws["plant"].get("keys") or []):
            if key not in TABLE1_FIELDS:
                raise ConfigError(f"{source}: draws.plant.keys[{i}]: not a Table 1 parameter: {key!r}")
    for key in draws.get("initial", {}):
        if key not in scenario.initial:
            raise ConfigError(f"{source}: draws.initial.{key}: not an initial-state entry "
                              f"(known: {', '.join(scenario.initial)})")  # fmt: skip
    for group, dist_key in _distributions(draws):
        dist = _dig(draws, group)
        lo_hi = dist.get("uniform")
        if lo_hi is not None and not lo_hi[0] <= lo_hi[1]:
            raise ConfigError(f"{source}: draws.{dist_key}.uniform: expected [low, high] with low <= high")
        mean_std = dist.get("normal")
        if mean_std is not None and mean_std[1] < 0:
            raise ConfigError(f"{source}: draws.{dist_key}.normal: expected [mean, std] with std >= 0")
    sweep = {}
    for name, (lo, hi, n) in spec.sweep.items():
        _check_sweep_name(name, f"{source}: sweep")
        if n != int(n) or n < 2:
            raise ConfigError(f"{source}: sweep.{name}: expected [low, high, n] with an integer n >= 2")
        sweep[name] = (lo, hi, int(n))
    runs = spec.runs if runs is None else runs
    seed = spec.seed if seed is None else seed
    resolved = {
        "study": path.stem, "description": spec.description, "scenario": scenario.resolved,
        "methods": [m.resolved for m in methods], "reference": spec.reference, "runs": runs, "seed": seed,
        "chunk_size": spec.chunk_size, "draws": draws, "sweep": {k: list(v) for k, v in sweep.items()},
        "objective": spec.objective.model_dump(),
    }  # fmt: skip
    from auvbench.metrics import METRIC_KEYS

    for i, metric in enumerate(spec.objective.metrics):
        if metric not in METRIC_KEYS:
            raise ConfigError(f"{source}: objective.metrics[{i}]: expected one of {', '.join(METRIC_KEYS)}, "
                              f"got {metric!r}")  # fmt: skip
    return Study(
        name=path.stem, source=str(path), description=spec.description, scenario=scenario, methods=methods,
        reference=spec.reference, runs=runs, seed=seed, chunk_size=spec.chunk_size, draws=draws, sweep=sweep,
        resolved=resolved, objective=spec.objective.model_dump(),
    )  # fmt: skip


def _distributions(draws: dict[str, Any]):
    """(path tuple, dotted name) of every distribution in a resolved draws section, in a fixed order."""
    for group in ("current", "disturbance"):
        for key in ("amplitude_scale", "omega_scale", "phase_offset"):
            if key in draws.get(group, {}):
                yield (group, key), f"{group}.{key}"
    if "plant" in draws:
        yield ("plant", "scale"), "plant.scale"
    for key in draws.get("initial", {}):
        yield ("initial", key), f"initial.{key}"


def _dig(d: dict[str, Any], keys: tuple[str, ...]) -> dict[str, Any]:
    for k in keys:
        d = d[k]
    return d


def write_method_file(method: Method, path: Path, name: str, provenance: dict[str, Any], description: str) -> Path:
    """Write a method file (loadable by load_method) with the method's resolved gains and a provenance record."""
    from auvbench.results import atomic_write_text

    g = {"type": method.guidance, **{k: v for k, v in method.guidance_params.items() if v is not None}}
    c = {"type": method.controller, **{k: v for k, v in method.controller_params.items() if v is not None}}
    doc: dict[str, Any] = {
        "description": description,
        "name": name,
        "guidance": g,
        "controller": c,
        "variants": {"frame": method.frame, "sgn": method.sgn},
        "thrust_limits": method.thrust_limits,
        "thrust_rates": method.thrust_rates,
        "actuator_time_constant": method.actuator_time_constant,
        "search": method.search,
        "provenance": provenance,
    }
    text = "# Written by auvbench; the provenance section says how these gains were found.\n"
    atomic_write_text(Path(path), text + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None))
    return Path(path)
