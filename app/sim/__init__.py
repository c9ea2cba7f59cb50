"""The simulator (pybullet world) and the PointNav task on top of it.

``gymnasium.make("askhelp/PointNav-v0", split="val")`` builds the environment on a
bundled split.
"""

from gymnasium.envs.registration import register, registry

from app.sim.config import Action, SimConfig

if "askhelp/PointNav-v0" not in registry:
    register(id="askhelp/PointNav-v0", entry_point="app.sim.env:make_split_env", max_episode_steps=None)

__all__ = ["Action", "SimConfig"]
