"""The policy controller: its network against numpy, its weights files, its method files and where it runs."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from auvbench.config import load_method, load_scenario
from auvbench.core.errors import ConfigError
from auvbench.model.control.policy import (
    N_INPUTS,
    N_OUTPUTS,
    RELU,
    TANH,
    flatten,
    forward,
    initial_weights,
    layer_sizes,
    n_weights,
    policy_record,
    read_weights,
    unflatten,
    write_weights,
)


def numpy_mlp(layers, x, activation="tanh"):
    """The network written with numpy's matrix products: tanh or relu hidden layers, a tanh output."""
    h = np.asarray(x, dtype=float)
    for i, (W, b) in enumerate(layers):
        z = W @ h + b
        h = np.tanh(z) if i == len(layers) - 1 or activation == "tanh" else np.maximum(z, 0.0)
    return h


@pytest.mark.parametrize(("activation", "code"), [("tanh", TANH), ("relu", RELU)])
def test_the_engines_network_is_the_matrix_products(activation, code):
    sizes = layer_sizes([8, 5])
    rng = np.random.default_rng(3)
    layers = [(rng.normal(0, 1, (b, a)), rng.normal(0, 1, b)) for a, b in zip(sizes[:-1], sizes[1:], strict=True)]
    p = policy_record(flatten(layers), sizes, code, np.ones(3))
    for _ in range(20):
        x = rng.normal(0, 2, N_INPUTS)
        out = forward(p, x)
        assert out.shape == (N_OUTPUTS,) and np.all(np.abs(out) <= 1.0)
        np.testing.assert_allclose(out, numpy_mlp(layers, x, activation), rtol=1e-13, atol=1e-15)


def test_a_hand_computed_network():
    """19 inputs, one hidden unit, 3 outputs: tanh(w . x + b) by hand."""
    sizes = (19, 1, 3)
    W0, b0 = np.full((1, 19), 0.1), np.array([0.2])
    W1, b1 = np.array([[1.0], [-2.0], [0.0]]), np.array([0.0, 0.0, 0.5])
    x = np.arange(19.0) / 19.0  # sum = 9, so the hidden unit is tanh(0.9 + 0.2)
    h = np.tanh(1.1)
    expected = np.tanh([h, -2.0 * h, 0.5])
    p = policy_record(flatten([(W0, b0), (W1, b1)]), sizes, TANH, np.ones(3))
    np.testing.assert_allclose(forward(p, x), expected, rtol=1e-15)


@given(st.lists(st.integers(1, 12), min_size=0, max_size=3), st.integers(0, 2**31))
def test_flatten_and_unflatten_are_inverse(hidden, seed):
    sizes = layer_sizes(hidden)
    flat = np.random.default_rng(seed).normal(size=n_weights(sizes))
    layers = unflatten(flat, sizes)
    assert [W.shape for W, _ in layers] == [(b, a) for a, b in zip(sizes[:-1], sizes[1:], strict=True)]
    assert np.array_equal(flatten(layers), flat)


def test_the_seeded_start_is_repeatable_and_commands_little():
    sizes = layer_sizes([16])
    a, b = initial_weights(sizes, 0), initial_weights(sizes, 0)
    assert np.array_equal(a, b) and not np.array_equal(a, initial_weights(sizes, 1))
    p = policy_record(a, sizes, TANH, np.ones(3))
    x = np.random.default_rng(0).normal(size=(200, N_INPUTS))
    assert np.max(np.abs([forward(p, xi) for xi in x])) < 0.5  # small first commands: the output layer is a tenth


def test_a_weights_file_round_trips(tmp_path):
    sizes = layer_sizes([4])
    flat = np.random.default_rng(1).normal(size=n_weights(sizes))
    path = write_weights(tmp_path / "w.npz", flat, sizes)
    assert np.array_equal(read_weights(path, sizes, "m.yaml: controller.weights"), flat)


def _text(path, text):
    path.write_text(text)
    return path


def _npz(path, **arrays):
    np.savez(path, **arrays)
    return path


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda p: p / "none.npz", "no weights file at"),
        (lambda p: _text(p / "bad.npz", "not a zip"), "not a readable .npz"),
        (lambda p: _npz(p / "w.npz", W0=np.zeros((4, 19))), r"holds W0; expected W0 \(4, 19\), b0 \(4,\), W1 \(3, 4\)"),
        (lambda p: _npz(p / "w.npz", W0=np.zeros((4, 14)), b0=np.zeros(4), W1=np.zeros((3, 4)), b1=np.zeros(3)),
         r"W0 \(4, 14\), b0 \(4,\); expected"),
        (lambda p: _npz(p / "w.npz", W0=np.full((4, 19), np.nan), b0=np.zeros(4), W1=np.zeros((3, 4)), b1=np.zeros(3)),
         "not finite"),
        (lambda p: _npz(p / "w.npz", W0=np.zeros((4, 19), bool), b0=np.zeros(4), W1=np.zeros((3, 4)), b1=np.zeros(3)),
         "must be numbers"),
    ],
)  # fmt: skip
def test_a_bad_weights_file_is_one_line_naming_the_key(tmp_path, make, message):
    with pytest.raises(ConfigError, match=message) as err:
        read_weights(make(tmp_path), layer_sizes([4]), "m.yaml: controller.weights")
    assert str(err.value).startswith("m.yaml: controller.weights: ") and "\n" not in str(err.value)


def test_the_bundled_policy_loads_and_its_weights_are_recorded(tmp_path):
    m = load_method("policy")
    assert m.controller == "policy" and m.policy.sizes == (19, 16, 3)
    assert m.resolved["controller"]["weights_sha256"] == m.policy.digest
    other = m.with_policy(np.zeros(n_weights(m.policy.sizes)))
    assert other.policy.digest != m.policy.digest and other.resolved != m.resolved
    write_weights(tmp_path / "w.npz", np.zeros(n_weights(layer_sizes([8]))), layer_sizes([8]))
    doc = {"description": "d", "guidance": {"type": "ilos"}, "controller": {"type": "policy", "weights": "w.npz"}}
    (tmp_path / "m.yaml").write_text(str(doc).replace("'", '"'))
    with pytest.raises(ConfigError, match=r"m.yaml: controller.weights: .* expected W0 \(16, 19\)"):
        load_method(tmp_path / "m.yaml")  # the file's network has 8 hidden units, the method declares 16
    doc["controller"]["hidden"] = [8]
    (tmp_path / "m.yaml").write_text(str(doc).replace("'", '"'))
    assert np.array_equal(load_method(tmp_path / "m.yaml").policy.weights, np.zeros(n_weights(layer_sizes([8]))))


def test_a_policy_runs_under_sampled_control_only():
    from auvbench.runs.runner import prepare

    with pytest.raises(ConfigError, match="sampled control; case2 sets no control.rate_hz"):
        prepare(load_scenario("case2"), load_method("policy"))
    inp = prepare(load_scenario("case2", {"control.rate_hz": 10.0}), load_method("policy"))
    assert inp.method.policy.scale.tolist() == [
        load_scenario("case2").resolved["vehicle"]["actuator_limits"][k] for k in ("X", "M", "N")
    ]
