"""The sweeps of the real-vehicle sections: per sweep point every method's failure rate and median errors,
with the sweep's figure. The realistic section and the REMUS section show the sweeps of their scenarios."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from auvbench.config.labels import short_label
from auvbench.report.captions import sweep_message
from auvbench.report.evidence import Study, read_study

KEYS = ("y_e_rmse", "z_e_rmse")
#: Heading and meaning of the realism sweeps' parameters (runner.SWEEP_PARAMS).
SWEEP_TEXT = {
    "actuators.scale": (
        "Fin authority",
        "the scale multiplies both fin areas; 1 is the Table 1 vehicle file's fins (15.3 N m at 1.8 m/s and 15 deg), "
        "0.34 the moment of Prestero's tabulated REMUS fins (5.2 N m), 0.15 and 0.21 Fossen's simulator's rudder "
        "and stern planes (2.3 and 3.2 N m): scenarios/vehicles/table1.yaml gives the sources",
    ),
    "guidance.adaptation_scale": (
        "Adaptation gain",
        "the scale multiplies k_alpha and k_beta of the ALOS methods (I, IV); 1 is the paper's 0.5, 0.1 is 0.05 "
        "and 2 is 1.0; LOS+NDOBS has no adaptation and is the unaffected reference",
    ),
    "sensors.scale": (
        "Navigation noise",
        "scale 1 is the scenario's navigation errors, 0 is perfect navigation, the scale multiplies every sigma",
    ),
}


def sweep_table(study: Study):
    """Per sweep point: every method's failure rate and median y_e / z_e RMSE."""
    import pandas as pd

    s = study.summary
    rows = []
    for p, values in enumerate(study.points):
        row = {k: f"{v:.3g}" for k, v in values.items()}
        for m in study.methods:
            y, z = (s[(s["point"] == p) & (s["method"] == m) & (s["metric"] == k)].iloc[0] for k in KEYS)
            med = "-" if y["n_ok"] == 0 else f"{y['median']:.2f} / {z['median']:.2f} m"
            row[short_label(m)] = f"{y['failure_rate']:.0%} failed, {med}"
        rows.append(row)
    return pd.DataFrame(rows)


def sweep_blocks(out: Path, wanted: Callable[[str], bool]) -> list[tuple[str, Any]]:
    """A heading, a sentence, the table and the figures of every finished sweep stored under out whose
    scenario is ``wanted``."""
    blocks: list[tuple[str, Any]] = []
    for path in sorted(Path(out).glob("studies/*/sweep-*/study.json")):
        sweep = read_study(out, path)
        if sweep is None or not wanted(sweep.scenario):
            continue
        params = list(sweep.points[0]) if sweep.points and sweep.points[0] else []
        title, scale = SWEEP_TEXT.get(params[0] if len(params) == 1 else "", ("Sweep", "see the study file"))
        blocks.append(("h3", f"{title}: {sweep.name} (sweep of {', '.join(params) or '-'})"))
        blocks.append(
            (
                "p",
                f"Failure rate and median y_e / z_e RMSE over {sweep.runs} draw(s) per point "
                f"(`{sweep.summary_link}`); {scale}.",
            )
        )
        blocks.append(("table", sweep_table(sweep)))
        for param in params:
            figure = (sweep.folder / "figures" / f"sweep-{param}.png").as_posix()
            blocks.append(("image", (figure, f"{sweep.name}: {sweep_message(sweep, param)}")))
    return blocks
