"""Parametric 3D paths p(s) with analytic p'(s), p''(s), and the Serret-Frenet quantities of eqs (5)-(8).

A path is a type code and a small parameter vector (plain floats, so a compiled engine can use it). The
registry :data:`PATH_TYPES` maps the names used in scenario files to codes and parameter names; the
parameter s is not arc length in general, so the rates per unit arc length divide by |p'(s)| (docs/model.md §2).
"""

from __future__ import annotations

import math

import numpy as np

from auvbench.core.jit import kernel
from auvbench.model.registry import (  # noqa: F401 - the path types as plain data (re-exported); equations below
    HELIX,
    LINE,
    MIN_WAYPOINT_GAP,
    PATH_TYPES,
    S_CURVE,
    SEGMENTS,
    TABLE_PATHS,
    WAYPOINTS,
    PathType,
)

N_PATH_PRM = 8


def pack_params(values, table=None) -> tuple:
    """A path's parameters as the fixed-shape tuple the engine takes (floats, then the spline table)."""
    values = [float(v) for v in values]
    if len(values) > N_PATH_PRM:
        raise ValueError(f"a path takes at most {N_PATH_PRM} parameters, got {len(values)}")
    tab = np.zeros((1, 13)) if table is None else np.ascontiguousarray(table, dtype=float)
    return (*values, *([0.0] * (N_PATH_PRM - len(values))), tab)


def path_tuple(path_type: str, params: dict) -> tuple:
    """The engine's parameter tuple of a path from its resolved parameters (a waypoint path's spline built here)."""
    ptype = PATH_TYPES[path_type]
    params = {**ptype.defaults, **params}
    table = None
    if ptype.takes_points:
        table = (segment_table if ptype.code == SEGMENTS else spline_table)(params["points"])[0]
    return pack_params([params[k] for k in ptype.params], table)


def segment_table(points) -> tuple[np.ndarray, float]:
    """Straight segments between waypoints, parameterised by arc length, as the (segments, 13) table of
    :func:`spline_table` with only its linear terms (p(s) = p_i + (s - s_i) (p_{i+1} - p_i)/|p_{i+1} - p_i|);
    the last segment's line continues beyond its end. Returns the table and the parameter at the last waypoint."""
    pts = np.asarray(points, dtype=float)
    gaps = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(gaps)])
    unit = np.diff(pts, axis=0) / gaps[:, None]
    zero = np.zeros(len(gaps))
    cols = [s[:-1]]
    for axis in range(3):
        cols += [zero, zero, unit[:, axis], pts[:-1, axis]]
    return np.column_stack(cols), float(s[-1])


def spline_table(points) -> tuple[np.ndarray, float]:
    """Cubic spline through waypoints (scipy CubicSpline, natural ends), parameterised by cumulative chord
    length; returns its (segments, 13) table and the parameter at the last waypoint."""
    from scipy.interpolate import CubicSpline

    pts = np.asarray(points, dtype=float)
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    cs = CubicSpline(s, pts, bc_type="natural")
    c = cs.c  # (4, segments, 3): p(s) = sum_m c[m] (s - s_i)^(3 - m)
    table = np.column_stack([s[:-1], c[:, :, 0].T, c[:, :, 1].T, c[:, :, 2].T])
    return table, float(s[-1])


@kernel
def _cubic(c0: float, c1: float, c2: float, c3: float, d: float):
    """Value, first and second derivative of c0 d^3 + c1 d^2 + c2 d + c3 (one spline segment, one axis)."""
    return ((c0 * d + c1) * d + c2) * d + c3, (3.0 * c0 * d + 2.0 * c1) * d + c2, 6.0 * c0 * d + 2.0 * c1


@kernel
def path_point(kind: int, prm, s: float):
    """p(s), p'(s), p''(s) of a path, as nine floats (x, y, z, x', y', z', x'', y'', z'').

    ``prm`` is the path's parameter tuple from :func:`pack_params`, in the order of PATH_TYPES[...].params.
    """
    if kind == WAYPOINTS or kind == SEGMENTS:
        return waypoints_point(prm, s)
    return formula_point(kind, prm, s)


@kernel
def waypoints_point(prm, s: float):
    """:func:`path_point` of a path given by a table (a spline through waypoints, straight segments): the
    segment holding s, searched in its table."""
    tab = prm[N_PATH_PRM]
    i = max(0, min(tab.shape[0] - 1, np.searchsorted(tab[:, 0], s, side="right") - 1))
    d = s - tab[i, 0]  # beyond the last waypoint the last cubic is extrapolated
    x, x1, x2 = _cubic(tab[i, 1], tab[i, 2], tab[i, 3], tab[i, 4], d)
    y, y1, y2 = _cubic(tab[i, 5], tab[i, 6], tab[i, 7], tab[i, 8], d)
    z, z1, z2 = _cubic(tab[i, 9], tab[i, 10], tab[i, 11], tab[i, 12], d)
    return x, y, z, x1, y1, z1, x2, y2, z2


@kernel
def switch_segment(prm, s: float, x: float, y: float, z: float) -> float:
    """The switching circle of ALOS3D (MSS ``GNC/ALOS3D.m``) on a ``segments`` path: s, or the parameter of
    the segment's end waypoint when the position (x, y, z) is within the path's ``switch_radius`` (prm[0]) of
    that waypoint, so the next segment becomes active before its corner is reached. Stateless: while the
    vehicle is inside the circle every sample puts s back on the waypoint, so the target cannot slide back to
    the old segment. The last segment (extended beyond its end) has no switch; radius 0 switches only when s
    passes the waypoint."""
    radius = prm[0]
    tab = prm[N_PATH_PRM]
    i = max(0, np.searchsorted(tab[:, 0], s, side="right") - 1)
    if radius <= 0.0 or i + 1 >= tab.shape[0]:
        return s
    dx, dy, dz = x - tab[i + 1, 4], y - tab[i + 1, 8], z - tab[i + 1, 12]
    if dx * dx + dy * dy + dz * dz < radius * radius:
        return tab[i + 1, 0]
    return s


@kernel
def formula_point(kind: int, prm, s: float):
    """:func:`path_point` of a path given by a formula (S-curve, helix, line): straight-line code, no search."""
    if kind == S_CURVE:
        a, half, slope = prm[0], prm[1], prm[2]
        w = math.pi / half
        sn, cs = math.sin(w * s), math.cos(w * s)
        return s, a * sn, slope * s, 1.0, a * w * cs, slope, 0.0, -a * w * w * sn, 0.0
    if kind == HELIX:
        x0, y0, z0, rad, pitch, ph = prm[0], prm[1], prm[2], prm[3], prm[4], prm[5]
        k = math.sqrt(rad * rad + pitch * pitch)  # arc length per radian
        phi = ph + s / k
        cp, sp = math.cos(phi), math.sin(phi)
        x, y, z = x0 + rad * cp, y0 + rad * sp, z0 + pitch * (phi - ph)
        return x, y, z, -rad * sp / k, rad * cp / k, pitch / k, -rad * cp / (k * k), -rad * sp / (k * k), 0.0
    # LINE
    x0, y0, z0, hd, dv = prm[0], prm[1], prm[2], prm[3], prm[4]
    dx, dy, dz = math.cos(dv) * math.cos(hd), math.cos(dv) * math.sin(hd), math.sin(dv)
    return x0 + s * dx, y0 + s * dy, z0 + s * dz, dx, dy, dz, 0.0, 0.0, 0.0


@kernel
def frame_angles(x1: float, y1: float, z1: float):
    """Path-frame pitch and yaw, eq. (5): theta_f = -atan(z'/sqrt(x'^2 + y'^2)), psi_f = atan2(y', x')."""
    return -math.atan(z1 / math.sqrt(x1 * x1 + y1 * y1)), math.atan2(y1, x1)


@kernel
def frame_rates(x1: float, y1: float, z1: float, x2: float, y2: float, z2: float):
    """Rates of the path frame per unit arc length (c_f, c_u) and the speed |p'(s)|, eq. (6) and docs/model.md §2.

    c_u = (d psi_f/ds)/|p'| and c_f = (d theta_f/ds)/|p'|, so that psi_f' = c_u u_F and theta_f' = c_f u_F
    when the virtual target moves with s' = u_F/|p'|.
    """
    h2 = x1 * x1 + y1 * y1
    h = math.sqrt(h2)
    speed = math.sqrt(h2 + z1 * z1)
    dpsi = (x1 * y2 - y1 * x2) / h2
    dh = (x1 * x2 + y1 * y2) / h
    dtheta = -(z2 * h - z1 * dh) / (h2 + z1 * z1)
    return dtheta / speed, dpsi / speed, speed


FRAME_STANDARD = 0
FRAME_PAPER_EQ8 = 1
#: Variant `frame` of docs/model.md §2: names used in method files -> engine codes.
FRAMES = {"standard": FRAME_STANDARD, "paper-eq8": FRAME_PAPER_EQ8}


@kernel
def frame_axes(x1: float, y1: float, z1: float):
    """cos and sin of the path-frame angles of eq. (5), straight from p'(s) (no trigonometric calls).

    With h = sqrt(x'^2 + y'^2) and |p'| = sqrt(h^2 + z'^2): cos(theta_f) = h/|p'|, sin(theta_f) = -z'/|p'|,
    cos(psi_f) = x'/h, sin(psi_f) = y'/h. Returns (cos theta_f, sin theta_f, cos psi_f, sin psi_f).
    """
    h = math.sqrt(x1 * x1 + y1 * y1)
    speed = math.sqrt(h * h + z1 * z1)
    return h / speed, -z1 / speed, x1 / h, y1 / h


@kernel
def position_error(frame: int, ct: float, st: float, cp: float, sp: float, dx: float, dy: float, dz: float):
    """Along-track, cross-track and vertical errors P_e = R1 (eta1 - eta_d1), eq. (8).

    (ct, st, cp, sp) are cos and sin of theta_f and psi_f (:func:`frame_axes`). ``frame`` selects R1:
    FRAME_STANDARD is (R_z(psi_f) R_y(theta_f))^T, whose first row is the path tangent; FRAME_PAPER_EQ8 is the
    matrix exactly as eq. (8) prints it (docs/model.md §2 variant `frame`).
    """
    if frame == FRAME_STANDARD:
        xe = cp * ct * dx + sp * ct * dy - st * dz
        ye = -sp * dx + cp * dy
        ze = cp * st * dx + sp * st * dy + ct * dz
    else:
        xe = cp * ct * dx + sp * dy - cp * st * dz
        ye = -sp * ct * dx + cp * dy + sp * st * dz
        ze = st * dx + ct * dz
    return xe, ye, ze


def rotation_matrix(frame: int, theta_f: float, psi_f: float) -> np.ndarray:
    """R1 of eq. (8) as a 3x3 array (for tests and plots; the engine uses :func:`position_error`)."""
    trig = (math.cos(theta_f), math.sin(theta_f), math.cos(psi_f), math.sin(psi_f))
    cols = [position_error(frame, *trig, *e) for e in np.eye(3)]
    return np.array(cols).T


@kernel
def max_rates(kind: int, prm, s_start: float, s_end: float, n: int = 20001):
    """c_f,max and c_u,max of eq. (12): max |c_f|, |c_u| over n samples of s in [s_start, s_end].

    A sampled maximum below 1e-12 is round-off of an exactly zero rate (a line; the pitch of a helix) and
    is returned as 0, which :func:`auvbench.model.guidance.alos.lookahead_distance` treats as "no adaptation".
    """
    cf_max = 0.0
    cu_max = 0.0
    for i in range(n):
        s = s_start + (s_end - s_start) * i / (n - 1)
        pt = path_point(kind, prm, s)
        cf, cu, _ = frame_rates(pt[3], pt[4], pt[5], pt[6], pt[7], pt[8])
        cf_max = max(cf_max, abs(cf))
        cu_max = max(cu_max, abs(cu))
    return (cf_max if cf_max >= 1e-12 else 0.0), (cu_max if cu_max >= 1e-12 else 0.0)


def sample_path(path_type: str, params: dict, s_values) -> np.ndarray:
    """Points p(s) of a path (type name and resolved parameters) at the given s, as an (n, 3) array."""
    ptype = PATH_TYPES[path_type]
    prm = path_tuple(path_type, params)
    return np.array([path_point(ptype.code, prm, float(s))[:3] for s in s_values])
