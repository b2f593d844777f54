"""Tables of the stored metrics in the layout of the paper's Tables 2-3, beside the published values.

Reads only what runs wrote (metrics.json); never runs anything.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvbench.methods import PAPER_LABELS, PAPER_METHODS
from auvbench.metrics import relative_deviation
from auvbench.results import ResultsError, atomic_write_text, read_metrics

#: The paper's Tables 2 (case 1) and 3 (case 2): y_e MAE, y_e RMSE, z_e MAE, z_e RMSE in m.
PAPER_VALUES: dict[str, dict[str, tuple[float, float, float, float]]] = {
    "case1": {
        "alos-bs": (0.2723, 0.3117, 0.1659, 0.2346),
        "los-ndobs": (0.2726, 0.3882, 0.4080, 0.4328),
        "ilos-ndobs": (0.1848, 0.2431, 0.0992, 0.1711),
        "ndo-absc": (0.0753, 0.1460, 0.0502, 0.1029),
    },
    "case2": {
        "alos-bs": (0.3297, 0.3880, 0.4310, 0.5055),
        "los-ndobs": (0.2697, 0.3518, 0.2973, 0.3478),
        "ilos-ndobs": (0.2004, 0.2552, 0.2089, 0.2685),
        "ndo-absc": (0.0758, 0.1381, 0.0834, 0.1396),
    },
}
#: Rows of Tables 2-3: (metrics.json key, label).
INDICATORS = (
    ("y_e_mae", "y_e MAE (m)"),
    ("y_e_rmse", "y_e RMSE (m)"),
    ("z_e_mae", "z_e MAE (m)"),
    ("z_e_rmse", "z_e RMSE (m)"),
)
FORMATS = ("markdown", "csv", "latex")
_SUFFIX = {"markdown": "md", "csv": "csv", "latex": "tex"}


def paper_value(case: str, method: str, key: str) -> float | None:
    """The published value of one cell, or None if the paper has none."""
    row = PAPER_VALUES.get(case, {}).get(method)
    if row is None:
        return None
    return row[[k for k, _ in INDICATORS].index(key)]


def _ordered(names, preferred) -> list[str]:
    return [n for n in preferred if n in names] + sorted(n for n in names if n not in preferred)


def method_label(name: str) -> str:
    return PAPER_LABELS.get(name, name)


def collect(out: Path) -> tuple[list[str], list[str], dict[tuple[str, str], dict[str, Any]]]:
    """Cases, methods (paper order first) and records of every stored run under out."""
    records = read_metrics(out)
    if not records:
        raise ResultsError(f"{out}: no results found; run `auvbench run all --method all` first")
    by_key = {(r["scenario"], r["method"]): r for r in records}
    cases = _ordered({c for c, _ in by_key}, ("case1", "case2"))
    methods = _ordered({m for _, m in by_key}, PAPER_METHODS)
    return cases, methods, by_key


def metrics_table(out: Path, paper: bool = False):
    """The Tables 2-3 layout as a DataFrame: one row per (case, indicator), one column per method.

    With ``paper``, each method gets two more columns: the published value and our relative deviation.
    """
    import pandas as pd

    cases, methods, by_key = collect(out)
    rows = []
    for case in cases:
        for key, label in INDICATORS:
            row: dict[str, Any] = {"case": case, "indicator": label}
            for m in methods:
                rec = by_key.get((case, m))
                ours = None if rec is None else rec.get(key)
                col = method_label(m)
                if rec is not None and rec.get("diverged"):
                    row[col] = f"failed at {rec['t_diverged']:.2f} s"
                else:
                    row[col] = ours
                if paper:
                    ref = paper_value(case, m, key)
                    row[f"{col} paper"] = ref
                    ok = isinstance(ours, float) and ref is not None
                    row[f"{col} dev"] = relative_deviation(ours, ref) if ok else None
            rows.append(row)
    return pd.DataFrame(rows)


def window_note(out: Path) -> str:
    """One line saying which window, step and variants the stored metrics used."""
    _, _, by_key = collect(out)
    parts = sorted(
        {
            f"t in [{r['window_start']:g}, {r['window_end']:g}] s at every step of dt = {r['dt']:g} s, "
            f"frame = {r['frame']}, sgn = {r['sgn']}"
            for r in by_key.values()
        }
    )
    return "Metrics over " + "; ".join(parts) + "."


def _cell(value: Any, kind: str) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:+.1%}" if kind == "dev" else f"{value:.4f}"
    return str(value)


def _merged(df):
    """One text cell per method: ours, then the paper's value and our deviation when the table has them."""
    shown = df[["case", "indicator"]].copy()
    for col in df.columns[2:]:
        if col.endswith((" paper", " dev")):
            continue
        cells = [_cell(v, "value") for v in df[col]]
        if f"{col} paper" in df.columns:
            cells = [
                f"{c} (paper {_cell(p, 'value')}, {_cell(d, 'dev')})" if p is not None else c
                for c, p, d in zip(cells, df[f"{col} paper"], df[f"{col} dev"], strict=True)
            ]
        shown[col] = cells
    return shown


def render(df, fmt: str, note: str = "") -> str:
    """The table as markdown, csv or latex text (csv keeps ours, paper and deviation in separate columns)."""
    if fmt == "csv":
        return df.to_csv(index=False, float_format="%.6g")
    shown = _merged(df)
    if fmt == "markdown":
        text = shown.to_markdown(index=False)
        return text + (f"\n\n{note}\n" if note else "\n")
    if fmt == "latex":
        body = shown.to_latex(index=False, escape=True)
        return body + (f"% {note}\n" if note else "")
    raise ValueError(f"unknown table format {fmt!r}; expected one of {', '.join(FORMATS)}")


def write_tables(out: Path, paper: bool = False) -> dict[str, Path]:
    """Write results/table.{md,csv,tex}; returns the paths by format."""
    df = metrics_table(out, paper=paper)
    note = window_note(out)
    written = {}
    for fmt in FORMATS:
        path = Path(out) / f"table.{_SUFFIX[fmt]}"
        atomic_write_text(path, render(df, fmt, note))
        written[fmt] = path
    return written


# --------------------------------------------------------------------------------- paper orderings


def orderings(out: Path) -> list[dict[str, Any]]:
    """For every (case, indicator), does the paper's ranking of the four methods hold in our results?

    The paper's claim is that the proposed method is best in every cell; we report that and the full
    ranking, ours beside the paper's.
    """
    _, _, by_key = collect(out)
    rows = []
    for case in PAPER_VALUES:
        for i, (key, label) in enumerate(INDICATORS):
            recs = {m: by_key.get((case, m)) for m in PAPER_METHODS}
            if any(r is None or r.get("diverged") for r in recs.values()):
                continue
            ours = sorted(PAPER_METHODS, key=lambda m: recs[m][key])
            theirs = sorted(PAPER_METHODS, key=lambda m: PAPER_VALUES[case][m][i])
            rows.append(
                {
                    "case": case,
                    "indicator": label,
                    "ours": ours,
                    "paper": theirs,
                    "same_ranking": ours == theirs,
                    "proposed_best": ours[0] == "ndo-absc",
                }
            )
    return rows


# --------------------------------------------------------------------------------------------- figures


def desired_path(manifest: dict[str, Any], s_max: float, n: int = 2000):
    """The desired path p(s) for s in [0, s_max], from a run's resolved scenario, as (x, y, z) arrays."""
    import numpy as np

    from auvbench.paths import PATH_TYPES, path_point, path_tuple

    p = manifest["scenario_config"]["path"]
    ptype = PATH_TYPES[p["type"]]
    prm = path_tuple(p["type"], p)
    pts = np.array([path_point(ptype.code, prm, float(s))[:3] for s in np.linspace(0.0, s_max, n)])
    return pts[:, 0], pts[:, 1], pts[:, 2]


def figure_context(out: Path, case: str, trajs: dict) -> dict[str, Any]:
    """What the figures need beyond the trajectories: the desired path, and each ILOS method's gains."""
    from auvbench.results import read_manifest

    manifests = {m: read_manifest(out, case, m) for m in trajs}
    first = next(iter(manifests.values()))
    s_max = max(float(df["s"].max()) for df in trajs.values())
    ilos = {}
    for m, man in manifests.items():
        g = man["method_config"]["guidance"]
        if g["type"] == "ilos":
            length = man["scenario_config"]["vehicle"]["L"]
            ilos[m] = (g["sigma_y"], g["sigma_z"], g["lookahead"] * length)
    return {"desired": desired_path(first, s_max), "ilos": ilos}


def load_case(out: Path, case: str, methods: list[str] | None = None) -> dict:
    """Stored trajectories of one case, {method: DataFrame}, for the selected (or every stored) method."""
    from auvbench.results import read_trajectory, stored_runs

    available = stored_runs(out).get(case, [])
    if not available:
        raise ResultsError(f"{out}/{case}: no stored runs; run `auvbench run {case}` first")
    chosen = _ordered(set(available), PAPER_METHODS) if methods is None else methods
    return {m: read_trajectory(out, case, m) for m in chosen}


def plot_cases(out: Path, cases: list[str], methods: list[str] | None = None, formats=("png",)) -> list[Path]:
    """Draw every figure of each case from stored results into <out>/<case>/figures/."""
    from auvbench import figures

    written = []
    for case in cases:
        trajs = load_case(out, case, methods)
        ctx = figure_context(out, case, trajs)
        written += figures.draw_case(trajs, case, Path(out) / case / "figures", formats, ctx)
    return written


# ---------------------------------------------------------------------------------------------- claims


def _cells(by_key, case: str, key: str) -> dict[str, float] | None:
    recs = {m: by_key.get((case, m)) for m in PAPER_METHODS}
    if any(r is None or r.get("diverged") for r in recs.values()):
        return None
    return {m: r[key] for m, r in recs.items()}


def claims(out: Path) -> list[dict[str, Any]]:
    """The paper's claims about Tables 2-3 and Figs 12/18, each checked against our stored results.

    Every entry: the claim (with where the paper makes it), whether it held, and the evidence.
    """
    import numpy as np

    from auvbench.methods import PAPER_NUMERALS as num

    _, _, by_key = collect(out)
    rows: list[dict[str, Any]] = []
    for case in PAPER_VALUES:
        for key, lab in INDICATORS:
            cells = _cells(by_key, case, key)
            if cells is None:
                continue
            ranking = sorted(cells, key=cells.get)
            rows.append({
                "claim": f"{case}: the proposed method (IV) has the smallest {lab} (Tables 2-3)",
                "held": ranking[0] == "ndo-absc",
                "evidence": "ours: " + " < ".join(f"{num[m]} {cells[m]:.4f}" for m in ranking),
            })  # fmt: skip
    for key, lab in INDICATORS:
        cells = _cells(by_key, "case1", key)
        if cells is None:
            continue
        ranking = sorted(cells, key=cells.get)
        rows.append({
            "claim": f"case1: method II (LOS) has the worst {lab} (text after Table 2)",
            "held": ranking[-1] == "los-ndobs",
            "evidence": f"worst is {num[ranking[-1]]} ({cells[ranking[-1]]:.4f})",
        })  # fmt: skip
        rows.append({
            "claim": f"case1: method III (ILOS) is the closest to the proposed method in {lab} (text after Table 2)",
            "held": ranking[:2] == ["ndo-absc", "ilos-ndobs"],
            "evidence": "ours: " + " < ".join(num[m] for m in ranking),
        })  # fmt: skip
    for key, lab in INDICATORS:
        c1, c2 = _cells(by_key, "case1", key), _cells(by_key, "case2", key)
        if c1 is None or c2 is None:
            continue
        rise = {m: c2[m] - c1[m] for m in PAPER_METHODS}
        smallest = min(rise, key=rise.get)
        rows.append({
            "claim": f"case2 vs case1: the proposed method's {lab} grows least under time-varying currents (Sec. IV-B)",
            "held": smallest == "ndo-absc",
            "evidence": ", ".join(f"{num[m]} {rise[m]:+.4f}" for m in PAPER_METHODS),
        })  # fmt: skip
    for case in PAPER_VALUES:
        try:
            from auvbench.results import read_trajectory

            df = read_trajectory(out, case, "ndo-absc")
        except ResultsError:
            continue
        late = df[df["t"] >= 10.0]
        parts, worst = [], 0.0
        for c in "uqr":
            err = np.sqrt(np.mean((late[f"tau_hat_{c}"] - late[f"tau_{c}"]) ** 2))
            ref = np.sqrt(np.mean(late[f"tau_{c}"] ** 2))
            worst = max(worst, err / ref)
            parts.append(f"tau_d{c}: {err / ref:.1%}")
        rows.append({
            "claim": f"{case}: the NDO estimates the disturbances well (Figs 12, 18); criterion: RMS estimation "
                     "error below 20 % of the disturbance's RMS after t = 10 s",
            "held": bool(worst < 0.2),
            "evidence": "IV, relative RMS error " + ", ".join(parts),
        })  # fmt: skip
    return rows


# ---------------------------------------------------------------------------------------------- report


def _provenance(out: Path, case: str):
    """Per method: config hash, SPEC variants, window and step, peak inputs (a DataFrame)."""
    import pandas as pd

    _, methods, by_key = collect(out)
    rows = []
    for m in methods:
        r = by_key.get((case, m))
        if r is None:
            continue
        peaks = "-" if r.get("diverged") else f"{r['peak_X']:.1f} / {r['peak_M']:.1f} / {r['peak_N']:.1f}"
        rows.append({
            "method": method_label(m),
            "config hash": r["config_hash"][:12],
            "frame": r["frame"],
            "sgn": r["sgn"],
            "window (s)": f"[{r['window_start']:g}, {r['window_end']:g}]",
            "dt (s)": f"{r['dt']:g}",
            "peak X / M / N (N, N m)": peaks,
            "status": f"failed at {r['t_diverged']:.2f} s" if r.get("diverged") else "ok",
        })  # fmt: skip
    return pd.DataFrame(rows)


def report_blocks(out: Path) -> list[tuple[str, Any]]:
    """The report as a list of blocks: ("h1"|"h2"|"h3"|"p", text), ("list", [text]), ("table", df),
    ("image", (relative path, caption)). Rendered to markdown and to self-contained HTML."""
    from auvbench import __version__
    from auvbench.figures import FIGURES

    cases, _, _ = collect(out)
    held = claims(out)
    n_held = sum(c["held"] for c in held)
    blocks: list[tuple[str, Any]] = [
        ("h1", "auvbench report: the NDO-ABSC comparison study, reproduced"),
        ("p", f"Generated by auvbench {__version__} from the stored results under `{out}/` (`auvbench report`). "
              "Every number and figure below is read from those files; the paper's values are Tables 2-3."),
        ("h2", "Which of the paper's claims held"),
        ("p", f"{n_held} of {len(held)} checks held."),
        ("list", [f"{'HELD' if c['held'] else 'NOT HELD'}: {c['claim']}. {c['evidence']}." for c in held]),
    ]  # fmt: skip
    blocks += tuning_blocks(out)
    table = metrics_table(out, paper=True)
    for case in cases:
        blocks.append(("h2", case))
        blocks.append(("h3", "Metrics beside the paper (ours (paper, deviation))"))
        blocks.append(("table", _merged(table[table["case"] == case])))
        blocks.append(("p", window_note(out)))
        blocks.append(("h3", "Configuration and variants"))
        blocks.append(("table", _provenance(out, case)))
        blocks.append(("h3", "Figures"))
        for name, (what, f1, f2) in FIGURES.items():
            path = Path(case) / "figures" / f"{name}.png"
            paper_fig = f1 if case == "case1" else f2 if case == "case2" else "-"
            caption = f"{what}" + (f" (paper's Fig. {paper_fig})" if paper_fig != "-" else "")
            blocks.append(("image", (path.as_posix(), caption)))
    return blocks


def _md(blocks) -> str:
    out = []
    for kind, value in blocks:
        if kind in ("h1", "h2", "h3"):
            out.append("#" * int(kind[1]) + " " + value)
        elif kind == "p":
            out.append(value)
        elif kind == "list":
            out.append("\n".join(f"- {item}" for item in value))
        elif kind == "table":
            out.append(value.to_markdown(index=False))
        elif kind == "image":
            path, caption = value
            out.append(f"![{caption}]({path})\n\n*{caption}*")
    return "\n\n".join(out) + "\n"


def _html(blocks, root: Path) -> str:
    import base64
    import html

    body = []
    for kind, value in blocks:
        if kind in ("h1", "h2", "h3"):
            body.append(f"<{kind}>{html.escape(value)}</{kind}>")
        elif kind == "p":
            body.append(f"<p>{html.escape(value)}</p>")
        elif kind == "list":
            body.append("<ul>" + "".join(f"<li>{html.escape(i)}</li>" for i in value) + "</ul>")
        elif kind == "table":
            body.append(value.to_html(index=False, border=0, classes="t"))
        elif kind == "image":
            path, caption = value
            data = base64.b64encode(_screen_png(root / path)).decode()
            body.append(f'<figure><img alt="{html.escape(caption)}" src="data:image/png;base64,{data}">'
                        f"<figcaption>{html.escape(caption)}</figcaption></figure>")  # fmt: skip
    style = ("body{font-family:sans-serif;max-width:62rem;margin:2rem auto;padding:0 1rem;line-height:1.4}"
             "table.t{border-collapse:collapse;font-size:.85rem}table.t td,table.t th{border:1px solid #ccc;"
             "padding:.2rem .5rem}img{max-width:100%}figcaption{font-style:italic;font-size:.9rem}")  # fmt: skip
    return (f"<!doctype html><html><head><meta charset='utf-8'><title>auvbench report</title><style>{style}"
            f"</style></head><body>{''.join(body)}</body></html>\n")  # fmt: skip


def _screen_png(path: Path, factor: int = 3) -> bytes:
    """A print-resolution PNG reduced for the screen (keeps report.html a few MB, not tens)."""
    import io

    from PIL import Image  # a dependency of matplotlib

    with Image.open(path) as img:
        buf = io.BytesIO()
        img.reduce(factor).save(buf, format="PNG", optimize=True)
    return buf.getvalue()


def write_report(out: Path) -> list[Path]:
    """results/report.md (figures linked) and results/report.html (figures embedded), drawing missing PNGs."""
    cases, _, _ = collect(out)
    missing = [c for c in cases if not all((Path(out) / c / "figures" / f"{n}.png").is_file() for n in _figure_names())]
    if missing:
        plot_cases(out, missing)
    blocks = report_blocks(out)
    md, html_path = Path(out) / "report.md", Path(out) / "report.html"
    atomic_write_text(md, _md(blocks))
    atomic_write_text(html_path, _html(blocks, Path(out)))
    return [md, html_path]


def _figure_names():
    from auvbench.figures import FIGURES

    return list(FIGURES)


# ---------------------------------------------------------------------------------------------- studies

STUDY_FIGURE_METRICS = ("y_e_rmse", "z_e_rmse", "y_e_mae", "z_e_mae", "x_e_rmse", "peak_N")


def study_figures(folder: Path, df, study, kind: str, grid) -> list[Path]:
    """Box plots and ECDFs of a Monte Carlo study, or metric-against-parameter lines of a sweep."""
    from auvbench import figures

    methods = [m.name for m in study.methods]
    written = []
    if kind == "montecarlo":
        title = f"{study.name}: {study.runs} paired runs per method (seed {study.seed})"
        drawings = {"boxes": figures.fig_mc_boxes(df, STUDY_FIGURE_METRICS, methods, title),
                    "ecdf": figures.fig_mc_ecdf(df, STUDY_FIGURE_METRICS, methods, title)}  # fmt: skip
    else:
        band = bool(study.draws) and study.runs > 1
        drawings = {}
        for param in grid:
            title = f"{study.name}: metrics against {param} ({study.runs} run(s) per point; band: 10-90 %)"
            drawings[f"sweep-{param}"] = figures.fig_sweep(df, STUDY_FIGURE_METRICS, methods, param, title, band)
    for name, fig in drawings.items():
        try:
            written += figures.save(fig, folder / "figures" / name, ("png",))
        finally:
            figures.plt.close(fig)
    return written


def study_markdown(record: dict, summary, pairs, study) -> str:
    """summary.md of a study: what ran, then per metric the statistics and the paired comparisons."""
    lines = [f"# {study.name} ({record['kind']})", "", study.description, "",
             f"{record['simulations']} simulations ({record['runs']} runs x {len(record['methods'])} methods"
             f" x {len(record['points'])} point(s)), seed {record['seed']}, executor: {record['executor']}, "
             f"wall {record['wall_time_s']:.1f} s.", "",
             "Statistics over the runs that did not fail; [95 % CI] bootstrap (BCa) for mean, median, p95, CVaR95 "
             "(mean of the worst 5 %), Wilson for the failure rate. Paired: the share of runs where the "
             f"reference ({study.reference}) is better, and the Wilcoxon signed-rank p-value.", ""]  # fmt: skip
    points = record["points"]
    for p, values in enumerate(points):
        if values:
            lines += [f"## point {p}: " + ", ".join(f"{k} = {v:.4g}" for k, v in values.items()), ""]
        s = summary[summary["point"] == p]
        for metric in ("y_e_rmse", "z_e_rmse", "y_e_mae", "z_e_mae", "peak_N"):
            rows = s[s["metric"] == metric]
            table = [{"method": method_label(r["method"]),
                      "mean [CI]": f"{r['mean']:.4f} [{r['mean_ci_low']:.4f}, {r['mean_ci_high']:.4f}]",
                      "std": f"{r['std']:.4f}", "median": f"{r['median']:.4f}", "p95": f"{r['p95']:.4f}",
                      "CVaR95 [CI]": f"{r['cvar95']:.4f} [{r['cvar95_ci_low']:.4f}, {r['cvar95_ci_high']:.4f}]",
                      "failed [CI]": f"{r['failure_rate']:.1%} [{r['failure_rate_ci_low']:.1%}, "
                                     f"{r['failure_rate_ci_high']:.1%}]"}
                     for _, r in rows.iterrows()]  # fmt: skip
            import pandas as pd

            lines += [f"### {metric}", "", pd.DataFrame(table).to_markdown(index=False), ""]
            pr = pairs[(pairs["point"] == p) & (pairs["metric"] == metric)]
            if len(pr):
                lines.append("Paired with " + method_label(study.reference) + ": " + "; ".join(
                    f"vs {method_label(r['other'])}: wins {r['win_rate']:.0%} of {int(r['n_pairs'])}, "
                    f"p = {r['wilcoxon_p']:.2g}" for _, r in pr.iterrows()))  # fmt: skip
                lines.append("")
    return "\n".join(lines) + "\n"


def tuning_blocks(out: Path) -> list[tuple[str, Any]]:
    """'How the ranking depends on tuning': default, calibrated and equal-budget-tuned rankings side by side."""
    import json

    import pandas as pd

    from auvbench.methods import PAPER_NUMERALS as num

    cal_path, tuned_path = Path(out) / "calibration.json", Path(out) / "tuned" / "summary.json"
    if not cal_path.is_file() and not tuned_path.is_file():
        return []
    blocks: list[tuple[str, Any]] = [("h2", "How the ranking depends on tuning")]
    _, _, by_key = collect(out)
    cal = json.loads(cal_path.read_text()) if cal_path.is_file() else None
    rows = []
    for case in PAPER_VALUES:
        for i, (key, label) in enumerate(INDICATORS):
            row = {
                "case": case,
                "indicator": label,
                "paper": " < ".join(num[m] for m in sorted(PAPER_METHODS, key=lambda m: PAPER_VALUES[case][m][i])),
            }
            cells = _cells(by_key, case, key)
            row["default gains"] = " < ".join(num[m] for m in sorted(cells, key=cells.get)) if cells else "-"
            if cal:
                got = {c["method"]: c["ours"] for c in cal["cells"] if c["case"] == case and c["key"] == key}
                ok = len(got) == 4 and all(v is not None for v in got.values())
                row["calibrated to the paper"] = " < ".join(num[m] for m in sorted(got, key=got.get)) if ok else "-"
            rows.append(row)  # fmt: skip
    blocks.append(
        ("p", "Rankings best first (I ALOS+BS, II LOS+NDOBS, III ILOS+NDOBS, IV NDO-ABSC) on the paper's cases.")
    )
    blocks.append(("table", pd.DataFrame(rows)))
    if cal:
        w = cal["within"]
        held = sum(o["holds"] for o in cal["orderings"])
        blocks.append(
            (
                "p",
                f"Calibration ({cal['budget']} simulations per method): {w['10%']} / {w['15%']} / {w['25%']} "
                f"of {cal['n_cells']} cells within 10 / 15 / 25 % of the paper; the paper's full ranking "
                f"holds in {held} of {len(cal['orderings'])} cells. Gains at a bound and peak torques:",
            )
        )
        blocks.append(("table", pd.DataFrame([{
            "method": r["method"], "gains at a bound": ", ".join(r["at_bound"]) or "-",
            "peak X / M / N, case 1": _peaks(r["cells"].get("case1")),
            "peak X / M / N, case 2": _peaks(r["cells"].get("case2"))} for r in cal["records"]])))  # fmt: skip
    if tuned_path.is_file():
        t = json.loads(tuned_path.read_text())
        h = t.get("heldout")
        blocks.append(
            (
                "p",
                f"Equal-budget tuning on {t['study']}: {t['budget']} simulations per method; judged on "
                f"{h['runs'] if h else 0} held-out draws (seed {h['seed'] if h else '-'}).",
            )
        )
        if h:
            trows = []
            for name, st in h["stats"].items():
                trows.append({"method": name, **{m: f"{st[m]['mean']:.4f} [{st[m]['mean_ci_low']:.4f}, "
                                                     f"{st[m]['mean_ci_high']:.4f}]" for m in ("y_e_rmse", "z_e_rmse")},
                              "failed": f"{st['y_e_rmse']['failure_rate']:.1%}",
                              "peak N median (N m)": f"{st['peak_N']['median']:.0f}"})  # fmt: skip
            blocks.append(("table", pd.DataFrame(trows)))
            blocks.append(("list", [f"{m}: default {' < '.join(rk['default'])}; tuned {' < '.join(rk['tuned'])}"
                                    for m, rk in h["rankings"].items()]))  # fmt: skip
    return blocks


def _peaks(rec) -> str:
    if not rec or rec.get("diverged"):
        return "failed"
    return f"{rec['peak_X']:.0f} / {rec['peak_M']:.1f} / {rec['peak_N']:.0f}"
