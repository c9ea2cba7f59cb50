"""What the robot can tell about its own recent progress, from its own sensors.

The nav policy's failures are mostly long stretches stuck against walls, which one
frame's embedding cannot show. The GPS+compass sensor can: the distance to the goal
stops falling, and a ``move_forward`` that barely changes the goal vector is a bump.
The step loop keeps this record for every episode, so a stuck heuristic and a gate
with memory read the same, sensor-only, numbers (never the privileged pose).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from app.sim.config import Action

NEW_BEST_M = 0.05
"""A new closest distance to the goal counts as progress when it beats the old by this much."""
BUMP_MOVED_M = 0.1
"""A ``move_forward`` (0.25 m) that moves the robot less than this relative to the goal is a bump."""
HISTORY = 64
"""Steps of distances and bumps kept; every window asked for must be shorter."""


def _goal_vector(pointgoal: np.ndarray) -> tuple[float, float]:
    r, theta = float(pointgoal[0]), float(pointgoal[1])
    return r * math.cos(theta), r * math.sin(theta)


@dataclass
class RecentProgress:
    """Updated once per executed step with the new observation and the action taken."""

    distances: deque = field(default_factory=lambda: deque(maxlen=HISTORY + 1))
    bumps: deque = field(default_factory=lambda: deque(maxlen=HISTORY))
    best: float = math.inf
    steps_since_best: int = 0
    _last_vector: tuple[float, float] | None = None

    def start(self, pointgoal: np.ndarray) -> None:
        d = float(pointgoal[0])
        self.distances.clear()
        self.bumps.clear()
        self.distances.append(d)
        self.best, self.steps_since_best = d, 0
        self._last_vector = _goal_vector(pointgoal)

    def update(self, pointgoal: np.ndarray, action: Action) -> None:
        d = float(pointgoal[0])
        vec = _goal_vector(pointgoal)
        if action == Action.MOVE_FORWARD and self._last_vector is not None:
            # A forward move keeps the heading, so the goal vector in the robot's frame
            # shifts by exactly the robot's displacement: 0.25 m when nothing is in the way.
            moved = math.hypot(vec[0] - self._last_vector[0], vec[1] - self._last_vector[1])
            self.bumps.append(moved < BUMP_MOVED_M)
        else:
            self.bumps.append(False)
        self._last_vector = vec
        self.distances.append(d)
        if d < self.best - NEW_BEST_M:
            self.best, self.steps_since_best = d, 0
        else:
            self.steps_since_best += 1

    @property
    def steps(self) -> int:
        return len(self.distances) - 1

    def distance_fell(self, window: int) -> float | None:
        """How much the GPS distance fell over the last ``window`` steps (None before that many)."""
        if window > HISTORY:
            raise ValueError(f"progress is kept for {HISTORY} steps, not {window}")
        if self.steps < window:
            return None
        return self.distances[-1 - window] - self.distances[-1]

    def recent_bumps(self, window: int) -> int:
        return int(sum(list(self.bumps)[-window:]))

    def features(self, window: int = 10) -> np.ndarray:
        """Fixed-size, roughly unit-scaled inputs for a gate: steps since the last new
        closest distance (/50, capped at 2), bumps in the last ``window`` steps (share),
        and the distance fallen over the window (metres, 0 before the window fills)."""
        fell = self.distance_fell(window)
        return np.array([min(self.steps_since_best / 50.0, 2.0), self.recent_bumps(window) / window,
                         0.0 if fell is None else fell], dtype=np.float32)


RECENT_FEATURES = 3
"""Length of :meth:`RecentProgress.features`."""
