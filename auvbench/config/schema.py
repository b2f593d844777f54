"""The pydantic schemas of the file kinds: scenario, method, vehicle, study and suite.

Strict (a string is never a number), unknown keys are errors, and every model exports a JSON Schema for
editors. What depends on registries or on several keys at once is checked by the loaders after this layer.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter

from auvbench.core.spec import PieceSpec, Positive, ScheduleSpec, Strict, TermSpec
from auvbench.model.registry import CONTROLLERS, GUIDANCE, LosObserverSpec

__all__ = ["PieceSpec", "TermSpec"]


_Strict = Strict  # the base of every file section (auvbench.core.spec)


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
    phi: float = 0.0  # roll and roll rate: 6-DOF plants only
    p: float = 0.0


class PathSpec(BaseModel):
    # Type-specific parameters are checked against registry.PATH_TYPES after this layer.
    model_config = ConfigDict(strict=True, extra="allow", allow_inf_nan=False, frozen=True)
    type: str
    s_range: Annotated[list[float], Field(min_length=2, max_length=2)]


class PlantSpec(_Strict):
    scale: dict[str, float] = {}
    set: dict[str, float] = {}


class MetricsSpec(_Strict):
    window_start: Annotated[float, Field(ge=0.0)] = 0.0


class LimitsSpec(_Strict):
    cross_track: Positive = 50.0
    vertical: Positive = 50.0
    pitch_deg: Annotated[float, Field(gt=0.0, lt=90.0)] = 85.0


class ControlRateSpec(_Strict):
    rate_hz: Positive  # guidance, observer and control run at this rate; plant and actuators at every step


class DriftSpec(_Strict):
    sigma: Annotated[float, Field(ge=0.0)]  # stationary standard deviation of a first-order Gauss-Markov drift
    tau: Positive  # its correlation time (s)


class SensorGroupSpec(_Strict):
    sigma: Annotated[float, Field(ge=0.0)] = 0.0  # white noise, in the group's unit
    bias: float = 0.0
    drift: DriftSpec | None = None


class SensorsSpec(_Strict):
    seed: Annotated[int, Field(ge=0)] = 0  # with the run index, seeds every measurement error
    position: SensorGroupSpec | None = None  # x, y (m)
    depth: SensorGroupSpec | None = None  # z (m)
    pitch: SensorGroupSpec | None = None  # theta (rad)
    yaw: SensorGroupSpec | None = None  # psi (rad)
    rates: SensorGroupSpec | None = None  # q, r (rad/s)
    velocity: SensorGroupSpec | None = None  # u_r, v_r, w_r (m/s)


class ScenarioFile(_Strict):
    description: str
    vehicle: str = "table1"
    actuators: Literal["ideal", "vehicle"] = "ideal"  # vehicle: the vehicle file's propeller and fins
    control: ControlRateSpec | None = None  # sampled control; absent: continuous (the paper's)
    sensors: SensorsSpec | None = None  # measurement errors at the control samples (needs control)
    plant: PlantSpec = PlantSpec()
    path: PathSpec
    current: CurrentSpec = CurrentSpec()
    disturbance: DisturbanceSpec = DisturbanceSpec()
    initial: InitialSpec
    duration: Positive
    dt: Positive
    output_interval: Positive | None = None
    metrics: MetricsSpec = MetricsSpec()
    limits: LimitsSpec = LimitsSpec()


#: A method's guidance and controller sections: one declaration per law (auvbench.model.registry), told
#: apart by `type`.
GuidanceSpec = Annotated[Union[tuple(g.spec for g in GUIDANCE.values())], Field(discriminator="type")]  # noqa: UP007
ControllerSpec = Annotated[Union[tuple(c.spec for c in CONTROLLERS.values())], Field(discriminator="type")]  # noqa: UP007


class VariantsSpec(_Strict):
    frame: Literal["standard", "paper-eq8"] = "standard"
    sgn: Literal["tanh", "sign"] = "tanh"
    observer_input: Literal["achieved", "commanded"] = "achieved"  # what the NDO is told the plant received


class ThrustLimitsSpec(_Strict):
    X: Positive | None = None
    M: Positive | None = None
    N: Positive | None = None


class SearchParam(_Strict):
    """One tunable gain (or several tied to one value): where it lives, its bounds and its scale."""

    keys: Annotated[list[str], Field(min_length=1)]  # e.g. [controller.h_1, controller.h_2, controller.h_3]
    bounds: Annotated[list[float], Field(min_length=2, max_length=2)]
    scale: Literal["linear", "log"] = "linear"


#: A method's label: what tables, legends and prose call it (one line, short enough for a legend).
LABEL_CHARS = 40
Label = Annotated[str, Field(min_length=1, max_length=LABEL_CHARS, pattern=r"^[^\n\r]*\S[^\n\r]*$")]


class MethodFile(_Strict):
    description: str
    name: str | None = None  # defaults to the file's stem
    label: Label | None = None  # what reports call it; defaults to the name
    guidance: GuidanceSpec
    controller: ControllerSpec
    los_observer: LosObserverSpec | None = None  # MSS's LOS observer between guidance and control (issue 28)
    variants: VariantsSpec = VariantsSpec()
    thrust_limits: ThrustLimitsSpec = ThrustLimitsSpec()
    thrust_rates: ThrustLimitsSpec = ThrustLimitsSpec()  # N/s, N m/s: rate limits of the applied inputs
    actuator_time_constant: Positive = 0.05  # s, of a rate-limited actuator
    search: dict[str, SearchParam] = {}  # the search space of `auvbench tune` and `auvbench calibrate`
    provenance: dict[str, Any] | None = None  # written by tune/calibrate: where the gains came from


class ActuatorLimitsSpec(_Strict):
    X: Positive
    M: Positive
    N: Positive


class PropellerSpec(_Strict):
    diameter: Positive  # m
    kt_0: Positive  # open-water thrust coefficient at J = 0
    kt_max: float  # ... at J = j_max
    kq_0: Positive  # torque coefficients, likewise
    kq_max: float
    j_max: Positive
    wake_fraction: Annotated[float, Field(ge=0.0, lt=1.0)]
    thrust_deduction: Annotated[float, Field(ge=0.0, lt=1.0)]
    max_rpm: Positive
    time_constant: Positive  # s


class FinSpec(_Strict):
    area: Positive  # m^2, the pair
    lift_slope: Positive  # C_Ldelta, 1/rad
    x: Annotated[float, Field(lt=0.0)]  # m, behind the origin
    max_deg: Annotated[float, Field(gt=0.0, le=45.0)]
    rate_deg_s: Positive | None = None  # none: no rate limit
    time_constant: Positive  # s, servo
    stall_deg: Positive | None = None


class ActuatorsSpec(_Strict):
    propeller: PropellerSpec
    stern_planes: FinSpec
    rudder: FinSpec
    scale: Positive = 1.0  # multiplies the fin areas (authority)


class VehicleFile(_Strict):
    description: str
    model: Literal["table1"] = "table1"
    actuator_limits: ActuatorLimitsSpec | None = None  # what the vehicle can deliver (N, N m); not a saturation
    actuators: ActuatorsSpec | None = None  # its propeller and fins, for scenarios with `actuators: vehicle`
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


class HullSpec(_Strict):
    """A 6-DOF REMUS-class hull (auvbench.model.plants.remus100): geometry, drag and damping."""

    L: Positive  # m
    diam: Positive  # m
    z_g: Annotated[float, Field(gt=0.0)]  # m, CG below the CO (the model needs a positive metacentric height)
    area_fraction: Positive
    Cd: Annotated[float, Field(ge=0.0)]
    oswald: Positive
    r44: Annotated[float, Field(ge=0.0)]
    T_surge: Positive  # s
    T_sway: Positive
    T_heave: Positive
    zeta_roll: Annotated[float, Field(ge=0.0)]
    zeta_pitch: Annotated[float, Field(ge=0.0)]
    T_yaw: Positive
    damping_fade: Annotated[float, Field(ge=0.0)]
    strips: Annotated[int, Field(ge=1, le=1000)]
    roll_torque: float


class NominalSpec(_Strict):
    speed: Positive  # m/s: the design speed the controllers' model is linearised at


class RemusVehicleFile(_Strict):
    """A vehicle file with ``model: remus100``: the 6-DOF hull, its actuators, the controllers' model rule."""

    description: str
    model: Literal["remus100"]
    hull: HullSpec
    nominal: NominalSpec
    actuator_limits: ActuatorLimitsSpec | None = None
    actuators: ActuatorsSpec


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


class FamilySpec(_Strict):
    """One scenario family of a suite: a scenario, its per-run draws (the study draw format) and run count."""

    name: str
    group: str  # what the family stresses (paper, paths, currents, plant, realism, remus, ...)
    scenario: str
    runs: Annotated[int, Field(ge=1)]
    description: str = ""
    draws: DrawsSpec = DrawsSpec()


class SuiteFile(_Strict):
    description: str
    seed: Annotated[int, Field(ge=0)]
    baselines: Annotated[list[str], Field(min_length=1)] = ["alos-bs", "los-ndobs", "ilos-ndobs", "ndo-absc"]
    chunk_size: Annotated[int, Field(ge=1)] = 10
    families: Annotated[list[FamilySpec], Field(min_length=1)]


def json_schema() -> dict[str, Any]:
    """JSON Schemas of the file kinds, for editors that check YAML against a schema."""
    return {
        "scenario": ScenarioFile.model_json_schema(),
        "method": MethodFile.model_json_schema(),
        "vehicle": TypeAdapter(VehicleFile | RemusVehicleFile).json_schema(),  # Table 1, or a 6-DOF hull
        "study": StudyFile.model_json_schema(),
        "suite": SuiteFile.model_json_schema(),
    }
