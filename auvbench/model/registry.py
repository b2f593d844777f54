"""The registries as plain data: every guidance law, controller, path type, actuation and plant by name,
with its engine code, its method- or scenario-file parameters and their defaults, and its description.

Nothing here imports numba (the equations live in the laws' own modules, which import this one), so the
config layer reads it at import and a registry is one entry in one place. Each guidance law and
controller declares its parameters once, as a pydantic model per ``type``; the method-file schema, the
defaults, the engine record (:data:`GuidanceParams`, :data:`ControlParams`) and the lanes engine's packing
are generated from it (:mod:`auvbench.core.spec`). A new law: its equations in its module, its class and
its entry here. A new gain: one line in its law's class.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Annotated, Any, Literal, NamedTuple

import numpy as np
from pydantic import Field

from auvbench.core.spec import (
    GAIN,
    LawSpec,
    NonNegative,
    Positive,
    ScheduleSpec,
    Strict,
    To,
    record_of,
    record_type,
)


def defaults(spec: type[LawSpec]) -> dict[str, Any]:
    """A law's parameters and their defaults, in declaration order."""
    return {k: f.default for k, f in spec.model_fields.items() if k != "type"}


# ------------------------------------------------------------------------------------ guidance laws

NONE = 0
LOS = 1
ILOS = 2
ALOS = 3
ALOS3D = 4

#: LOS/ILOS constant look-ahead: vehicle lengths in the file, metres in the record (2.5 L where a law has none:
#: the look-ahead signal a run without one reports)
LOOKAHEAD = To("delta", per_length=True, absent=2.5)


class NoGuidance(LawSpec):
    """theta_d = theta_f, psi_d = psi_f (open-loop runs: errors are still reported)"""

    type: Literal["none"]


class LosGuidance(LawSpec):
    """line of sight, constant look-ahead in vehicle lengths"""

    type: Literal["los"]
    lookahead: Annotated[Positive, LOOKAHEAD] = 2.5


class IlosGuidance(LawSpec):
    """integral LOS (Borhaug-Caharija form)"""

    type: Literal["ilos"]
    lookahead: Annotated[Positive, LOOKAHEAD] = 2.5
    sigma_y: Annotated[float, GAIN] = 0.3
    sigma_z: Annotated[float, GAIN] = 0.3


class AlosGuidance(LawSpec):
    """adaptive LOS, eqs (11), (12), (16)"""

    type: Literal["alos"]
    k_alpha: Annotated[float, GAIN] = 0.5
    k_beta: Annotated[float, GAIN] = 0.5
    k_ct: Annotated[float, GAIN] = 1.0
    k_cu: Annotated[float, GAIN] = 1.0
    # the anti-windup remedies of eq. (16), each off by default so the paper's law stays as printed:
    # projection: bound (rad) of the ALOS estimates; leakage: sigma (1/s) of a sigma-modification;
    # freeze_on_saturation: conditional integration (alpha_hat while the pitch input saturates, beta_hat yaw)
    projection: Annotated[Positive | None, To("alos_bound", off=math.inf, absent=math.inf)] = None
    leakage: Annotated[NonNegative, GAIN] = 0.0
    freeze_on_saturation: Annotated[bool, To("freeze")] = False


#: The projections of alos3d, by engine index: the paper's smooth one, MSS's freeze at the bound.
PROJECTIONS = ("smooth", "freeze")


class Alos3dGuidance(LawSpec):
    """adaptive LOS of Fossen & Aguiar (2024), MSS ALOS3D.m: constant look-aheads, projected adaptation"""

    # MSS's REMUS 100 demo (CRAFT/AUV/SIMremus100.m): Delta = 20 m, gamma = 0.001, M_theta = 20 deg
    type: Literal["alos3d"]
    delta_h: Annotated[Positive, To("a3_delta_h", absent=1.0)] = 20.0  # m, horizontal look-ahead
    delta_v: Annotated[Positive, To("a3_delta_v", absent=1.0)] = 20.0  # m, vertical look-ahead
    gamma_h: Annotated[NonNegative, To("a3_gamma_h")] = 0.001  # adaptation gains (1/(m s))
    gamma_v: Annotated[NonNegative, To("a3_gamma_v")] = 0.001
    bound_deg: Annotated[Positive, To("a3_bound", scale=math.pi / 180.0, absent=1.0)] = 20.0  # M_theta
    # the paper's smooth projection fades the rate across [M, M + width]; MSS's stops it at M
    projection: Annotated[Literal["smooth", "freeze"], To("a3_freeze", shared=True, absent=0, choices=PROJECTIONS)] = (
        "smooth"
    )
    width_deg: Annotated[Positive, To("a3_width", scale=math.pi / 180.0, absent=1.0)] = math.degrees(0.001)  # MSS eps


@dataclass(frozen=True)
class Law:
    """A registered guidance law or controller: its engine code and its declaration (parameters, defaults,
    description)."""

    code: int
    spec: type[LawSpec]

    @property
    def defaults(self) -> dict[str, Any]:
        return defaults(self.spec)

    @property
    def description(self) -> str:
        return self.spec.__doc__


GuidanceLaw = Controller = Law

GUIDANCE: dict[str, GuidanceLaw] = {
    "none": GuidanceLaw(NONE, NoGuidance),
    "los": GuidanceLaw(LOS, LosGuidance),
    "ilos": GuidanceLaw(ILOS, IlosGuidance),
    "alos": GuidanceLaw(ALOS, AlosGuidance),
    "alos3d": GuidanceLaw(ALOS3D, Alos3dGuidance),
}

#: What the engine needs of a guidance law (m, rad): its code, the vehicle length L (the ALOS look-ahead unit
#: of eq. 12), then every field the laws mark (generated: a new gain is its line in its law's class).
GuidanceParams = record_type("GuidanceParams", ("code",), ("l",), [g.spec for g in GUIDANCE.values()], module=__name__)


def guidance_record(name: str, spec: LawSpec, length: float) -> GuidanceParams:
    """The engine record of a law from its validated spec; look-aheads scale by the vehicle length."""
    return record_of(GuidanceParams, spec, {"code": GUIDANCE[name].code, "l": length}, length)


# ------------------------------------------------------------------------------------ controllers

BACKSTEPPING = 0
SCHEDULE = 1  # the inputs come from the thrust channels: an open-loop schedule, or a user law's outputs
AUTOPILOT = 2  # rudder, stern planes and rpm commanded directly (fin vehicles)
POLICY = 3  # a learned network's commands (auvbench.model.control.policy), under sampled control

SGN_TANH = 0
SGN_SIGN = 1
SGN_VARIANTS = {"tanh": SGN_TANH, "sign": SGN_SIGN}


class Backstepping(LawSpec):
    """backstepping sliding mode, eqs (15), (20)-(35)"""

    # docs/model.md §6: gains shared by the four methods (a faithful, untuned baseline; the paper gives none)
    type: Literal["backstepping"]
    observer: Annotated[bool, To(shared=True, absent=False)] = True  # the NDO of eqs (20)-(22)
    k_b: Annotated[float, GAIN] = 1.0  # eq. (15)
    k_1: Annotated[float, GAIN] = 1.0
    k_theta: Annotated[float, GAIN] = 2.0
    k_psi: Annotated[float, GAIN] = 4.0
    k_u: Annotated[float, GAIN] = 1.0
    k_q: Annotated[float, GAIN] = 1.0
    k_r: Annotated[float, GAIN] = 2.0
    h_1: Annotated[float, GAIN] = 5.0  # observer gains
    h_2: Annotated[float, GAIN] = 5.0
    h_3: Annotated[float, GAIN] = 5.0
    k_delta_1: Annotated[float, GAIN] = 0.01
    k_delta_2: Annotated[float, GAIN] = 0.01
    k_delta_3: Annotated[float, GAIN] = 0.01
    epsilon: Annotated[Positive, To(absent=0.05)] = 0.05
    T_f: Annotated[Positive, GAIN] = 0.05  # command filters (s)
    u_d: Annotated[float, GAIN] = 1.8


class ThrustSpec(Strict):
    X: ScheduleSpec = 0.0
    M: ScheduleSpec = 0.0
    N: ScheduleSpec = 0.0


class CommandsSpec(Strict):
    """Open-loop actuator commands of a fin vehicle (scenarios with `actuators: vehicle`)."""

    rpm: ScheduleSpec = 0.0
    delta_s_deg: ScheduleSpec = 0.0
    delta_r_deg: ScheduleSpec = 0.0


class OpenLoop(LawSpec):
    """a fixed schedule of forces (`thrust`) or of rpm and fin angles (`commands`): the plant on its own"""

    # it still moves the virtual target (k_b, k_1 of eq. 15) and needs T_f for its command filters
    type: Literal["open-loop"]
    thrust: ThrustSpec | None = None
    commands: CommandsSpec | None = None  # rpm and fin angles instead of forces
    T_f: Annotated[Positive, GAIN] = 0.05
    k_b: Annotated[float, GAIN] = 1.0
    k_1: Annotated[float, GAIN] = 1.0


class PythonLaw(LawSpec):
    """a user's law (plugins); `path`: the folder its module is imported from, relative to the method file"""

    # the benchmark still moves the virtual target (k_b, k_1) and runs the chosen guidance and command
    # filters (T_f); the law turns them into X, M, N
    type: Literal["python"]
    entry: str | None = None  # "package.module:factory"
    params: dict[str, float | int | bool | str | list[float]] = {}  # passed to the factory
    path: str = "."
    T_f: Annotated[Positive, GAIN] = 0.05
    k_b: Annotated[float, GAIN] = 1.0
    k_1: Annotated[float, GAIN] = 1.0


#: MSS's pitch gains for REMUS 100 (SIMremus100.m, 2025): K_p = M_55 w^2, K_d = 2 zeta w M_55, K_i = K_p w / 10
#: with w = 0.8 rad/s, zeta = 0.8 and M_55 = I_y + A_5 = 7.4664 kg m^2 of scenarios/vehicles/remus100.yaml.
_W_THETA, _M55 = 0.8, 7.4664


class Autopilot(LawSpec):
    """fin autopilots of MSS's REMUS 100: integral SMC heading (rudder), PID pitch (stern planes), held rpm"""

    # the rudder, GNC/integralSMCheading.m in MSS's ALOS mode (SMC: K_d = 0, K_sigma = 0.05; PID: 0.5, 0)
    type: Literal["autopilot"]
    nomoto_K: Annotated[Positive, To("ap_K", absent=1.0)] = 0.25  # 1/s: 5 deg/s of turn at 20 deg of rudder
    nomoto_T: Annotated[NonNegative, To("ap_T")] = 1.0  # s
    lambda_psi: Annotated[NonNegative, To("ap_lambda")] = 1.0  # 1/s
    phi_b: Annotated[Positive, To("ap_phi_b", absent=1.0)] = 0.1  # rad/s, boundary layer
    K_d: Annotated[NonNegative, To("ap_K_d")] = 0.0
    K_sigma: Annotated[NonNegative, To("ap_K_sigma")] = 0.05
    r_max_deg: Annotated[Positive, To("ap_r_max", scale=math.pi / 180.0, absent=1.0)] = 5.0  # |r_d| limit
    # the stern planes (the pitch loop of MSS's 2025 revision)
    kp_theta: Annotated[NonNegative, To("ap_kp")] = round(_M55 * _W_THETA**2, 4)
    kd_theta: Annotated[NonNegative, To("ap_kd")] = round(_M55 * 2.0 * 0.8 * _W_THETA, 4)
    ki_theta: Annotated[NonNegative, To("ap_ki")] = round(_M55 * _W_THETA**2 * _W_THETA / 10.0, 4)
    rpm: Annotated[float, To("ap_rpm")] = 1300.0  # MSS's n_d
    # the virtual target still moves along the path (eq. 15), for the errors and the guidance
    k_b: Annotated[float, GAIN] = 1.0
    k_1: Annotated[float, GAIN] = 1.0


class PolicySpec(LawSpec):
    """a learned policy: a small network from the observations to the actuator commands, under sampled control"""

    # the virtual target still moves (k_b, k_1 of eq. 15) and the guidance's command filters run (T_f): the
    # network sees the guidance angles among its observations (auvbench.sim.observe)
    type: Literal["policy"]
    weights: str | None = None  # an .npz file (W0, b0, W1, b1, ...), relative to the method file; none: the
    init_seed: Annotated[int, Field(ge=0)] = 0  # network's seeded initialisation (where `auvbench train` starts)
    hidden: list[Annotated[int, Field(gt=0, le=256)]] = Field(default=[16], max_length=4)
    activation: Literal["tanh", "relu"] = "tanh"  # of the hidden layers; the output is tanh
    T_f: Annotated[Positive, GAIN] = 0.05
    k_b: Annotated[float, GAIN] = 1.0
    k_1: Annotated[float, GAIN] = 1.0


#: A controller's fields that hold its input schedules (open loop), kept apart from its parameters.
SCHEDULE_FIELDS = ("thrust", "commands")


CONTROLLERS: dict[str, Controller] = {
    "backstepping": Controller(BACKSTEPPING, Backstepping),
    "open-loop": Controller(SCHEDULE, OpenLoop),
    "python": Controller(SCHEDULE, PythonLaw),
    "autopilot": Controller(AUTOPILOT, Autopilot),
    "policy": Controller(POLICY, PolicySpec),
}
#: Controllers that command the vehicle's fins and propeller themselves (a scenario with `actuators: vehicle`).
FIN_CONTROLLERS = ("autopilot",)
BACKSTEPPING_DEFAULTS = defaults(Backstepping)

#: What the engine needs of a controller (SI units): its code, the sign variant, then every field the
#: controllers mark (generated).
ControlParams = record_type(
    "ControlParams", ("code", "sgn"), (), [c.spec for c in CONTROLLERS.values()], module=__name__
)


def control_record(name: str, spec: LawSpec, sgn: str) -> ControlParams:
    """The engine record of a controller from its validated spec and the `sgn` variant."""
    return record_of(ControlParams, spec, {"code": CONTROLLERS[name].code, "sgn": SGN_VARIANTS[sgn]})


# ------------------------------------------------------------------------------------ the LOS observer

LOS_RATES = ("derivative", "mss")


class LosObserverSpec(Strict):
    """MSS's LOS observer between guidance and control (method-file section `los_observer`): the references
    theta_d, psi_d and their rates from the guidance law's angles (auvbench.model.guidance.los_observer)."""

    K_f: Positive = 0.5
    rate: Literal["derivative", "mss"] = "derivative"  # the rate reference: d(estimate)/dt, or MSS's omega_hat


class LosParams(NamedTuple):
    """The engine record of the LOS observer: on (0/1), MSS's rate (0/1), K_f."""

    on: int
    mss: int
    K_f: float


def los_record(spec: LosObserverSpec | None) -> LosParams:
    """The engine record of a method's `los_observer` section (None: off)."""
    if spec is None:
        return LosParams(0, 0, 1.0)
    return LosParams(1, LOS_RATES.index(spec.rate), float(spec.K_f))


# ------------------------------------------------------------------------------------ paths

S_CURVE = 0
LINE = 1
HELIX = 2
WAYPOINTS = 3
SEGMENTS = 4  # straight segments between waypoints (ALOS3D's paths), evaluated from a table like WAYPOINTS
#: Path kinds evaluated from a table of per-segment polynomials (the rest from a formula).
TABLE_PATHS = (WAYPOINTS, SEGMENTS)
#: Path parameters travel as a tuple of this many floats (zero-padded), then one spline table, whatever the
#: path type: a (segments, 13) array of [s_i, 4 x-coefficients, 4 y-, 4 z-] (zeros for analytic paths).


def _no_check(params: dict) -> str | None:
    return None


def _check_s_curve(params: dict) -> str | None:
    return "path.half_period: expected a non-zero number, got 0" if params["half_period"] == 0.0 else None


def _check_helix(params: dict) -> str | None:
    return f"path.radius: expected a number > 0, got {params['radius']}" if params["radius"] <= 0.0 else None


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _check_waypoints(params: dict, fewest: int = 3) -> str | None:
    points = params.get("points")
    ok = isinstance(points, list) and len(points) >= fewest
    ok = ok and all(isinstance(p, list) and len(p) == 3 and all(_is_number(v) for v in p) for p in points)
    if not ok:
        shown = repr(points) if isinstance(points, str) else json.dumps(points, default=str)
        return f"path.points: expected at least {fewest} waypoints [x, y, z] of finite numbers, got {shown}"
    if any(a == b for a, b in zip(points, points[1:], strict=False)):
        return "path.points: two consecutive waypoints are the same"
    gaps = np.array([math.dist(a, b) for a, b in zip(points, points[1:], strict=False)])  # no underflow
    with np.errstate(over="ignore", invalid="ignore"):
        s = np.concatenate([[0.0], np.cumsum(gaps)])
    if not np.all(np.isfinite(s)):
        return "path.points: the waypoints are too far apart for the path's length to be a finite number"
    i = int(np.argmin(gaps))
    if gaps[i] < MIN_WAYPOINT_GAP or not np.all(np.diff(s) > 0.0):
        return (
            f"path.points: waypoints {i} and {i + 1} are {gaps[i]:.3g} m apart; expected at least "
            f"{MIN_WAYPOINT_GAP:g} m between consecutive waypoints"
        )
    return None


def _check_segments(params: dict) -> str | None:
    problem = _check_waypoints(params, fewest=2)
    if problem:
        return problem
    radius = params["switch_radius"]
    shortest = min(math.dist(a, b) for a, b in zip(params["points"], params["points"][1:], strict=False))
    if not 0.0 <= radius < shortest:  # ALOS3D.m's check: a circle that holds two waypoints skips one
        return f"path.switch_radius: expected a number >= 0 below the shortest segment ({shortest:.6g} m), got {radius}"
    return None


#: The closest two consecutive waypoints may be (m): closer, the spline's chord parameter is not resolved.
MIN_WAYPOINT_GAP = 1e-3


@dataclass(frozen=True)
class PathType:
    """A registered path type: its engine code, numeric parameters (in order) with their defaults, whether it
    takes a list of ``points``, and a check of its resolved parameters (a one-line problem, or None)."""

    code: int
    params: tuple[str, ...]
    defaults: dict[str, float]
    description: str
    check: Callable[[dict], str | None] = _no_check
    takes_points: bool = False


PATH_TYPES: dict[str, PathType] = {
    "s-curve": PathType(
        S_CURVE,
        ("amplitude", "half_period", "slope"),
        {"amplitude": 50.0, "half_period": 50.0, "slope": 0.1},
        "x = s, y = amplitude sin(pi s / half_period), z = slope s (eq. 37 with the defaults)",
        _check_s_curve,
    ),
    "line": PathType(
        LINE,
        ("x0", "y0", "z0", "heading", "dive"),
        {"x0": 0.0, "y0": 0.0, "z0": 0.0, "heading": 0.0, "dive": 0.0},
        "straight line from (x0, y0, z0), heading and dive angle (rad, dive > 0 goes down), s = arc length",
    ),
    "waypoints": PathType(
        WAYPOINTS,
        (),
        {},
        "cubic spline (natural ends) through `points: [[x, y, z], ...]`, s = cumulative chord length",
        _check_waypoints,
        takes_points=True,
    ),
    "segments": PathType(
        SEGMENTS,
        ("switch_radius",),
        {"switch_radius": 0.0},
        "straight segments through `points: [[x, y, z], ...]` (ALOS3D's waypoint paths), the last one extended "
        "beyond its end; s = arc length; `switch_radius` (m, sampled control only): the next segment becomes "
        "active when the vehicle is that close to its first waypoint (ALOS3D's switching circle)",
        _check_segments,
        takes_points=True,
    ),
    "helix": PathType(
        HELIX,
        ("x0", "y0", "z0", "radius", "pitch", "phase"),
        {"x0": 0.0, "y0": 0.0, "z0": 0.0, "radius": 20.0, "pitch": 1.0, "phase": 0.0},
        "helix about the vertical through (x0, y0): radius, pitch = depth gained per radian (m, > 0 dives), "
        "starting at angle phase; s = arc length",
        _check_helix,
    ),
}


# ------------------------------------------------------------------------------------ actuation and plants

IDEAL = 0
FINS = 1
ACTUATIONS = {"ideal": IDEAL, "vehicle": FINS}

TABLE1 = 0
REMUS100 = 1
PLANTS = {"table1": TABLE1, "remus100": REMUS100}
