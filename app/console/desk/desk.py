"""The operator desk: the operators, the robots they look after, and where their input goes.

Each robot plays its own session and asks for help on its own. Each operator is on one
robot at a time, the one they **drive**: their actions and hand-backs go to it, their
page's large view shows it, and a request it makes is served at once. No robot is ever
driven by two operators. Any other robot that asks waits in the **help queue**, which
every operator present serves, standing still (no autonomous steps) until an operator
takes it, and its robot keeps the time it waits. The queue is ordered by an allocation
of :mod:`app.fleets.allocation`: how long each robot has been waiting (``oldest``, the
default), the gate's certainty c_t when it asked, the least certain first
(``uncertain``; robots whose gate has no certainty come after, oldest first), or
Fleet-DAgger's C.U.R. (``cur``: a robot that collided or is stuck first, then the gate's
uncertainty, then its P(ask)).

An operator moves on by taking a robot: the next one in the queue (the page's Tab, a
gamepad shoulder button) or one they name (a click on its tile) that no other operator
present is on. A robot they leave while it still asks goes to the back of the queue.
The desk gives a request to a **free** operator by itself: one on no robot that can
take input (just arrived, or their robot paused or ended), the first to arrive first;
so input meant for one robot never lands on another. An operator whose last page
closes leaves: the robot they were on goes back to the **head** of the queue, where a
free operator takes it at once, or the next Tab of anyone present. A desk of one robot
is always on it: the console of one robot behaves as it always has.

Operators are named (:mod:`app.fleets.operator_names`, :mod:`app.console.desk.seats`); a page or API client that names
none is the default operator, so a console with one person at it needs no name. A
protocol may fix a session's operators; then only they may join. A robot that asks
while no operator's page is there at all pauses until one is back, rather than let
anything else drive. The desk knows nothing of HTTP: the routes and the WebSocket call it.

Thread-safety: the desk's lock guards its robots, the seats and the head of the queue,
and is never held while calling a robot. A robot asks :meth:`OperatorDesk.unavailable`
while holding its own lock. The desk's second lock orders the changes of who is driven
and the robots' attendance that follows from them; it is taken only from outside any
robot's lock (the robots call their listeners with no lock held), so no two locks are
ever taken in opposite orders.
"""

from __future__ import annotations

import threading
from collections.abc import Iterable, Sequence

from app.console.desk.fleet_controls import FleetControls
from app.console.desk.seats import Seat, Seats
from app.console.questionnaires.desk import DeskQuestionnaires
from app.console.robot.help_request import NOT_ASKING, ActionTicket, NotInHelpMode
from app.console.robot.listeners import Listener, Listeners
from app.console.robot.robot import NO_TAKEOVER, Robot
from app.console.robot.session_state import SessionState
from app.fleets.allocation import ALLOCATIONS, Asking
from app.fleets.operator_names import DEFAULT_OPERATOR, check_operator
from app.sim.config import Action

OPERATOR_LEFT = "operator disconnected"
"""The pause reason of a robot that asked while no operator's page was connected."""
QUEUE_ORDERS = tuple(ALLOCATIONS)
"""How the help queue is ordered (app.fleets.allocation, the same rules the fleet simulation
plays): the robot waiting longest first, the least certain (the gate's c_t when it asked)
first, or Fleet-DAgger's C.U.R. (a robot that collided or is stuck first, then the most
uncertain, then the riskiest)."""
NO_ROBOT_WAITING = "no robot is waiting for help"


class NoSuchRobot(LookupError):
    """A robot number the desk does not have."""


class NobodyWaiting(RuntimeError):
    """The operator asked for the next robot in the queue, and the queue is empty."""


class RobotTaken(RuntimeError):
    """The robot an operator named is driven by another operator who is there."""


class OperatorDesk(FleetControls, DeskQuestionnaires):
    """The operators' desk over a fleet of robots (the console's has one). ``operators``:
    the only operators who may join (a protocol's), or empty for anyone."""

    def __init__(self, robots: Sequence[Robot], queue_order: str = "oldest", operators: Iterable[str] = ()) -> None:
        if not robots:
            raise ValueError("a desk needs at least one robot")
        if queue_order not in QUEUE_ORDERS:
            raise ValueError(f"queue order must be one of {', '.join(QUEUE_ORDERS)}, got {queue_order!r}")
        self.queue_order = queue_order
        self._lock = threading.Lock()
        self._moving = threading.RLock()
        """Orders the changes of who is driven with the robots' attendance (see the module)."""
        self._robots = list(robots)
        self._seats = Seats(operators)
        self._front: list[Robot] = []
        """Robots an operator left while they asked: the head of the queue, in the order left."""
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
    def allowed_operators(self) -> tuple[str, ...]:
        """The operators this session's protocol names (empty: anyone may join)."""
        return self._seats.allowed

    def replace_robot(self, robot: Robot) -> None:
        """The coordinator started another session of one robot (see :meth:`replace_fleet`)."""
        self.replace_fleet([robot])

    def replace_fleet(self, robots: Sequence[Robot], queue_order: str | None = None,
                      operators: Iterable[str] | None = None) -> None:
        """The coordinator started another fleet: its robots take the place of the old
        ones, which are closed. The operators' pages stay connected, and count as seen
        for the new sessions only if one is connected now (or connects later)."""
        if not robots:
            raise ValueError("a desk needs at least one robot")
        if queue_order is not None and queue_order not in QUEUE_ORDERS:
            raise ValueError(f"queue order must be one of {', '.join(QUEUE_ORDERS)}, got {queue_order!r}")
        with self._moving:
            with self._lock:
                self.queue_order = queue_order or self.queue_order
                old, self._robots = self._robots, list(robots)
                self._seats.clear()
                if operators is not None:
                    self._seats.allowed = tuple(operators)
                self._front = []
                self._page_seen = self._seats.pages > 0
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
        """A robot's new frame or state: a free operator may now have a robot to take."""
        self._settle()
        self._changed()

    def _changed(self) -> None:
        self.version += 1
        self._listeners.notify()

    # -- the operators' pages ------------------------------------------------------------
    def add_listener(self, fn: Listener) -> None:
        """Called after any robot's new frame or state change (mostly from its loop thread)."""
        self._listeners.add(fn)

    @property
    def operators(self) -> int:
        """Pages that may drive connected now (every operator's)."""
        with self._lock:
            return self._seats.pages

    def operator_names(self) -> list[str]:
        """The operators with a page connected now, first come first."""
        with self._lock:
            return [s.name for s in self._seats.present()]

    def operator_joined(self, operator: str = DEFAULT_OPERATOR) -> None:
        """A page of ``operator`` that may drive connected (OperatorNotAllowed where the
        protocol names others): robots paused because every page was gone go on, in the
        same episode, and a free operator takes the head of the queue."""
        name = check_operator(operator)
        with self._lock:
            self._seats.seat(name).pages += 1
            self._page_seen = True
        for robot in self.robots:
            robot.resume(only_after=OPERATOR_LEFT)
        self._settle()
        self._changed()

    def operator_left(self, operator: str = DEFAULT_OPERATOR) -> None:
        """A page of ``operator`` closed; with their last one, the robot they were on goes
        back to the head of the queue."""
        with self._lock:
            if (seat := self._seats.find(check_operator(operator))) is not None:
                seat.pages = max(0, seat.pages - 1)
        self._settle()
        for robot in self.robots:
            robot.help_line_changed()
        self._changed()

    def unavailable(self) -> str | None:
        """The robots' :class:`~app.console.robot.robot.HelpLine`: whether any operator is there."""
        with self._lock:
            return OPERATOR_LEFT if self._page_seen and self._seats.pages == 0 else None

    # -- help ---------------------------------------------------------------------------
    def _seat(self, operator: str, make: bool = False) -> Seat:
        """``operator``'s seat, made only where they act (``make``): a read never grows the desk."""
        with self._lock:
            name = check_operator(operator)
            return self._seats.seat(name, check=False) if make else self._seats.find(name) or Seat(name, -1)

    def driven_by(self, operator: str = DEFAULT_OPERATOR) -> Robot | None:
        """The robot ``operator`` is on (None in a fleet before anyone asked)."""
        self._settle()
        return self._seat(operator).robot

    @property
    def driven(self) -> Robot | None:
        """The robot the default operator is on (see :meth:`driven_by`)."""
        return self.driven_by(DEFAULT_OPERATOR)

    def waiting(self) -> list[Robot]:
        """The help queue: the robots asking now that no operator is on, in queue order
        (the robots left by an operator who went away first). A paused or ended robot is
        not in it, whatever its last request: it takes no input, and must not keep an
        operator from a robot that does."""
        with self._lock:
            robots = list(self._robots)
            held = {id(s.robot) for s in self._seats.active() if s.robot is not None}
            front = list(self._front)
        asking = [r for r in robots if id(r) not in held and r.status is SessionState.RUNNING
                  and r.asking_since is not None]
        return sorted(asking, key=lambda r: self._queue_key(r, front))

    def _queue_key(self, robot: Robot, front: list[Robot]) -> tuple:
        if robot in front:
            return (0, front.index(robot))
        asking = robot.asking() or Asking(robot.number, 0.0)
        return (1, ALLOCATIONS[self.queue_order](asking))

    def help_queue(self, operator: str = DEFAULT_OPERATOR) -> list[Robot]:
        """Every robot asking now that ``operator`` may serve: the one they are on first
        (if it asks), then the ones waiting, in queue order."""
        helped = self.helped(operator)
        return ([helped] if helped is not None else []) + self.waiting()

    def helped(self, operator: str = DEFAULT_OPERATOR) -> Robot | None:
        """The robot ``operator``'s input goes to: the one they are on, while it asks; else None."""
        driven = self.driven_by(operator)
        if driven is not None and driven.status is SessionState.RUNNING and driven.asking_since is not None:
            return driven
        return None

    def shown(self, operator: str = DEFAULT_OPERATOR) -> Robot:
        """The robot whose frame and state ``operator``'s page shows in its large view:
        the one they are on, else the first of the fleet."""
        return self.driven_by(operator) or self.robots[0]

    def take(self, number: int | None = None, operator: str = DEFAULT_OPERATOR) -> Robot:
        """``operator`` moves to robot ``number``, or (None) to the next robot in the help
        queue; the robot they leave, if it still asks, goes to the back of the queue.
        Raises NoSuchRobot, NobodyWaiting, or RobotTaken for a robot another operator
        who is there is on."""
        with self._moving:
            seat = self._seat(operator, make=True)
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
                holder = self._seats.holder(target)
                if holder is not None and holder is not seat:
                    if any(holder is s for s in self._seats.active()):
                        raise RobotTaken(f"robot {target.number} is driven by {holder.name}")
                    holder.robot = None
                seat.robot = target
                if target in self._front:
                    self._front.remove(target)
            self._attend()
        self._changed()
        return target

    def _settle(self) -> None:
        """Operators who left let go of their robots (to the head of the queue); each free
        operator (on no robot that can take input), first come first, takes the head of
        the help queue; the one robot of a desk of one always has an operator; then every
        robot is told whether an operator is on it."""
        with self._moving:
            with self._lock:
                active = self._seats.active()
                for seat in self._seats:
                    if seat not in active and seat.robot is not None:
                        if seat.robot.asking_since is not None and seat.robot not in self._front:
                            self._front.append(seat.robot)
                        seat.robot = None
                robots = list(self._robots)
                if len(robots) == 1 and self._seats.holder(robots[0]) is None:
                    active[0].robot = robots[0]
                free = [s for s in active if s.robot is None or s.robot.status is not SessionState.RUNNING]
            if len(robots) > 1:
                for seat in free:
                    queue = self.waiting()
                    if not queue:
                        break
                    with self._lock:
                        seat.robot = queue[0]
                        if queue[0] in self._front:
                            self._front.remove(queue[0])
            with self._lock:
                self._front = [r for r in self._front if r.asking_since is not None]
            self._attend()

    def _attend(self) -> None:
        """Tell every robot which operator is on it (if any), and whether a large view shows it."""
        with self._lock:
            robots = list(self._robots)
            active = self._seats.active()
            on = {id(s.robot): s.name for s in active if s.robot is not None}
            shown = {id(s.robot or robots[0]) for s in active}
        for robot in robots:
            robot.attend(id(robot) in on, large=id(robot) in shown, operator=on.get(id(robot), ""))

    def submit_action(self, action: Action | str | int, frame: int | None = None,
                      robot: int | None = None, operator: str = DEFAULT_OPERATOR) -> ActionTicket:
        """``operator``'s action, for the robot they drive. Refused (NotInHelpMode) while
        it does not ask; the robot refuses it too if it stopped asking meanwhile, and
        (StaleInput) if it names the frame it acted on (``frame``, of robot ``robot``)
        and that frame is older than the robot's last move of its own, or another
        robot's: after the desk moved the operator, a key meant for one robot must not
        move another they have not looked at."""
        act = action if isinstance(action, Action) else Action.parse(action)
        # After any attendance change in flight: a response is timed from when the robot knew.
        with self._moving:
            helped = self.helped(operator)
            if helped is None:
                raise NotInHelpMode(self._why_not_helping(operator))
            return helped.submit_action(act, seen_frame=frame, seen_robot=robot, operator=check_operator(operator))

    def _why_not_helping(self, operator: str) -> str:
        queue = self.waiting()
        if not queue:
            return NOT_ASKING
        driven = self._seat(operator).robot
        on = f"robot {driven.number} is not asking for help" if driven is not None else "you are on no robot"
        return f"{on}: input is ignored (Tab takes robot {queue[0].number}, which asks)"

    def hand_back(self, operator: str = DEFAULT_OPERATOR) -> str | None:
        """``operator`` hands the robot they drive back its control; why not, or None."""
        robot = self.helped(operator)
        return NO_TAKEOVER if robot is None else robot.hand_back()

    def state(self, operator: str = DEFAULT_OPERATOR) -> dict:
        """What ``operator``'s page and ``GET /api/state`` show: the shown robot's session,
        the operators' pages, the help queue, a line on every robot of the fleet (its
        tile, with who drives it) and the questionnaire the participant is asked now (or None)."""
        name = check_operator(operator)
        questions = self.questions  # read before the robot: a robot pauses before its questionnaire opens
        asked = questions.page() if questions is not None else None
        shown = self.shown(name)
        with self._lock:
            driven = (self._seats.find(name) or Seat(name, -1)).robot
            drivers = {id(s.robot): s.name for s in self._seats.active() if s.robot is not None}
            names = [s.name for s in self._seats.present()]
            pages = self._seats.pages
        return {**shown.state(), "operators": pages, "operator": name, "operator_names": names,
                "fleet_status": self.status.value,
                "questionnaire": asked,
                "driven": driven.number if driven is not None else None,
                "queue": [r.number for r in self.waiting()], "queue_order": self.queue_order,
                "robots": [{**r.tile_state(), "driven": r is driven, "driven_by": drivers.get(id(r))}
                           for r in self.robots]}
