"""The bench's speed targets (issue 27), each figure beside its own, and the Gymnasium environment's speed
(issue 29): parts of :mod:`auvbench.cli.bench` (`make bench`), never asserted in a test."""

from __future__ import annotations

import time

import numpy as np

#: What issue 27 asks of each figure (`make bench` prints each beside its target; never asserted in a test).
TARGETS = {
    "us_per_rk4_step": ("<=", 1.3, "us per RK4 step, ideal case-2 run, each paper method"),
    "study_8_runs_s": ("<=", 1.5, "s, auvbench run all --method all end to end"),
    "cold_compile_s": ("<=", 20.0, "s of compile, first auvbench run case2 after an install"),
    "cold_compile_lanes_s": ("<=", 40.0, "s of compile, first study on lanes"),
    "robustness_study": (">=", 150.0, "simulations/s, auvbench montecarlo robustness-case2 --n 200"),
}


def against_targets(doc: dict) -> dict[str, dict]:
    """Each measured figure of :data:`TARGETS` with its target and whether it is met (worst method for the
    per-step figure)."""
    out = {}
    for key, (sense, target, what) in TARGETS.items():
        if key not in doc:
            continue
        value = doc[key]
        if key == "us_per_rk4_step":
            value = max(v["median"] for v in value.values())
        elif isinstance(value, dict):
            value = value["median"]
        met = value <= target if sense == "<=" else value >= target
        out[key] = {"value": float(value), "target": f"{sense} {target:g}", "met": bool(met), "what": what}
    return out


#: The environment's scenarios in the bench: a fin vehicle of Table 1 and REMUS 100 (both 10 Hz control).
ENV_SCENARIOS = ("realistic-case2", "remus-case2")


def env_speed(repeats: int, steps: int = 3000) -> dict[str, dict[str, float]]:
    """Steps/s of one :mod:`auvbench.gym` environment per scenario, stepped with the method's own commands
    (``info["reference_action"]``) for ``steps`` steps (re-reset at an episode's end); {} without gymnasium."""
    try:
        import gymnasium

        import auvbench.gym  # noqa: F401
    except ImportError:
        return {}
    out = {}
    for name in ENV_SCENARIOS:
        env = gymnasium.make("auvbench/PathFollowing-v0", scenario=name)
        _, info = env.reset(seed=0)
        env.step(info["reference_action"])  # the loops' first calls load their compiled code
        rates = []
        for _ in range(repeats):
            _, info = env.reset(seed=0)
            start = time.perf_counter()
            for _ in range(steps):
                _, _, term, trunc, info = env.step(info["reference_action"])
                if term or trunc:
                    _, info = env.reset()
            rates.append(steps / (time.perf_counter() - start))
        out[name] = {"median": float(np.median(rates)), "min": float(np.min(rates)), "max": float(np.max(rates))}
    return out
