"""Elementary functions the compiler can vectorise: sin, cos, atan, atan2, tanh, and a branch-free wrap.

libm's functions are calls, and a call in a loop over lanes stops LLVM from vectorising it (numba's SVML
route is gone from current numba). These are straight-line code of our own — a range reduction and the
minimax polynomials of fdlibm (Sun's freely distributable libm, the source of most C libraries' double
functions), with the quadrant and interval selection done by selects instead of branches — so a lane loop
that calls them compiles to packed instructions. No fastmath: every operation rounds as written (in the lanes
engine, whose loop lets a product fuse with the sum it feeds, :data:`auvbench.core.jit.FUSED`, they stay within
the same bound: measured 2 ulp for sin, cos and tanh, 1 for the others; ``accuracy(fused=True)``).

Accuracy, against the C library (tests/unit/test_vecmath.py measures the worst error on dense grids and
random samples, :func:`accuracy`): at most 2 ulp for every function (measured: 1 for sin, atan, atan2 and
exp, 2 for cos and tanh), sin and cos for |x| <= SIN_RANGE. sin and cos reduce by pi/2 in two rounds
(fdlibm's medium reduction, 118 bits of pi/2), exact while k = round(2x/pi) < 2^20; beyond SIN_RANGE they
lose accuracy (finite values in [-1, 1], not sin x: the argument is lost), which is why the lanes engine
refuses a schedule whose phase can leave that range (the engine's angles and path arguments stay far inside
it; only a diverging run's state gets there, and it fails alike on both engines). Every function returns a
finite value for a finite argument, as libm's do.

:data:`MATH` is a stand-in for the ``math`` module with these in place of libm's, for
:func:`auvbench.core.jit.variant`.
"""

from __future__ import annotations

import math
import types

import numpy as np

from auvbench.core import jit
from auvbench.core.jit import kernel, pow2

# sin/cos: pi/2 in three parts (fdlibm's pio2_1 has 33 bits, so k * PIO2_1 is exact for |k| < 2^20)
TWO_OVER_PI = 6.36619772367581382433e-01
PIO2_1 = 1.57079632673412561417e00
PIO2_2 = 6.07710050630396597660e-11
PIO2_2T = 2.02226624879595063154e-21
#: |x| up to which sin and cos are accurate (k < 2^19: the two-round reduction is exact with margin).
SIN_RANGE = 2.0**19 * (math.pi / 2.0)
#: A bound on the reduced argument, above pi/4 plus the reduction's error: it never binds inside SIN_RANGE.
R_MAX = 0.7854
# fdlibm __kernel_sin, __kernel_cos
S1, S2, S3 = -1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04
S4, S5, S6 = 2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10
C1, C2, C3 = 4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05
C4, C5, C6 = -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11


@kernel
def _reduce(x: float):
    """x = k pi/2 + r with |r| <= ~pi/4: (r, k mod 4)."""
    k = np.floor(x * TWO_OVER_PI + 0.5)
    t = x - k * PIO2_1
    w = k * PIO2_2
    r = t - w
    r = r - (k * PIO2_2T - ((t - r) - w))  # the second round (fdlibm __ieee754_rem_pio2)
    # beyond SIN_RANGE the reduction loses r: bounded, so that sin and cos stay finite in [-1, 1] there as
    # libm's do (a run that diverges then fails as the scalar engine's does); inside, |r| < R_MAX already
    r = min(R_MAX, max(-R_MAX, r)) if r == r else r  # (NaN stays NaN)
    return r, (int(k) & 3) if abs(k) < 4e18 else 0  # (k from a huge or non-finite x: any quadrant will do)


@kernel
def _kernels(r: float):
    """sin r and cos r for |r| <= ~pi/4 (fdlibm's polynomials)."""
    z = r * r
    s = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))))
    c = 1.0 - 0.5 * z + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))))
    return s, c


@kernel
def _quadrant(s: float, c: float, q: int) -> float:
    """sin(k pi/2 + r) from sin r, cos r and q = k mod 4."""
    v = s if (q & 1) == 0 else c
    return v if q < 2 else -v


@kernel
def sin(x: float) -> float:
    """sin x (|x| <= SIN_RANGE for the stated accuracy)."""
    r, q = _reduce(x)
    s, c = _kernels(r)
    return _quadrant(s, c, q)


@kernel
def cos(x: float) -> float:
    """cos x = sin(x + pi/2): the next quadrant of the same reduction."""
    r, q = _reduce(x)
    s, c = _kernels(r)
    return _quadrant(s, c, (q + 1) & 3)


# atan: fdlibm s_atan.c (reduction to |t| < 7/16 about 0, 0.5, 1, 1.5 or infinity)
ATANHI = (4.63647609000806093515e-01, 7.85398163397448278999e-01, 9.82793723247329054082e-01, 1.57079632679489655800e00)
ATANLO = (
    2.26987774529616870924e-17,
    3.06161699786838301793e-17,
    1.39033110312309984516e-17,
    6.12323399573676603587e-17,
)
AT = (
    3.33333333333329318027e-01, -1.99999999998764832476e-01, 1.42857142725034663711e-01,
    -1.11111104054623557880e-01, 9.09088713343650656196e-02, -7.69187620504482999495e-02,
    6.66107313738753120669e-02, -5.83357013379057348645e-02, 4.97687799461593236017e-02,
    -3.65315727442169155270e-02, 1.62858201153657823623e-02,
)  # fmt: skip
PI_HI, PI_LO = 3.1415926535897931160e00, 1.2246467991473531772e-16
PIO2_HI, PIO2_LO = 1.57079632679489655800e00, 6.12323399573676603587e-17


@kernel
def _atan_abs(a: float) -> float:
    """atan a for a >= 0 (or NaN). The interval's reduction t = (a - c)/(1 + c a) is fdlibm's exactly: its
    (2a - 1)/(2 + a) is this with c = 1/2 scaled by 2 in numerator and denominator, which rounds the same."""
    big = a >= 2.4375
    c = 1.5 if a >= 1.1875 else (1.0 if a >= 0.6875 else (0.5 if a >= 0.4375 else 0.0))
    hi = ATANHI[3] if big else (ATANHI[2] if c == 1.5 else (ATANHI[1] if c == 1.0 else ATANHI[0]))
    lo = ATANLO[3] if big else (ATANLO[2] if c == 1.5 else (ATANLO[1] if c == 1.0 else ATANLO[0]))
    hi = hi if c > 0.0 or big else 0.0
    lo = lo if c > 0.0 or big else 0.0
    t = -1.0 / a if big else (a - c) / (1.0 + c * a)
    z = t * t
    w = z * z
    s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))))
    s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))))
    return hi - ((t * (s1 + s2) - lo) - t)  # with hi = lo = 0 this is fdlibm's t - t (s1 + s2), rounded alike


@kernel
def atan(x: float) -> float:
    """atan x."""
    return math.copysign(_atan_abs(abs(x)), x)


@kernel
def atan2(y: float, x: float) -> float:
    """atan2(y, x) for finite arguments (0 at the origin, as the C library's atan2(+-0, +0))."""
    ax, ay = abs(x), abs(y)
    swap = ay > ax
    num, den = (ax, ay) if swap else (ay, ax)
    r = _atan_abs(num / den) if den > 0.0 else 0.0
    r = PIO2_HI - (r - PIO2_LO) if swap else r
    r = PI_HI - (r - PI_LO) if x < 0.0 else r
    return math.copysign(r, y)


# exp and expm1: fdlibm e_exp.c's reduction and polynomial; expm1 near 0 by its Taylor series
LN2_HI, LN2_LO, INV_LN2 = 6.93147180369123816490e-01, 1.90821492927058770002e-10, 1.44269504088896338700e00
P1, P2, P3 = 1.66666666666666019037e-01, -2.77777777770155933842e-03, 6.61375632143793436117e-05
P4, P5 = -1.65339022054652515390e-06, 4.13813679705723846039e-08
#: 1/n! for n = 2..26: expm1(x) = x + x^2/2! + ... to 1e-18 relative for 0 <= x <= 2, a sum of positive terms
INV_FACT = tuple(1.0 / math.factorial(n) for n in range(2, 27))


@kernel
def exp(x: float) -> float:
    """e^x (0 below -708, inf above 709: no subnormal results)."""
    xc = min(709.0, max(-708.0, x))
    k = np.floor(xc * INV_LN2 + 0.5)
    hi = xc - k * LN2_HI
    lo = k * LN2_LO
    r = hi - lo
    z = r * r
    c = r - z * (P1 + z * (P2 + z * (P3 + z * (P4 + z * P5))))
    y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi)
    e = y * pow2(int(k))
    e = 0.0 if x < -708.0 else (math.inf if x > 709.0 else e)
    return e if x == x else x  # NaN stays NaN


@kernel
def _expm1_series(x: float) -> float:
    """expm1 x for 0 <= x <= 2: Horner over the Taylor series (all terms positive), the leading x added last."""
    c = INV_FACT  # written out: a loop over a tuple compiles to a switch, which does not vectorise
    p = c[24]
    p = p * x + c[23]
    p = p * x + c[22]
    p = p * x + c[21]
    p = p * x + c[20]
    p = p * x + c[19]
    p = p * x + c[18]
    p = p * x + c[17]
    p = p * x + c[16]
    p = p * x + c[15]
    p = p * x + c[14]
    p = p * x + c[13]
    p = p * x + c[12]
    p = p * x + c[11]
    p = p * x + c[10]
    p = p * x + c[9]
    p = p * x + c[8]
    p = p * x + c[7]
    p = p * x + c[6]
    p = p * x + c[5]
    p = p * x + c[4]
    p = p * x + c[3]
    p = p * x + c[2]
    p = p * x + c[1]
    p = p * x + c[0]
    return x + x * x * p


@kernel
def tanh(x: float) -> float:
    """tanh x: fdlibm's forms, t/(t + 2) for |x| <= 1 and 1 - 2/(t + 2) beyond, with t = e^(2|x|) - 1."""
    a = abs(x)
    t = _expm1_series(2.0 * min(a, 1.0))
    near = t / (t + 2.0)
    t = exp(2.0 * min(a, 22.0)) - 1.0
    far = 1.0 - 2.0 / (t + 2.0)
    v = near if a <= 1.0 else (far if a < 22.0 else 1.0)
    v = v if a == a else a  # NaN
    return math.copysign(v, x)


TWO_PI = 2.0 * math.pi


@kernel
def wrap(a: float) -> float:
    """:func:`auvbench.core.angles.wrap` without loops: equal to it for |a| < 3 pi (at most one turn, the engine's
    case), and within rounding of it beyond (a floor instead of repeated turns)."""
    b = a - TWO_PI if a >= math.pi else (a + TWO_PI if a < -math.pi else a)
    far = a - np.floor((a + math.pi) / TWO_PI) * TWO_PI  # within rounding of a's size of the wrap
    far = far - np.floor((far + math.pi) / TWO_PI) * TWO_PI  # (so again, for a huge a)
    far = far - TWO_PI if far >= math.pi else (far + TWO_PI if far < -math.pi else far)
    return b if -math.pi <= b < math.pi else far


def _math_module() -> types.ModuleType:
    """``math`` with sin, cos, atan, atan2, tanh and exp replaced by the functions above."""
    mod = types.ModuleType("auvbench_vecmath_math", "math with vectorisable elementary functions")
    mod.__dict__.update({k: v for k, v in vars(math).items() if not k.startswith("__")})
    mod.__dict__.update(sin=sin, cos=cos, atan=atan, atan2=atan2, tanh=tanh, exp=exp)
    return mod


MATH = _math_module()


# ------------------------------------------------------------------------------------------- accuracy


def ulp_error(got, want) -> np.ndarray:
    """|got - want| in units of the last place of want (NaN where both are NaN counts as 0)."""
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    err = np.abs(got - want) / np.spacing(np.maximum(np.abs(want), np.finfo(float).tiny))
    return np.where(np.isnan(got) & np.isnan(want), 0.0, np.where(got == want, 0.0, err))


def samples(seed: int = 0, n: int = 100_000) -> dict[str, tuple[np.ndarray, ...]]:
    """The arguments the accuracy is measured on, per function: dense grids over the ranges the engine meets,
    random samples over wider ones, and the points where a reduction changes interval or a result crosses
    zero."""
    rng = np.random.default_rng(seed)
    k = np.arange(-2000, 2001)
    near_zeros = (k[:, None] * (np.pi / 2.0) + np.linspace(-1e-6, 1e-6, 21)[None, :]).ravel()
    trig = np.concatenate([
        np.linspace(-2.0 * np.pi, 2.0 * np.pi, n), rng.uniform(-1e3, 1e3, n), near_zeros,
        rng.uniform(-SIN_RANGE, SIN_RANGE, n // 10),
    ])  # fmt: skip
    edges = np.array([0.4375, 0.6875, 1.1875, 2.4375])
    around = (edges[:, None] * (1.0 + np.arange(-8, 9)[None, :] * 2.0**-52)).ravel()
    mags = 10.0 ** rng.uniform(-12, 12, n)
    atan_x = np.concatenate([np.linspace(-4.0, 4.0, n), mags * rng.choice([-1.0, 1.0], n), around, -around])
    y2, x2 = rng.normal(size=n) * 10.0 ** rng.uniform(-6, 6, n), rng.normal(size=n) * 10.0 ** rng.uniform(-6, 6, n)
    axes = np.array([0.0, 1.0, -1.0, 0.5, -2.0])
    ya, xa = (a.ravel() for a in np.meshgrid(axes, axes))
    tanh_x = np.concatenate([np.linspace(-25.0, 25.0, n), np.linspace(-1.2, 1.2, n), 10.0 ** rng.uniform(-300, 1.4, n)])
    return {
        "sin": (trig,),
        "cos": (trig,),
        "atan": (atan_x,),
        "atan2": (np.concatenate([y2, ya]), np.concatenate([x2, xa])),
        "tanh": (np.concatenate([tanh_x, -tanh_x]),),
        "exp": (np.concatenate([np.linspace(-700.0, 700.0, n), rng.uniform(-1.0, 1.0, n)]),),
    }


REFERENCE = {"sin": np.sin, "cos": np.cos, "atan": np.arctan, "atan2": np.arctan2, "tanh": np.tanh, "exp": np.exp}


def _fused_map(fn, arity: int):
    """``fn`` over arrays, compiled as the lanes engine compiles it: inlined into a loop whose products may fuse
    with their sums (:data:`auvbench.core.jit.FUSED`)."""
    if arity == 1:

        def run(out, a):
            for i in range(out.shape[0]):
                out[i] = fn(a[i])
    else:

        def run(out, a, b):
            for i in range(out.shape[0]):
                out[i] = fn(a[i], b[i])

    loop = jit.compile_loop(run, cache=False, fused=True)

    def call(*args):
        out = np.empty(args[0].shape[0])
        loop(out, *args)
        return out

    return call


def accuracy(seed: int = 0, n: int = 100_000, fused: bool = False) -> dict[str, float]:
    """The worst error of each function against the C library's (numpy's ufuncs), in ulp, on :func:`samples`;
    ``fused``: compiled as the lanes engine runs them, multiply-adds fused (:func:`_fused_map`)."""
    fns = {"sin": sin, "cos": cos, "atan": atan, "atan2": atan2, "tanh": tanh, "exp": exp}
    out = {}
    for name, args in samples(seed, n).items():
        if fused:
            got = _fused_map(fns[name], len(args))(*args)
        else:
            got = np.array([fns[name](*a) for a in zip(*(x.tolist() for x in args), strict=True)])
        out[name] = float(ulp_error(got, REFERENCE[name](*args)).max())
    return out
