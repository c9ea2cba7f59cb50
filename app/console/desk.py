"""The operator desk: one operator, the robots they look after, and where their input goes.

Each robot plays its own session and asks for help on its own. The desk keeps the help
queue (the robots asking now, the one asking longest first), decides who is being
helped (the head of that queue, so the operator stays with a robot until it stops
asking and a newer request waits behind it), and routes the operator's input, an action
or a hand-back, to that robot. It also counts the operator's pages: a robot that asks
while the operator's page is gone pauses until a page is back, rather than let anything
else drive. The console runs a fleet of one, and its session routes act on that robot.

It knows nothing of HTTP: the routes and the WebSocket call it.

Thread-safety: the desk's lock guards its robots and its count of pages. The desk never
calls a robot while holding it; a robot asks :meth:`OperatorDesk.unavailable` while
holding its own lock, so the two are only ever taken in that order.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence

from app.console.help_request import NOT_ASKING, ActionTicket, NotInHelpMode
from app.console.listeners import Listener, Listeners
from app.console.robot import NO_TAKEOVER, Robot
from app.console.session_state import SessionNotRunning, SessionState
from app.sim.config import Action

OPERATOR_LEFT = "operator disconnected"
"""The pause reason of a robot that asked while no page of the operator's was connected."""


class OperatorDesk:
    """One operator's desk over a fleet of robots (the console's has one)."""

    def __init__(self, robots: Sequence[Robot]) -> None:
        if not robots:
            raise ValueError("a desk needs at least one robot")
        self._lock = threading.Lock()
        self._robots = list(robots)
        self._pages = 0
        self._page_seen = False
        """Whether a page that may drive has connected during this session: a scripted
        client driving through the REST API alone never needs one, so a robot only
        pauses for a missing operator once one has been there."""
        self._listeners = Listeners("operator desk")
        for robot in self._robots:
            self._take_on(robot)

    # -- the fleet -----------------------------------------------------------------------
    @property
    def robots(self) -> list[Robot]:
        with self._lock:
            return list(self._robots)

    @property
    def robot(self) -> Robot:
        """The fleet's one robot (a desk of one)."""
        robots = self.robots
        if len(robots) != 1:
            raise RuntimeError(f"the desk has {len(robots)} robots: name the one meant")
        return robots[0]

    def robot_numbered(self, number: int) -> Robot | None:
        """The robot with that number in the fleet (1, 2, ...), or None."""
        return next((r for r in self.robots if r.number == number), None)

    @property
    def session_ids(self) -> list[str]:
        """The fleet's recorded sessions, one per robot, in robot order."""
        return [r.session_id for r in self.robots]

    @property
    def status(self) -> SessionState:
        """The fleet's state: running while any robot runs, paused while every live robot
        is paused, idle before the start, finished once every robot has finished and
        stopped once every robot has ended and one was stopped."""
        states = {r.status for r in self.robots}
        if SessionState.RUNNING in states:
            return SessionState.RUNNING
        if SessionState.PAUSED in states:
            return SessionState.PAUSED
        if SessionState.IDLE in states:
            return SessionState.IDLE
        return SessionState.FINISHED if states == {SessionState.FINISHED} else SessionState.STOPPED

    def replace_robot(self, robot: Robot) -> None:
        """The coordinator started another session of one robot (see :meth:`replace_fleet`)."""
        self.replace_fleet([robot])

    def replace_fleet(self, robots: Sequence[Robot]) -> None:
        """The coordinator started another fleet: its robots take the place of the old
        ones, which are closed. The operator's pages stay connected, and count as seen
        for the new sessions only if one is connected now (or connects later)."""
        if not robots:
            raise ValueError("a desk needs at least one robot")
        with self._lock:
            old, self._robots = self._robots, list(robots)
            self._page_seen = self._pages > 0
        for robot in robots:
            self._take_on(robot)
        for r in old:
            r.remove_listener(self._listeners.notify)
            r.close()
        self._listeners.notify()

    def close(self) -> None:
        for robot in self.robots:
            robot.close()

    def _take_on(self, robot: Robot) -> None:
        robot.answer_through(self)
        robot.add_listener(self._listeners.notify)

    # -- the fleet's controls (the page's buttons act on every robot) --------------------
    def start(self) -> None:
        """Start every robot that has not ended; SessionNotRunning if all have."""
        ended = 0
        for robot in self.robots:
            try:
                robot.start()
            except SessionNotRunning:
                ended += 1
        if ended == len(self.robots):
            raise SessionNotRunning("every session of this console has already finished or was stopped")

    def pause(self) -> None:
        for robot in self.robots:
            robot.pause()

    def resume(self) -> None:
        for robot in self.robots:
            robot.resume()

    def stop(self) -> None:
        for robot in self.robots:
            robot.stop()

    def set_step_rate(self, hz: float) -> None:
        for robot in self.robots:
            robot.set_step_rate(hz)

    def skip(self) -> None:
        """End the episode of the robot the operator's page shows (the others go on)."""
        self.shown().skip()

    # -- the operator's pages ------------------------------------------------------------
    def add_listener(self, fn: Listener) -> None:
        """Called after any robot's new frame or state change (mostly from its loop thread)."""
        self._listeners.add(fn)

    @property
    def operators(self) -> int:
        """Pages that may drive connected now."""
        return self._pages

    def operator_joined(self) -> None:
        """A page that may drive connected: robots paused because the operator's page
        was gone go on, in the same episode."""
        with self._lock:
            self._pages += 1
            self._page_seen = True
        for robot in self.robots:
            robot.resume(only_after=OPERATOR_LEFT)

    def operator_left(self) -> None:
        with self._lock:
            self._pages = max(0, self._pages - 1)
        for robot in self.robots:
            robot.help_line_changed()

    def unavailable(self) -> str | None:
        """The robots' :class:`~app.console.robot.HelpLine`: whether the operator is there."""
        with self._lock:
            return OPERATOR_LEFT if self._page_seen and self._pages == 0 else None

    # -- help ---------------------------------------------------------------------------
    def help_queue(self) -> list[Robot]:
        """The robots asking for help now, the one asking longest first. A paused or
        ended robot is not in it, whatever its last request: it takes no input, and must
        not keep the operator from a robot that does."""
        asking = [(since, i, r) for i, r in enumerate(self.robots)
                  if r.status is SessionState.RUNNING and (since := r.asking_since) is not None]
        return [r for _, _, r in sorted(asking, key=lambda a: a[:2])]

    def helped(self) -> Robot | None:
        """The robot the operator's input goes to: the head of the help queue, or None
        while every robot drives itself."""
        queue = self.help_queue()
        return queue[0] if queue else None

    def shown(self) -> Robot:
        """The robot whose frame and state the operator's page shows: the one being
        helped, else the first of the fleet."""
        return self.helped() or self.robots[0]

    def submit_action(self, action: Action | str | int) -> ActionTicket:
        """The operator's action, for the robot being helped. Refused (NotInHelpMode)
        while no robot asks; the robot refuses it too if it stopped asking meanwhile."""
        act = Action.parse(action)
        robot = self.helped()
        if robot is None:
            raise NotInHelpMode(NOT_ASKING)
        return robot.submit_action(act)

    def hand_back(self) -> str | None:
        """The operator hands the robot being helped back its control; why not, or None."""
        robot = self.helped()
        return NO_TAKEOVER if robot is None else robot.hand_back()

    def state(self) -> dict:
        """What the page and ``GET /api/state`` show: the shown robot's session, the
        operator's pages, and a line on every robot of the fleet (its tile)."""
        shown = self.shown()
        robots = self.robots
        return {**shown.state(), "operators": self.operators, "fleet_status": self.status.value,
                "robots": [r.tile_state() for r in robots]}
