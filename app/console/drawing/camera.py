"""A robot's display: the frame its operator is shown, and the views rendered ahead.

The display render (about 45 ms at 320x240) is most of the time between an operator's
key press and the frame it leads to. While the operator decides, the robot renders the
views each of their next moves would show (:meth:`DisplayCamera.render_ahead`), so the
frame is ready the moment the input arrives; the drawing itself (border, banner, the
bearing dial) is :mod:`app.console.drawing.frame`'s, shared with replays.

With the map aid on, the camera also keeps the robot's own map (:mod:`app.sensing`) and
shows it beside the view. Sensing a pose (a small depth render and its rays) and drawing
the map's panel happen in :meth:`DisplayCamera.sense`, which the robot calls *after* a
frame is out; a frame shows the panel of the last pose sensed with the robot drawn at
its current pose, so the map costs nothing on the way from a press to its frame. What a
step reveals appears on the map with the next frame.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from app.console.drawing.frame import TILE_SIZE, FrameMode, FrameSettings, decorate, draw_tile, render_view
from app.console.drawing.sensed_map import draw_robot, draw_sensed_map, map_column, panel_size
from app.sensing.mapper import Mapper, odometry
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
        self._last: tuple[FrameMode, tuple[float, float] | None, Pose, bool] | None = None
        """The mode, bearing and pose of the frame shown, and whether it was rendered sharp."""
        self.mapper: Mapper | None = None
        """The robot's map while the map aid is on (None: off)."""
        self._panel: tuple[np.ndarray, tuple[float, float, float]] | None = None
        """The map's panel as last drawn, and the map pose it is centred on."""
        self._start: Pose | None = None
        self._sensed_at: Pose | None = None
        """The map pose sensed last: a pose is sensed once, however many frames show it."""

    def map_aid(self, on: bool) -> None:
        """Start a new episode's map (the robot is at its start now), or turn the aid off."""
        self._panel = None
        self._sensed_at = None
        self.mapper = Mapper(self._env.config.hfov_deg) if on else None
        if on:
            self._start = self._pose()
            self.sense()

    def sense(self) -> None:
        """Add the current pose's depth row to the map (once a pose) and redraw its panel.
        Call it once a frame is out: this is the map aid's only cost. A robot in the
        background (``small``) maps but keeps its last panel; once it is the large view
        again, the first call redraws it."""
        m = self.mapper
        if m is None or self._start is None:
            return
        pose = self._pose()
        here = odometry(self._start, pose[:2], pose[2])
        if here != self._sensed_at:
            m.observe(pose[:2], pose[2], self._env.sim.render_depth, self._env.pointgoal())
            self._sensed_at = here
        if not self.small and (self._panel is None or self._panel[1] != here):
            self._panel = self._draw_panel(here)

    def _draw_panel(self, centre: Pose) -> tuple[np.ndarray, Pose]:
        """The map's column (the map around ``centre`` and the legend), all but the robot."""
        assert self.mapper is not None
        h = self.settings.display_height
        panel = draw_sensed_map(self.mapper.map, centre, size_px=panel_size(h), robot=False)
        return map_column(panel, h), centre

    def _with_map(self, frame: np.ndarray) -> np.ndarray:
        """The frame with the map's column to its right (the panel as last drawn, the robot
        drawn where it is now); every frame of a robot has the same size, aid on or off
        within an episode."""
        if self.mapper is None or self._start is None:
            return frame
        if self._panel is None:
            self._panel = self._draw_panel(self._sensed_at or (0.0, 0.0, 0.0))
        column, centre = self._panel
        pose = self._pose()
        now = odometry(self._start, pose[:2], pose[2])
        side = column.shape[1]
        out = np.concatenate([frame, column[: frame.shape[0]]], axis=1)
        draw_robot(out[:side, frame.shape[1]:], now, centre[:2], self.mapper.map.resolution, side)
        return out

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
        self._draw(raw, mode, bearing)

    def _draw(self, raw: np.ndarray, mode: FrameMode, bearing: tuple[float, float] | None) -> None:
        seq = self._shown[0] + 1
        self._tile = (seq, raw, mode)
        self._last = (mode, bearing, self._pose(), raw.shape[1] >= self.settings.sharp_width)
        self._shown = (seq, self._with_map(decorate(raw, mode, self.settings, bearing)))

    @property
    def sense_pending(self) -> bool:
        """Whether the map aid has a pose the robot stands at and has not sensed yet."""
        if self.mapper is None or self._start is None:
            return False
        pose = self._pose()
        return odometry(self._start, pose[:2], pose[2]) != self._sensed_at or (self._panel is None and not self.small)

    @property
    def shown_sharp(self) -> bool:
        """Whether the frame shown now was rendered at the sharp size (and is of the pose
        the robot is at)."""
        return self._last is not None and self._last[3] and self._last[2] == self._pose()

    def sharpen(self) -> bool:
        """Show the view again rendered at the sharp size, in the same mode, if the robot
        has not moved since the frame shown; True if a frame was drawn. The robot calls it
        once it has stood still for :data:`~app.console.drawing.frame.SHARP_AFTER_S` under the operator."""
        if self._last is None or self.small or self.shown_sharp or self._last[2] != self._pose():
            return False
        mode, bearing, pose, _ = self._last
        raw = render_view(self._env.sim, pose, self.settings, (self.settings.sharp_width, self.settings.sharp_height))
        self._draw(raw, mode, bearing)
        return True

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
