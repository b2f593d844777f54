"""The bench's speed targets (issues 27 and 29), each figure beside its own: part of :mod:`auvbench.cli.bench`
(`make bench`), never asserted in a test."""

from __future__ import annotations

#: What issues 27 and 29 ask of each figure (`make bench` prints each beside its target; never asserted in a test).
TARGETS = {
    "us_per_rk4_step": ("<=", 1.3, "us per RK4 step, ideal case-2 run, each paper method"),
    "study_8_runs_s": ("<=", 1.5, "s, auvbench run all --method all end to end"),
    "cold_compile_s": ("<=", 20.0, "s of compile, first auvbench run case2 after an install"),
    "cold_compile_lanes_s": ("<=", 40.0, "s of compile, first study on lanes"),
    "robustness_study": (">=", 150.0, "simulations/s, auvbench montecarlo robustness-case2 --n 200"),
    "gym_vector_env_steps_per_s": (">=", 50000.0, "env steps/s, the Gymnasium vector env of 64 remus-case2 envs"),
    "calibration": (">=", 25.0, "of 32 cells within 15 % of Tables 2-3, every ordering kept (make calibrate; read)"),
}


def against_targets(doc: dict) -> dict[str, dict]:
    """Each measured figure of :data:`TARGETS` with its target and whether it is met (worst method for the
    per-step figure)."""
    out = {}
    for key, (sense, target, what) in TARGETS.items():
        if key not in doc:
            continue
        value, kept = doc[key], True  # kept: the calibration's orderings, which its target also asks
        if key == "us_per_rk4_step":
            value = max(v["median"] for v in value.values())
        elif key == "gym_vector_env_steps_per_s":
            if "64" not in value:  # gymnasium not installed
                continue
            value = value["64"]["median"]
        elif key == "calibration":
            if not value:  # no results/calibration.json beside the bench's record
                continue
            kept, value = value["orderings_kept"] == value["orderings"], value["cells_within_15pct"]
        elif isinstance(value, dict):
            value = value["median"]
        met = (value <= target if sense == "<=" else value >= target) and kept
        out[key] = {"value": float(value), "target": f"{sense} {target:g}", "met": bool(met), "what": what}
    return out
