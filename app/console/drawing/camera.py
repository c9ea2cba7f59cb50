"""A robot's display: the frame its operator is shown, and the views rendered ahead.

The display render (about 45 ms at 320x240) is most of the time between an operator's
key press and the frame it leads to. While the operator decides, the robot renders the
views each of their next moves would show (:meth:`DisplayCamera.render_ahead`), so the
frame is ready the moment the input arrives; the drawing itself (border, banner, the
bearing dial) is :mod:`app.console.drawing.frame`'s, shared with replays.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from app.console.drawing.frame import TILE_SIZE, FrameMode, FrameSettings, decorate, draw_tile, render_view
from app.sim.config import Action
from app.sim.env import PointNavEnv

Pose = tuple[float, float, float]


class DisplayCamera:
    """The frames one robot shows. Only the robot's own thread draws and renders ahead
    (before the start, the thread that builds it); any thread may read :meth:`frame`,
    which hands out the number and the image together."""

    def __init__(self, env: PointNavEnv, settings: FrameSettings) -> None:
        self._env = env
        self.settings = settings
        self._views: dict[tuple[Pose, tuple[int, int]], np.ndarray] = {}
        self._shown: tuple[int, np.ndarray | None] = (0, None)
        self.small = False
        """Render at the tile's size: a fleet's robot the operator is not on shows only its
        tile, and a render of a third of the pixels takes a third of the time (pybullet
        holds the interpreter while it renders, so a robot that renders less keeps the
        operator's robot waiting less). Its next frame after the operator comes is full size."""
        self._tile: tuple[int, np.ndarray | None, FrameMode] = (0, None, "ready")
        """The raw view and the mode of the frame shown, for the fleet's tile (drawn on demand)."""
        self._tile_drawn: tuple[int, np.ndarray | None] = (0, None)

    def frame(self) -> tuple[int, np.ndarray | None]:
        """The frame shown now and its number (it grows by one with every frame drawn)."""
        return self._shown

    @property
    def seq(self) -> int:
        return self._shown[0]

    def show(self, mode: FrameMode, bearing: tuple[float, float] | None) -> None:
        """Draw the frame at the robot's pose in ``mode``, with the goal's bearing
        (distance in metres, angle in radians, as the sensor reads them) when given."""
        key = (self._pose(), self._size())
        raw = self._view(*key)
        self._views = {key: raw}  # views rendered ahead from the last pose are stale now
        seq = self._shown[0] + 1
        self._tile = (seq, raw, mode)
        self._shown = (seq, decorate(raw, mode, self.settings, bearing))

    def tile(self) -> tuple[int, np.ndarray | None]:
        """The small frame of the robot's tile in a fleet (the view with the border of its
        mode) and the number of the frame it shows; drawn once per frame, on first ask."""
        seq, raw, mode = self._tile
        drawn = self._tile_drawn
        if raw is None or drawn[0] == seq:
            return drawn
        self._tile_drawn = (seq, draw_tile(raw, mode))
        return self._tile_drawn

    def render_ahead(self, moves: Sequence[Action]) -> bool:
        """Render the view of the first of ``moves`` (most likely first) not yet
        rendered. Returns False once every one is: there is nothing left to do."""
        size = self._size()
        for act in moves:
            pose = self._env.sim.peek(act)
            if (pose, size) not in self._views:
                self._view(pose, size)
                return True
        return False

    @property
    def shown_small(self) -> bool:
        """Whether the frame shown now was rendered at the tile's size."""
        raw = self._tile[1]
        return raw is not None and raw.shape[1] < self.settings.render_width

    def forget(self) -> None:
        """Drop the views rendered ahead: another scene may share a pose with the last one."""
        self._views = {}

    def _pose(self) -> Pose:
        sim = self._env.sim
        return (*sim.position, sim.heading)

    def _size(self) -> tuple[int, int]:
        return TILE_SIZE if self.small else (self.settings.render_width, self.settings.render_height)

    def _view(self, pose: Pose, size: tuple[int, int]) -> np.ndarray:
        raw = self._views.get((pose, size))
        if raw is None:
            raw = render_view(self._env.sim, pose, self.settings, size)
            self._views[(pose, size)] = raw
        return raw
