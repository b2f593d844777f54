"""The Gymnasium environment's speed (issue 29): part of :mod:`auvbench.cli.bench` (`make bench`), never
asserted in a test."""

from __future__ import annotations

import time

import numpy as np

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
    return {name: _rates(gymnasium.make(auvbench.gym.ENV_ID, scenario=name), repeats, steps) for name in ENV_SCENARIOS}


def _rates(env, repeats: int, steps: int, n_envs: int = 0) -> dict[str, float]:
    """Median, min and max env steps/s of ``steps`` steps of the method's own commands, ``repeats`` times
    from the same reset; a single env (n_envs 0) is reset at an episode's end, a vector env of ``n_envs``
    autoresets its sub-environments."""
    _, info = env.reset(seed=0)
    env.step(info["reference_action"])  # the first call loads the compiled code
    rates = []
    for _ in range(repeats):
        _, info = env.reset(seed=0)
        start = time.perf_counter()
        for _ in range(steps):
            _, _, term, trunc, info = env.step(info["reference_action"])
            if not n_envs and (term or trunc):
                _, info = env.reset()
        rates.append(max(n_envs, 1) * steps / (time.perf_counter() - start))
    env.close()
    return {"median": float(np.median(rates)), "min": float(np.min(rates)), "max": float(np.max(rates))}


#: The vector environment's sizes in the bench (issue 29 asks for 8 and 64) and its scenario.
VECTOR_SIZES = (8, 64)
VECTOR_SCENARIO = "remus-case2"


def vector_env_speed(repeats: int, steps: int = 300) -> dict[str, dict[str, float]]:
    """Sub-environment steps/s of :class:`auvbench.gym.vector.PathFollowingVectorEnv` (default threads: the
    machine's cores) at each of :data:`VECTOR_SIZES`, ``steps`` vector steps of the method's own commands
    (one episode of remus-case2 is 300; finished sub-environments autoreset); {} without gymnasium."""
    try:
        import gymnasium

        import auvbench.gym  # noqa: F401
    except ImportError:
        return {}
    return {
        str(n): _rates(gymnasium.make_vec(auvbench.gym.ENV_ID, num_envs=n, scenario=VECTOR_SCENARIO), repeats, steps, n)
        for n in VECTOR_SIZES
    }
