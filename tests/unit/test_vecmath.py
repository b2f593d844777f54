"""The vectorisable elementary functions of auvbench.sim.vecmath: accuracy against the C library, identities,
special values, and that a loop over lanes calling them compiles to packed instructions."""

import math
import re

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from auvbench.core import angles, jit
from auvbench.sim import soa, vecmath
from auvbench.sim.soa import flat

BOUND_ULP = 2.0  # the bound against libm


def test_worst_error_against_libm_is_within_two_ulp():
    worst = vecmath.accuracy()
    print("worst error (ulp):", worst)  # shown with pytest -s; make bench records the same figures
    assert set(worst) == {"sin", "cos", "atan", "atan2", "tanh", "exp"}
    assert all(0.0 <= w <= BOUND_ULP for w in worst.values()), worst


@pytest.mark.skipif(not jit.ENABLED, reason="fused multiply-adds are a compiler's; interpreted, nothing fuses")
def test_fused_multiply_adds_keep_the_two_ulp_bound():
    """The lanes engine compiles these in a loop whose products may fuse with their sums (jit.FUSED): the
    same bound holds there."""
    worst = vecmath.accuracy(fused=True)
    print("worst error, fused (ulp):", worst)
    assert set(worst) == {"sin", "cos", "atan", "atan2", "tanh", "exp"}
    assert all(0.0 <= w <= BOUND_ULP for w in worst.values()), worst


def test_exact_values_and_identities():
    assert vecmath.sin(0.0) == 0.0 and vecmath.cos(0.0) == 1.0
    assert vecmath.atan(1.0) == math.pi / 4 and vecmath.atan(0.0) == 0.0
    assert vecmath.atan(math.inf) == math.pi / 2 and vecmath.atan(-math.inf) == -math.pi / 2
    assert vecmath.atan2(0.0, 0.0) == 0.0  # as the C library's atan2(+0, +0)
    assert vecmath.atan2(1.0, 0.0) == math.pi / 2 and vecmath.atan2(0.0, -1.0) == math.pi
    assert vecmath.atan2(-1.0, -1.0) == -3 * math.pi / 4
    assert vecmath.tanh(0.0) == 0.0 and vecmath.tanh(30.0) == 1.0 and vecmath.tanh(-math.inf) == -1.0
    assert vecmath.exp(0.0) == 1.0 and vecmath.exp(-1000.0) == 0.0 and vecmath.exp(1000.0) == math.inf
    for fn in (vecmath.sin, vecmath.cos, vecmath.atan, vecmath.tanh, vecmath.exp):
        assert math.isnan(fn(math.nan))


def test_finite_arguments_give_finite_results_as_libm_does():
    """A diverging run's state reaches huge values: our functions must stay finite there, like libm's, so that
    the run fails for the same reason on both engines."""
    huge = np.concatenate([10.0 ** np.arange(6, 308, 0.5), -(10.0 ** np.arange(6, 308, 0.5))])
    for x in huge:
        assert -1.0 <= vecmath.sin(x) <= 1.0 and -1.0 <= vecmath.cos(x) <= 1.0
        assert abs(vecmath.atan(x)) <= math.pi / 2 and abs(vecmath.tanh(x)) == 1.0
        assert abs(vecmath.atan2(x, 1.0)) <= math.pi and abs(vecmath.atan2(1.0, x)) <= math.pi
        assert -math.pi <= vecmath.wrap(x) < math.pi


def test_pow2_is_exact_over_the_normal_exponents():
    assert all(jit.pow2(k) == 2.0**k for k in range(-1022, 1024))


@given(st.floats(-1e4, 1e4))
def test_sin_and_cos_are_odd_and_even_and_on_the_circle(x):
    s, c = vecmath.sin(x), vecmath.cos(x)
    # -x may reduce to the neighbouring quadrant (k = round(2x/pi) at a half): then within the 2-ulp bound
    assert abs(vecmath.sin(-x) + s) <= 4 * np.spacing(abs(s)) and abs(vecmath.cos(-x) - c) <= 4 * np.spacing(abs(c))
    assert abs(s * s + c * c - 1.0) <= 1e-15


@given(st.floats(-1e300, 1e300), st.floats(-1e300, 1e300))
def test_atan2_quadrant_and_symmetry(y, x):
    a = vecmath.atan2(y, x)
    assert -math.pi <= a <= math.pi
    assert vecmath.atan2(-y, x) == -a or (y == 0.0)
    assert (a >= 0.0) == (math.copysign(1.0, y) > 0.0) or a == 0.0


@given(st.floats(-50.0, 50.0))
def test_tanh_is_odd_and_bounded(x):
    t = vecmath.tanh(x)
    assert vecmath.tanh(-x) == -t and -1.0 <= t <= 1.0


def test_wrap_equals_the_engines_within_one_turn_and_stays_in_range():
    a = np.linspace(-3 * math.pi + 1e-9, 3 * math.pi - 1e-9, 200_001)
    assert all(vecmath.wrap(x) == angles.wrap(x) for x in a)
    far = np.random.default_rng(1).uniform(-1e4, 1e4, 20_000)
    got = np.array([vecmath.wrap(x) for x in far])
    want = np.array([angles.wrap(x) for x in far])
    assert np.all((got >= -math.pi) & (got < math.pi))
    assert np.max(np.abs(got - want)) < 1e-11


@pytest.mark.skipif(not jit.ENABLED, reason="needs the compiler")
def test_a_lane_loop_of_them_is_vectorised():
    import numba

    from auvbench.sim.soa import WIDTH, lane

    @numba.njit(error_model="numpy")
    def loop(B):
        for l in range(WIDTH):  # noqa: E741
            v, w = lane(B, l), lane(B, l, 6)
            w[0] = vecmath.sin(v[0]) + vecmath.cos(v[1]) + vecmath.atan(v[2])
            w[1] = vecmath.atan2(v[3], v[4]) + vecmath.tanh(v[5]) + vecmath.wrap(v[0])

    B = np.random.default_rng(0).uniform(-3, 3, (8, WIDTH))
    loop(B)
    packed = re.findall(r"\bv(?:mul|add|sub|div)pd\b", loop.inspect_asm(loop.signatures[0]))
    assert len(packed) > 50  # the loop body works on vectors of lanes


@jit.kernel
def _axpy(X, K, c):
    x, k = flat(X), flat(K)
    for m in range(x.shape[0]):
        x[m] += c * k[m]


def _flat_loop(X, K, c):
    _axpy(X, K, c)


def test_a_flat_view_reads_and_writes_its_block_and_vectorises():
    """soa.flat: the block's own memory as one vector (no copy, no call into numba's reshape), usable in a loop
    compiled without reference counting, and a loop over it is packed."""
    loop = jit.compile_march(_flat_loop, cache=False)
    X = np.arange(3.0 * soa.WIDTH).reshape(3, soa.WIDTH)
    K = np.ones((3, soa.WIDTH))
    expected = X + 0.5 * K
    loop(X, K, 0.5)
    np.testing.assert_array_equal(X, expected)
    if jit.ENABLED:
        sig = loop.signatures[0]
        assert re.findall(r"\bv(?:mul|add|fmadd\d*)pd\b", loop.inspect_asm(sig))  # packed
        assert "NRT_incref" not in loop.inspect_llvm(sig) and "attempt_nocopy_reshape" not in loop.inspect_llvm(sig)
