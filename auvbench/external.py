"""The interpreted RK4 loop for user laws (auvbench.plugins): the compiled closed loop around a Python law.

Each stage calls the compiled closed loop twice: first for the signals (errors, guidance, filters — none of
which depend on the inputs), then, with the law's inputs in the open-loop thrust channels, for the state
derivative. The law's own states are appended to the augmented state and integrated by the same RK4
tableau. Metrics, failure checks and storage follow engine.simulate.
"""

from __future__ import annotations

import math

import numpy as np

from auvbench import engine
from auvbench import environment as env
from auvbench.plugins import PluginError


def simulate(law, X0, dt, n_steps, every, n_window, pr, tab, mp):
    """Like engine.simulate, for a python law; also returns (state names, stored law states)."""
    names = tuple(getattr(law, "state_names", ()))
    N, nz = engine.N_STATES, len(names)
    E = np.zeros(env.N_CHANNELS)
    piece = np.zeros(env.N_CHANNELS, dtype=np.int64)
    dX = np.zeros(N)
    sig = np.zeros(engine.N_SIGNALS)

    def derivative(t, Xa, sig_out):
        X = Xa[:N]
        E[env.THR_X] = E[env.THR_M] = E[env.THR_N] = 0.0
        engine.closed_loop(X, E, dX, sig_out, pr, mp)
        signals = dict(zip(engine.SIGNALS, sig_out.tolist(), strict=True))
        out = law(t, X[:10].copy(), signals, Xa[N:].copy())
        try:
            Xt, Mt, Nt, dz = out
        except (TypeError, ValueError):
            raise PluginError("the law must return (X, M, N, dz)") from None
        E[env.THR_X], E[env.THR_M], E[env.THR_N] = Xt, Mt, Nt
        engine.closed_loop(X, E, dX, sig_out, pr, mp)
        dz = np.asarray(dz, dtype=float).reshape(-1)
        if dz.shape[0] != nz:
            raise PluginError(f"the law returned {dz.shape[0]} state derivatives for {nz} states")
        return np.concatenate([dX, dz])

    env.select_pieces(tab, 0.5 * dt, piece)
    env.evaluate_pieces(tab, piece, 0.0, E)
    engine.closed_loop(X0, E, dX, sig, pr, mp)
    z0 = getattr(law, "initial_state", lambda s: [])(dict(zip(engine.SIGNALS, sig.tolist(), strict=True)))
    Xa = np.concatenate([X0, np.asarray(z0, dtype=float).reshape(-1)])
    if Xa.shape[0] != N + nz:
        raise PluginError(f"law.initial_state gave {Xa.shape[0] - N} values for {nz} states")

    n_out = n_steps // every + 2
    T, XS, SIG = np.zeros(n_out), np.zeros((n_out, N)), np.zeros((n_out, engine.N_SIGNALS))
    Z = np.zeros((n_out, nz))
    acc = np.zeros(engine.N_ACC)
    A, B, C = engine.RK4_A, engine.RK4_B, engine.RK4_C
    K = np.zeros((B.shape[0], N + nz))
    sig0 = np.zeros(engine.N_SIGNALS)
    stored, status, t_fail = 0, engine.FAIL_NONE, math.nan
    for n in range(n_steps + 1):
        t = n * dt
        env.select_pieces(tab, t + 0.5 * dt, piece)
        for i in range(B.shape[0] if n < n_steps else 1):
            env.evaluate_pieces(tab, piece, t + C[i] * dt, E)
            Xs = Xa + dt * (A[i, :i] @ K[:i]) if i else Xa
            K[i] = derivative(t + C[i] * dt, Xs, sig0 if i == 0 else sig)
            if i == 0:
                E0 = E.copy()
        status = engine._failure(Xa[:N], sig0, pr)
        if not np.all(np.isfinite(Xa[N:])):
            status = engine.FAIL_NONFINITE
        if n % every == 0 or n == n_steps or status != engine.FAIL_NONE:
            engine.flow_signals(Xa[:N], E0, sig0)
            T[stored], XS[stored], SIG[stored], Z[stored] = t, Xa[:N], sig0, Xa[N:]
            stored += 1
        if status != engine.FAIL_NONE:
            t_fail = t
            break
        if n >= n_window:
            acc[0] += 1.0
            for a, s in ((1, engine.S_XE), (3, engine.S_YE), (5, engine.S_ZE)):
                acc[a] += abs(sig0[s])
                acc[a + 1] += sig0[s] * sig0[s]
            for a, s in ((7, engine.S_X), (8, engine.S_M), (9, engine.S_N)):
                acc[a] = max(acc[a], abs(sig0[s]))
        if n == n_steps:
            break
        Xa = Xa + dt * (B @ K)
    return T, XS, SIG, acc, stored, status, t_fail, (names, Z)
