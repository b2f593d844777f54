"""'What breaks which method': the factor attribution of a realistic case (`auvbench factors`, stored under
<out>/factors/<case>/factors.json) as a table, its figure and one sentence of what it shows."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auvbench.config.labels import short_label
from auvbench.core.errors import AuvbenchError
from auvbench.core.jsonfile import read_json
from auvbench.studies.factors import factors_table


def read_factors(out: Path, case: str) -> list[dict[str, Any]] | None:
    """The stored rows of a case's attribution, or None when there is none (or it is not ours)."""
    path = Path(out) / "factors" / case / "factors.json"
    try:
        rows = read_json(path, kind="factors table")["rows"]
        return rows if rows and all({"configuration", "method", "failed"} <= set(r) for r in rows) else None
    except (AuvbenchError, ValueError, KeyError, TypeError):
        return None


def _failing(rows, configuration: str) -> list[str]:
    return [r["method"] for r in rows if r["configuration"] == configuration and r["failed"]]


def _methods(names: list[str], verb: str, none: str) -> str:
    """'IV fails', 'II, IV fail' or the ``none`` phrase."""
    if not names:
        return none
    return f"{', '.join(short_label(m) for m in names)} {verb if len(names) == 1 else verb[:-1]}"


def factors_sentence(rows: list[dict[str, Any]]) -> str:
    """Which methods each factor fails on its own, which of those each change of the fins saves, and which fail
    with every factor on (the scenario as it is)."""
    confs = list(dict.fromkeys(r["configuration"] for r in rows))
    methods = list(dict.fromkeys(r["method"] for r in rows))
    singles = [c for c in confs if "+" not in c and "," not in c and c not in ("ideal", "fins")]
    parts = [f"{c} alone: {_methods(_failing(rows, c), 'fails', 'no method fails')}" for c in singles]
    base = "actuators" if "actuators" in confs else "fins"
    broken = set(_failing(rows, base)) if base in confs else set()
    changes = [c for c in confs if c.startswith(f"{base}, ")]
    if broken and changes:
        saved = [
            f"with {c[len(base) + 2 :]}: "
            + _methods([m for m in methods if m in broken and m not in _failing(rows, c)], "survives", "none survive")
            for c in changes
        ]
        parts.append(f"of the methods the {base} fail, " + ", ".join(saved))
    together = [r["configuration"] for r in rows if r.get("group") == "factors"]
    if together:  # the last of the factor configurations: every factor on, the scenario as it is
        parts.append(f"all together: {_methods(_failing(rows, together[-1]), 'fails', 'no method fails')}")
    return "; ".join(parts) + "."


def factor_blocks(out: Path, case: str) -> list[tuple[str, Any]]:
    """The heading, the sentence, the table and the figure of a case's stored attribution (nothing without)."""
    rows = read_factors(out, case)
    if rows is None:
        return []
    return [
        ("h3", f"What breaks which method: {case}"),
        (
            "p",
            "Each realism factor switched on alone, in pairs and all together, and within the fins their limits, "
            "lags and side forces one at a time (auvbench/studies/factors.py; `auvbench factors`); y_e / z_e RMSE in m "
            f"and the stern-plane / rudder saturation, or when the run fails (`factors/{case}/factors.md`). "
            + factors_sentence(rows),
        ),
        ("table", factors_table(rows)),
        ("image", (f"factors/{case}/factors.png", f"{case}, what breaks which method: {factors_sentence(rows)}")),
    ]
