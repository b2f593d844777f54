"""The summary of a learned policy (`auvbench train`): its search, its training objective, and where it stands
beside the study's methods on the held-out draws."""

from __future__ import annotations

from typing import Any

from auvbench.report.tuning import _number, mean_ci
from auvbench.studies.training import LEARNING_RATE, SIGMA
from auvbench.studies.tuning import RANK_METRICS


def learned_markdown(summary: dict[str, Any]) -> str:
    """<out>/learned/<name>-summary.md."""
    p, t, s0 = summary["provenance"], summary["training"], summary["initial"]
    name = p["trained_from"]
    curve = summary.get("curve_rows") or []
    lines = [
        f"# {name} trained on {summary['study']}",
        "",
        f"OpenAI-ES, population {summary['population']} (and the mean), sigma {SIGMA}, Adam step {LEARNING_RATE}, "
        f"seed {summary['seed']}: {summary['generations']} generations, {summary['simulations']} simulations on "
        f"{p['training_draws']} training draws (seed {p['training_seed']}).",
        "",
        f"Training objective (the study's, with the graded failure and the progress term of "
        f"auvbench/studies/training.py): {s0['objective']:.4f} at the start -> {t['objective']:.4f} "
        f"(its study part {t['study']:.4f}, progress shortfall {t['shortfall']:.3f}).",
    ]
    if curve:
        by = {c["simulations"]: c["mean"] for c in curve}
        marks = [b for b in (1024, 4096) if b < summary["simulations"]]
        for b in marks:
            best = min((m for n, m in by.items() if n <= b), default=None)
            if best is not None:
                lines.append(f"- best mean within {b} simulations: {best:.4f}")
    h = summary.get("heldout")
    if h:
        lines += [
            "",
            f"## Held-out evaluation: {h['runs']} draws, seed {h['seed']} (mean [95 % CI])",
            "",
            "| method | " + " | ".join(RANK_METRICS) + " | failed | peak N median |",
            "|---|" + "---|" * (len(RANK_METRICS) + 2),
        ]
        for method, st in h["stats"].items():
            cells = [mean_ci(st[m]) for m in RANK_METRICS]
            lines.append(
                f"| {method} | " + " | ".join(cells)
                + f" | {st['y_e_rmse']['failure_rate']:.1%} | {_number(st['peak_N']['median'], '.0f')} |"
            )  # fmt: skip
        lines += ["", _standing(h)]
    return "\n".join(lines) + "\n"


def _standing(heldout: dict[str, Any]) -> str:
    """One sentence: the methods ordered by failure rate, then by mean y_e_rmse over the draws they survived."""

    def key(method: str) -> tuple[float, float]:
        st = heldout["stats"][method]["y_e_rmse"]
        mean = st["mean"]
        return st["failure_rate"], float("inf") if mean is None else mean

    order = sorted(heldout["stats"], key=key)
    learned = heldout["rankings"]["y_e_rmse"]["tuned"][0]
    return (
        "Standing on the held-out draws (fewest failed draws first, then the lowest mean y_e_rmse): "
        + ", ".join(order)
        + f"; the learned policy ({learned}) is {order.index(learned) + 1} of {len(order)}."
    )
