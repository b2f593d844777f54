"""What a study leaves for a reader: its figures (box plots and ECDFs, or metric-against-parameter lines)
and summary.md."""

from __future__ import annotations

from pathlib import Path

from auvbench.config.labels import method_label
from auvbench.core.io import atomic_write_text, write_json

STUDY_FIGURE_METRICS = ("y_e_rmse", "z_e_rmse", "y_e_mae", "z_e_mae", "x_e_rmse", "peak_N")


def study_figures(folder: Path, df, study, kind: str, grid) -> list[Path]:
    """Box plots and ECDFs of a Monte Carlo study, or metric-against-parameter lines of a sweep."""
    from auvbench.report import figures

    methods = [m.name for m in study.methods]
    if kind == "montecarlo":
        title = f"{study.name}: {study.runs} paired runs per method (seed {study.seed})"
        drawings = {
            "boxes": figures.fig_mc_boxes(df, STUDY_FIGURE_METRICS, methods, title),
            "ecdf": figures.fig_mc_ecdf(df, STUDY_FIGURE_METRICS, methods, title),
        }
    else:
        band = bool(study.draws) and study.runs > 1
        drawings = {}
        for param in grid:
            title = f"{study.name}: metrics against {param} ({study.runs} run(s) per point; band: 10-90 %)"
            drawings[f"sweep-{param}"] = figures.fig_sweep(df, STUDY_FIGURE_METRICS, methods, param, title, band)
    written = []
    for name, fig in drawings.items():
        try:
            written += figures.save(fig, folder / "figures" / name, ("png",))
        finally:
            figures.plt.close(fig)
    return written


def _summary_row(r) -> dict[str, str]:
    """One method's statistics of one metric, as summary.md shows them ('all failed' when none survived)."""
    failed = f"{r['failure_rate']:.1%} [{r['failure_rate_ci_low']:.1%}, {r['failure_rate_ci_high']:.1%}]"
    if r["n_ok"] == 0:
        return {"method": method_label(r["method"]), "mean [CI]": "all failed", "failed [CI]": failed}
    return {
        "method": method_label(r["method"]),
        "mean [CI]": f"{r['mean']:.4f} [{r['mean_ci_low']:.4f}, {r['mean_ci_high']:.4f}]",
        "std": f"{r['std']:.4f}",
        "median": f"{r['median']:.4f}",
        "p95": f"{r['p95']:.4f}",
        "CVaR95 [CI]": f"{r['cvar95']:.4f} [{r['cvar95_ci_low']:.4f}, {r['cvar95_ci_high']:.4f}]",
        "failed [CI]": failed,
    }


def _paired_text(r) -> str:
    if int(r["n_pairs"]) == 0:
        return f"vs {method_label(r['other'])}: no draw in which both ran"
    return f"vs {method_label(r['other'])}: wins {r['win_rate']:.0%} of {int(r['n_pairs'])}, p = {r['wilcoxon_p']:.2g}"


def study_markdown(record: dict, summary, pairs, study) -> str:
    """summary.md of a study: what ran, then per metric the statistics and the paired comparisons."""
    import pandas as pd

    lines = [
        f"# {study.name} ({record['kind']})",
        "",
        study.description,
        "",
        f"{record['simulations']} simulations ({record['runs']} runs x {len(record['methods'])} methods"
        f" x {len(record['points'])} point(s)), seed {record['seed']} (the executor and wall time are in "
        "study.json).",
        "",
        "Statistics over the runs that did not fail; [95 % CI] bootstrap (BCa) for mean, median, p95, CVaR95 "
        "(mean of the worst 5 %), Wilson for the failure rate. Paired: the share of runs where the "
        f"reference ({study.reference}) is better, and the Wilcoxon signed-rank p-value.",
        "",
    ]
    for p, values in enumerate(record["points"]):
        if values:
            lines += [f"## point {p}: " + ", ".join(f"{k} = {v:.4g}" for k, v in values.items()), ""]
        s = summary[summary["point"] == p]
        for metric in ("y_e_rmse", "z_e_rmse", "y_e_mae", "z_e_mae", "peak_N"):
            rows = s[s["metric"] == metric]
            table = [_summary_row(r) for _, r in rows.iterrows()]
            lines += [f"### {metric}", "", pd.DataFrame(table).fillna("-").to_markdown(index=False), ""]
            pr = pairs[(pairs["point"] == p) & (pairs["metric"] == metric)]
            if len(pr):
                lines.append(
                    "Paired with "
                    + method_label(study.reference)
                    + ": "
                    + "; ".join(_paired_text(r) for _, r in pr.iterrows())
                )
                lines.append("")
    return "\n".join(lines) + "\n"


def write_study_report(result) -> list[Path]:
    """Figures and summary.md of a finished study (auvbench.studies.study.StudyResult); study.json gains the figures."""
    folder, record = result.folder, result.record
    figures = study_figures(folder, result.runs, result.study, result.kind, result.grid)
    record["figures"] = [str(p) for p in figures]
    atomic_write_text(folder / "summary.md", study_markdown(record, result.summary, result.paired, result.study))
    write_json(folder / "study.json", record)
    return [*figures, folder / "summary.md"]
