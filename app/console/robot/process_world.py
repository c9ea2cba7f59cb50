"""A robot's world in a process of its own: its simulator, its policies and its camera.

pybullet holds the interpreter while it renders or steps, and so does a policy's
forward pass: a fleet's robots in the console's own process take turns with each other
and with the operator's frame path, so every robot added slows the one being driven.
Here each robot's world (:class:`app.console.robot.local_world.LocalSim`, unchanged) runs in a
worker process, and the console keeps what must be one: the robot's loop and its help
request, the desk, the server and the one writer of the recording. The loop makes the
same calls either way; :class:`ProcessSim` forwards each over a pipe and returns its
answer, and the frames come back through shared memory (the worker writes a frame and
its number under a lock; the console copies a frame once, when its number changes).

Workers are forked from a forkserver that has imported the simulator and the policies
once, so a fleet starts in about the time of one robot. A worker that dies (killed, out
of memory) is noticed at once, even while no call is in flight: the robot's session
stops with the reason on the page, its open attempt is marked interrupted, and the
other robots go on. ``--resume`` plays that attempt's episode again, as after a crash.
"""

from __future__ import annotations

import logging
import math
import multiprocessing as mp
import signal
import threading
import traceback
from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from multiprocessing.connection import Connection, wait
from multiprocessing.shared_memory import SharedMemory
from typing import Protocol

import numpy as np

from app.console.drawing.frame import TILE_SIZE, FrameMode, FrameSettings
from app.console.drawing.sensed_map import panel_size
from app.console.robot.local_world import LocalSim
from app.console.robot.priority import Background
from app.console.robot.remote_run import FrameSource, RemoteCamera, RemoteRun
from app.episode.loop import RunProgress
from app.episode.records import EpisodeRecord, StepRecord
from app.scenarios.loader import Episode
from app.sim.config import Action, SimConfig
from app.studies.protocol import PlanItem

log = logging.getLogger("app.console.robot")

_HEADER = 4
"""int64 slots before the pixels: the frame's number, its height, its width, the tile's number."""
_STOP_S = 3.0


class RobotProcessDied(RuntimeError):
    """The robot's worker process ended while the robot was playing."""


def _frame_shape(frame: FrameSettings) -> tuple[int, int, int]:
    """The largest display frame ``frame`` makes (decorate scales the render to its height),
    with the map aid's square panel of the same height beside it."""
    h = frame.display_height
    return h, -(-h * frame.render_width // frame.render_height) + 2 + panel_size(h), 3


class _FrameBuffer:
    """The shared memory a worker writes its robot's frames into: a header, the display
    frame and the fleet tile. Both sides map the same block; ``lock`` (a process-shared
    lock) keeps a frame and its number together."""

    def __init__(self, shm: SharedMemory, lock, frame: FrameSettings) -> None:
        self.shm, self.lock = shm, lock
        fh, fw, _ = _frame_shape(frame)
        tw, th = TILE_SIZE
        self.header = np.ndarray((_HEADER,), np.int64, shm.buf, 0)
        at = _HEADER * 8
        self.frame = np.ndarray((fh, fw, 3), np.uint8, shm.buf, at)
        self.tile = np.ndarray((th, tw, 3), np.uint8, shm.buf, at + fh * fw * 3)

    @staticmethod
    def size(frame: FrameSettings) -> int:
        fh, fw, _ = _frame_shape(frame)
        return _HEADER * 8 + fh * fw * 3 + TILE_SIZE[0] * TILE_SIZE[1] * 3

    def write(self, seq: int, frame: np.ndarray, tile: np.ndarray | None) -> None:
        h, w = frame.shape[:2]
        with self.lock:
            self.frame[:h, :w] = frame
            if tile is not None:
                self.tile[:] = tile
                self.header[3] = seq
            self.header[1], self.header[2] = h, w
            self.header[0] = seq

    def read_frame(self) -> tuple[int, np.ndarray | None]:
        with self.lock:
            seq, h, w = (int(v) for v in self.header[:3])
            return (seq, self.frame[:h, :w].copy()) if seq else (0, None)

    def read_tile(self, wait: bool = True) -> tuple[int, np.ndarray | None] | None:
        """The tile and its number; with ``wait`` False, None at once if the worker is
        writing it now. A robot in the background runs at idle priority, and may be
        holding the lock without the CPU to finish: the console's tiles, and the large
        view queued behind them, must not wait for it (a priority inversion)."""
        if not self.lock.acquire(wait):
            return None
        try:
            seq = int(self.header[3])
            return (seq, self.tile.copy()) if seq else (0, None)
        finally:
            self.lock.release()


# -- the worker ---------------------------------------------------------------------------

def _serve(conn: Connection, shm_name: str, lock, first: Episode, config: SimConfig, frame: FrameSettings) -> None:
    """A worker's life: answer the console's calls on ``conn`` until it closes."""
    import torch

    torch.set_num_threads(1)  # a fleet's workers share the machine's cores
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the console's Ctrl-C is the console's to handle
    shm = SharedMemory(name=shm_name)
    try:
        _serve_pipe(conn, WorldCalls(_FrameBuffer(shm, lock, frame), LocalSim(first, config, frame),
                                     background=Background().set))
    finally:
        shm.close()


def _serve_pipe(conn: Connection, worker: WorldCalls) -> None:
    """The world's side of the pipe: one call at a time, in the order sent."""
    while True:
        try:
            cmd, args = conn.recv()
        except (EOFError, OSError):
            return
        if cmd == "close":
            worker.world.close()
            return
        try:
            conn.send(("ok", worker.handle(cmd, args)))
        except Exception as exc:  # the console raises it in the robot's loop, which reports it
            conn.send(("error", f"{type(exc).__name__}: {exc}", traceback.format_exc()))


class FrameSink(Protocol):
    def write(self, seq: int, frame: np.ndarray, tile: np.ndarray | None) -> None: ...


class WorldCalls:
    """The world's side of a remote robot: the calls :class:`RemoteWorld` forwards, on a
    :class:`LocalSim`, each frame it draws written to ``frames`` (shared memory for a
    local process; kept for the next answer in a Ray actor, app.console.robot.ray_world)."""

    def __init__(self, frames: FrameSink, world: LocalSim, background: Callable[[bool], None] | None = None) -> None:
        self.frames, self.world = frames, world
        self.run = None
        self._background = background or (lambda small: None)
        """Told whether the robot is in the background (its frames tile-sized) before each
        render: a local worker yields the CPU then (app.console.robot.priority)."""

    def handle(self, cmd: str, args: Sequence) -> object:
        return getattr(self, f"do_{cmd}")(*args)

    def _publish(self) -> bool:
        cam = self.world.camera
        seq, frame = cam.frame()
        _, tile = cam.tile()
        self.frames.write(seq, frame, tile)
        return cam.shown_small

    def view(self) -> dict:
        return {"progress": RunProgress.of(self.run), "pose": self.world.pose()}

    def do_ready(self, item: PlanItem) -> tuple[bool, tuple[float, float, float]]:
        ok = self.world.ready(item)
        if ok:
            self._publish()
        return ok, self.world.pose()

    def do_prepare(self, item: PlanItem) -> None:
        self.world.prepare(item)

    def do_begin(self, item: PlanItem) -> dict:
        self.run = self.world.begin(item)
        return self.view()

    def do_decide(self) -> tuple[bool, dict]:
        return self.run.decide().help_requested, self.view()

    def do_execute(self, action: Action | None) -> tuple[StepRecord, dict, EpisodeRecord | None]:
        step = self.run.execute(action)
        return step, self.view(), self.run.record if self.run.done else None

    def do_hand_back(self) -> tuple[str | None, dict]:
        return self.run.hand_back(), self.view()

    def do_record(self) -> EpisodeRecord:
        return self.run.record

    def do_show(self, mode: FrameMode, bearing: tuple[float, float] | None, small: bool) -> bool:
        self._background(small)
        self.world.camera.small = small
        self.world.camera.show(mode, bearing)
        return self._publish()

    def do_sense(self) -> None:
        self.world.camera.sense()

    def do_sharpen(self) -> tuple[bool, bool]:
        drawn = self.world.camera.sharpen()
        if drawn:
            self._publish()
        return drawn, self.world.camera.shown_sharp

    def do_render_ahead(self, moves: Sequence[Action], small: bool) -> bool:
        self._background(small)
        self.world.camera.small = small
        return self.world.camera.render_ahead(moves)

    def do_forget(self) -> None:
        self.world.camera.forget()


# -- the console's side ----------------------------------------------------------------------

_CONTEXT: mp.context.BaseContext | None = None


def _context() -> mp.context.BaseContext:
    """The forkserver every robot process is forked from, preloaded with this module
    (the simulator, the policies' code, torch): each worker then starts in a fraction of
    a second instead of importing everything again."""
    global _CONTEXT
    if _CONTEXT is None:
        ctx = mp.get_context("forkserver")
        ctx.set_forkserver_preload(["torch", "pybullet", "app.console.robot.process_world", "app.roles.agents", "app.roles.gates"])
        _CONTEXT = ctx
    return _CONTEXT


class RemoteWorld(ABC):
    """:class:`LocalSim`'s calls for a robot whose world runs elsewhere: each is forwarded
    by :meth:`call` (a subclass's: over a pipe, or to a Ray actor) and what the loop reads
    between calls (the pose, the frames) is kept here."""

    in_process = False

    def __init__(self, first: Episode, config: SimConfig, frames: FrameSource) -> None:
        self.config = config
        self.camera = RemoteCamera(self, frames)
        self._pose = (float(first.start[0]), float(first.start[1]), math.radians(first.start_heading_deg))

    @abstractmethod
    def call(self, cmd: str, *args):
        """Send one call and wait for its answer; RobotProcessDied if the world is gone."""

    def prepare(self, item: PlanItem) -> None:
        self.call("prepare", item)

    def ready(self, item: PlanItem) -> bool:
        ok, self._pose = self.call("ready", item)
        return ok

    def begin(self, item: PlanItem) -> RemoteRun:
        return RemoteRun(self, item, self.call("begin", item))

    def record_of(self, run: RemoteRun) -> EpisodeRecord:
        return run.final if run.final is not None else self.call("record")

    def pose(self) -> tuple[float, float, float]:
        return self._pose


class ProcessSim(RemoteWorld):
    """A robot's world in a worker process, with :class:`LocalSim`'s calls. ``on_death``
    is called (from a watcher thread) if the worker ends while the robot still has it."""

    def __init__(self, first: Episode, config: SimConfig, frame: FrameSettings, name: str,
                 on_death: Callable[[str], None] | None = None) -> None:
        ctx = _context()
        self._shm = SharedMemory(create=True, size=_FrameBuffer.size(frame))
        lock = ctx.Lock()
        self._frames = _FrameBuffer(self._shm, lock, frame)
        self._frames.header[:] = 0
        super().__init__(first, config, self._frames)
        self._conn, child = ctx.Pipe()
        self.process = ctx.Process(target=_serve, args=(child, self._shm.name, lock, first, config, frame),
                                   name=f"askhelp-{name}", daemon=True)
        self.process.start()
        child.close()
        self._calls = threading.Lock()
        self._closing = False
        self.on_death = on_death
        threading.Thread(target=self._watch, name=f"watch-{name}", daemon=True).start()

    @property
    def pid(self) -> int | None:
        return self.process.pid

    @property
    def where(self) -> str:
        return f"process {self.pid}"

    def died_why(self) -> str:
        code = self.process.exitcode
        if code is not None and code < 0:
            try:
                return f"the robot's process was killed ({signal.Signals(-code).name})"
            except ValueError:
                return f"the robot's process was killed (signal {-code})"
        return f"the robot's process ended (exit code {code})"

    def _watch(self) -> None:
        wait([self.process.sentinel])
        self.process.join()
        if not self._closing and self.on_death is not None:
            self.on_death(self.died_why())

    def call(self, cmd: str, *args):
        with self._calls:
            try:
                self._conn.send((cmd, args))
                answer = self._conn.recv()
            except (EOFError, OSError) as exc:
                self.process.join(1.0)
                raise RobotProcessDied(self.died_why()) from exc
        if answer[0] == "error":
            log.error("%s: the robot's process failed in %s:\n%s", self.process.name, cmd, answer[2])
            raise RuntimeError(answer[1])
        return answer[1]

    def close(self) -> None:
        self._closing = True
        if self.process.is_alive():
            try:
                with self._calls:
                    self._conn.send(("close", ()))
            except (OSError, ValueError):
                pass
            self.process.join(_STOP_S)
            if self.process.is_alive():
                self.process.terminate()
                self.process.join(_STOP_S)
        self._conn.close()
        self._shm.close()
        try:
            self._shm.unlink()
        except FileNotFoundError:
            pass
