"""The console's side of a robot whose world runs elsewhere (a worker process or a Ray
actor): its camera and its episode as the robot's loop sees them, each call forwarded to
the world and what the loop reads between calls kept from the answers.

Why apart from :mod:`app.console.robot.process_world`: the Ray actor's world
(:mod:`app.console.robot.ray_world`) answers the same calls, so these stand-ins serve both,
and what they carry of an episode is :class:`~app.episode.loop.RunProgress`'s one
declaration, never a copy of it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

import numpy as np

from app.console.drawing.frame import FrameMode
from app.episode.loop import RECORD_FIELDS, RunProgress
from app.episode.records import EpisodeRecord, StepRecord
from app.roles.takeover import TakeoverConfig
from app.sim.config import Action
from app.studies.protocol import PlanItem


class Caller(Protocol):
    """A remote world's one entry: a call by name, answered when the world has done it."""

    _pose: tuple[float, float, float]

    def call(self, cmd: str, *args: object) -> object: ...


class FrameSource(Protocol):
    """Where the console reads a remote robot's frames: ``header`` holds the frame's number
    (slot 0) and the tile's (slot 3); each read copies out one frame with its number."""

    header: np.ndarray

    def read_frame(self) -> tuple[int, np.ndarray | None]: ...

    def read_tile(self, wait: bool = True) -> tuple[int, np.ndarray | None] | None: ...


class RemoteCamera:
    """:class:`~app.console.drawing.camera.DisplayCamera`'s calls for a robot in a worker: the
    drawing and rendering happen there; the frames are read from shared memory (or, from
    a Ray actor, from what came back with the last call)."""

    def __init__(self, sim: Caller, frames: FrameSource) -> None:
        self._sim, self._frames = sim, frames
        self.small = False
        self._shown_small = False
        self._shown_sharp = False
        self._sense_pending = False
        self._frame: tuple[int, np.ndarray | None] = (0, None)
        self._tile: tuple[int, np.ndarray | None] = (0, None)

    @property
    def seq(self) -> int:
        return int(self._frames.header[0])

    def frame(self) -> tuple[int, np.ndarray | None]:
        if self.seq != self._frame[0]:
            self._frame = self._frames.read_frame()
        return self._frame

    def tile(self) -> tuple[int, np.ndarray | None]:
        """The newest tile, or the last one read while the worker is writing the next."""
        if int(self._frames.header[3]) != self._tile[0]:
            self._tile = self._frames.read_tile(wait=False) or self._tile
        return self._tile

    def show(self, mode: FrameMode, bearing: tuple[float, float] | None) -> None:
        self._shown_small = self._sim.call("show", mode, bearing, self.small)
        self._shown_sharp = False
        self._sense_pending = True

    def render_ahead(self, moves: Sequence[Action]) -> bool:
        return self._sim.call("render_ahead", list(moves), self.small)

    def sense(self) -> None:
        self._sim.call("sense")
        self._sense_pending = False

    @property
    def sense_pending(self) -> bool:
        """A frame was shown since the last sense (the worker's camera skips a pose it has
        sensed, so a call too many costs one round trip)."""
        return self._sense_pending

    def sharpen(self) -> bool:
        drawn, self._shown_sharp = self._sim.call("sharpen")
        return drawn

    @property
    def shown_sharp(self) -> bool:
        """As the worker's camera said at the last sharpen (any show makes it False)."""
        return self._shown_sharp

    @property
    def shown_small(self) -> bool:
        return self._shown_small

    def forget(self) -> None:
        self._sim.call("forget")


class _Record:
    """What the loop reads of an episode's record while it plays (the worker has the record):
    the fields :class:`~app.episode.loop.RunProgress` carries of it, and the steps so far."""

    def __init__(self) -> None:
        for name in RECORD_FIELDS:
            setattr(self, name, None)
        self.steps = self.human_steps = 0
        self.success = False
        self.trajectory: list[StepRecord] = []


class _Takeover:
    def __init__(self, steps: int, releasable: bool) -> None:
        self.steps, self._releasable = steps, releasable

    def may_release(self, config: TakeoverConfig) -> bool:
        return self._releasable


class _Reading:
    """The gate's last certainty and P(ask), as :func:`app.episode.loop.gate_reading` reads them."""

    last_certainty: float | None = None
    last_p_ask: float | None = None


class RemoteRun:
    """:class:`~app.episode.loop.EpisodeRun`'s calls for an episode played in a worker: each
    call is forwarded, and what the loop and the page read (the record's counts, the
    goal's bearing, the open takeover, the gate's reading) comes back with its answer."""

    def __init__(self, sim: Caller, item: PlanItem, view: dict) -> None:
        self._sim = sim
        self.episode = item.episode
        self.takeover_config = TakeoverConfig.parse(item.takeover)
        self.record = _Record()
        self.gate = _Reading()
        self.final: EpisodeRecord | None = None
        self._asked: bool | None = None
        self._apply(view)

    def _apply(self, v: dict) -> None:
        p: RunProgress = v["progress"]
        for name in RECORD_FIELDS:
            setattr(self.record, name, getattr(p, name))
        self.done = p.done
        self.observation = {"pointgoal_with_gps_compass": np.asarray(p.pointgoal, np.float32)}
        self.open_takeover = _Takeover(*p.takeover) if p.takeover is not None else None
        self.last_released_by = p.last_released_by
        self.gate.last_certainty, self.gate.last_p_ask = p.certainty, p.risk
        self._sim._pose = tuple(v["pose"])

    def decide(self) -> _Decided:
        if self._asked is None:  # EpisodeRun keeps its decision until the step: so does this
            self._asked, view = self._sim.call("decide")
            self._apply(view)
        return _Decided(self._asked)

    def execute(self, action: Action | None = None) -> StepRecord:
        step, view, final = self._sim.call("execute", action)
        self._asked = None
        self.record.trajectory.append(step)
        self._apply(view)
        if final is not None:
            self.final = final
            self.record.success = final.success
        return step

    def hand_back(self) -> str | None:
        why, view = self._sim.call("hand_back")
        self._asked = None
        self._apply(view)
        return why


class _Decided:
    def __init__(self, help_requested: bool) -> None:
        self.help_requested = help_requested
