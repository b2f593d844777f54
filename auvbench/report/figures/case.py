"""The paper's figures (Figs 5-18) of one case, from stored trajectories.

Every function takes ``{method: trajectory DataFrame}`` and a context (the desired path, ILOS gains, the
vehicle's actuator limits, the schedule switch times; see report.cases.figure_context) and returns a
Figure whose lines are the stored columns. Time figures of runs longer than 3 x T_START draw the start-up
(t <= T_START) in a narrow left panel with its full range, and the rest in a wide right panel on a range
that shows the steady behaviour; switch times are marked; panels that are compared share their y-range.
"""

from __future__ import annotations

import numpy as np

from auvbench.report.figures.style import (
    LIMIT,
    REFERENCE,
    SWITCH,
    T_START,
    WAYPOINT,
    label,
    legend,
    ordered,
    plt,
    styles,
    wrapped_deg,
)

#: y labels (mathtext, with units) of the stored columns the figures draw.
LABELS = {
    "x_e": r"$x_e$ (m)",
    "y_e": r"$y_e$ (m)",
    "z_e": r"$z_e$ (m)",
    "u_r": r"$u_r$ (m/s)",
    "v_r": r"$v_r$ (m/s)",
    "w_r": r"$w_r$ (m/s)",
    "q": r"$q$ (rad/s)",
    "r": r"$r$ (rad/s)",
    "X_tau": r"$X_\tau$ (N)",
    "M_tau": r"$M_\tau$ (N m)",
    "N_tau": r"$N_\tau$ (N m)",
    "n_prop": r"$n$ (rpm)",
    "delta_s": r"$\delta_s$ (rad)",
    "delta_r": r"$\delta_r$ (rad)",
    "tau_hat_u": r"$\hat\tau_{du}$ (m/s$^2$)",
    "tau_hat_q": r"$\hat\tau_{dq}$ (rad/s$^2$)",
    "tau_hat_r": r"$\hat\tau_{dr}$ (rad/s$^2$)",
}


def _split(trajs) -> bool:
    return max(float(df["t"].iloc[-1]) for df in trajs.values()) > 3.0 * T_START


def _rows(n: int, split: bool, height: float = 1.75):
    """n rows of time axes: (start-up panel or None, main panel) per row."""
    if not split:
        fig, axes = plt.subplots(
            n, 1, figsize=(7.2, 0.9 + height * n), squeeze=False, sharex=True, layout="constrained"
        )
        return fig, [(None, a) for a in axes[:, 0]]
    fig, axes = plt.subplots(
        n,
        2,
        figsize=(7.2, 0.9 + height * n),
        squeeze=False,
        sharex="col",
        layout="constrained",
        gridspec_kw={"width_ratios": [1, 3]},
    )
    return fig, [(a, b) for a, b in axes]


def _draw(pair, t, y, **kw) -> None:
    """One series on a row: its start-up on the left panel (if any), everything from T_START on the right."""
    start, main = pair
    if start is None:
        main.plot(t, y, **kw)
        return
    early, late = t <= T_START, t >= T_START
    start.plot(t[early], y[early], **{**kw, "label": "_" + str(kw.get("label", ""))})
    main.plot(t[late], y[late], **kw)


def _finish(fig, rows, ylabels, title, ctx, more_axes=()) -> None:
    switches = [s for s in (ctx or {}).get("switches", ()) if s > 0.0]
    for (start, main), ylabel in zip(rows, ylabels, strict=True):
        for ax in (start, main):
            if ax is None:
                continue
            ax.grid(alpha=0.3)
            for i, s in enumerate(switches):
                lo, hi = ax.get_xlim()
                if lo <= s <= hi:
                    ax.axvline(s, label="schedule switch" if i == 0 else "_switch", **SWITCH)
        if start is not None:
            start.set_ylabel(ylabel)
            start.set_xlim(0.0, T_START)
            ends = [ln.get_xdata()[-1] for ln in main.get_lines() if len(ln.get_xdata()) and ln.get_label()[:1] != "_"]
            if ends:
                main.set_xlim(T_START, max(ends))
        else:
            main.set_ylabel(ylabel)
    last = rows[-1]
    last[1].set_xlabel("t (s)")
    if last[0] is not None:
        last[0].set_xlabel("t (s), start-up")
        rows[0][0].set_title(f"t < {T_START:g} s", fontsize=8, loc="left")
        rows[0][1].set_title(f"t ≥ {T_START:g} s", fontsize=8, loc="left")
    fig.suptitle(title, fontsize=10)
    legend(fig, [*more_axes, *(a for pair in rows for a in pair if a is not None)])


def _time_figure(trajs, columns, title, ctx, reference=None, limits=None):
    """One row per stored column, one line per method; optional black reference columns and limits."""
    st = styles(trajs)
    fig, rows = _rows(len(columns), _split(trajs))
    for pair, col in zip(rows, columns, strict=True):
        for m in st:
            df = trajs[m]
            if col in BANDED:
                _draw_banded(pair, df["t"].to_numpy(), df[col].to_numpy(), label=label(m), **st[m])
            else:
                _draw(pair, df["t"].to_numpy(), df[col].to_numpy(), label=label(m), **st[m])
        if reference and col in reference:
            ref_col, df = reference[col]
            _draw(pair, df["t"].to_numpy(), df[ref_col].to_numpy(), label="true", **REFERENCE)
        limit = (limits or {}).get(col)
        if limit is not None:
            for ax in pair:
                if ax is not None:
                    ax.axhline(limit, label="actuator limit", **LIMIT)
                    if col in ONE_SIDED:  # a propeller that does not reverse: no negative half to show
                        ax.set_ylim(bottom=min(0.0, ax.get_ylim()[0]))
                    else:
                        ax.axhline(-limit, label="_limit", **LIMIT)
    if any(c in BANDED for c in columns):
        title += f" (fins after {T_START:g} s: {BAND_S:g}-s means, the band their range)"
    _finish(fig, rows, [LABELS.get(c, c) for c in columns], title, ctx)
    return fig


#: Inputs that switch at the control rate and fill a 300-s panel solid: drawn after the start-up as
#: BAND_S-long means with the range of each window as a band.
BANDED = ("delta_s", "delta_r")
ONE_SIDED = ("n_prop",)
BAND_S = 2.0


def _draw_banded(pair, t, y, **kw) -> None:
    """A fast-switching input: the start-up as it is (left panel), then BAND_S-s window means as the line and
    each window's min-max as a light band (right panel)."""
    start, main = pair
    if start is not None:
        early = t <= T_START
        start.plot(t[early], y[early], **{**kw, "label": "_" + str(kw.get("label", ""))})
    late = t >= T_START if start is not None else np.ones(t.size, bool)
    tl, yl = t[late], y[late]
    if tl.size == 0:
        return
    n = max(1, int((tl[-1] - tl[0]) // BAND_S))  # whole windows; the last one takes the remainder
    k = np.minimum(np.floor((tl - tl[0]) / BAND_S).astype(int), n - 1)
    counts = np.maximum(np.bincount(k, minlength=n), 1)
    mean = np.bincount(k, weights=yl, minlength=n) / counts
    lo, hi = np.full(n, np.inf), np.full(n, -np.inf)
    np.minimum.at(lo, k, yl)
    np.maximum.at(hi, k, yl)
    centre = np.bincount(k, weights=tl, minlength=n) / counts
    main.plot(centre, mean, **kw)
    main.fill_between(centre, lo, hi, color=kw.get("color"), alpha=0.15, linewidth=0)


def _waypoints(ctx: dict | None):
    """The path's waypoints as an (n, 3) array, or None for a path given by a formula."""
    points = (ctx or {}).get("waypoints")
    return None if not points else np.asarray(points, dtype=float)


def fig_path_3d(trajs: dict, case: str, ctx: dict | None = None):
    """The desired path and every method's trajectory in 3D (Figs 5a, 13a); z is drawn down."""
    st = styles(trajs)
    fig = plt.figure(figsize=(7.0, 5.6), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    if ctx and "desired" in ctx:
        ax.plot(*ctx["desired"], label="desired path", **REFERENCE)
    wpt = _waypoints(ctx)
    if wpt is not None:
        ax.scatter(wpt[:, 0], wpt[:, 1], wpt[:, 2], label="waypoints", **WAYPOINT)
    for m in st:
        df = trajs[m]
        ax.plot(df["x"].to_numpy(), df["y"].to_numpy(), df["z"].to_numpy(), label=label(m), **st[m])
    ax.set_xlabel("$x$ (m)")
    ax.set_ylabel("$y$ (m)")
    ax.set_zlabel("$z$ (m, down)")
    ax.invert_zaxis()
    ax.set_title(f"{case}: 3D path following", fontsize=10)
    legend(fig, ax)
    return fig


def fig_path_projections(trajs: dict, case: str, ctx: dict | None = None):
    """x-y and x-z projections (Figs 5b-c, 13b-c), each beside its error along the path (magnified: the
    cross-track and vertical errors against the path parameter s, where decimetres are visible)."""
    st = styles(trajs)
    fig, axes = plt.subplots(2, 2, figsize=(7.6, 6.0), layout="constrained", gridspec_kw={"width_ratios": [3, 2]})
    if ctx and "desired" in ctx:
        xd, yd, zd = ctx["desired"]
        axes[0, 0].plot(xd, yd, label="desired path", **REFERENCE)
        axes[1, 0].plot(xd, zd, label="desired path", **REFERENCE)
    wpt = _waypoints(ctx)
    if wpt is not None:
        axes[0, 0].scatter(wpt[:, 0], wpt[:, 1], label="waypoints", **WAYPOINT)
        axes[1, 0].scatter(wpt[:, 0], wpt[:, 2], label="_waypoints", **WAYPOINT)
    for m in st:
        df = trajs[m]
        axes[0, 0].plot(df["x"].to_numpy(), df["y"].to_numpy(), label=label(m), **st[m])
        axes[1, 0].plot(df["x"].to_numpy(), df["z"].to_numpy(), label=label(m), **st[m])
        axes[0, 1].plot(df["s"].to_numpy(), df["y_e"].to_numpy(), label=label(m), **st[m])
        axes[1, 1].plot(df["s"].to_numpy(), df["z_e"].to_numpy(), label=label(m), **st[m])
    axes[0, 0].set_ylabel("$y$ (m)")
    axes[1, 0].set_ylabel("$z$ (m, down)")
    axes[1, 0].invert_yaxis()
    axes[0, 1].set_ylabel(r"$y_e$ (m)")
    axes[1, 1].set_ylabel(r"$z_e$ (m)")
    for ax in axes[:, 0]:
        ax.set_xlabel("$x$ (m)")
    for ax in axes[:, 1]:
        ax.set_xlabel("path parameter $s$")
        ax.axhline(0.0, **{**REFERENCE, "linewidth": 0.6})
        ax.set_title("error along the path (magnified)", fontsize=8, loc="left")
    for ax in axes.ravel():
        ax.grid(alpha=0.3)
    fig.suptitle(f"{case}: x-y and x-z projections", fontsize=10)
    legend(fig, axes)
    return fig


def fig_errors(trajs: dict, case: str, ctx: dict | None = None):
    """Along-track, cross-track and vertical errors against time (Figs 6, 14)."""
    return _time_figure(trajs, ["x_e", "y_e", "z_e"], f"{case}: position errors in the path frame", ctx)


def _angle_figure(trajs, case, actual, desired, symbol, name, ctx):
    """Per method the angle against its command (one shared y-range), then every method's error (Figs 7, 8)."""
    st = styles(trajs)
    methods = list(st)
    n = len(methods)
    fig = plt.figure(figsize=(7.2, 1.0 + 1.45 * (n + 1.3)), layout="constrained")
    grid = fig.add_gridspec(n + 1, 2, width_ratios=[1, 3], height_ratios=[1.0] * n + [1.3])
    first = fig.add_subplot(grid[0, :])
    tops = [first] + [fig.add_subplot(grid[i, :], sharex=first, sharey=first) for i in range(1, n)]
    for ax, m in zip(tops, methods, strict=True):
        df = trajs[m]
        t = df["t"].to_numpy()
        ax.plot(t, np.degrees(df[actual].to_numpy()), label=label(m), **st[m])
        command = {**REFERENCE, "linestyle": (0, (3, 2)), "zorder": 3}  # on top: the command stays visible
        ax.plot(t, np.degrees(df[desired].to_numpy()), label=f"command ${symbol}_d$", **command)
        ax.set_ylabel(f"${symbol}$ (deg)")
        ax.set_title(label(m), fontsize=8, loc="left")
        ax.grid(alpha=0.3)
    split = _split(trajs)
    pair = (fig.add_subplot(grid[n, 0]), fig.add_subplot(grid[n, 1])) if split else (None, fig.add_subplot(grid[n, :]))
    for m in methods:
        df = trajs[m]
        err = wrapped_deg(df[actual].to_numpy() - df[desired].to_numpy())
        _draw(pair, df["t"].to_numpy(), err, label=label(m), **st[m])
    rows = [pair]
    title = f"{case}: {name} ${symbol}$ against its command"
    _finish(fig, rows, [f"${symbol} - {symbol}_d$ (deg)"], title, ctx, more_axes=tops)
    for ax in tops:
        for s in [s for s in (ctx or {}).get("switches", ()) if s > 0.0]:
            ax.axvline(s, label="_switch", **SWITCH)
    return fig


def fig_heading(trajs: dict, case: str, ctx: dict | None = None):
    """Yaw against desired yaw per method, and the yaw error (Fig. 7)."""
    return _angle_figure(trajs, case, "psi", "psi_d", r"\psi", "yaw", ctx)


def fig_pitch(trajs: dict, case: str, ctx: dict | None = None):
    """Pitch against desired pitch per method, and the pitch error (Fig. 8)."""
    return _angle_figure(trajs, case, "theta", "theta_d", r"\theta", "pitch", ctx)


def ilos_equivalent_angles(df, sigma_y: float, sigma_z: float, delta: float):
    """The ILOS integral terms as angles (guidance.ilos.ilos_equivalent_angle): atan(sigma_z z_i / Delta)
    beside alpha_hat, atan(sigma_y y_i / Delta) beside beta_hat."""
    from auvbench.model.guidance.ilos import ilos_equivalent_angle

    a = np.array([ilos_equivalent_angle(float(v), sigma_z, delta) for v in df["z_i"].to_numpy()])
    b = np.array([ilos_equivalent_angle(float(v), sigma_y, delta) for v in df["y_i"].to_numpy()])
    return a, b


def fig_angle_estimates(trajs: dict, case: str, ctx: dict | None = None):
    """ALOS estimates and ILOS equivalent angles against the true angles of eq. (7) (Figs 9, 17).

    alpha_hat converges to -alpha with eqs (11) and (16) as printed (the paper's sign slip), so the
    reference drawn beside it is -alpha; beta_hat is drawn against beta. ``ctx["ilos"]`` maps an ILOS method
    to (sigma_y, sigma_z, Delta in m), read from its manifest.
    """
    ilos_params = (ctx or {}).get("ilos", {})
    st = styles(trajs)
    fig, rows = _rows(2, _split(trajs), height=2.2)
    ref = trajs[next(iter(st))]
    t_ref = ref["t"].to_numpy()
    truth = r"true $-\alpha$ / $\beta$ (eq. 7)"
    _draw(rows[0], t_ref, -np.degrees(ref["alpha"].to_numpy()), label=truth, **REFERENCE)
    _draw(rows[1], t_ref, np.degrees(ref["beta"].to_numpy()), label=truth, **REFERENCE)
    for m in st:
        df = trajs[m]
        t = df["t"].to_numpy()
        if m in ilos_params:
            a_eq, b_eq = ilos_equivalent_angles(df, *ilos_params[m])
            name = f"{label(m)} " + r"($\arctan(\sigma e_i/\Delta)$)"
            _draw(rows[0], t, np.degrees(a_eq), label=name, **st[m])
            _draw(rows[1], t, np.degrees(b_eq), label=name, **st[m])
        elif np.any(df["alpha_hat"].to_numpy() != 0.0) or np.any(df["beta_hat"].to_numpy() != 0.0):
            _draw(rows[0], t, np.degrees(df["alpha_hat"].to_numpy()), label=label(m), **st[m])
            _draw(rows[1], t, np.degrees(df["beta_hat"].to_numpy()), label=label(m), **st[m])
    title = (f"{case}: angle-of-attack and crab-angle estimates\n"
             r"($\hat\alpha$ converges to $-\alpha$ of eq. 7: the paper's sign slip)")  # fmt: skip
    _finish(fig, rows, [r"$\hat\alpha$ vs $-\alpha$ (deg)", r"$\hat\beta$ vs $\beta$ (deg)"], title, ctx)
    return fig


def fig_velocities(trajs: dict, case: str, ctx: dict | None = None):
    """Surge, sway and heave velocities relative to the water (Figs 10, 15)."""
    return _time_figure(trajs, ["u_r", "v_r", "w_r"], f"{case}: linear velocities (relative to the water)", ctx)


def fig_rates(trajs: dict, case: str, ctx: dict | None = None):
    """Pitch and yaw rates (Figs 11, 16)."""
    return _time_figure(trajs, ["q", "r"], f"{case}: angular velocities", ctx)


def fig_disturbances(trajs: dict, case: str, ctx: dict | None = None):
    """The NDO's estimates against the true disturbances (Figs 12, 18), then the estimation errors
    tau_hat - tau; methods without an observer are left out."""
    observed = {m: df for m, df in trajs.items() if np.any(df["tau_hat_u"].to_numpy() != 0.0)}
    shown = observed or trajs
    st = styles(shown)
    fig, rows = _rows(6, _split(shown), height=1.45)
    ref = shown[next(iter(st))]
    for i, c in enumerate("uqr"):
        _draw(rows[i], ref["t"].to_numpy(), ref[f"tau_{c}"].to_numpy(), label="true", **REFERENCE)
        for m in st:
            df = shown[m]
            t = df["t"].to_numpy()
            _draw(rows[i], t, df[f"tau_hat_{c}"].to_numpy(), label=label(m), **st[m])
            _draw(rows[3 + i], t, df[f"tau_hat_{c}"].to_numpy() - df[f"tau_{c}"].to_numpy(), label=label(m), **st[m])
    names = [("u", "m/s$^2$"), ("q", "rad/s$^2$"), ("r", "rad/s$^2$")]
    ylabels = [LABELS[f"tau_hat_{c}"] for c, _ in names]
    ylabels += [rf"$\hat\tau_{{d{c}}}-\tau_{{d{c}}}$ ({u})" for c, u in names]
    _finish(fig, rows, ylabels, f"{case}: disturbance estimates (NDO) against the truth, and their errors", ctx)
    return fig


def fig_inputs(trajs: dict, case: str, ctx: dict | None = None):
    """Control inputs per method, with the vehicle's actuator limits (not in the paper): the forces and
    moments with ideal actuators; the propeller rpm and fin deflections the plant got, with a fin vehicle."""
    ctx = ctx or {}
    if ctx.get("fins"):
        cols = ["n_prop", "delta_s", "delta_r"]
        return _time_figure(trajs, cols, f"{case}: propeller and fins (applied)", ctx, limits=ctx["fins"])
    lim = {f"{k}_tau": v for k, v in (ctx.get("limits") or {}).items()}
    return _time_figure(trajs, ["X_tau", "M_tau", "N_tau"], f"{case}: control inputs", ctx, limits=lim)


#: Output name -> (what it shows, the paper's figures for case 1 and case 2).
FIGURES = {
    "path-3d": ("3D path following", "5a", "13a"),
    "path-projections": ("x-y and x-z projections of the path, with the errors along it", "5b-c", "13b-c"),
    "errors": ("errors x_e, y_e, z_e against time", "6", "14"),
    "heading": ("yaw ψ against its command ψ_d per method, and ψ − ψ_d", "7", "-"),
    "pitch": ("pitch θ against its command θ_d per method, and θ − θ_d", "8", "-"),
    "angle-estimates": ("ALOS estimates α̂, β̂ and ILOS equivalent angles against the true −α, β", "9", "17"),
    "velocities": ("velocities u_r, v_r, w_r", "10", "15"),
    "rates": ("angular rates q, r", "11", "16"),
    "disturbances": ("NDO estimates τ̂ against the true disturbances, and τ̂ − τ", "12", "18"),
    "inputs": ("inputs X_τ, M_τ, N_τ (with fins: rpm, δ_s, δ_r) and their limits (not in the paper)", "-", "-"),
}

DRAW = {
    "path-3d": fig_path_3d,
    "path-projections": fig_path_projections,
    "errors": fig_errors,
    "heading": fig_heading,
    "pitch": fig_pitch,
    "angle-estimates": fig_angle_estimates,
    "velocities": fig_velocities,
    "rates": fig_rates,
    "disturbances": fig_disturbances,
    "inputs": fig_inputs,
}


def order(trajs: dict) -> list[str]:
    return ordered(trajs)
