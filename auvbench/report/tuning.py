"""The tuning and calibration sections: markdown of their summaries, and the report's ranking table."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvbench.config.labels import method_label, short_label
from auvbench.core.jsonfile import read_json, reads
from auvbench.model.paper import INDICATORS, PAPER_CASES, paper_ranking, rank
from auvbench.report.claims import cell_values
from auvbench.report.tables import stored_metrics
from auvbench.studies.tuning import POPULATION, RANK_METRICS


def mean_ci(stats, digits: int = 4) -> str:
    """'mean [low, high]' of a summary (a held-out record or a study summary row), or 'all failed' when no
    run survived (the mean is None or NaN)."""
    mean = stats.get("mean")
    if mean is None or mean != mean:
        return "all failed"
    return f"{mean:.{digits}f} [{stats['mean_ci_low']:.{digits}f}, {stats['mean_ci_high']:.{digits}f}]"


def _number(value, fmt: str) -> str:
    return "-" if value is None else format(value, fmt)


def _engine_note(summary: dict[str, Any]) -> str:
    """', on the lanes engine' when a search ran there (nothing for the scalar engine, the reference)."""
    engine = summary.get("engine", "scalar")
    return "" if engine == "scalar" else f", on the {engine} engine"


def tuning_markdown(summary: dict[str, Any]) -> str:
    """results/tuned/summary.md: budgets, objectives and gains, then the held-out evaluation."""

    lines = [
        f"# Equal-budget tuning on {summary['study']}",
        "",
        f"Budget: {summary['budget']} simulations per method (differential evolution, population "
        f"{POPULATION}, seed {summary['seed']}{_engine_note(summary)}).",
        "",
        "| method | simulations | objective default -> tuned | gains at a bound | tuned gains |",
        "|---|---|---|---|---|",
    ]
    for r in summary["tuned"]:
        gains = ", ".join(f"{k} = {v:.3g}" for k, v in r["values"].items())
        lines.append(
            f"| {method_label(r['method'])} | {r['simulations']} | "
            f"{r['default_objective']:.4f} -> {r['objective']:.4f} | "
            f"{', '.join(r['at_bound']) or '-'} | {gains} |"
        )
    h = summary.get("heldout")
    if h:
        lines += [
            "",
            f"## Held-out evaluation: {h['runs']} draws, seed {h['seed']} (mean [95 % CI])",
            "",
            "| method | " + " | ".join(RANK_METRICS) + " | failed | peak N median |",
            "|---|" + "---|" * (len(RANK_METRICS) + 2),
        ]
        for name, st in h["stats"].items():
            cells = [mean_ci(st[m]) for m in RANK_METRICS]
            lines.append(
                f"| {method_label(name)} | "
                + " | ".join(cells)
                + f" | {st['y_e_rmse']['failure_rate']:.1%} | {_number(st['peak_N']['median'], '.0f')} |"
            )
        lines += ["", "Rankings by mean (best first):", ""]
        lines += [f"- {line}" for line in ranking_lines(h)]
    return "\n".join(lines) + "\n"


def calibration_markdown(s: dict[str, Any]) -> str:
    """results/calibration.md: every cell beside the paper's, losses, bounds, peaks and orderings."""
    lines = [
        "# Calibration to the paper's Tables 2-3",
        "",
        f"Per method, differential evolution ({s['budget']} simulations, seed {s['seed']}{_engine_note(s)}) "
        "minimising the sum of "
        "squared log-ratios of its 8 cells to the paper's. Within 10 / 15 / 25 %: "
        f"{s['within']['10%']} / {s['within']['15%']} / {s['within']['25%']} of {s['n_cells']} cells.",
        "",
        "| method | case | indicator | ours | paper | error |",
        "|---|---|---|---|---|---|",
    ]
    for c in s["cells"]:
        ours = "failed" if c["ours"] is None else f"{c['ours']:.4f}"
        err = "-" if c["rel_error"] is None else f"{c['rel_error']:+.1%}"
        lines.append(
            f"| {method_label(c['method'])} | {c['case']} | {c['indicator']} | {ours} | {c['paper']:.4f} | {err} |"
        )
    lines += [
        "",
        "| method | loss | gains at a bound | peak X / M / N (case 1; case 2) | gains |",
        "|---|---|---|---|---|",
    ]
    for r in s["records"]:
        peaks = "; ".join(
            "failed" if c["diverged"] else f"{c['peak_X']:.0f} / {c['peak_M']:.1f} / {c['peak_N']:.0f}"
            for c in r["cells"].values()
        )
        gains = ", ".join(f"{k} = {v:.3g}" for k, v in r["values"].items())
        lines.append(
            f"| {method_label(r['method'])} | {r['objective']:.4f} | {', '.join(r['at_bound']) or '-'} | {peaks} | "
            f"{gains} |"
        )
    if s["orderings"]:
        held = sum(o["holds"] for o in s["orderings"])
        lines += ["", f"The paper's full ranking holds in {held} of {len(s['orderings'])} cells:", ""]
        for o in s["orderings"]:
            lines.append(
                f"- {o['case']} {o['indicator']}: {'holds' if o['holds'] else 'differs'} "
                f"(ours {' < '.join(map(method_label, o['ours']))}; paper {' < '.join(map(method_label, o['paper']))})"
            )
    return "\n".join(lines) + "\n"


def _peaks(rec) -> str:
    if not rec or rec.get("diverged"):
        return "failed"
    return f"{rec['peak_X']:.0f} / {rec['peak_M']:.1f} / {rec['peak_N']:.0f}"


def _ranking_text(names) -> str:
    return " < ".join(short_label(m) for m in names)


def ranking_lines(heldout: dict[str, Any]) -> list[str]:
    """Per metric of a held-out record: the default and the tuned methods best first, by their labels."""

    def chain(names) -> str:
        return " < ".join(map(method_label, names))

    return [f"{m}: default {chain(r['default'])}; tuned {chain(r['tuned'])}" for m, r in heldout["rankings"].items()]


def untuned(name: str) -> str:
    """'los-ndobs' for los-ndobs-tuned (the name `tune` gives what it writes), the name itself otherwise."""
    return name.removesuffix("-tuned")


def _objective_text(t: dict[str, Any], limits: dict[str, float] | None) -> str:
    """What the tuner minimised, and how much of the default gains' objective was the torque penalty."""
    first = t["tuned"][0]["provenance"]["objective"]
    metrics = " + ".join(first["metrics"])
    lim = f" ({limits['X']:g} N, {limits['M']:g} N m, {limits['N']:g} N m)" if limits else ""
    defaults = [r["default_objective"] for r in t["tuned"]]
    return (
        f"Equal-budget tuning on {t['study']}: {t['budget']} simulations per method (differential evolution, "
        f"population {POPULATION}, seed {t['seed']}). The objective is the mean over the training draws of "
        f"{metrics}, plus {first['divergence_penalty']:g} per failed draw, plus {first['torque_penalty']:g} x the "
        f"relative excess of each peak |X_tau|, |M_tau|, |N_tau| over the vehicle's actuator limits{lim}. With "
        f"the default gains the objective is {min(defaults):.2f}-{max(defaults):.2f}, mostly that penalty (their "
        "errors alone are well below 1): the tuner buys torques inside the limits with accuracy, which is why "
        "the tuned methods' cross-track errors are larger than the defaults' below."
    )


@reads("tuning record", "calibration.json", "tuned/summary.json")
def tuning_blocks(out: Path) -> list[tuple[str, Any]]:
    """'How the ranking depends on tuning': default, calibrated and equal-budget-tuned rankings side by side,
    the tuning objective and its penalty, and the peak torques beside the errors."""
    import pandas as pd

    cal_path, tuned_path = Path(out) / "calibration.json", Path(out) / "tuned" / "summary.json"
    if not cal_path.is_file() and not tuned_path.is_file():
        return []
    blocks: list[tuple[str, Any]] = [("h2", "How the ranking depends on tuning")]
    _, _, by_key = stored_metrics(out)
    cal = read_json(cal_path, {"type": "object"}, "calibration record") if cal_path.is_file() else None
    tuned = read_json(tuned_path, {"type": "object"}, "tuning summary") if tuned_path.is_file() else None
    heldout = (tuned or {}).get("heldout")
    rows = []
    for case in PAPER_CASES:
        for key, label in INDICATORS:
            row = {"case": case, "indicator": label, "paper": _ranking_text(paper_ranking(case, key))}
            cells = cell_values(by_key, case, key)
            row["default gains"] = _ranking_text(rank(cells)) if cells else "-"
            if cal:
                got = {c["method"]: c["ours"] for c in cal["cells"] if c["case"] == case and c["key"] == key}
                ok = len(got) == 4 and all(v is not None for v in got.values())
                row["calibrated to the paper"] = _ranking_text(rank(got)) if ok else "-"
            if heldout:
                order = [untuned(n) for n in heldout["rankings"][key]["tuned"]]
                row["tuned (held-out case-2 draws)"] = _ranking_text(order) if case == "case2" else "-"
            rows.append(row)
    blocks.append(
        (
            "p",
            "Rankings best first (I ALOS+BS, II LOS+NDOBS, III ILOS+NDOBS, IV NDO-ABSC). The default and "
            "calibrated columns are the nominal paper cases; the tuned column ranks the held-out means over "
            "perturbed case-2 draws, the only case the tuning study covers.",
        )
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
        table = [
            {
                "method": method_label(r["method"]),
                "gains at a bound": ", ".join(r["at_bound"]) or "-",
                "peak X / M / N, case 1": _peaks(r["cells"].get("case1")),
                "peak X / M / N, case 2": _peaks(r["cells"].get("case2")),
            }
            for r in cal["records"]
        ]
        blocks.append(("table", pd.DataFrame(table)))
    if tuned:
        limits = None
        if by_key:
            from auvbench.runs.results import read_manifest

            limits = read_manifest(out, *next(iter(by_key)))["scenario_config"]["vehicle"].get("actuator_limits")
        blocks.append(("p", _objective_text(tuned, limits)))
        if heldout:
            blocks.append(
                (
                    "p",
                    f"Judged on {heldout['runs']} held-out draws (seed {heldout['seed']}): mean [95 % CI], "
                    "failure rate, and the median peak torques beside the errors.",
                )
            )
            trows = []
            for name, st in heldout["stats"].items():
                ci = {m: mean_ci(st[m]) for m in ("y_e_rmse", "z_e_rmse")}
                lim = f" (limit {limits['N']:g})" if limits else ""
                trows.append(
                    {
                        "method": method_label(name),
                        **ci,
                        "failed": f"{st['y_e_rmse']['failure_rate']:.1%}",
                        f"peak N median, N m{lim}": _number(st["peak_N"]["median"], ".0f"),
                    }
                )
            blocks.append(("table", pd.DataFrame(trows)))
            blocks.append(("list", ranking_lines(heldout)))
    return blocks
