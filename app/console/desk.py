"""The operator desk: one operator, the robots they look after, and where their input goes.

Each robot plays its own session and asks for help on its own. The operator is on one
robot at a time, the one they **drive**: their actions and hand-backs go to it, the
page's large view shows it, and a request it makes is served at once. Any other robot
that asks waits in the **help queue**, standing still (no autonomous steps) until the
operator takes it, and its robot keeps the time it waits. The queue is ordered by an
allocation of :mod:`app.allocation`: how long each robot has been waiting (``oldest``,
the default), the gate's certainty c_t when it asked, the least certain first
(``uncertain``; robots whose gate has no certainty come after, oldest first), or
Fleet-DAgger's C.U.R. (``cur``: a robot that collided or is stuck first, then the gate's
uncertainty, then its P(ask)).

The operator moves on by taking a robot: the next one in the queue (the page's Tab, a
gamepad shoulder button) or one they name (a click on its tile). A robot they leave
while it still asks goes to the back of the queue. The desk takes the head of the queue
by itself only while the operator is on no robot that can take input (at the start, or
after their robot paused or ended), so input meant for one robot never lands on
another. A desk of one robot is always on it: the console of one robot behaves as it
always has.

The desk also counts the operator's pages: a robot that asks while the operator's page
is gone pauses until a page is back, rather than let anything else drive. It knows
nothing of HTTP: the routes and the WebSocket call it.

Thread-safety: the desk's lock guards its robots, the driven robot and its count of
pages, and is never held while calling a robot. A robot asks
:meth:`OperatorDesk.unavailable` while holding its own lock. The desk's second lock
orders the changes of who is driven and the robots' attendance that follows from them;
it is taken only from outside any robot's lock (the robots call their listeners with no
lock held), so no two locks are ever taken in opposite orders.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence

from app.allocation import ALLOCATIONS, Asking
from app.console.help_request import NOT_ASKING, ActionTicket, NotInHelpMode
from app.console.listeners import Listener, Listeners
from app.console.questionnaire_desk import DeskQuestionnaires
from app.console.robot import NO_TAKEOVER, Robot
from app.console.session_state import SessionNotRunning, SessionState
from app.sim.config import Action

OPERATOR_LEFT = "operator disconnected"
"""The pause reason of a robot that asked while no page of the operator's was connected."""
QUEUE_ORDERS = tuple(ALLOCATIONS)
"""How the help queue is ordered (app.allocation, the same rules the fleet simulation
plays): the robot waiting longest first, the least certain (the gate's c_t when it asked)
first, or Fleet-DAgger's C.U.R. (a robot that collided or is stuck first, then the most
uncertain, then the riskiest)."""
NO_ROBOT_WAITING = "no robot is waiting for help"


class NoSuchRobot(LookupError):
    """A robot number the desk does not have."""


class NobodyWaiting(RuntimeError):
    """The operator asked for the next robot in the queue, and the queue is empty."""


class OperatorDesk(DeskQuestionnaires):
    """One operator's desk over a fleet of robots (the console's has one)."""

    def __init__(self, robots: Sequence[Robot], queue_order: str = "oldest") -> None:
        if not robots:
            raise ValueError("a desk needs at least one robot")
        if queue_order not in QUEUE_ORDERS:
            raise ValueError(f"queue order must be one of {', '.join(QUEUE_ORDERS)}, got {queue_order!r}")
        self.queue_order = queue_order
        self._lock = threading.Lock()
        self._moving = threading.RLock()
        """Orders the changes of who is driven with the robots' attendance (see the module)."""
        self._robots = list(robots)
        self._driven: Robot | None = self._robots[0] if len(self._robots) == 1 else None
        self._pages = 0
        self._page_seen = False
        """Whether a page that may drive has connected during this session: a scripted
        client driving through the REST API alone never needs one, so a robot only
        pauses for a missing operator once one has been there."""
        self._listeners = Listeners("operator desk")
        self.version = 0
        """Counts the changes the desk's listeners were told of: what the page is shown
        has not changed while it stays the same (a robot's clock aside)."""
        for robot in self._robots:
            self._take_on(robot)
        self._settle()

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

    def replace_fleet(self, robots: Sequence[Robot], queue_order: str | None = None) -> None:
        """The coordinator started another fleet: its robots take the place of the old
        ones, which are closed. The operator's pages stay connected, and count as seen
        for the new sessions only if one is connected now (or connects later)."""
        if not robots:
            raise ValueError("a desk needs at least one robot")
        if queue_order is not None and queue_order not in QUEUE_ORDERS:
            raise ValueError(f"queue order must be one of {', '.join(QUEUE_ORDERS)}, got {queue_order!r}")
        with self._moving:
            with self._lock:
                self.queue_order = queue_order or self.queue_order
                old, self._robots = self._robots, list(robots)
                self._driven = self._robots[0] if len(self._robots) == 1 else None
                self._page_seen = self._pages > 0
            for robot in robots:
                self._take_on(robot)
            self._settle()
        for r in old:
            r.remove_listener(self._robot_changed)
            r.close()
        self._changed()

    def close(self) -> None:
        for robot in self.robots:
            robot.close()

    def _take_on(self, robot: Robot) -> None:
        robot.answer_through(self)
        robot.add_listener(self._robot_changed)

    def _robot_changed(self) -> None:
        """A robot's new frame or state: the operator may now have a robot to take."""
        self._settle()
        self._changed()

    def _changed(self) -> None:
        self.version += 1
        self._listeners.notify()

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
        self._changed()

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
        self._changed()

    def operator_left(self) -> None:
        with self._lock:
            self._pages = max(0, self._pages - 1)
        for robot in self.robots:
            robot.help_line_changed()
        self._changed()

    def unavailable(self) -> str | None:
        """The robots' :class:`~app.console.robot.HelpLine`: whether the operator is there."""
        with self._lock:
            return OPERATOR_LEFT if self._page_seen and self._pages == 0 else None

    # -- help ---------------------------------------------------------------------------
    @property
    def driven(self) -> Robot | None:
        """The robot the operator is on (None in a fleet before anyone asked)."""
        self._settle()
        return self._driven

    def waiting(self) -> list[Robot]:
        """The help queue: the robots asking now while the operator is on another, in
        queue order. A paused or ended robot is not in it, whatever its last request: it
        takes no input, and must not keep the operator from a robot that does."""
        with self._lock:
            robots, driven = list(self._robots), self._driven
        asking = [r for r in robots if r is not driven and r.status is SessionState.RUNNING
                  and r.asking_since is not None]
        return sorted(asking, key=self._queue_key)

    def _queue_key(self, robot: Robot) -> tuple:
        asking = robot.asking() or Asking(robot.number, 0.0)
        return ALLOCATIONS[self.queue_order](asking)

    def help_queue(self) -> list[Robot]:
        """Every robot asking now: the one the operator is on first (if it asks), then
        the ones waiting, in queue order."""
        driven = self.driven
        first = [driven] if driven is not None and driven.status is SessionState.RUNNING \
            and driven.asking_since is not None else []
        return first + self.waiting()

    def helped(self) -> Robot | None:
        """The robot the operator's input goes to: the one they are on, while it asks;
        else None."""
        driven = self.driven
        if driven is not None and driven.status is SessionState.RUNNING and driven.asking_since is not None:
            return driven
        return None

    def shown(self) -> Robot:
        """The robot whose frame and state the operator's page shows in its large view:
        the one they are on, else the first of the fleet."""
        return self.driven or self.robots[0]

    def take(self, number: int | None = None) -> Robot:
        """The operator moves to robot ``number``, or (None) to the next robot in the
        help queue; the robot they leave, if it still asks, goes to the back of the
        queue. Raises NoSuchRobot or NobodyWaiting."""
        with self._moving:
            if number is None:
                queue = self.waiting()
                if not queue:
                    raise NobodyWaiting(NO_ROBOT_WAITING)
                target = queue[0]
            else:
                target = self.robot_numbered(number)
                if target is None:
                    raise NoSuchRobot(f"no robot {number}: this console has robots 1 to {len(self.robots)}")
            with self._lock:
                self._driven = target
            self._attend()
        self._changed()
        return target

    def _settle(self) -> None:
        """While the operator is on no robot that can take input (none yet, or theirs
        paused or ended), they go to the head of the help queue; then every robot is
        told whether the operator is on it."""
        with self._moving:
            with self._lock:
                driven, many = self._driven, len(self._robots) > 1
            if many and (driven is None or driven.status is not SessionState.RUNNING):
                queue = self.waiting()
                if queue:
                    with self._lock:
                        self._driven = queue[0]
            self._attend()

    def _attend(self) -> None:
        """Tell every robot whether the operator is on it, and whether the large view shows it."""
        with self._lock:
            robots, driven = list(self._robots), self._driven
        shown = driven or robots[0]
        for robot in robots:
            robot.attend(robot is driven, large=robot is shown)

    def submit_action(self, action: Action | str | int, frame: int | None = None,
                      robot: int | None = None) -> ActionTicket:
        """The operator's action, for the robot they drive. Refused (NotInHelpMode) while
        it does not ask; the robot refuses it too if it stopped asking meanwhile, and
        (StaleInput) if it names the frame it acted on (``frame``, of robot ``robot``)
        and that frame is older than the robot's last move of its own, or another
        robot's: after the desk moved the operator, a key meant for one robot must not
        move another they have not looked at."""
        act = action if isinstance(action, Action) else Action.parse(action)
        helped = self.helped()
        if helped is None:
            raise NotInHelpMode(self._why_not_helping())
        return helped.submit_action(act, seen_frame=frame, seen_robot=robot)

    def _why_not_helping(self) -> str:
        queue = self.waiting()
        if not queue:
            return NOT_ASKING
        driven = self._driven
        on = f"robot {driven.number} is not asking for help" if driven is not None else "you are on no robot"
        return f"{on}: input is ignored (Tab takes robot {queue[0].number}, which asks)"

    def hand_back(self) -> str | None:
        """The operator hands the robot they drive back its control; why not, or None."""
        robot = self.helped()
        return NO_TAKEOVER if robot is None else robot.hand_back()

    def state(self) -> dict:
        """What the page and ``GET /api/state`` show: the shown robot's session, the
        operator's pages, the help queue, a line on every robot of the fleet (its tile)
        and the questionnaire the participant is asked now (or None)."""
        shown = self.shown()
        driven = self._driven
        questions = self.questions
        return {**shown.state(), "operators": self.operators, "fleet_status": self.status.value,
                "questionnaire": questions.page() if questions is not None else None,
                "driven": driven.number if driven is not None else None,
                "queue": [r.number for r in self.waiting()], "queue_order": self.queue_order,
                "robots": [{**r.tile_state(), "driven": r is driven} for r in self.robots]}
