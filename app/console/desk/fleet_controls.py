"""A fleet's robots as one: reading them, and the page's buttons that act on all of them
(start, pause, resume, stop, skip, the step rate). A mixin of
:class:`app.console.desk.desk.OperatorDesk`, whose lock (``_lock``), robots (``_robots``) and
change counter (``_changed``) it uses."""

from __future__ import annotations

from app.console.robot.robot import Robot
from app.console.robot.session_state import SessionNotRunning, SessionState
from app.fleets.operator_names import DEFAULT_OPERATOR


class FleetControls:
    """The whole fleet's reading and controls (see the module)."""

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

    def skip(self, operator: str = DEFAULT_OPERATOR) -> None:
        """End the episode of the robot the operator's page shows (the others go on)."""
        self.shown(operator).skip()

    def set_target(self, target: float) -> None:
        """Every robot keeps success ``target`` from its next episode on (each its own stream)."""
        for robot in self.robots:
            robot.set_target(target)
        self._changed()

    def set_step_rate(self, hz: float) -> None:
        for robot in self.robots:
            robot.set_step_rate(hz)
        self._changed()
