"""A helper's slips: a wrong driving key now and then, as a person in a hurry presses.

Why a module of its own: any simulated helper can slip (the expert who knows the building,
the explorer who knows only what the robot saw), and the same episode seed must give the
same slips whoever the helper is, so that every gate meets them at the same steps.
"""

from __future__ import annotations

import numpy as np

from app.sim.config import Action
from app.tools.seeds import HELPER_SLIP_SALT, draw_seed

WRONG_KEYS = (Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT)
"""The keys a slip lands on: the three driving keys. A slip never presses stop, which a
person gives deliberately (and which would end the episode outright)."""


class Slips:
    """With probability ``wrong`` at each action, one of the other driving keys (uniformly),
    or a driving key instead of stop. Seeded from the episode's seed at :meth:`reset`."""

    def __init__(self, wrong: float) -> None:
        if not 0.0 <= wrong <= 1.0:
            raise ValueError(f"a helper's wrong-key probability must be in [0, 1], got {wrong}")
        self.wrong = wrong
        self._rng = np.random.default_rng(0)

    def reset(self, seed: int) -> None:
        self._rng = np.random.default_rng(draw_seed(seed, HELPER_SLIP_SALT))

    def apply(self, right: Action) -> Action:
        """``right``, or the slip that replaces it. Draws nothing when ``wrong`` is 0, so a
        helper that never slips consumes no randomness."""
        if self.wrong == 0.0 or self._rng.random() >= self.wrong:
            return right
        others = [a for a in WRONG_KEYS if a != right]
        return others[int(self._rng.integers(len(others)))]
