"""The paper's figures (Figs 5-18) from stored trajectories: the only module that imports matplotlib.

Every function takes ``{method: trajectory DataFrame}`` for one case and returns a matplotlib Figure whose
lines are exactly the stored columns; :func:`draw_case` saves them under ``<out>/<case>/figures/``.
One colour and line style per method across every figure; the desired path, desired angles and true values
are black.
"""

from __future__ import annotations

import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from auvbench.io import atomic_write_bytes  # noqa: E402
from auvbench.paper import PAPER_LABELS, PAPER_METHODS, PAPER_NUMERALS  # noqa: E402

#: Okabe-Ito colours (distinguishable with colour-blindness), one style per paper method.
METHOD_STYLE = {
    "alos-bs": {"color": "#E69F00", "linestyle": "--", "linewidth": 1.3},
    "los-ndobs": {"color": "#56B4E9", "linestyle": "-.", "linewidth": 1.3},
    "ilos-ndobs": {"color": "#009E73", "linestyle": ":", "linewidth": 1.6},
    "ndo-absc": {"color": "#D55E00", "linestyle": "-", "linewidth": 1.4},
}
_OTHER_COLOURS = ("#0072B2", "#CC79A7", "#F0E442", "#7F7F7F", "#8C564B")
REFERENCE = {"color": "black", "linestyle": "-", "linewidth": 0.9, "alpha": 0.8}
FORMATS = ("png", "pdf", "svg")
PNG_DPI = 300  # print resolution

#: Output name -> (what it shows, the paper's figures for case 1 and case 2).
FIGURES = {
    "path-3d": ("3D path following", "5a", "13a"),
    "path-projections": ("x-y and x-z projections of the path", "5b-c", "13b-c"),
    "errors": ("errors x_e, y_e, z_e against time", "6", "14"),
    "heading": ("yaw psi against psi_d, per method", "7", "-"),
    "pitch": ("pitch theta against theta_d, per method", "8", "-"),
    "angle-estimates": ("ALOS estimates and ILOS equivalent angles against the true alpha, beta", "9", "17"),
    "velocities": ("velocities u, v, w", "10", "15"),
    "rates": ("angular rates q, r", "11", "16"),
    "disturbances": ("NDO estimates against the true disturbances", "12", "18"),
    "inputs": ("inputs X_tau, M_tau, N_tau (not in the paper)", "-", "-"),
}


def style(method: str) -> dict:
    """The line style of a method (paper methods fixed; others take the next free colour, solid)."""
    if method in METHOD_STYLE:
        return dict(METHOD_STYLE[method])
    colour = _OTHER_COLOURS[sum(map(ord, method)) % len(_OTHER_COLOURS)]
    return {"color": colour, "linestyle": "-", "linewidth": 1.2}


def label(method: str) -> str:
    return PAPER_LABELS.get(method, method)


def _ordered(trajs: dict) -> list[str]:
    return [m for m in PAPER_METHODS if m in trajs] + sorted(m for m in trajs if m not in PAPER_METHODS)


def _legend(fig, axes) -> None:
    """One legend for the figure, below the axes, so it never covers data."""
    handles, labels = [], []
    for ax in np.atleast_1d(axes).ravel():
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    fig.legend(handles, labels, loc="outside lower center", ncols=min(len(labels), 4), frameon=False, fontsize=8)


def _figure(nrows: int, ncols: int = 1, height: float = 2.1, width: float = 7.0):
    fig, axes = plt.subplots(
        nrows, ncols, figsize=(width, 0.9 + height * nrows), sharex=True, squeeze=False, layout="constrained"
    )
    return fig, axes


def _time_panels(trajs: dict, columns: list[tuple[str, str]], title: str, reference: dict | None = None):
    """One panel per (column, y label), one line per method, optional black reference columns."""
    fig, axes = _figure(len(columns))
    for ax, (col, ylabel) in zip(axes[:, 0], columns, strict=True):
        for m in _ordered(trajs):
            df = trajs[m]
            ax.plot(df["t"].to_numpy(), df[col].to_numpy(), label=label(m), **style(m))
        if reference and col in reference:
            ref_label, df = reference[col]
            ax.plot(df["t"].to_numpy(), df[ref_label].to_numpy(), label="true", **REFERENCE)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t (s)")
    fig.suptitle(title, fontsize=10)
    _legend(fig, axes)
    return fig


def fig_path_3d(trajs: dict, case: str, ctx: dict | None = None):
    """The desired path and every method's trajectory in 3D (Figs 5a, 13a); z is drawn down.

    ``ctx["desired"]`` is the desired path as (x, y, z) arrays (see :func:`auvbench.report.cases.desired_path`).
    """
    fig = plt.figure(figsize=(7.0, 5.6), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    if ctx and "desired" in ctx:
        ax.plot(*ctx["desired"], label="desired path", **REFERENCE)
    for m in _ordered(trajs):
        df = trajs[m]
        ax.plot(df["x"].to_numpy(), df["y"].to_numpy(), df["z"].to_numpy(), label=label(m), **style(m))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m, down)")
    ax.invert_zaxis()
    ax.set_title(f"{case}: 3D path following", fontsize=10)
    _legend(fig, ax)
    return fig


def fig_path_projections(trajs: dict, case: str, ctx: dict | None = None):
    """x-y and x-z projections (Figs 5b-c, 13b-c)."""
    fig, axes = plt.subplots(2, 1, figsize=(7.0, 6.0), layout="constrained")
    if ctx and "desired" in ctx:
        xd, yd, zd = ctx["desired"]
        axes[0].plot(xd, yd, label="desired path", **REFERENCE)
        axes[1].plot(xd, zd, label="desired path", **REFERENCE)
    for m in _ordered(trajs):
        df = trajs[m]
        axes[0].plot(df["x"].to_numpy(), df["y"].to_numpy(), label=label(m), **style(m))
        axes[1].plot(df["x"].to_numpy(), df["z"].to_numpy(), label=label(m), **style(m))
    axes[0].set_ylabel("y (m)")
    axes[1].set_ylabel("z (m, down)")
    axes[1].invert_yaxis()
    for ax in axes:
        ax.set_xlabel("x (m)")
        ax.grid(alpha=0.3)
    fig.suptitle(f"{case}: x-y and x-z projections", fontsize=10)
    _legend(fig, axes)
    return fig


def fig_errors(trajs: dict, case: str, ctx: dict | None = None):
    """Along-track, cross-track and vertical errors against time (Figs 6, 14)."""
    cols = [("x_e", "x_e (m)"), ("y_e", "y_e (m)"), ("z_e", "z_e (m)")]
    return _time_panels(trajs, cols, f"{case}: position errors in the path frame")


def _angle_pairs(trajs: dict, case: str, actual: str, desired: str, name: str):
    """Per method: the actual angle against the desired one (Figs 7, 8), in degrees."""
    methods = _ordered(trajs)
    fig, axes = _figure(len(methods), height=1.8)
    for ax, m in zip(axes[:, 0], methods, strict=True):
        df = trajs[m]
        ax.plot(df["t"].to_numpy(), np.degrees(df[desired].to_numpy()), label=f"desired ({desired})", **REFERENCE)
        ax.plot(df["t"].to_numpy(), np.degrees(df[actual].to_numpy()), label=label(m), **style(m))
        ax.set_ylabel(f"{name} (deg)")
        ax.set_title(label(m), fontsize=8, loc="left")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t (s)")
    fig.suptitle(f"{case}: {name} against its command {desired}", fontsize=10)
    _legend(fig, axes)
    return fig


def fig_heading(trajs: dict, case: str, ctx: dict | None = None):
    """Yaw against desired yaw per method (Fig. 7)."""
    return _angle_pairs(trajs, case, "psi", "psi_d", "yaw psi")


def fig_pitch(trajs: dict, case: str, ctx: dict | None = None):
    """Pitch against desired pitch per method (Fig. 8)."""
    return _angle_pairs(trajs, case, "theta", "theta_d", "pitch theta")


def ilos_equivalent_angles(df, sigma_y: float, sigma_z: float, delta: float):
    """The ILOS integral terms as angles (guidance.ilos.ilos_equivalent_angle): atan(sigma_z z_i / Delta)
    beside alpha_hat, atan(sigma_y y_i / Delta) beside beta_hat."""
    from auvbench.guidance.ilos import ilos_equivalent_angle

    a = np.array([ilos_equivalent_angle(float(v), sigma_z, delta) for v in df["z_i"].to_numpy()])
    b = np.array([ilos_equivalent_angle(float(v), sigma_y, delta) for v in df["y_i"].to_numpy()])
    return a, b


def fig_angle_estimates(trajs: dict, case: str, ctx: dict | None = None):
    """ALOS estimates and ILOS equivalent angles against the true angles of eq. (7) (Figs 9, 17).

    alpha_hat converges to -alpha with eqs (11) and (16) as printed (SPEC §3), so the reference drawn beside
    it is -alpha; beta_hat is drawn against beta. ``ctx["ilos"]`` maps an ILOS method to (sigma_y, sigma_z,
    Delta in m), read from its manifest.
    """
    ilos_params = (ctx or {}).get("ilos", {})
    fig, axes = _figure(2, height=2.4)
    ref = trajs[_ordered(trajs)[0]]
    axes[0, 0].plot(
        ref["t"].to_numpy(), -np.degrees(ref["alpha"].to_numpy()), label="true, -alpha / beta (eq 7)", **REFERENCE
    )
    axes[1, 0].plot(
        ref["t"].to_numpy(), np.degrees(ref["beta"].to_numpy()), label="true, -alpha / beta (eq 7)", **REFERENCE
    )
    for m in _ordered(trajs):
        df = trajs[m]
        t = df["t"].to_numpy()
        if m in ilos_params:
            a_eq, b_eq = ilos_equivalent_angles(df, *ilos_params[m])
            axes[0, 0].plot(t, np.degrees(a_eq), label=f"{label(m)} (atan(sigma e_i / Delta))", **style(m))
            axes[1, 0].plot(t, np.degrees(b_eq), label=f"{label(m)} (atan(sigma e_i / Delta))", **style(m))
        elif np.any(df["alpha_hat"].to_numpy() != 0.0) or np.any(df["beta_hat"].to_numpy() != 0.0):
            axes[0, 0].plot(t, np.degrees(df["alpha_hat"].to_numpy()), label=label(m), **style(m))
            axes[1, 0].plot(t, np.degrees(df["beta_hat"].to_numpy()), label=label(m), **style(m))
    axes[0, 0].set_ylabel("alpha_hat vs -alpha (deg)")
    axes[1, 0].set_ylabel("beta_hat vs beta (deg)")
    axes[0, 0].set_title(
        "alpha_hat converges to -alpha of eq 7: the paper's sign slip (SPEC §3)", fontsize=8, loc="left"
    )
    for ax in axes[:, 0]:
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t (s)")
    fig.suptitle(f"{case}: angle-of-attack and crab-angle estimates", fontsize=10)
    _legend(fig, axes)
    return fig


def fig_velocities(trajs: dict, case: str, ctx: dict | None = None):
    """Surge, sway and heave velocities relative to the water (Figs 10, 15)."""
    cols = [("u_r", "u_r (m/s)"), ("v_r", "v_r (m/s)"), ("w_r", "w_r (m/s)")]
    return _time_panels(trajs, cols, f"{case}: linear velocities (relative to the water)")


def fig_rates(trajs: dict, case: str, ctx: dict | None = None):
    """Pitch and yaw rates (Figs 11, 16)."""
    return _time_panels(trajs, [("q", "q (rad/s)"), ("r", "r (rad/s)")], f"{case}: angular velocities")


def fig_disturbances(trajs: dict, case: str, ctx: dict | None = None):
    """The NDO's estimates against the true disturbances (Figs 12, 18); methods without an observer are left out."""
    observed = {m: df for m, df in trajs.items() if np.any(df["tau_hat_u"].to_numpy() != 0.0)}
    shown = observed or trajs
    ref_df = shown[_ordered(shown)[0]]
    reference = {f"tau_hat_{c}": (f"tau_{c}", ref_df) for c in "uqr"}
    cols = [("tau_hat_u", "tau_du (m/s^2)"), ("tau_hat_q", "tau_dq (rad/s^2)"), ("tau_hat_r", "tau_dr (rad/s^2)")]
    return _time_panels(shown, cols, f"{case}: disturbance estimates (NDO) and true disturbances", reference)


def fig_inputs(trajs: dict, case: str, ctx: dict | None = None):
    """Control inputs per method (not in the paper)."""
    cols = [("X_tau", "X_tau (N)"), ("M_tau", "M_tau (N m)"), ("N_tau", "N_tau (N m)")]
    return _time_panels(trajs, cols, f"{case}: control inputs")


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


def save(fig, path_stem: Path, formats) -> list[Path]:
    """Save a figure as each format (PNG at print resolution), atomically; returns the files."""
    written = []
    for fmt in formats:
        buf = io.BytesIO()
        fig.savefig(buf, format=fmt, dpi=PNG_DPI if fmt == "png" else None)
        path = path_stem.with_name(f"{path_stem.name}.{fmt}")
        atomic_write_bytes(path, buf.getvalue())
        written.append(path)
    return written


def draw_case(trajs: dict, case: str, folder: Path, formats=("png",), ctx: dict | None = None) -> list[Path]:
    """Every figure of one case into folder; figures are closed once saved."""
    written = []
    for name, draw in DRAW.items():
        fig = draw(trajs, case, ctx)
        try:
            written += save(fig, folder / name, formats)
        finally:
            plt.close(fig)
    return written


# ------------------------------------------------------------------------------------ Monte Carlo figures

METRIC_LABELS = {
    "x_e_mae": "x_e MAE (m)",
    "x_e_rmse": "x_e RMSE (m)",
    "y_e_mae": "y_e MAE (m)",
    "y_e_rmse": "y_e RMSE (m)",
    "z_e_mae": "z_e MAE (m)",
    "z_e_rmse": "z_e RMSE (m)",
    "peak_X": "peak |X_tau| (N)",
    "peak_M": "peak |M_tau| (N m)",
    "peak_N": "peak |N_tau| (N m)",
}


def _grid(n: int, ncols: int = 3, size=(3.0, 2.5)):
    nrows = -(-n // ncols)
    fig, axes = plt.subplots(
        nrows, ncols, figsize=(size[0] * ncols, 0.8 + size[1] * nrows), squeeze=False, layout="constrained"
    )
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    return fig, axes.ravel()[:n]


def fig_mc_boxes(df, metrics, methods, title: str):
    """Box plots of each metric, one box per method, over the runs that did not fail."""
    fig, axes = _grid(len(metrics))
    for ax, metric in zip(axes, metrics, strict=True):
        data = [df[(df["method"] == m) & ~df["diverged"].astype(bool)][metric].to_numpy() for m in methods]
        boxes = ax.boxplot(
            data, patch_artist=True, showfliers=True, widths=0.6, flierprops={"markersize": 2, "alpha": 0.5}
        )
        for patch, m in zip(boxes["boxes"], methods, strict=True):
            patch.set_facecolor(style(m)["color"])
            patch.set_alpha(0.6)
        ax.set_xticks(range(1, len(methods) + 1), [PAPER_NUMERALS.get(m, m) for m in methods])
        ax.set_ylabel(METRIC_LABELS.get(metric, metric))
        ax.grid(alpha=0.3, axis="y")
    fig.suptitle(title, fontsize=10)
    return fig


def fig_mc_ecdf(df, metrics, methods, title: str):
    """Empirical CDFs of each metric, one line per method (failed runs count as +inf, so a curve that
    stops below 1 shows the failure rate)."""
    fig, axes = _grid(len(metrics))
    for ax, metric in zip(axes, metrics, strict=True):
        for m in methods:
            g = df[df["method"] == m]
            v = np.where(g["diverged"].astype(bool), np.inf, g[metric].to_numpy(dtype=float))
            v = np.sort(v)
            y = np.arange(1, v.size + 1) / v.size
            finite = np.isfinite(v)
            ax.step(v[finite], y[finite], where="post", label=label(m), **style(m))
        ax.set_xlabel(METRIC_LABELS.get(metric, metric))
        ax.set_ylabel("fraction of runs")
        ax.set_ylim(0, 1.02)
        ax.grid(alpha=0.3)
    fig.suptitle(title, fontsize=10)
    _legend(fig, axes)
    return fig


def fig_sweep(df, metrics, methods, param: str, title: str, band: bool):
    """Each metric against a swept parameter: the median over the runs per method, and where the study
    draws random conditions, a band from the 10th to the 90th percentile."""
    fig, axes = _grid(len(metrics))
    for ax, metric in zip(axes, metrics, strict=True):
        for m in methods:
            g = df[(df["method"] == m) & ~df["diverged"].astype(bool)].groupby(param)[metric]
            x = np.array(sorted(g.groups))
            ax.plot(x, g.median().reindex(x).to_numpy(), marker="o", markersize=3, label=label(m), **style(m))
            if band:
                lo, hi = g.quantile(0.1).reindex(x).to_numpy(), g.quantile(0.9).reindex(x).to_numpy()
                ax.fill_between(x, lo, hi, color=style(m)["color"], alpha=0.15, linewidth=0)
        ax.set_xlabel(param)
        ax.set_ylabel(METRIC_LABELS.get(metric, metric))
        ax.grid(alpha=0.3)
    fig.suptitle(title, fontsize=10)
    _legend(fig, axes)
    return fig
