"""The simulator (pybullet world) and the PointNav task on top of it.

Importing this package registers ``askhelp/PointNav-v0``, so
``gymnasium.make("askhelp/PointNav-v0", split="val")`` builds the environment on a
bundled split; from a fresh interpreter, ``gymnasium.make("app.sim:askhelp/PointNav-v0",
split="val")`` imports it first. Gymnasium 1.x reads no plugin entry points; the
``gymnasium.envs`` entry point (``register_envs``) is there for tools that do.
"""

from gymnasium.envs.registration import register, registry

from app.sim.config import Action, SimConfig

ENV_ID = "askhelp/PointNav-v0"


def register_envs() -> None:
    """Registers the PointNav env with the task's step limit (so ``gymnasium.make``
    truncates where the task does). A no-op when it is already registered, so importing
    this package and calling the entry point in one process neither warns nor fails."""
    if ENV_ID not in registry:
        register(id=ENV_ID, entry_point="app.sim.env:make_split_env",
                 max_episode_steps=SimConfig().max_episode_steps)


register_envs()

__all__ = ["ENV_ID", "Action", "SimConfig", "register_envs"]
