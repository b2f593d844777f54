"""The Gymnasium environment: Gymnasium's own checks, its spaces, and the equality with `auvbench run`."""

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

import auvbench.gym  # noqa: E402,F401  (registers the environment)
from auvbench.config import load_method, load_scenario  # noqa: E402
from auvbench.core.errors import ConfigError, UsageError  # noqa: E402
from auvbench.gym.env import N_OBS  # noqa: E402
from auvbench.runs.runner import run  # noqa: E402


def _make(**kw):
    return gymnasium.make("auvbench/PathFollowing-v0", **kw).unwrapped


@pytest.mark.parametrize("scenario", ["remus-case2", "case2"])
def test_gymnasiums_env_checker_passes(scenario):
    from gymnasium.utils.env_checker import check_env

    env = _make(scenario=scenario, render_mode="rgb_array")
    check_env(env, skip_render_check=False)
    assert env.observation_space.shape == (N_OBS,) and env.action_space.shape == (3,)
    env.reset(seed=1)
    frame = env.render()
    assert frame.ndim == 3 and frame.shape[2] == 3 and frame.dtype == np.uint8


def test_a_rollout_of_the_reference_law_is_auvbench_run():
    """Feeding back the method's own commands reproduces `auvbench run` of the method, sample for sample."""
    env = _make(scenario="realistic-case2", method="ilos-ndobs")
    _, info = env.reset(seed=0)
    errors, done = [(info["y_e"], info["z_e"])], False
    while not done:
        _, _, term, trunc, info = env.step(info["reference_action"])
        errors.append((info["y_e"], info["z_e"]))
        done = term or trunc
    assert trunc and not term
    sc = load_scenario("realistic-case2", {"output_interval": 0.1})
    res = run(sc, load_method("ilos-ndobs"))
    cols = [res.signal_names.index("y_e"), res.signal_names.index("z_e")]
    assert np.array_equal(np.array(errors), res.signals[:, cols])


def test_rewards_terminations_and_clipping():
    env = _make(scenario="realistic-case2")
    env.reset(seed=0)
    _, r, term, trunc, info = env.step(np.array([5.0, 0.0, 0.0]))  # clipped to full rpm
    assert r < 0 and not term and not trunc and info["failure"] == ""
    env = _make(scenario="remus-case2")
    env.reset(seed=0)
    steps, term = 0, False
    while not term:  # hard over on both fins: REMUS dives past its limits and fails
        _, r, term, trunc, info = env.step(np.array([1.0, 1.0, 1.0]))
        steps += 1
        assert not trunc
    assert r == -env.failure_penalty and info["failure"]


def test_bad_input_is_a_clear_exception():
    with pytest.raises(ConfigError):
        _make(scenario="no-such-scenario")
    env = _make(scenario="realistic-case2")
    with pytest.raises(UsageError, match="reset"):
        env.step(np.zeros(3))
    env.reset(seed=0)
    with pytest.raises(UsageError, match="action"):
        env.step(np.zeros(2))
    with pytest.raises(UsageError, match="action"):
        env.step(np.array([np.nan, 0.0, 0.0]))
    from auvbench.gym.env import PathFollowingEnv

    with pytest.raises(UsageError, match="render_mode"):
        PathFollowingEnv(scenario="realistic-case2", render_mode="human")


def test_a_study_draw_is_the_studys_run_and_seeds_repeat():
    """reset(options={"run": k}) is run k of the study (its draws and sensor errors), bit for bit."""
    from auvbench.config import load_study
    from auvbench.core.layout import sx
    from auvbench.runs.runner import prepare
    from auvbench.sim import engine
    from auvbench.studies.study import draw_conditions, plant_keys

    env = _make(study="remus-case2")
    _, info = env.reset(options={"run": 7})
    errors = [info["y_e"]]
    for _ in range(300):
        _, _, term, trunc, info = env.step(info["reference_action"])
        errors.append(info["y_e"])
    st = load_study("remus-case2")
    sc, me = st.scenario, load_method("ilos-ndobs")
    inp = prepare(sc, me, draw_conditions(st, 7), None, plant_keys(st), run=7)._replace(every=sc.control_every)
    out = engine.simulate(inp)
    assert np.array_equal(np.array(errors), out.signals[: len(errors), sx.y_e])
    first, _ = env.reset(seed=5)
    again, _ = env.reset(seed=5)
    other, _ = env.reset(seed=6)
    assert np.array_equal(first, again) and not np.array_equal(first, other)
    with pytest.raises(UsageError, match="run index"):
        env.reset(options={"run": -1})
    with pytest.raises(UsageError, match="not both"):
        _make(scenario="remus-case2", study="remus-case2")


@pytest.mark.parametrize("scenario", ["realistic-case2", "remus-case2"])
def test_the_engines_policy_sees_the_envs_observation(scenario):
    """Under a policy method the engine's commands at each sample are the network (here in numpy) of the env's
    observation: the env and the engine's policy controller see the same vector; and the rollout that holds
    them is `auvbench run` of the policy."""
    from auvbench.model.control.policy import unflatten
    from auvbench.sim.observe import OBS_SCALE
    from tests.unit.test_policy import numpy_mlp

    env = _make(scenario=scenario, method="policy")
    method = load_method("policy")
    layers = unflatten(method.policy.weights, method.policy.sizes)
    obs, info = env.reset(seed=0)
    errors, done = [(info["y_e"], info["z_e"])], False
    while not done:
        expected = numpy_mlp(layers, obs / np.array(OBS_SCALE))
        np.testing.assert_allclose(info["reference_action"], expected, rtol=1e-12, atol=1e-14)
        obs, _, term, trunc, info = env.step(info["reference_action"])
        errors.append((info["y_e"], info["z_e"]))
        done = term or trunc
    res = run(load_scenario(scenario, {"output_interval": 0.1}), method)
    cols = [res.signal_names.index("y_e"), res.signal_names.index("z_e")]
    assert np.array_equal(np.array(errors), res.signals[: len(errors), cols])


@pytest.mark.parametrize("scenario", ["realistic-case2", "remus-case2"])
def test_the_curvature_observations_are_the_path_frames_turn_rates_per_metre(scenario):
    """Observations 15-18, c_u and c_f at the virtual target and 10 m of arc ahead, against central finite
    differences of the path frame's angles (eq. 5) along the arc: d(psi_f)/d(arc), d(theta_f)/d(arc)."""
    from auvbench.core.layout import ix
    from auvbench.model.paths import frame_angles, path_point
    from auvbench.sim.observe import CURVATURE_AHEAD

    env = _make(scenario=scenario)
    pr = env._pr
    obs, info = env.reset(seed=0)
    for _ in range(400):  # 40 s on: into the S-curve's bend
        obs, *_, info = env.step(info["reference_action"])
    s = env._stepper.sample.X[ix.s]

    def turn_rates(s0):
        def angles(s_):
            p = path_point(pr.path_kind, pr.path_prm, s_)
            return np.array(frame_angles(p[3], p[4], p[5])), np.linalg.norm(p[3:6])

        h = 1e-4
        (a_plus, _), (a_minus, _), (_, speed) = angles(s0 + h), angles(s0 - h), angles(s0)
        d_theta, d_psi = (a_plus - a_minus) / (2 * h) / speed  # per metre of arc
        return d_psi, d_theta, speed

    cu, cf, speed = turn_rates(s)
    cu_ahead, cf_ahead, _ = turn_rates(s + CURVATURE_AHEAD / speed)
    np.testing.assert_allclose(obs[15:19], [cu, cf, cu_ahead, cf_ahead], rtol=1e-6, atol=1e-10)
    assert abs(obs[15]) > 1e-4  # the bend: a curvature the test can see
