"""The report's first screen: the verdict grid (claims x where they were judged) and the forest plot of IV's
paired win rates. Both draw from plain data (auvbench.report.verdicts builds it), so they are tested without
a results folder."""

from __future__ import annotations

import numpy as np

from auvbench.report.figures.style import plt
from auvbench.report.verdicts import NOT_JUDGED, VERDICT_COLOURS


def fig_verdict_grid(rows: list[str], columns: list[str], cells: list[list[str]], title: str):
    """A coloured table: one row per claim, one column per place it was judged, each cell its verdict."""
    n_r, n_c = len(rows), len(columns)
    fig, ax = plt.subplots(figsize=(7.2, 0.34 * n_r + 1.1), layout="constrained")
    for i, row in enumerate(cells):
        for j, verdict in enumerate(row):
            face, ink = VERDICT_COLOURS[verdict]
            ax.add_patch(plt.Rectangle((j, n_r - 1 - i), 1, 1, facecolor=face, edgecolor="white", linewidth=2))
            ax.text(j + 0.5, n_r - 0.5 - i, verdict, ha="center", va="center", fontsize=7.5, color=ink,
                    fontweight="bold" if verdict != NOT_JUDGED else "normal")  # fmt: skip
    ax.set_xlim(0, n_c)
    ax.set_ylim(0, n_r)
    ax.set_xticks(np.arange(n_c) + 0.5, [c.replace(", ", ",\n") for c in columns], fontsize=7.5)
    ax.xaxis.tick_top()
    ax.set_yticks(np.arange(n_r) + 0.5, list(reversed(rows)), fontsize=7.5)
    ax.tick_params(length=0)
    for side in ax.spines.values():
        side.set_visible(False)
    ax.set_title(title, fontsize=9, loc="left")
    return fig


def fig_win_rates(groups: list[tuple[str, list[str]]], panels: list[tuple[str, dict]], title: str):
    """A forest plot: per group (where IV was judged) and method it was judged against, IV's share of the
    paired draws it wins, with its 95 % Wilson interval; right of 0.5 is IV better. ``groups``: [(where,
    [against, ...])]; ``panels``: [(metric label, {(where, against): (share, low, high, draws)})], one panel
    each, sharing the rows (a missing pair is left blank)."""
    rows, y, heads = [], [], []
    pos = 0.0
    for where, against in groups:
        heads.append((where, pos + 0.9))
        for a in against:
            rows.append((where, a))
            y.append(pos)
            pos -= 1.0
        pos -= 1.0
    fig, axes = plt.subplots(1, len(panels), figsize=(7.2, 0.22 * len(y) + 0.22 * len(groups) + 1.0),
                             layout="constrained", sharey=True, squeeze=False)  # fmt: skip
    draws: dict[tuple[str, str], int] = {}
    for ax, (metric, values) in zip(axes[0], panels, strict=True):
        for (where, a), yk in zip(rows, y, strict=True):
            if (where, a) not in values:
                ax.text(0.5, yk, "no draw that one of the two survived", fontsize=6.5, color="0.4", ha="center",
                        va="center")  # fmt: skip
                continue
            p, lo, hi, n = values[where, a]
            draws[where, a] = max(draws.get((where, a), 0), n)
            colour = "#2e7d32" if lo > 0.5 else "#c62828" if hi < 0.5 else "#8d6e00"
            ax.plot([lo, hi], [yk, yk], color=colour, linewidth=1.6, solid_capstyle="butt")
            ax.plot(p, yk, "o", color=colour, markersize=3.5)
        ax.axvline(0.5, color="black", linewidth=0.8, linestyle=(0, (4, 2)))
        ax.set_xlim(-0.02, 1.02)
        ax.set_ylim(min(y) - 0.7, 1.4)
        ax.grid(axis="x", alpha=0.3)
        ax.set_title(metric, fontsize=8.5)
        ax.set_xlabel("share of paired draws IV wins", fontsize=7.5)
        ax.tick_params(labelsize=7)
    ticks = [f"vs {a} ({draws[where, a]})" if (where, a) in draws else f"vs {a}" for where, a in rows]
    axes[0][0].set_yticks(y, ticks, fontsize=7)
    for where, yh in heads:
        axes[0][0].text(0.0, yh, where, fontsize=7.5, fontweight="bold", va="center")
    fig.suptitle(title + " (draws compared in brackets)", fontsize=9, x=0.01, ha="left")
    return fig
