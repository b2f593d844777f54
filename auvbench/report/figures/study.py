"""Figures of studies: box plots and ECDFs of a Monte Carlo study, metrics against a swept parameter."""

from __future__ import annotations

import numpy as np

from auvbench.config.labels import short_label
from auvbench.report.figures.style import label, legend, plt, styles

METRIC_LABELS = {
    "x_e_mae": r"$x_e$ MAE (m)",
    "x_e_rmse": r"$x_e$ RMSE (m)",
    "y_e_mae": r"$y_e$ MAE (m)",
    "y_e_rmse": r"$y_e$ RMSE (m)",
    "z_e_mae": r"$z_e$ MAE (m)",
    "z_e_rmse": r"$z_e$ RMSE (m)",
    "peak_X": r"peak $|X_\tau|$ (N)",
    "peak_M": r"peak $|M_\tau|$ (N m)",
    "peak_N": r"peak $|N_\tau|$ (N m)",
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
    """Box plots of each metric, one box per method, over the runs that did not fail (black medians); under
    each box how many of its runs that is, and in the slot of a method that failed every run, "all failed"."""
    st = styles(methods)
    fig, axes = _grid(len(metrics))
    ok = ~df["diverged"].astype(bool)
    runs = [int((df["method"] == m).sum()) for m in methods]
    names = [short_label(m) for m in methods]
    turn = sum(len(n) for n in names) > 40  # long names: slanted, so that they do not run into each other
    for ax, metric in zip(axes, metrics, strict=True):
        data = [df[(df["method"] == m) & ok][metric].to_numpy() for m in methods]
        boxes = ax.boxplot(
            data,
            patch_artist=True,
            showfliers=True,
            widths=0.6,
            flierprops={"markersize": 2, "alpha": 0.5},
            medianprops={"color": "black", "linewidth": 1.5, "gid": "median"},
        )
        for patch, m in zip(boxes["boxes"], methods, strict=True):
            patch.set_facecolor(st[m]["color"])
            patch.set_alpha(0.55)
        for i, d in enumerate(data):
            if d.size == 0:
                ax.text(i + 1, 0.5, "all failed", transform=ax.get_xaxis_transform(), rotation=90, ha="center",
                        va="center", fontsize=7, color="#b00020")  # fmt: skip
        sep = "  " if turn else "\n"  # slanted labels on one line each, so that neighbours do not overlap
        ticks = [f"{n}{sep}{d.size}/{r}" for n, d, r in zip(names, data, runs, strict=True)]
        ax.set_xticks(range(1, len(methods) + 1), ticks, fontsize=7, rotation=40 if turn else 0,
                      ha="right" if turn else "center", rotation_mode="anchor")  # fmt: skip
        ax.set_ylabel(METRIC_LABELS.get(metric, metric))
        ax.grid(alpha=0.3, axis="y")
    fig.suptitle(title + "; under each box: its runs that did not fail", fontsize=10)
    return fig


def fig_mc_ecdf(df, metrics, methods, title: str):
    """Empirical CDFs of each metric, one line per method (failed runs count as +inf, so a curve that
    stops below 1 shows the failure rate)."""
    st = styles(methods)
    fig, axes = _grid(len(metrics))
    for ax, metric in zip(axes, metrics, strict=True):
        for m in methods:
            g = df[df["method"] == m]
            v = np.sort(np.where(g["diverged"].astype(bool), np.inf, g[metric].to_numpy(dtype=float)))
            y = np.arange(1, v.size + 1) / v.size
            finite = np.isfinite(v)
            ax.step(v[finite], y[finite], where="post", label=label(m), **st[m])
        ax.set_xlabel(METRIC_LABELS.get(metric, metric))
        ax.set_ylabel("fraction of runs")
        ax.set_ylim(0, 1.02)
        ax.grid(alpha=0.3)
    fig.suptitle(title, fontsize=10)
    legend(fig, axes)
    return fig


def fig_sweep(df, metrics, methods, param: str, title: str, band: bool):
    """Each metric against a swept parameter: the median over the runs per method (failed runs left out), and
    where the study draws random conditions, a band from the 10th to the 90th percentile; a method that failed
    every run is named so in the legend (it has no line)."""
    st = styles(methods)
    fig, axes = _grid(len(metrics))
    ok = ~df["diverged"].astype(bool)
    failed_all = {m for m in methods if not (ok & (df["method"] == m)).any()}  # drawn as nothing: say so
    for ax, metric in zip(axes, metrics, strict=True):
        for m in methods:
            g = df[(df["method"] == m) & ok].groupby(param)[metric]
            x = np.array(sorted(g.groups))
            name = label(m) + (" (failed every run)" if m in failed_all else "")
            ax.plot(x, g.median().reindex(x).to_numpy(), marker="o", markersize=3, label=name, **st[m])
            if band:
                lo, hi = g.quantile(0.1).reindex(x).to_numpy(), g.quantile(0.9).reindex(x).to_numpy()
                ax.fill_between(x, lo, hi, color=st[m]["color"], alpha=0.15, linewidth=0)
        ax.set_xlabel(param)
        ax.set_ylabel(METRIC_LABELS.get(metric, metric))
        ax.grid(alpha=0.3)
    fig.suptitle(title, fontsize=10)
    legend(fig, axes)
    return fig
