"""What a suite leaves for a reader: scoreboard.md and its figures (aggregates, profiles, ecdf, poi), from
scoreboard.json alone; and the text of `auvbench suite --compare`."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from auvbench.config.labels import method_label
from auvbench.core.io import atomic_write_text
from auvbench.report.captions import (
    aggregate_message,
    ecdf_message,
    poi_message,
    profile_message,
    score_message,
)
from auvbench.studies.scoreboard import read_scoreboard

FIGURES = ("aggregates", "scores", "profiles", "ecdf", "poi")


def _num(v, fmt: str = ".3f") -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "—"
    if isinstance(v, float) and math.isinf(v):
        return "∞" if v > 0 else "−∞"
    return format(v, fmt)


def _ci(row: dict, key: str, fmt: str = ".3f") -> str:
    """'point [low, high]', or "—" when the point is undefined (None in the JSON, NaN before it is written)."""
    v = row.get(key)
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "—"
    return f"{_num(row[key], fmt)} [{_num(row.get(key + '_low'), fmt)}, {_num(row.get(key + '_high'), fmt)}]"


def _failed(row: dict) -> str:
    low, high = _num(row["failure_rate_low"], ".0%"), _num(row["failure_rate_high"], ".0%")
    return f"{row['failures']}/{row['n']} [{low}, {high}]"


def poi_cells(board: dict[str, Any], row: dict[str, Any]) -> list[str]:
    """One row of the probability-of-improvement matrix as text: 'p [low, high]', '—' on the diagonal."""
    return [
        "—" if other == row["method"] else f"{_num(c[0], '.2f')} [{_num(c[1], '.2f')}, {_num(c[2], '.2f')}]"
        for other, c in zip(board["methods"], row["over"], strict=True)
    ]


def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    """A markdown table through pandas (tabulate), as summary.md and report.md write theirs."""
    import pandas as pd

    return pd.DataFrame(rows, columns=header).to_markdown(index=False).splitlines()


def _dwell(board: dict[str, Any]) -> str:
    dwell = board.get("target_dwell_s")
    return "a tenth of the run" if dwell is None else f"{dwell:g} s (or a tenth of the run, if shorter)"


def _time(v) -> str:
    return "never" if v is None or not math.isfinite(v) else f"{v:.0f} s"


PLANTS = {"ideal": "the ideal-plant families", "real": "the real-vehicle families (propeller and fins)"}


def ranked(rows: list[dict]) -> list[dict[str, Any]]:
    """Aggregate rows, best mean normalised score first, undefined last: a failed run scores the floor (-1),
    so the mean counts every failure, where the IQM ignores up to a quarter."""
    return sorted(rows, key=lambda r: -(r["score_mean"] if r["score_mean"] is not None else -math.inf))


def by_iqm(rows: list[dict]) -> list[dict]:
    """The aggregate rows, best IQM normalised score first, undefined last; equal IQMs (two methods that fail
    more than a quarter of their runs both sit at the floor) keep the mean's order."""
    mean_rank = {r["method"]: i for i, r in enumerate(ranked(rows))}
    return sorted(rows, key=lambda r: (-(r["score_iqm"] if r["score_iqm"] is not None else -math.inf),
                                      mean_rank[r["method"]]))  # fmt: skip


def standing(rows: list[dict]) -> tuple[list[str], list[list[str]]]:
    """The standing table of aggregate rows: rank by the mean, beside it the IQM with its own rank."""
    iqm_rank = {r["method"]: i + 1 for i, r in enumerate(by_iqm(rows))}
    header = ["rank", "method", "mean score [95 % CI]", "IQM [CI] (its rank)", "median [CI]", "failed [Wilson 95 %]"]
    body = [
        [
            str(i + 1),
            method_label(r["method"]),
            _ci(r, "score_mean"),
            f"{_ci(r, 'score_iqm')} ({iqm_rank[r['method']]})",
            _ci(r, "score_median"),
            _failed(r),
        ]
        for i, r in enumerate(ranked(rows))
    ]
    return header, body


def order_note(rows: list[dict]) -> str | None:
    """A sentence when the IQM orders the methods otherwise than the mean does, else None."""
    by_mean, iqm_order = [r["method"] for r in ranked(rows)], [r["method"] for r in by_iqm(rows)]
    if by_mean == iqm_order:
        return None
    moved = [m for i, m in enumerate(iqm_order) if by_mean[i] != m]
    return (
        f"The IQM orders {', '.join(map(method_label, moved))} otherwise ({' > '.join(map(method_label, iqm_order))}): "
        "it drops each method's worst quarter of runs, so failures in up to a quarter of the draws do not lower "
        "it; the standing is by the mean, where a failed run scores -1."
    )


def headline(board: dict[str, Any]) -> list[str]:
    """The standing over the common families, then split by plant (used by scoreboard.md and the report)."""
    common = board["common_families"]
    header, body = standing(board["aggregate"])
    lines = [
        f"Over the {len(common)} of {len(board['families'])} families that every method ran "
        f"({', '.join(common) or 'none'}), best mean score first:",
        "",
        *_table(header, body),
    ]
    note = order_note(board["aggregate"])
    if note:
        lines += ["", note]
    for plant, rows in board.get("aggregate_by_plant", {}).items():
        if rows and rows[0]["families"] < len(common):
            lines += ["", f"On {PLANTS.get(plant, plant)} alone ({rows[0]['families']}):", "", *_table(*standing(rows))]
            note = order_note(rows)
            if note:
                lines += ["", note]
    lines += [
        "",
        SCORE_NOTE,
    ]
    return lines


SCORE_NOTE = (
    "Normalised score of a run: max(1 − e / w, −1), e its path error sqrt(y_e RMSE² + z_e RMSE²) and w the "
    "family's largest mean path error among the baselines; 1 is zero error, 0 the worst baseline on average, "
    "−1 twice as bad or a failed run. Intervals: stratified bootstrap over the families (2,000 resamples). The "
    "standing is by the mean, which counts every failure; the IQM (rliable's recommendation) drops the best and "
    "the worst quarter of the runs, so failures in up to a quarter of the draws do not move it."
)


def scoreboard_markdown(board: dict[str, Any], compared_note: str = "") -> str:
    """scoreboard.md: headline, per-family statistics, fixed targets, inputs, POI matrix, profiles."""
    methods = board["methods"]
    lines = [
        f"# Scoreboard: {board['suite']}",
        "",
        board["description"],
        "",
        f"auvbench {board['auvbench_version']}, suite hash `{board['suite_hash'][:16]}`, seed {board['seed']}; "
        f"baselines {', '.join(map(method_label, board['baselines']))}; methods "
        f"{', '.join(map(method_label, methods))}. Every method runs on the same draws of a family (paired).",
        "",
        "## Standing",
        "",
        *headline(board),
        "",
        "## Per family (over the finished runs; failures beside)",
        "",
    ]
    by_family: dict[str, list[dict]] = {}
    for r in board["rows"]:
        by_family.setdefault(r["family"], []).append(r)
    rows = []
    for fam in board["families"]:
        for r in by_family.get(fam["name"], []):
            rows.append(
                [
                    f"{fam['group']} / {fam['name']}",
                    method_label(r["method"]),
                    _ci(r, "score_iqm"),
                    _ci(r, "y_e_rmse_iqm"),
                    _ci(r, "z_e_rmse_iqm"),
                    f"{_num(r['path_rmse_mean'])} / {_num(r['path_rmse_median'])}",
                    _num(r["path_rmse_cvar95"]),
                    _failed(r),
                ]
            )
    lines += _table(
        [
            "family",
            "method",
            "score IQM [CI]",
            "y_e RMSE IQM [CI] (m)",
            "z_e RMSE IQM [CI] (m)",
            "path error mean / median (m)",
            "CVaR95 (m)",
            "failed",
        ],
        rows,
    )
    eps = board["targets_m"]
    lines += [
        "",
        "## Fixed targets",
        "",
        "Share of runs that enter and then stay within |y_e| ≤ ε and |z_e| ≤ ε (from t = 0) to the end, "
        f"entering at least {_dwell(board)} before it (a later entry is censored: not reached), and the median "
        "time to it (never: fewer than half do). ECDFs per family, and pooled on a log time axis, in `ecdf.png`.",
        "",
    ]
    rows = []
    for fam in board["families"]:
        for r in by_family.get(fam["name"], []):
            cells = [f"{_num(r[f'reached_{e:g}'], '.0%')} ({_time(r[f'median_t_{e:g}'])})" for e in eps]
            rows.append([fam["name"], method_label(r["method"]), *cells])
    lines += _table(["family", "method", *(f"ε = {e:g} m" for e in eps)], rows)
    lines += ["", "## Inputs (medians of the peaks; saturation: share of steps at a limit, vehicle actuators)", ""]
    rows = []
    for fam in board["families"]:
        for r in by_family.get(fam["name"], []):
            sat = "/".join(_num(r[f"{s}_mean"], ".0%") for s in ("sat_prop", "sat_stern", "sat_rudder"))
            peaks = [_num(r[f"{p}_median"], ".1f") for p in ("peak_X", "peak_M", "peak_N")]
            rows.append([fam["name"], method_label(r["method"]), *peaks, sat])
    lines += _table(["family", "method", "X (N)", "M (N m)", "N (N m)", "propeller/stern/rudder"], rows)
    lines += ["", "## Probability of improvement (path error; row beats column on a random draw)", ""]
    rows = []
    for row in board["poi"]:
        rows.append([method_label(row["method"]), *poi_cells(board, row)])
    lines += _table(["P(row > column)", *map(method_label, methods)], rows)
    curves, taus = board["profiles"]["curves"], board["profiles"]["taus"]
    at = {t: min(range(len(taus)), key=lambda i, t=t: abs(taus[i] - t)) for t in (1.0, 2.0, 5.0)}
    lines += ["", "## Performance profiles (share of draws within τ × the best path error; `profiles.png`)", ""]
    lines += _table(
        ["method", "τ = 1 (best)", "τ = 2", "τ = 5"],
        [[method_label(m), *(_num(curves[m][i], ".0%") for i in at.values())] for m in methods],
    )
    excluded = [(f["name"], e) for f in board["families"] for e in f["excluded"]]
    if excluded:
        lines += ["", "## Not run", ""]
        lines += [f"- {name}: {e['why']}" for name, e in excluded]
    lines += ["", "Figures: `aggregates.png`, `profiles.png`, `ecdf.png`, `poi.png`.", ""]
    if compared_note:
        lines += [compared_note, ""]
    return "\n".join(lines)


def write_suite_report(folder: Path, board: dict[str, Any]) -> list[Path]:
    """scoreboard.md and the three figures into a suite's folder."""
    atomic_write_text(folder / "scoreboard.md", scoreboard_markdown(board))
    return [folder / "scoreboard.md", *suite_figures(folder, board)]


def suite_figures(folder: Path, board: dict[str, Any]) -> list[Path]:
    """aggregates.png, scores.png, profiles.png, ecdf.png and poi.png of a scoreboard, into its folder."""
    from auvbench.report import figures

    written = []
    drawers = (
        figures.fig_aggregates,
        figures.fig_score_distributions,
        figures.fig_profiles,
        figures.fig_target_ecdf,
        figures.fig_poi,
    )
    for name, draw in zip(FIGURES, drawers, strict=True):
        fig = draw(board)
        try:
            written += figures.save(fig, folder / name, ("png",))
        finally:
            figures.plt.close(fig)
    return written


def comparison_text(result: dict[str, Any], show_all: bool = False) -> str:
    """The lines `auvbench suite --compare` prints: the suites, then each significant difference."""
    diffs = result["differences"]
    counts = {v: sum(d["verdict"] == v for d in diffs) for v in ("significant", "within noise", "identical")}
    lines = []
    if not result["same_draws"]:
        lines.append(
            f"note: not the same draws ({result['suites'][0]} vs {result['suites'][1]}: their draws_hash differs); "
            "a difference may come from the conditions, not the methods"
        )
    elif not result["same_suite"]:
        lines.append("same draws; the methods' files differ (their suite_hash differs)")
    if result["versions"][0] != result["versions"][1]:
        lines.append(f"auvbench {result['versions'][0]} vs {result['versions'][1]}")
    for what, keys in (("only in A", result["only_in_a"]), ("only in B", result["only_in_b"])):
        if keys:
            lines.append(f"{what}: {', '.join(keys)}")
    for d in diffs:
        if d["verdict"] == "significant" or (show_all and d["verdict"] != "identical"):
            a, b = d["a"], d["b"]
            lines.append(
                f"{d['verdict']}: {d['family']} / {d['method']} / {d['statistic']}: "
                f"A {_num(a[0])} [{_num(a[1])}, {_num(a[2])}] vs B {_num(b[0])} [{_num(b[1])}, {_num(b[2])}]"
            )
    lines.append(
        f"{counts['significant']} significant difference(s) (95 % intervals apart), {counts['within noise']} within "
        f"noise, {counts['identical']} identical, of {len(diffs)} compared"
    )
    return "\n".join(lines)


# ------------------------------------------------------------------------------------ the report's section

SUITE_TITLE = "Where the methods stand across a suite"
#: The suites the report shows (`make suite` runs them), each with the methods it runs besides its baselines and
#: what it is for: the standard one over every family; the fin-vehicle one where the fin autopilots can fly.
REPORTED_SUITES = {
    "standard": ("all,ndo-absc-projected,alos3d-bs", "every scenario family"),
    "fin-vehicles": (
        "all,ndo-absc-projected,alos3d-bs,alos3d-smc,ilos-smc,"
        "results/learned/policy-tuning-remus-case2.yaml,results/learned/policy-tuning-realistic-case2.yaml",
        f"the vehicles with fins, where MSS's fin autopilots ({method_label('alos3d-smc')}, "
        f"{method_label('ilos-smc')}) and the two learned policies "
        "of `make train` (each trained on one family's vehicle, and flown on every family) can fly too",
    ),
}
REPORTED_SUITE = "standard"  # the one the findings quote


def draw_missing_suite_figures(out: Path) -> None:
    """The reported suites' figures, drawn from their stored scoreboard.json when a PNG is missing (the
    repository keeps the scoreboards' text, not their pictures)."""

    for name in REPORTED_SUITES:
        folder = Path(out) / "suites" / name
        if (folder / "scoreboard.json").is_file() and not all((folder / f"{n}.png").is_file() for n in FIGURES):
            suite_figures(folder, read_scoreboard(folder / "scoreboard.json"))


def suite_blocks(out: Path) -> list[tuple[str, Any]]:
    """The report's section on the stored scoreboards of the reported suites (`make suite`), or nothing."""
    blocks = []
    for name, (methods, scope) in REPORTED_SUITES.items():
        path = Path(out) / "suites" / name / "scoreboard.json"
        if path.is_file():
            blocks += _one_suite(read_scoreboard(path), name, methods, scope)
    return [("h2", SUITE_TITLE), *blocks] if blocks else []


def _plant_blocks(board: dict[str, Any]) -> list[tuple[str, Any]]:
    """The standing on the ideal-plant and on the real-vehicle families alone, when the suite has both."""
    import pandas as pd

    blocks: list[tuple[str, Any]] = []
    for plant, rows in board.get("aggregate_by_plant", {}).items():
        if rows and rows[0]["families"] < len(board["common_families"]):
            header, body = standing(rows)
            blocks += [("p", f"**On {PLANTS.get(plant, plant)} alone ({rows[0]['families']})**"),
                       ("table", pd.DataFrame(body, columns=header))]  # fmt: skip
            blocks += [("p", n) for n in [order_note(rows)] if n]
    return blocks


def _one_suite(board: dict[str, Any], name: str, chosen: str, scope: str) -> list[tuple[str, Any]]:
    """One scoreboard: its standing, each family's scores, the probability of improvement and the figures."""
    import pandas as pd

    methods = board["methods"]
    header, body = standing(board["aggregate"])
    head = pd.DataFrame(body, columns=header)
    by = {(r["family"], r["method"]): r for r in board["rows"]}
    per_family = pd.DataFrame(
        [
            {
                "family": f"{fam['group']} / {fam['name']}",
                **{
                    method_label(m): (
                        "not run"
                        if (fam["name"], m) not in by
                        else f"{_num(by[fam['name'], m]['score_iqm'], '.2f')} ({by[fam['name'], m]['failures']} failed)"
                    )
                    for m in methods
                },
            }
            for fam in board["families"]
        ]
    )
    poi = pd.DataFrame(
        [
            {
                "P(row beats column)": method_label(row["method"]),
                **dict(zip(map(method_label, methods), poi_cells(board, row), strict=True)),
            }
            for row in board["poi"]
        ]
    )
    folder = Path("suites") / name
    runs = sorted({f["runs"] for f in board["families"]})
    return [
        ("h3", f"The {name} suite: {scope}"),
        (
            "p",
            f"`auvbench suite {name} --method {chosen}` (`make suite`): "
            f"{len(board['families'])} scenario families in "
            f"{len({f['group'] for f in board['families']})} groups, {', '.join(map(str, runs))} paired draws "
            f"each, every method on the same draws. Full scoreboard: `{folder.as_posix()}/scoreboard.md`. "
            "The standing is by the mean normalised score, in which a failed run scores -1; the IQM, median and "
            "failure rate stand beside it, and the families are shown one by one below.",
        ),
        ("table", head),
        *[("p", n) for n in [order_note(board["aggregate"])] if n],
        *_plant_blocks(board),
        ("p", SCORE_NOTE),
        ("p", f"**Per family ({name}): IQM normalised score (failures of the draws)**"),
        ("table", per_family),
        ("p", f"**Probability of improvement ({name}, path error)**"),
        ("table", poi),
        ("image", ((folder / "aggregates.png").as_posix(), f"{name}, aggregate scores: {aggregate_message(board)}")),
        ("image", ((folder / "scores.png").as_posix(), f"{name}, score distributions: {score_message(board)}")),
        ("image", ((folder / "profiles.png").as_posix(), f"{name}, performance profiles: {profile_message(board)}")),
        ("image", ((folder / "ecdf.png").as_posix(), f"{name}, fixed-target ECDFs: {ecdf_message(board)}")),
        ("image", ((folder / "poi.png").as_posix(), f"{name}, probability of improvement: {poi_message(board)}")),
    ]


def suite_finding(out: Path) -> str | None:
    """The report's finding on the stored standard scoreboard: who leads by IQM score, and who fails often."""

    path = Path(out) / "suites" / REPORTED_SUITE / "scoreboard.json"
    if not path.is_file():
        return None
    board = read_scoreboard(path)
    rows = [r for r in ranked(board["aggregate"]) if r["score_mean"] is not None]
    if not rows:
        return None
    base = [r for r in rows if r["method"] in board["baselines"]]
    text = (
        f"across the {len(board['common_families'])} scenario families of the standard suite "
        f"({board['families'][0]['runs']} paired draws each), {method_label(rows[0]['method'])} has the best "
        f"mean normalised score, {_ci(rows[0], 'score_mean', '.2f')} (a failed run scores -1)"
    )
    if base and base[0] is not rows[0]:
        text += f"; of the paper's four, {method_label(base[0]['method'])} ({_ci(base[0], 'score_mean', '.2f')})"
    four_by_iqm = [r for r in by_iqm(rows) if r["method"] in board["baselines"]]
    if base and four_by_iqm and four_by_iqm[0] is not base[0]:
        text += (
            f"; by the IQM, which drops the worst quarter of the runs, {method_label(four_by_iqm[0]['method'])} "
            f"would lead the four ({_ci(four_by_iqm[0], 'score_iqm', '.2f')})"
        )
    failing = [r for r in rows if r["failure_rate"] is not None and r["failure_rate"] > 0.05]
    if failing:
        text += "; " + ", ".join(f"{method_label(r['method'])} fails {r['failure_rate']:.0%}" for r in failing)
        text += " of the draws"
    plants = board.get("aggregate_by_plant", {})
    if len(plants) == 2:
        leads = {p: ranked([r for r in v if r["method"] in board["baselines"]]) for p, v in plants.items()}
        text += (
            f"; of the four, {method_label(leads['ideal'][0]['method'])} leads on the ideal-plant families and "
            f"{method_label(leads['real'][0]['method'])} on the real-vehicle ones"
        )
    return text + f" ([suite](#{SUITE_TITLE.lower().replace(' ', '-')}))."
