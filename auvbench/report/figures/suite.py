"""Figures of a suite's scoreboard: aggregate scores, score distributions, performance profiles, fixed-target
ECDFs per family, the probability-of-improvement matrix. Each draws from scoreboard.json's data only (so
`auvbench report` can redraw them)."""

from __future__ import annotations

import numpy as np

from auvbench.config.labels import short_label
from auvbench.report.figures.study import _grid
from auvbench.report.figures.style import label, legend, plt, styles


def fig_profiles(board):
    """Performance profiles (Dolan-More) of the path error over every paired draw of the common families."""
    methods = board["methods"]
    st = styles(methods)
    fig, ax = plt.subplots(figsize=(6.0, 3.8), layout="constrained")
    taus = np.asarray(board["profiles"]["taus"], dtype=float)
    for m in methods:
        curve = np.asarray([np.nan if v is None else v for v in board["profiles"]["curves"][m]], dtype=float)
        ax.step(taus, curve, where="post", label=label(m), **st[m])
    ax.set_xlabel(r"$\tau$: path error within $\tau$ times the best method's on the same draw")
    ax.set_ylabel("fraction of draws")
    ax.set_xscale("log")
    ax.set_xticks([1, 2, 3, 5, 10], ["1", "2", "3", "5", "10"])
    ax.set_ylim(0, 1.02)
    ax.grid(alpha=0.3, which="both")
    n = len(board["common_families"])
    ax.set_title(f"{board['suite']}: performance profiles over {n} families (failed: never within)", fontsize=9)
    legend(fig, [ax])
    return fig


def fig_score_distributions(board):
    """rliable's score distributions: per method, the fraction of the runs of the common families whose
    normalised score exceeds tau, with its 95 % stratified-bootstrap band (a failed run scores -1, so it is
    never above any tau > -1)."""
    methods = board["methods"]
    st = styles(methods)
    dist = board["score_distributions"]
    taus = np.asarray(dist["taus"], dtype=float)
    fig, ax = plt.subplots(figsize=(6.0, 3.8), layout="constrained")

    def arr(values):
        return np.asarray([np.nan if v is None else v for v in values], dtype=float)

    for m in methods:
        c = dist["curves"][m]
        ax.fill_between(taus, arr(c["low"]), arr(c["high"]), step="post", color=st[m]["color"], alpha=0.2, lw=0)
        ax.step(taus, arr(c["fraction"]), where="post", label=label(m), **st[m])
    ax.set_xlabel(r"$\tau$: normalised score (1: no error, 0: the worst baseline's mean error, -1: failed)")
    ax.set_ylabel(r"fraction of runs with score > $\tau$")
    ax.set_xlim(taus[0], taus[-1])
    ax.set_ylim(0, 1.02)
    ax.grid(alpha=0.3)
    n = len(board["common_families"])
    ax.set_title(f"{board['suite']}: score distributions over {n} families, 95 % bands", fontsize=9)
    legend(fig, [ax])
    return fig


def fig_target_ecdf(board):
    """Per family: the fraction of (run, target) pairs whose run is within the target for good by time t
    (targets |y_e|, |z_e| <= 0.5, 0.2, 0.1 m; COCO-style runtime ECDFs; an entry too close to the end is
    censored, auvbench.studies.scoreboard.DWELL_S), and first, when every family runs as long, their mean
    (each family weighing the same) on a log time axis."""
    families = board["families"]
    methods = board["methods"]
    st = styles(methods)
    pooled = len({f["duration"] for f in families}) == 1 and len(families) > 1
    fig, axes = _grid(len(families) + pooled)
    if pooled:  # every family weighs the same, as in the probability of improvement; log t shows the early part
        ax = axes[0]
        t = np.linspace(0.0, families[0]["duration"], len(families[0]["ecdf"][methods[0]]))
        for m in methods:
            curves = [np.asarray([np.nan if v is None else v for v in f["ecdf"][m]], dtype=float)
                      for f in families if m in f["ecdf"]]  # fmt: skip
            if len(curves) == len(families):
                ax.step(t[1:], np.mean(curves, axis=0)[1:], where="post", label=label(m), **st[m])
        ax.set_xscale("log")
        ax.set_title(f"all {len(families)} families pooled (log t)", fontsize=9)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("(run, target) pairs reached")
        ax.set_ylim(0, 1.02)
        ax.grid(alpha=0.3, which="both")
        axes = axes[1:]
    for ax, fam in zip(axes, families, strict=True):
        for m in fam["methods"]:
            y = np.asarray([np.nan if v is None else v for v in fam["ecdf"][m]], dtype=float)
            t = np.linspace(0.0, fam["duration"], y.size)
            ax.step(t, y, where="post", label=label(m), **st[m])
        ax.set_title(fam["name"], fontsize=9)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("(run, target) pairs reached")
        ax.set_ylim(0, 1.02)
        ax.grid(alpha=0.3)
    targets = ", ".join(f"{e:g}" for e in board["targets_m"])
    fig.suptitle(f"{board['suite']}: time to stay within |y_e|, |z_e| <= {targets} m to the end", fontsize=10)
    legend(fig, axes)
    return fig


def fig_poi(board):
    """The probability-of-improvement matrix: row method beats column method on a random draw (every family of
    the common families weighs the same), with its 95 % stratified-bootstrap interval."""
    methods = board["methods"]
    p = np.array([[np.nan if c[0] is None else c[0] for c in row["over"]] for row in board["poi"]], dtype=float)
    k = len(methods)
    fig, ax = plt.subplots(figsize=(1.3 * k + 2.2, 1.0 * k + 1.4), layout="constrained")
    im = ax.imshow(p, vmin=0.0, vmax=1.0, cmap="RdBu")
    for i in range(k):
        for j in range(k):
            if i == j:
                continue
            lo, hi = board["poi"][i]["over"][j][1:]
            text = f"{p[i, j]:.2f}" + ("" if lo is None else f"\n[{lo:.2f}, {hi:.2f}]")
            ax.text(
                j, i, text, ha="center", va="center", fontsize=7, color="black" if 0.25 < p[i, j] < 0.75 else "white"
            )
    names = [short_label(m) for m in methods]
    ax.set_xticks(range(k), names)
    ax.set_yticks(range(k), names)
    ax.set_xlabel("over (column)")
    ax.set_ylabel("P(row beats column)")
    fig.colorbar(im, ax=ax, shrink=0.8)
    ax.set_title(f"{board['suite']}: probability of improvement, path error", fontsize=9)
    return fig


def fig_aggregates(board):
    """rliable's aggregate-interval plot: per method, the mean, IQM and median of the normalised scores over
    the common families with their 95 % stratified-bootstrap intervals (a failed run scores the floor, -1),
    methods in the order of the mean."""
    rows = sorted(board["aggregate"], key=lambda r: -(r["score_mean"] if r["score_mean"] is not None else -9))
    stats = [("score_mean", "mean (failures count)"), ("score_iqm", "IQM (drops the worst quarter)"),
             ("score_median", "median")]  # fmt: skip
    stats = [s for s in stats if all(s[0] in r for r in rows)]
    st = styles([r["method"] for r in rows])
    fig, axes = plt.subplots(1, len(stats), figsize=(7.2, 0.32 * len(rows) + 1.2), sharey=True, squeeze=False,
                             layout="constrained")  # fmt: skip
    y = np.arange(len(rows))[::-1]
    for ax, (key, title) in zip(axes[0], stats, strict=True):
        for yk, r in zip(y, rows, strict=True):
            if r[key] is None:
                continue
            colour = st[r["method"]]["color"]
            ax.plot([r[f"{key}_low"], r[f"{key}_high"]], [yk, yk], color=colour, linewidth=5, alpha=0.55,
                    solid_capstyle="butt")  # fmt: skip
            ax.plot([r[key]], [yk], "|", color="black", markersize=9)
        ax.set_title(title, fontsize=8)
        ax.set_xlim(-1.05, 1.05)
        ax.axvline(0.0, color="0.6", linewidth=0.7)
        ax.grid(axis="x", alpha=0.3)
        ax.tick_params(labelsize=7)
        ax.set_xlabel("normalised score", fontsize=7.5)
    axes[0][0].set_yticks(y, [label(r["method"]) for r in rows], fontsize=7)
    n = len(board["common_families"])
    fig.suptitle(f"{board['suite']}: aggregate scores over {n} families (1: no error; -1: a failed run)",
                 fontsize=9)  # fmt: skip
    return fig
