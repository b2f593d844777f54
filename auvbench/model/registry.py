"""The registries as plain data: every guidance law, controller, path type, actuation and plant by name,
with its engine code, its method- or scenario-file parameters and their defaults, and its description.

Nothing here imports numba (the equations live in the laws' own modules, which import this one), so the
config layer reads it at import and a registry is one entry in one place. A new law: its equations in its
module, its entry here, its gains in its engine record (guidance.GuidanceParams, control.ControlParams).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

# ------------------------------------------------------------------------------------ guidance laws

NONE = 0
LOS = 1
ILOS = 2
ALOS = 3


@dataclass(frozen=True)
class GuidanceLaw:
    """A registered guidance law: engine code, method-file parameters with their defaults, description."""

    code: int
    defaults: dict[str, float | None]
    description: str


GUIDANCE: dict[str, GuidanceLaw] = {
    "none": GuidanceLaw(NONE, {}, "theta_d = theta_f, psi_d = psi_f (open-loop runs: errors are still reported)"),
    "los": GuidanceLaw(LOS, {"lookahead": 2.5}, "line of sight, constant look-ahead in vehicle lengths"),
    "ilos": GuidanceLaw(
        ILOS, {"lookahead": 2.5, "sigma_y": 0.3, "sigma_z": 0.3}, "integral LOS (Borhaug-Caharija form)"
    ),
    # the anti-windup remedies of eq. (16), each off by default so the paper's law stays as printed:
    # projection: bound (rad) of the ALOS estimates; leakage: sigma (1/s) of a sigma-modification;
    # freeze_on_saturation: conditional integration (alpha_hat while the pitch input saturates, beta_hat yaw)
    "alos": GuidanceLaw(
        ALOS,
        {
            "k_alpha": 0.5,
            "k_beta": 0.5,
            "k_ct": 1.0,
            "k_cu": 1.0,
            "projection": None,
            "leakage": 0.0,
            "freeze_on_saturation": False,
        },
        "adaptive LOS, eqs (11), (12), (16)",
    ),
}


# ------------------------------------------------------------------------------------ controllers

BACKSTEPPING = 0
SCHEDULE = 1  # the inputs come from the thrust channels: an open-loop schedule, or a user law's outputs


@dataclass(frozen=True)
class Controller:
    """A registered controller: engine code, method-file parameters with their defaults, description."""

    code: int
    defaults: dict[str, Any]
    description: str


#: SPEC §6: gains shared by the four methods (a faithful, untuned baseline; the paper gives none).
BACKSTEPPING_DEFAULTS: dict[str, float | bool] = {
    "observer": True,
    "k_b": 1.0,
    "k_1": 1.0,
    "k_theta": 2.0,
    "k_psi": 4.0,
    "k_u": 1.0,
    "k_q": 1.0,
    "k_r": 2.0,
    "h_1": 5.0,
    "h_2": 5.0,
    "h_3": 5.0,
    "k_delta_1": 0.01,
    "k_delta_2": 0.01,
    "k_delta_3": 0.01,
    "epsilon": 0.05,
    "T_f": 0.05,
    "u_d": 1.8,
}

CONTROLLERS: dict[str, Controller] = {
    "backstepping": Controller(BACKSTEPPING, BACKSTEPPING_DEFAULTS, "backstepping sliding mode, eqs (15), (20)-(35)"),
    # open-loop applies a thrust schedule (or, on a fin vehicle, rpm and fin schedules) and needs T_f for its
    # command filters
    "open-loop": Controller(
        SCHEDULE,
        {"thrust": None, "commands": None, "T_f": 0.05, "k_b": 1.0, "k_1": 1.0},
        "a fixed schedule of forces (`thrust`) or of rpm and fin angles (`commands`): the plant on its own",
    ),
    # a user's law (auvbench.model.plugins): the benchmark still moves the virtual target (k_b, k_1 of eq 15) and
    # runs the chosen guidance and command filters (T_f); the law turns them into X, M, N
    "python": Controller(
        SCHEDULE,
        {"entry": None, "params": {}, "path": ".", "T_f": 0.05, "k_b": 1.0, "k_1": 1.0},
        "a user's law (plugins); `path`: the folder its module is imported from, relative to the method file",
    ),
}


# ------------------------------------------------------------------------------------ paths

S_CURVE = 0
LINE = 1
HELIX = 2
WAYPOINTS = 3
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


def _check_waypoints(params: dict) -> str | None:
    points = params.get("points")
    ok = isinstance(points, list) and len(points) >= 3
    ok = ok and all(isinstance(p, list) and len(p) == 3 and all(_is_number(v) for v in p) for p in points)
    if not ok:
        shown = repr(points) if isinstance(points, str) else json.dumps(points, default=str)
        return f"path.points: expected at least 3 waypoints [x, y, z] of finite numbers, got {shown}"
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
