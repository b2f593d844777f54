"""The summary of a learned policy (`auvbench train`): its search, its training objective, and where it stands
beside the study's methods on the held-out draws; and the report's section on the committed policies
(<results>/learned/*-summary.json, written by `make train`)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvbench.config.labels import method_label
from auvbench.report.tuning import _number, mean_ci
from auvbench.studies.training import LEARNING_RATE, SIGMA, TUNE_BUDGET
from auvbench.studies.tuning import RANK_METRICS


def learned_markdown(summary: dict[str, Any]) -> str:
    """<out>/learned/<name>-summary.md."""
    p, t, s0 = summary["provenance"], summary["training"], summary["initial"]
    name = p["trained_from"]
    curve = summary.get("curve_rows") or []
    lines = [
        f"# {method_label(name)} trained on {summary['study']}",
        "",
        f"OpenAI-ES, population {summary['population']} (and the mean), sigma {SIGMA}, Adam step {LEARNING_RATE}, "
        f"seed {summary['seed']}: {summary['generations']} generations, {summary['simulations']} simulations on "
        f"{p['training_draws']} training draws (seed {p['training_seed']}).",
        "",
        f"Training objective (the study's, with the graded failure and the progress term of "
        f"auvbench/studies/training.py): {s0['objective']:.4f} at the start -> {t['objective']:.4f} "
        f"(its study part {t['study']:.4f}, progress shortfall {t['shortfall']:.3f}).",
    ]
    for b in (TUNE_BUDGET, 4 * TUNE_BUDGET):
        best = best_within(curve, b) if b < summary["simulations"] else None
        if best is not None:
            lines.append(f"- best mean within {b} simulations: {best:.4f}")
    h = summary.get("heldout")
    if h:
        rows = heldout_rows(h)
        lines += [
            "",
            f"## Held-out evaluation: {h['runs']} draws, seed {h['seed']} (mean [95 % CI])",
            "",
            "| " + " | ".join(rows[0]) + " |",
            "|---|" + "---|" * (len(rows[0]) - 1),
        ]
        lines += ["| " + " | ".join(r.values()) + " |" for r in rows]
        lines += ["", _standing(h)]
    return "\n".join(lines) + "\n"


def heldout_rows(heldout: dict[str, Any]) -> list[dict[str, str]]:
    """One row per method of a held-out record: mean [CI] per metric, the failure rate, the median peak |N|."""
    rows = []
    for method, st in heldout["stats"].items():
        row = {"method": method_label(method), **{m: mean_ci(st[m]) for m in RANK_METRICS}}
        row["failed"] = f"{st['y_e_rmse']['failure_rate']:.1%}"
        row["peak N median"] = _number(st["peak_N"]["median"], ".0f")
        rows.append(row)
    return rows


LEARNED_TITLE = "A learned contender"


def _order(heldout: dict[str, Any]) -> list[str]:
    """The methods of a held-out record, fewest failed draws first, then the lowest mean y_e_rmse."""

    def key(method: str) -> tuple[float, float]:
        st = heldout["stats"][method]["y_e_rmse"]
        mean = st["mean"]
        return st["failure_rate"], float("inf") if mean is None else mean

    return sorted(heldout["stats"], key=key)


def _summaries(out: Path) -> list[dict[str, Any]]:
    from auvbench.core.jsonfile import read_json

    paths = sorted((Path(out) / "learned").glob("*-summary.json"))
    return [read_json(p, {"type": "object"}, "learned policy summary") for p in paths]


def best_within(curve: list[dict], budget: int) -> float | None:
    """The best mean objective of a training curve's generations within ``budget`` simulations (None if none
    fits)."""
    within = [c["mean"] for c in curve if c["simulations"] <= budget]
    return float(min(within)) if within else None


def _stored_best_within(out: Path, name: str, budget: int) -> float | None:
    """:func:`best_within` of a committed curve (<out>/learned/<name>-curve.csv), or None without it."""
    import pandas as pd

    path = Path(out) / "learned" / f"{name}-curve.csv"
    return best_within(pd.read_csv(path).to_dict("records"), budget) if path.is_file() else None


def learned_finding(out: Path) -> str | None:
    """One sentence per committed policy: where it stands on its held-out draws, beside the best method."""
    parts = []
    for summary in _summaries(out):
        h = summary.get("heldout")
        if not h:
            continue
        order = _order(h)
        learned = h["rankings"]["y_e_rmse"]["tuned"][0]
        st = h["stats"][learned]["y_e_rmse"]
        best = order[0] if order[0] != learned else order[1]
        b = h["stats"][best]["y_e_rmse"]
        text = (
            f"on {summary['study']} the network trained with {summary['simulations']} simulations stands "
            f"{order.index(learned) + 1} of {len(order)} on {h['runs']} held-out draws by mean (y_e RMSE "
            f"{mean_ci(st, 3)}, {st['failure_rate']:.0%} failed; the best other, {method_label(best)}: "
            f"{mean_ci(b, 3)}, "
            f"{b['failure_rate']:.0%} failed{_overlaps(h, learned, order)})"
        )
        early = _stored_best_within(out, Path(summary["file"]).stem, TUNE_BUDGET)
        if early is not None and summary["simulations"] > TUNE_BUDGET:
            text += (
                f", but within the {TUNE_BUDGET} simulations `make tune` gives each law its training objective "
                f"was still {early:.2f} (from {summary['initial']['objective']:.2f}; "
                f"{summary['training']['objective']:.2f} at the end)"
            )
        parts.append(text)
    return "; ".join(parts) + " ([a learned contender](#a-learned-contender))." if parts else None


def learned_blocks(out: Path) -> list[tuple[str, Any]]:
    """'A learned contender': per committed policy, its training, the held-out table beside the study's laws
    (default and tuned) and its training curve."""
    import pandas as pd

    summaries = _summaries(out)
    if not summaries:
        return []
    blocks: list[tuple[str, Any]] = [
        ("h2", LEARNED_TITLE),
        (
            "p",
            "A `policy` controller (a small network on the Gym environment's observations, evaluated inside the "
            "compiled engine at 10 Hz) trained by OpenAI-ES on a tuning study's training draws (`make train`), "
            "then judged on the same held-out draws as the laws `make tune` tuned on that study. The failure "
            "rate is shown beside each mean; a mean is over the draws the method survived.",
        ),
    ]
    for summary in summaries:
        t, s0, h = summary["training"], summary["initial"], summary.get("heldout")
        name = Path(summary["file"]).stem
        blocks.append(("h3", f"{method_label(name)}: trained on {summary['study']}"))
        blocks.append(
            (
                "p",
                f"{summary['generations']} generations, {summary['simulations']} simulations; training objective "
                f"{s0['objective']:.3f} at the seeded start -> {t['objective']:.3f}.",
            )
        )
        if h:
            blocks.append(("p", f"Held-out: {h['runs']} draws, seed {h['seed']} (mean [95 % CI])."))
            blocks.append(("table", pd.DataFrame(heldout_rows(h))))
            blocks.append(("p", _standing(h)))
        curve = Path("learned") / f"{name}-curve.png"
        if (Path(out) / curve).is_file():
            blocks.append(("image", (curve.as_posix(), f"{method_label(name)}: the training objective by generation")))
    return blocks


def _standing(heldout: dict[str, Any]) -> str:
    """One sentence: the methods ordered by failure rate, then by mean y_e_rmse over the draws they survived."""

    order = _order(heldout)
    learned = heldout["rankings"]["y_e_rmse"]["tuned"][0]
    return (
        "Standing on the held-out draws (fewest failed draws first, then the lowest mean y_e_rmse): "
        + ", ".join(map(method_label, order))
        + f"; {method_label(learned)} stands {order.index(learned) + 1} of {len(order)}"
        + _overlaps(heldout, learned, order)
        + "."
    )


def _overlaps(heldout: dict[str, Any], learned: str, order: list[str]) -> str:
    """'; its y_e_rmse interval overlaps A's and B's (their order is not established)' for the methods next
    to the policy in ``order`` with the same failure rate whose 95 % intervals of the mean overlap its own."""
    stats = {m: heldout["stats"][m]["y_e_rmse"] for m in order}
    own = stats[learned]
    if own["mean"] is None:
        return ""
    near = []
    i = order.index(learned)
    for j in (i - 1, i + 1):
        if 0 <= j < len(order):
            other = stats[order[j]]
            same = other["failure_rate"] == own["failure_rate"] and other["mean"] is not None
            if same and other["mean_ci_low"] <= own["mean_ci_high"] and own["mean_ci_low"] <= other["mean_ci_high"]:
                near.append(method_label(order[j]))
    if not near:
        return ""
    return f"; its y_e_rmse interval overlaps {' and '.join(near)}'s (the order between them is not established)"
