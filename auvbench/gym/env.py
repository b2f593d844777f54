"""One scenario's path-following task as a Gymnasium environment, stepped by the compiled engine.

One step is one control period (the scenario's ``control.rate_hz``; a continuous-control scenario is sampled
at ``control_rate_hz``, 10 Hz by default): the action is held over it while the plant and its actuators
integrate with the engine's RK4, exactly as the method's own commands are in ``auvbench run``
(:class:`auvbench.runs.stepper.Stepper`).

**Action** (3 values in [-1, 1]): on a vehicle with actuators the propeller rpm, stern-plane and rudder
commands as fractions of their limits (``max_rpm``, ``max_deg``); on an ideal vehicle the surge force and the
pitch and yaw moments X, M, N as fractions of the vehicle file's ``actuator_limits``.

**Observation** (19 values, float64, SI units and radians; :mod:`auvbench.sim.observe`, the one the engine's
policy controller sees), measured through the scenario's sensors at the sample: 0-2 the errors x_e, y_e, z_e
to the virtual target in its path frame; 3-4 the path frame's pitch and heading less the vehicle's
(wrapped); 5-6 the method's guidance angles theta_d - theta and psi_d - psi (wrapped); 7-11 u_r, v_r, w_r, q,
r; 12-14 the actuator states as fractions of their limits (rpm, delta_s, delta_r; on an ideal vehicle the
applied X, M, N where the method's actuators are rate-limited, else 0); and of the path itself, 15-18 its
curvature c_u, c_f (eq 6, rad/m) at the virtual target and about 10 m of arc ahead of it.

**Reward** per step: ``-(|y_e| + |z_e|) T - effort * |a|^2 T`` with the true errors at the step's end and
T the control period (so a return does not depend on the rate), and ``-failure_penalty`` once when the run
fails (a state not finite, a path error or pitch past the scenario's limits): the episode then terminates;
it is truncated at the scenario's duration.

**Info**: ``reference_action``, the normalised commands the method's own controller would hold over the
next period (``method``, ilos-ndobs by default: III, the most robust of the paper's four on the real
vehicles), ``t``, the true errors and ``failure``. An action equal to it holds those commands themselves
(not a * limit, which can differ from them in the last bit and, through a sensitive closed loop, by 0.2 m
after 300 s), unclipped (the paper's laws on an ideal vehicle are not limited), so that feeding it back
reproduces ``auvbench run SCENARIO --method METHOD`` bit for bit (tests/unit/test_gym.py); any other action
is clipped to [-1, 1].
"""

from __future__ import annotations

import dataclasses

import gymnasium
import numpy as np
from gymnasium import spaces

from auvbench.core.errors import UsageError
from auvbench.core.layout import ix, sx
from auvbench.runs.runner import command_limits
from auvbench.sim.observe import N_OBS, observation

CONTROL_RATE_HZ = 10.0  # the control rate of a continuous-control scenario in the environment


def action_commands(a, reference, limits):
    """The action as rewarded and the commands held, for one action (3,) or a batch (N, 3): an action equal to
    the reference commands over the limits holds the reference commands themselves (their exact inverse map,
    module docstring), unclipped; any other is clipped to [-1, 1] and scaled by the limits."""
    exact = np.all(a == reference / limits, axis=-1, keepdims=True)
    a = np.where(exact, a, np.clip(a, -1.0, 1.0))
    return a, np.where(exact, reference, a * limits)


def step_reward(sig, a, failed, T: float, effort: float, failure_penalty: float):
    """The reward of a step (module docstring) from the signals at its end, for one step or a batch (sig of
    shape (N, N_SIGNALS), a (N, 3), failed (N,))."""
    path = np.abs(sig[..., sx.y_e]) + np.abs(sig[..., sx.z_e])
    return np.where(failed, -failure_penalty, -path * T - effort * np.sum(a * a, axis=-1) * T)


class PathFollowingEnv(gymnasium.Env):
    """``scenario`` (a name or path) followed under ``method``'s guidance with the policy's commands."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        scenario: str | None = None,
        method: str = "ilos-ndobs",
        study: str | None = None,
        control_rate_hz: float = CONTROL_RATE_HZ,
        effort: float = 0.01,
        failure_penalty: float = 100.0,
        render_mode: str | None = None,
    ):
        from auvbench.config import load_method, load_scenario
        from auvbench.runs.stepper import Stepper

        if render_mode not in (None, "rgb_array"):
            raise UsageError(f"render_mode: expected None or 'rgb_array', got {render_mode!r}")
        if scenario is not None and study is not None:
            raise UsageError("give a scenario or a study (whose scenario it is), not both")
        self.study = None
        if study is not None:
            from auvbench.config import load_study

            self.study = load_study(study)
            sc = self.study.scenario
        else:
            sc = load_scenario(scenario or "remus-case2")
        if not sc.control_every:  # sampled at the environment's rate; a study's draws follow its scenario
            sc = load_scenario(str(sc.source), {"control.rate_hz": float(control_rate_hz)})
            if self.study is not None:
                self.study = dataclasses.replace(self.study, scenario=sc)
        self.scenario, self.method = sc, load_method(method)
        self._stepper = Stepper(sc, self.method)
        self._pr = self._stepper.inp.problem
        self._limits = command_limits(sc, self._pr)
        self.effort, self.failure_penalty, self.render_mode = float(effort), float(failure_penalty), render_mode
        self.action_space = spaces.Box(-1.0, 1.0, (3,), dtype=np.float64)
        self.observation_space = spaces.Box(-np.inf, np.inf, (N_OBS,), dtype=np.float64)
        self._track: list[np.ndarray] = []

    def _study_stepper(self, run: int | None):
        """The stepper of the study's run ``run`` (its conditions drawn as a study draws them), or of a run
        drawn from the seeded generator (again while the drawn plant is not physical, which the study's
        checks at load make rare)."""
        from auvbench.runs.runner import NonPhysicalPlant
        from auvbench.runs.stepper import Stepper
        from auvbench.studies.study import draw_conditions, plant_keys

        if run is not None and (not isinstance(run, int) or isinstance(run, bool) or run < 0):
            raise UsageError(f"options['run']: expected a run index >= 0, got {run!r}")
        st = self.study
        for _ in range(100):
            k = run if run is not None else int(self.np_random.integers(0, 2**31 - 1))
            try:
                return Stepper(self.scenario, self.method, draw_conditions(st, k), k, plant_keys(st))
            except NonPhysicalPlant as exc:
                if run is not None:
                    raise UsageError(f"{st.name}: run {run}: {exc}") from None
        raise UsageError(f"{st.name}: 100 draws in a row gave a plant that is not physical")

    # --------------------------------------------------------------------------------------------- steps

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """A new episode; with a study, on one of its draws: ``options={"run": k}`` takes the study's run k
        (its currents, disturbances, plant, start and sensor errors, as `auvbench montecarlo` runs it), else
        a run index drawn from the environment's seeded generator (domain randomisation)."""
        super().reset(seed=seed)
        if self.study is not None:
            self._stepper = self._study_stepper((options or {}).get("run"))
        sample = self._stepper.reset()
        self._track = [sample.X[: ix.z + 1].copy()]
        return self._observe(sample), self._info(sample)

    def step(self, action):
        a = np.asarray(action, dtype=np.float64)
        if a.shape != (3,) or not np.isfinite(a).all():
            raise UsageError(f"action: expected 3 finite values in [-1, 1], got {np.asarray(action).tolist()!r}")
        if self._stepper.sample is None:
            raise UsageError("reset() the environment before stepping it")
        a, commands = action_commands(a, self._stepper.reference, self._limits)
        sample = self._stepper.step(commands)
        self._track.append(sample.X[: ix.z + 1].copy())
        failed = sample.status != 0
        reward = step_reward(sample.sig, a, failed, self._stepper.T, self.effort, self.failure_penalty)
        truncated = not failed and self._stepper.done
        return self._observe(sample), float(reward), bool(failed), truncated, self._info(sample)

    def _observe(self, sample) -> np.ndarray:
        obs = np.empty(N_OBS)
        frame = self._stepper.inp.method.frame
        observation(sample.sig[sx.meas_x : sx.meas_x + 10], sample.X, sample.sig, self._pr, frame, self._limits, obs)
        return obs

    def _info(self, sample) -> dict:
        return {
            "reference_action": self._stepper.reference / self._limits,
            "t": sample.t,
            "y_e": float(sample.sig[sx.y_e]),
            "z_e": float(sample.sig[sx.z_e]),
            "failure": sample.failure,
        }

    # -------------------------------------------------------------------------------------------- render

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        from auvbench.model.paths import sample_path

        sc = self.scenario
        pts = sample_path(sc.path_type, sc.path_params, np.linspace(*sc.s_range, 400))
        track = np.array(self._track)
        fig = plt.figure(figsize=(4.8, 3.6), dpi=100)
        ax = fig.add_subplot(projection="3d")
        ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], "k--", lw=0.8, label="path")
        ax.plot(track[:, 0], track[:, 1], track[:, 2], lw=1.2, label="vehicle")
        ax.scatter(*track[-1], color="C3", s=20)
        ax.invert_zaxis()
        ax.set(xlabel="x (m)", ylabel="y (m)", zlabel="z (m)", title=f"{sc.name}: t = {self._stepper.sample.t:.1f} s")
        ax.legend(loc="upper left", fontsize=7)
        fig.canvas.draw()
        frame = np.asarray(fig.canvas.buffer_rgba())[:, :, :3].copy()
        plt.close(fig)
        return frame

    def close(self):
        self._track = []
