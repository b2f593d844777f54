"""auvbench as a Gymnasium environment (the optional extra ``auvbench[gym]``).

Importing this package registers ``auvbench/PathFollowing-v0``::

    import gymnasium
    import auvbench.gym  # noqa: F401  (or gymnasium.make("auvbench.gym:auvbench/PathFollowing-v0", ...))
    env = gymnasium.make("auvbench/PathFollowing-v0", scenario="remus-case2")

The environment is :class:`auvbench.gym.env.PathFollowingEnv`; its observation, action and reward are
documented there and in docs/tutorial.md. ``gymnasium.make_vec(ENV_ID, num_envs=64, ...)`` gives
:class:`auvbench.gym.vector.PathFollowingVectorEnv`, every sub-environment stepped in one compiled call.
"""

from gymnasium.envs.registration import register, registry

ENV_ID = "auvbench/PathFollowing-v0"

if ENV_ID not in registry:
    register(
        id=ENV_ID,
        entry_point="auvbench.gym.env:PathFollowingEnv",
        vector_entry_point="auvbench.gym.vector:PathFollowingVectorEnv",
    )

__all__ = ["ENV_ID"]
