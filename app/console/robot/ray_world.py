"""A robot's world in a Ray actor: ``askhelp console --ray``.

A local fleet's robots each have a process (:mod:`app.console.robot.process_world`); on a Ray
cluster each robot's simulator, policies and camera are an actor instead, placed by Ray
on any node, while the console keeps the robot's loop, the desk, the server and the one
writer of the recording. The calls are :class:`~app.console.robot.process_world.WorldCalls`'
either way. What differs is how a frame comes back: an actor on another node shares no
memory with the console, so each answer carries the frames drawn since the last one
(Ray hands a large numpy array over through its object store, without a copy on the
same node), and the console keeps the newest for the page.

The actor is never restarted by Ray: it holds an episode half played, which no
constructor could rebuild. Its death is noticed at once (the console keeps a call
waiting on it) and handled as a local process's is: the robot's session stops with the
reason on the page, its open attempt is marked interrupted, and ``--resume`` plays it
again. The policies' files are read on the console's machine and sent with the actor,
so a node without them (a checkpoint given by path) builds the same policies.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable, Sequence

import numpy as np

from app import executors
from app.console.drawing.frame import FrameSettings
from app.console.robot.local_world import LocalSim
from app.console.robot.process_world import RemoteWorld, RobotProcessDied, WorldCalls
from app.executors import files
from app.roles.agents import build_agent
from app.scenarios.loader import Episode
from app.sim.config import SimConfig
from app.studies.protocol import PlanItem

log = logging.getLogger("app.console.robot")

Frames = tuple[int, np.ndarray | None, int, np.ndarray | None]
"""What an answer carries of the robot's frames: the frame's number and the frame (None:
the console has it already), the tile's number and the tile."""


class _LatestFrames:
    """The actor's side: the newest frame and tile, handed out once each."""

    def __init__(self) -> None:
        self._frame: tuple[int, np.ndarray | None] = (0, None)
        self._tile: tuple[int, np.ndarray | None] = (0, None)

    def write(self, seq: int, frame: np.ndarray, tile: np.ndarray | None) -> None:
        self._frame = (seq, frame.copy())
        if tile is not None:
            self._tile = (seq, tile.copy())

    def newer_than(self, frame_seq: int, tile_seq: int) -> Frames:
        (fs, frame), (ts, tile) = self._frame, self._tile
        return fs, frame if fs != frame_seq else None, ts, tile if ts != tile_seq else None


class ActorWorld:
    """What a robot's actor holds: its :class:`LocalSim` and the calls on it."""

    def __init__(self, first: Episode, config: SimConfig, frame: FrameSettings) -> None:
        import torch

        torch.set_num_threads(1)  # a node's robots share its cores
        self._frames = _LatestFrames()
        self._calls = WorldCalls(self._frames, LocalSim(first, config, frame))

    def call(self, cmd: str, args: Sequence, frame_seq: int, tile_seq: int) -> tuple[object, Frames]:
        """One call, and the frames the console (which has ``frame_seq`` and
        ``tile_seq``) has not seen."""
        return self._calls.handle(cmd, args), self._frames.newer_than(frame_seq, tile_seq)

    def close(self) -> None:
        self._calls.world.close()


class _ReceivedFrames:
    """The console's side: the newest frame and tile that came back, read by the page's
    threads while the robot's loop receives the next."""

    def __init__(self) -> None:
        self.header = np.zeros(4, np.int64)
        self._frame: np.ndarray | None = None
        self._tile: np.ndarray | None = None
        self._lock = threading.Lock()

    def seen(self) -> tuple[int, int]:
        return int(self.header[0]), int(self.header[3])

    def receive(self, frames: Frames) -> None:
        fs, frame, ts, tile = frames
        with self._lock:
            if frame is not None:
                self._frame, self.header[0] = frame, fs
            if tile is not None:
                self._tile, self.header[3] = tile, ts

    def read_frame(self) -> tuple[int, np.ndarray | None]:
        with self._lock:
            return int(self.header[0]), self._frame

    def read_tile(self, wait: bool = True) -> tuple[int, np.ndarray | None] | None:
        with self._lock:  # held by the console's own threads only, never by an idle worker
            return int(self.header[3]), self._tile


_FILES: dict[tuple[str, str, SimConfig], dict[str, bytes]] = {}


def policy_files(plan: Sequence[PlanItem], config: SimConfig) -> dict[str, bytes]:
    """The files every (agent, gate) of ``plan`` is built from, read here (once per pair):
    what an actor on a node without this machine's disk is sent."""
    from app.roles.gates import build_gate

    sent: dict[str, bytes] = {}
    for agent, gate in dict.fromkeys((it.agent, it.gate) for it in plan):
        key = (agent, gate, config)
        if key not in _FILES:
            with files.recording() as read:
                build_agent(agent, config)
                build_gate(gate, config)
            _FILES[key] = read
        sent.update(_FILES[key])
    return sent


class RaySim(RemoteWorld):
    """A robot's world in a Ray actor of the executor ``--ray`` installed, with
    :class:`LocalSim`'s calls. ``on_death`` is called (from a watcher thread) if the
    actor dies while the robot still has it."""

    def __init__(self, first: Episode, config: SimConfig, frame: FrameSettings, name: str,
                 plan: Sequence[PlanItem], on_death: Callable[[str], None] | None = None) -> None:
        self._frames = _ReceivedFrames()
        super().__init__(first, config, self._frames)
        try:
            self._hosted = executors.current().host(ActorWorld, first, config, frame, name=name,
                                                    files=policy_files(plan, config))
        except executors.HostGone as exc:
            raise RobotProcessDied(str(exc)) from None
        self.where = f"Ray actor ({self._hosted.where})"
        self._calls = threading.Lock()
        self._closing = False
        self.on_death = on_death
        threading.Thread(target=self._watch, name=f"watch-{name}", daemon=True).start()

    def _watch(self) -> None:
        why = self._hosted.wait_gone()
        if why is not None and not self._closing and self.on_death is not None:
            self.on_death(why)

    def call(self, cmd: str, *args):
        with self._calls:
            try:
                answer, frames = self._hosted.call("call", cmd, args, *self._frames.seen())
            except executors.HostGone as exc:
                raise RobotProcessDied(str(exc)) from None
        self._frames.receive(frames)
        return answer

    def close(self) -> None:
        self._closing = True
        with self._calls:
            self._hosted.close()
