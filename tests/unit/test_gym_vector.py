"""The vector environment: N single environments bit for bit (seeds, draws, actions, failures, autoreset),
Gymnasium's vector API, and its bad input."""

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

import auvbench.gym  # noqa: E402,F401  (registers the environment)
from auvbench.core.errors import ConfigError, UsageError  # noqa: E402
from auvbench.gym.vector import PathFollowingVectorEnv  # noqa: E402


@pytest.fixture(autouse=True)
def _compiled(vector_env_compiled):
    """The vector step compiled once per session (tests/conftest.py)."""


def _single(**kw):
    return gymnasium.make("auvbench/PathFollowing-v0", **kw).unwrapped


def test_sub_environment_i_is_the_single_environment_seeded_seed_plus_i():
    """Three sub-environments on the REMUS study's draws, over two threads: env 0 flies the method's own
    commands, env 1 random actions (clipped past +-1), env 2 hard over until it fails and is reset on the next
    step; each is its single environment, observation, reward and flags, bit for bit."""
    kw = dict(study="remus-case2")
    venv = gymnasium.make_vec("auvbench/PathFollowing-v0", num_envs=3, threads=2, **kw)
    assert isinstance(venv, PathFollowingVectorEnv) and venv.observation_space.shape == (3, 19)
    singles = [_single(**kw) for _ in range(3)]
    obs, info = venv.reset(seed=7)
    infos = []
    for i, env in enumerate(singles):
        o, inf = env.reset(seed=7 + i)
        assert np.array_equal(o, obs[i])
        infos.append(inf)
    rng = np.random.default_rng(0)
    ended, failed, resets = np.zeros(3, dtype=bool), 0, 0
    for k in range(320):
        actions = np.stack([infos[0]["reference_action"], rng.uniform(-1.5, 1.5, 3), np.ones(3)])
        if failed:  # after its failure env 2 follows its method
            actions[2] = infos[2]["reference_action"]
        obs, reward, term, trunc, info = venv.step(actions)
        for i, env in enumerate(singles):
            if ended[i]:  # Gymnasium's next-step autoreset: the single environment's reset(), unseeded
                o, infos[i] = env.reset()
                assert np.array_equal(o, obs[i]) and reward[i] == 0.0 and not term[i] and not trunc[i]
                resets += 1
                continue
            o, r, te, tr, infos[i] = env.step(actions[i])
            assert np.array_equal(o, obs[i]) and r == reward[i] and te == term[i] and tr == trunc[i], (k, i)
            assert np.array_equal(infos[i]["reference_action"], info["reference_action"][i])
        failed += int(term[2])
        ended = term | trunc
    assert failed and resets  # the hard-over run failed (at about 26 s) and came back
    venv.close()


def test_a_vector_rollout_of_the_reference_law_reaches_the_duration_without_failing():
    venv = PathFollowingVectorEnv(num_envs=2, scenario="remus-case2", threads=1)
    _, info = venv.reset(seed=0)
    steps = round(venv.envs[0].scenario.duration * 10)  # at 10 Hz
    for _ in range(steps):
        _, _, term, trunc, info = venv.step(info["reference_action"])
        assert not term.any()
    assert trunc.all() and np.all(info["t"] == venv.envs[0].scenario.duration)
    obs, reward, term, trunc, info = venv.step(info["reference_action"])  # both start again
    assert np.all(info["t"] == 0.0) and np.all(reward == 0.0) and not (term | trunc).any()


def test_bad_input_is_a_clear_error():
    with pytest.raises(UsageError, match="num_envs"):
        PathFollowingVectorEnv(num_envs=0, scenario="remus-case2")
    with pytest.raises(UsageError, match="render"):
        PathFollowingVectorEnv(num_envs=2, scenario="remus-case2", render_mode="rgb_array")
    venv = PathFollowingVectorEnv(num_envs=2, scenario="remus-case2", threads=1)
    with pytest.raises(UsageError, match="reset"):
        venv.step(np.zeros((2, 3)))
    venv.reset(seed=0)
    with pytest.raises(UsageError, match=r"shape \(2, 3\)"):
        venv.step(np.zeros(3))
    with pytest.raises(UsageError, match="finite"):
        venv.step(np.full((2, 3), np.nan))
    with pytest.raises(UsageError, match="seed"):
        venv.reset(seed=[1, 2, 3])
    with pytest.raises(ConfigError, match="unknown scenario"):
        PathFollowingVectorEnv(num_envs=2, scenario="no-such-scenario")
