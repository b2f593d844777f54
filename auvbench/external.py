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
        try:
            out = law(t, X[:10].copy(), signals, Xa[N:].copy())
        except Exception as exc:  # noqa: BLE001 - the user's code: reported in one line with the time
            raise PluginError(f"the law raised {type(exc).__name__}: {exc} (at t = {t:.3f} s)") from None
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
        rows = engine.record_step(n, t, Xa[:N], sig0, E0, status, every, n_steps, n_window, T, XS, SIG, acc, stored)
        if rows > stored:
            Z[stored] = Xa[N:]
            stored = rows
        if status != engine.FAIL_NONE:
            t_fail = t
            break
        if n == n_steps:
            break
        Xa = Xa + dt * (B @ K)
    return T, XS, SIG, acc, stored, status, t_fail, (names, Z)


# ------------------------------------------------------------------------------------ the compiled contract


def _compiled_loop():
    """The compiled twin of :func:`simulate` for laws that follow the compiled contract (built on first use:
    it is specialised for each law function, so it is not cached on disk)."""
    import numba

    closed_loop, failure, record = engine.closed_loop, engine._failure, engine.record_step
    select, evaluate = env.select_pieces, env.evaluate_pieces
    A, B, C = engine.RK4_A, engine.RK4_B, engine.RK4_C
    N, NS, NC = engine.N_STATES, engine.N_SIGNALS, env.N_CHANNELS
    THR_X, THR_M, THR_N = env.THR_X, env.THR_M, env.THR_N
    FAIL_NONE, FAIL_NONFINITE = engine.FAIL_NONE, engine.FAIL_NONFINITE

    @numba.njit(nogil=True, error_model="numpy")
    def loop(fn, p, z0, X0, dt, n_steps, every, n_window, pr, tab, mp):
        nz = z0.shape[0]
        n_all = N + nz
        E = np.zeros(NC)
        E0 = np.zeros(NC)
        piece = np.zeros(NC, dtype=np.int64)
        dX = np.zeros(N)
        sig = np.zeros(NS)
        sig0 = np.zeros(NS)
        out = np.zeros(3 + nz)
        Xa = np.zeros(n_all)
        Xa[:N] = X0
        Xa[N:] = z0
        Xs = np.zeros(n_all)
        K = np.zeros((B.shape[0], n_all))
        n_out = n_steps // every + 2
        T = np.zeros(n_out)
        XS = np.zeros((n_out, N))
        SIG = np.zeros((n_out, NS))
        Z = np.zeros((n_out, nz))
        acc = np.zeros(engine.N_ACC)
        stored = 0
        status = FAIL_NONE
        t_fail = math.nan
        for n in range(n_steps + 1):
            t = n * dt
            select(tab, t + 0.5 * dt, piece)
            n_stages = 1 if n == n_steps else B.shape[0]
            for i in range(n_stages):
                ts = t + C[i] * dt
                evaluate(tab, piece, ts, E)
                if i == 0:
                    E0[:] = E
                for j in range(n_all):
                    a = Xa[j]
                    for k in range(i):
                        a += dt * A[i, k] * K[k, j]
                    Xs[j] = a
                s_out = sig0 if i == 0 else sig
                E[THR_X] = 0.0
                E[THR_M] = 0.0
                E[THR_N] = 0.0
                closed_loop(Xs[:N], E, dX, s_out, pr, mp)
                fn(ts, Xs[:N], s_out, Xs[N:], p, out)
                E[THR_X] = out[0]
                E[THR_M] = out[1]
                E[THR_N] = out[2]
                closed_loop(Xs[:N], E, dX, s_out, pr, mp)
                K[i, :N] = dX
                K[i, N:] = out[3:]
            status = failure(Xa[:N], sig0, pr)
            for j in range(N, n_all):
                if not math.isfinite(Xa[j]):
                    status = FAIL_NONFINITE
            rows = record(n, t, Xa[:N], sig0, E0, status, every, n_steps, n_window, T, XS, SIG, acc, stored)
            if rows > stored:
                Z[stored, :] = Xa[N:]
                stored = rows
            if status != FAIL_NONE:
                t_fail = t
                break
            if n == n_steps:
                break
            for j in range(n_all):
                a = Xa[j]
                for k in range(B.shape[0]):
                    a += dt * B[k] * K[k, j]
                Xa[j] = a
        return T, XS, SIG, acc, stored, status, t_fail, Z

    return loop


_LOOP = None


def simulate_compiled(law, X0, dt, n_steps, every, n_window, pr, tab, mp):
    """Run a law that follows the compiled contract (auvbench.plugins.CompiledLaw) in the compiled loop."""
    global _LOOP
    if _LOOP is None:
        _LOOP = _compiled_loop()
    z0 = np.asarray(law.initial_state, dtype=float).reshape(-1)
    p = np.asarray(law.params, dtype=float).reshape(-1)
    T, XS, SIG, acc, stored, status, t_fail, Z = _LOOP(law.fn, p, z0, X0, dt, n_steps, every, n_window, pr, tab, mp)
    return T, XS, SIG, acc, stored, status, t_fail, (tuple(law.state_names), Z)
