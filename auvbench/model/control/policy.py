"""A learned controller: a small multilayer perceptron from the observation vector to normalised commands.

The network maps the 19 observations of :mod:`auvbench.sim.observe` (divided by their declared scales,
``OBS_SCALE`` there) through ``hidden`` layers of ``tanh`` or ``relu`` units to 3 outputs squashed by tanh into
[-1, 1]: the propeller rpm, stern-plane and rudder commands as fractions of their limits on a vehicle with
actuators, X, M, N as fractions of the vehicle's ``actuator_limits`` on an ideal one — the actions of the
Gymnasium environment (:mod:`auvbench.gym`), so that a policy trained there runs here unchanged.

Layer l is ``h_{l+1} = f(W_l h_l + b_l)`` with W_l of shape (n_{l+1}, n_l). The engine carries every layer in one
flat array, W_l row by row then b_l, layer after layer (:func:`flatten`); a weights file (.npz) holds them as
``W0, b0, W1, b1, ...`` (:func:`read_weights` checks their shapes and values).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import NamedTuple

import numpy as np

from auvbench.core.errors import ConfigError
from auvbench.core.jit import kernel

N_INPUTS = 19  # the observation (auvbench.sim.observe.N_OBS)
N_OUTPUTS = 3  # rpm, delta_s, delta_r (or X, M, N) as fractions of their limits
TANH = 0
RELU = 1
ACTIVATIONS = {"tanh": TANH, "relu": RELU}


class PolicyParams(NamedTuple):
    """The engine record of a policy: its flat weights, layer widths (inputs first), hidden activation, the
    limits its outputs are fractions of (3 values, the scenario's), and a scratch array (the compiled engine
    allocates nothing: :func:`work_array`)."""

    weights: np.ndarray  # float64, flat (module docstring)
    sizes: np.ndarray  # int64, (n_layers + 1,): N_INPUTS, hidden..., N_OUTPUTS
    activation: int  # TANH or RELU (the output is always tanh)
    scale: np.ndarray  # float64 (3,): the commands at output 1
    work: np.ndarray  # float64: the observation, then two layers' worth of units


def work_array(sizes) -> np.ndarray:
    """The scratch of a network of widths ``sizes``: N_INPUTS for the observation, two buffers of the widest
    layer for the units (read from one, written to the other)."""
    return np.zeros(N_INPUTS + 2 * max(sizes))


def policy_record(flat, sizes, activation: int, scale) -> PolicyParams:
    """The engine record of a network."""
    sizes = np.asarray(sizes, dtype=np.int64)
    return PolicyParams(
        np.asarray(flat, dtype=np.float64), sizes, int(activation), np.asarray(scale, float), work_array(sizes)
    )


def no_policy() -> PolicyParams:
    """The record of a method without a policy (the engine's types are the same for every method)."""
    return policy_record(np.zeros(0), (N_INPUTS, N_OUTPUTS), TANH, np.ones(3))


def layer_sizes(hidden) -> tuple[int, ...]:
    """The widths of every layer of a policy with ``hidden`` layers."""
    return (N_INPUTS, *(int(h) for h in hidden), N_OUTPUTS)


def n_weights(sizes) -> int:
    """How many weights and biases a network of layer widths ``sizes`` has."""
    return sum(a * b + b for a, b in zip(sizes[:-1], sizes[1:], strict=True))


@kernel
def mlp(p: PolicyParams, x, out) -> None:
    """The network's 3 outputs in [-1, 1] for the (already scaled) inputs x[:N_INPUTS] into ``out`` (module
    docstring); x may be ``p.work`` itself, whose first N_INPUTS entries the units never use."""
    W, sizes, buf = p.weights, p.sizes, p.work
    wide = (buf.shape[0] - N_INPUTS) // 2
    src, dst = N_INPUTS, N_INPUTS + wide
    for j in range(sizes[0]):
        buf[src + j] = x[j]
    k = 0
    last = sizes.shape[0] - 2
    for layer in range(last + 1):
        n_in, n_out = sizes[layer], sizes[layer + 1]
        for i in range(n_out):
            acc = W[k + n_in * n_out + i]
            for j in range(n_in):
                acc += W[k + i * n_in + j] * buf[src + j]
            if layer == last or p.activation == TANH:
                buf[dst + i] = math.tanh(acc)
            else:
                buf[dst + i] = acc if acc > 0.0 else 0.0
        k += n_in * n_out + n_out
        src, dst = dst, src
    for i in range(sizes[last + 1]):
        out[i] = buf[src + i]


def forward(p: PolicyParams, x) -> np.ndarray:
    """:func:`mlp` of x as a new array (for Python callers)."""
    out = np.empty(int(p.sizes[-1]))
    mlp(p, np.ascontiguousarray(x, dtype=np.float64), out)
    return out


def initial_weights(sizes, seed: int) -> np.ndarray:
    """A network's seeded starting point: weights drawn from N(0, 1/n_in) (unit-scale inputs keep unit-scale
    hidden units), the output layer's a tenth of that so that the first commands are small, biases 0."""
    rng = np.random.default_rng(seed)
    layers = []
    for i, (n_in, n_out) in enumerate(zip(sizes[:-1], sizes[1:], strict=True)):
        gain = 0.1 if i == len(sizes) - 2 else 1.0
        layers.append((gain * rng.normal(0.0, 1.0 / math.sqrt(n_in), (n_out, n_in)), np.zeros(n_out)))
    return flatten(layers)


def flatten(layers: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """The engine's flat array of [(W_0, b_0), (W_1, b_1), ...]."""
    return np.concatenate([np.concatenate([W.ravel(), b.ravel()]) for W, b in layers]).astype(np.float64)


def unflatten(flat, sizes) -> list[tuple[np.ndarray, np.ndarray]]:
    """The inverse of :func:`flatten` for layer widths ``sizes``."""
    flat, out, k = np.asarray(flat, dtype=np.float64), [], 0
    for n_in, n_out in zip(sizes[:-1], sizes[1:], strict=True):
        W = flat[k : k + n_in * n_out].reshape(n_out, n_in)
        b = flat[k + n_in * n_out : k + n_in * n_out + n_out]
        out.append((W, b))
        k += n_in * n_out + n_out
    return out


def write_weights(path: Path, flat, sizes) -> Path:
    """A weights file (.npz: W0, b0, W1, b1, ...) of the flat weights of a network of widths ``sizes``."""
    arrays = {}
    for i, (W, b) in enumerate(unflatten(flat, sizes)):
        arrays[f"W{i}"], arrays[f"b{i}"] = W, b
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez(tmp, **arrays)
    tmp.replace(path)
    return path


def read_weights(path: Path, sizes, where: str) -> np.ndarray:
    """The flat weights of the file at ``path`` for layer widths ``sizes``, or a one-line ConfigError naming
    ``where`` (the method file and key) and what was expected."""
    pairs = enumerate(zip(sizes[:-1], sizes[1:], strict=True))
    expected = ", ".join(f"W{i} {(b, a)}, b{i} ({b},)" for i, (a, b) in pairs)
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {k: np.asarray(data[k]) for k in data.files}
    except FileNotFoundError:
        raise ConfigError(f"{where}: no weights file at {path}") from None
    except (OSError, ValueError, EOFError) as exc:
        raise ConfigError(f"{where}: {path} is not a readable .npz weights file ({exc})") from None
    names = [f"{p}{i}" for i in range(len(sizes) - 1) for p in ("W", "b")]
    if sorted(arrays) != sorted(names):
        raise ConfigError(f"{where}: {path} holds {', '.join(sorted(arrays)) or 'no arrays'}; expected {expected}")
    layers = []
    for i, (n_in, n_out) in enumerate(zip(sizes[:-1], sizes[1:], strict=True)):
        W, b = arrays[f"W{i}"], arrays[f"b{i}"]
        if W.shape != (n_out, n_in) or b.shape != (n_out,):
            raise ConfigError(f"{where}: {path}: W{i} {W.shape}, b{i} {b.shape}; expected {expected}")
        if not all(np.issubdtype(a.dtype, np.floating) or np.issubdtype(a.dtype, np.signedinteger) for a in (W, b)):
            raise ConfigError(f"{where}: {path}: W{i} and b{i} must be numbers, got {W.dtype} and {b.dtype}")
        if not (np.isfinite(W).all() and np.isfinite(b).all()):
            raise ConfigError(f"{where}: {path}: W{i} or b{i} holds a value that is not finite (NaN or infinity)")
        layers.append((W.astype(np.float64), b.astype(np.float64)))
    return flatten(layers)
