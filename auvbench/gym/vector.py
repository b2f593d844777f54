"""Many path-following environments stepped together: ``gymnasium.make_vec("auvbench/PathFollowing-v0",
num_envs=64)`` (or :class:`PathFollowingVectorEnv` itself).

Sub-environment i is :class:`auvbench.gym.env.PathFollowingEnv` with the same arguments: the same
observation, action, reward, termination and truncation, and reset with ``seed + i`` it draws the run that
environment draws with that seed (so a vector rollout is N single rollouts, bit for bit:
tests/unit/test_gym_vector.py). A step marches every sub-environment one control period in one compiled call
(:mod:`auvbench.sim.stepped`), split over ``threads`` threads (the compiled march releases the GIL), instead
of one Python call into the engine per environment. Finished sub-environments are reset on the next step
(Gymnasium's next-step autoreset: that step returns the new episode's first observation, reward 0).
"""

from __future__ import annotations

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from auvbench.core.errors import UsageError
from auvbench.core.layout import N_SIGNALS, sx
from auvbench.gym.env import PathFollowingEnv, action_commands, step_reward
from auvbench.sim import stepped
from auvbench.sim.observe import N_OBS


class PathFollowingVectorEnv(VectorEnv):
    """``num_envs`` copies of :class:`PathFollowingEnv` (its keyword arguments), stepped in one compiled call
    per thread."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, num_envs: int = 8, threads: int | None = None, max_episode_steps: int | None = None, **kwargs):
        """``kwargs``: :class:`PathFollowingEnv`'s (scenario, method, study, control_rate_hz, effort,
        failure_penalty), the same for every sub-environment; ``threads``: default the machine's cores."""
        from auvbench.studies.batch import default_jobs

        if not isinstance(num_envs, int) or isinstance(num_envs, bool) or num_envs < 1:
            raise UsageError(f"num_envs: expected an integer >= 1, got {num_envs!r}")
        if max_episode_steps is not None:
            raise UsageError("max_episode_steps: the episode ends at the scenario's duration (set `duration`)")
        if kwargs.get("render_mode") is not None:
            raise UsageError("render_mode: the vector environment does not render (render a single one)")
        self.envs = [PathFollowingEnv(**kwargs) for _ in range(num_envs)]
        first = self.envs[0]
        self.num_envs = num_envs
        self.single_observation_space, self.single_action_space = first.observation_space, first.action_space
        self.observation_space = batch_space(first.observation_space, num_envs)
        self.action_space = batch_space(first.action_space, num_envs)
        self.effort, self.failure_penalty = first.effort, first.failure_penalty
        self._limits = first._limits
        self._frame = first._stepper.inp.method.frame
        self._T = first._stepper.T
        self._every = first._stepper.every
        N = num_envs
        self._X = np.zeros((N, first._stepper.inp.X0.shape[0]))
        self._sig, self._obs = np.zeros((N, N_SIGNALS)), np.zeros((N, N_OBS))
        self._n, self._last, self._resume = (np.zeros(N, dtype=np.int64) for _ in range(3))
        self._n_steps = np.zeros(N, dtype=np.int64)
        self._status, self._t = np.zeros(N, dtype=np.int64), np.zeros(N)
        self._hold, self._reference = np.zeros((N, 3)), np.zeros((N, 3))
        self._autoreset = np.zeros(N, dtype=bool)
        self._reset_once = False
        k = max(1, min(threads or default_jobs(), N))
        bounds = np.linspace(0, N, k + 1).astype(int)
        self._chunks = [(int(a), int(b)) for a, b in zip(bounds[:-1], bounds[1:], strict=True)]
        self._lists = [None] * len(self._chunks)
        if not stepped.is_compiled():
            import sys

            print("compiling the vector environment's step, once per install or upgrade (1-2 min) ...", file=sys.stderr)
        self._pool = None
        if len(self._chunks) > 1:
            from concurrent.futures import ThreadPoolExecutor

            self._pool = ThreadPoolExecutor(len(self._chunks) - 1)

    # -------------------------------------------------------------------------------------------- reset

    def _reset_one(self, i: int, seed: int | None, options: dict | None) -> None:
        """Sub-environment i's new episode, as its single environment starts it (its first sample taken)."""
        env = self.envs[i]
        env.reset(seed=seed, options=options)
        s = env._stepper
        self._X[i], self._sig[i] = s.sample.X, s.sample.sig
        self._n[i], self._n_steps[i] = s.sample.n, s.inp.n_steps
        self._status[i], self._t[i] = s.sample.status, s.sample.t
        self._reference[i] = s.reference
        self._obs[i] = env._observe(s.sample)
        self._autoreset[i] = False

    def _rebuild(self) -> None:
        """The typed lists of every sub-environment's run and context, one pair per thread's chunk."""
        for c, (a, b) in enumerate(self._chunks):
            steppers = [e._stepper for e in self.envs[a:b]]
            inps, ctxs = [s.inp for s in steppers], [s._ctx for s in steppers]
            self._lists[c] = (stepped.typed_list(inps), stepped.typed_list(ctxs))

    def reset(self, *, seed: int | list[int] | None = None, options: dict | None = None):
        """Every sub-environment's new episode: sub-environment i seeded with ``seed + i`` (or ``seed[i]``);
        ``options`` as the single environment's (``{"run": k}`` gives every sub-environment run k)."""
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, int | np.integer) and not isinstance(seed, bool):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise UsageError(f"seed: expected an integer or {self.num_envs} of them, got {len(seeds)}")
        for i in range(self.num_envs):
            self._reset_one(i, seeds[i], options)
        self._rebuild()
        self._reset_once = True
        return self._obs.copy(), self._info()

    # --------------------------------------------------------------------------------------------- steps

    def step(self, actions):
        if not self._reset_once:
            raise UsageError("reset() the environments before stepping them")
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != (self.num_envs, 3) or not np.isfinite(a).all():
            raise UsageError(f"actions: expected shape ({self.num_envs}, 3) of finite values, got {a.shape}")
        a, self._hold[:] = action_commands(a, self._reference, self._limits)
        again = np.flatnonzero(self._autoreset)
        self._resume[:] = self._n
        self._last[:] = np.minimum(self._n + self._every, self._n_steps)
        self._resume[again] = self._last[again] = -2  # not marched (reset below)
        self._march()
        failed = self._status != 0
        reward = step_reward(self._sig, a, failed, self._T, self.effort, self.failure_penalty)
        truncated = ~failed & (self._n >= self._n_steps)
        terminated = failed.copy()
        if again.size:
            for i in again:
                self._reset_one(int(i), None, None)
            self._rebuild()
            reward[again], terminated[again], truncated[again] = 0.0, False, False
        self._autoreset = terminated | truncated
        return self._obs.copy(), reward, terminated, truncated, self._info()

    def _march(self) -> None:
        def chunk(c: int) -> None:
            a, b = self._chunks[c]
            inps, ctxs = self._lists[c]
            stepped.MARCH_ALL(
                inps, ctxs, self._X[a:b], self._n[a:b], self._last[a:b], self._resume[a:b], self._hold[a:b],
                self._limits, self._frame, self._obs[a:b], self._sig[a:b], self._status[a:b], self._t[a:b],
                self._reference[a:b],
            )  # fmt: skip

        others = [self._pool.submit(chunk, c) for c in range(1, len(self._chunks))] if self._pool else []
        chunk(0)  # the first chunk in this thread, the others in the pool's
        for f in others:
            f.result()

    def _info(self) -> dict:
        return {
            "reference_action": self._reference / self._limits,
            "t": self._t.copy(),
            "y_e": self._sig[:, sx.y_e].copy(),
            "z_e": self._sig[:, sx.z_e].copy(),
            "status": self._status.copy(),
        }

    def close_extras(self, **kwargs) -> None:
        if self._pool is not None:
            self._pool.shutdown()
            self._pool = None
