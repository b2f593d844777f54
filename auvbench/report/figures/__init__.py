"""Figures: the only package that imports matplotlib (Agg). Case figures (the paper's Figs 5-18) in
:mod:`.case`, study figures in :mod:`.study`, suite figures in :mod:`.suite`, the look of all of them in
:mod:`.style`."""

from __future__ import annotations

from pathlib import Path

from auvbench.report.figures.case import (
    DRAW,
    FIGURES,
    LABELS,
    fig_angle_estimates,
    fig_disturbances,
    fig_errors,
    fig_heading,
    fig_inputs,
    fig_path_3d,
    fig_path_projections,
    fig_pitch,
    fig_rates,
    fig_velocities,
    ilos_equivalent_angles,
)
from auvbench.report.figures.factors import fig_factors
from auvbench.report.figures.study import METRIC_LABELS, fig_mc_boxes, fig_mc_ecdf, fig_sweep
from auvbench.report.figures.style import FORMATS, PNG_DPI, T_START, label, plt, save, style, styles
from auvbench.report.figures.suite import (
    fig_aggregates,
    fig_poi,
    fig_profiles,
    fig_score_distributions,
    fig_target_ecdf,
)

__all__ = [
    "DRAW",
    "FIGURES",
    "FORMATS",
    "LABELS",
    "METRIC_LABELS",
    "PNG_DPI",
    "T_START",
    "draw_case",
    "fig_aggregates",
    "fig_score_distributions",
    "fig_angle_estimates",
    "fig_disturbances",
    "fig_factors",
    "fig_errors",
    "fig_heading",
    "fig_inputs",
    "fig_mc_boxes",
    "fig_mc_ecdf",
    "fig_path_3d",
    "fig_path_projections",
    "fig_poi",
    "fig_profiles",
    "fig_pitch",
    "fig_rates",
    "fig_sweep",
    "fig_target_ecdf",
    "fig_velocities",
    "ilos_equivalent_angles",
    "label",
    "plt",
    "save",
    "style",
    "styles",
]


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
