"""The console's rooms without a server: robots that play their sessions, the operator
desk that routes one operator's input among them, and the lifecycle's one end.

Real robots (pybullet, the policies, a SQLite recording), two at one desk, so the help
queue and the routing are exercised the way a fleet will use them; no HTTP anywhere.
"""

from __future__ import annotations

import pytest

from app.console.desk.desk import OPERATOR_LEFT, OperatorDesk
from app.console.desk.session import plain_plan
from app.console.recording.store import SessionStore
from app.console.robot.episode_stream import EpisodeStream
from app.console.robot.help_request import NotInHelpMode
from app.console.robot.robot import NO_TAKEOVER, Robot
from app.console.robot.session_state import SessionLifecycle, SessionNotRunning, SessionState
from app.scenarios.bundled import pooled_episodes
from app.sim.config import Action
from tests.console_harness import EXAMPLE
from tests.waiting import until


def _robot(store: SessionStore, gate: str, episodes: int = 1) -> Robot:
    robot = Robot(plain_plan(pooled_episodes(EXAMPLE), episodes, 0, "expert", gate), store, scenario=str(EXAMPLE))
    robot.set_step_rate(30)
    return robot


def test_the_desk_helps_the_robot_that_asked_first_and_routes_input_to_it(store):
    first, second = _robot(store, "always"), _robot(store, "always")
    desk = OperatorDesk([first, second])
    try:
        assert desk.helped() is None and desk.shown() is first
        with pytest.raises(NotInHelpMode):
            desk.submit_action("move_forward")
        assert desk.hand_back() == NO_TAKEOVER
        first.start()
        until(lambda: first.help_requested, what="the first robot to ask")
        second.start()
        until(lambda: second.help_requested, what="the second robot to ask")
        assert desk.help_queue() == [first, second] and desk.helped() is first and desk.shown() is first
        ticket = desk.submit_action(Action.TURN_LEFT)
        assert ticket.done.wait(10) and ticket.status == "recorded" and ticket.step == 1
        # per-step help asks again at once: the operator stays with the robot they help
        until(lambda: first.help_requested)
        assert desk.helped() is first
        assert first.state()["steps"] == 1 and second.state()["steps"] == 0
        assert desk.state()["session_id"] == first.session_id and desk.state()["operators"] == 0
        # the robot's state is what RobotState declares (no field it does not), idle or playing,
        # and so is the desk's, as ConsoleState extends it: the API's schema tells the truth
        from app.console.robot.state import RobotState
        from app.console.web.models import ConsoleState

        idle = _robot(store, "never")
        try:
            for st in (first.state(), second.state(), idle.state()):
                assert RobotState.model_validate(st).model_dump(exclude_unset=True) == st
        finally:
            idle.close()
        ConsoleState.model_validate(desk.state())
        first.stop()  # an ended robot leaves the queue: the operator goes on to the next
        assert desk.help_queue() == [second] and desk.helped() is second
        with pytest.raises(NotInHelpMode):
            first.submit_action(Action.TURN_LEFT)
        ticket = desk.submit_action("move_forward")
        assert ticket.done.wait(10) and ticket.status == "recorded"
        assert second.state()["steps"] == 1 and first.state()["steps"] == 1
    finally:
        desk.close()


def test_a_robot_asking_while_the_operator_page_is_gone_pauses_until_it_is_back(store):
    robot = _robot(store, "always")
    desk = OperatorDesk([robot])
    try:
        desk.operator_joined()
        robot.start()
        until(lambda: robot.help_requested, what="the robot to ask")
        assert desk.unavailable() is None and desk.operators == 1
        desk.operator_left()
        until(lambda: robot.status is SessionState.PAUSED, what="the robot to pause")
        assert robot.state()["pause_reason"] == OPERATOR_LEFT == desk.unavailable()
        robot.resume(only_after="paused")  # not the reason it paused for: it stays paused
        assert robot.status is SessionState.PAUSED
        desk.operator_joined()
        assert robot.status is SessionState.RUNNING and robot.state()["pause_reason"] == ""
    finally:
        desk.close()


def test_a_new_robot_at_the_desk_counts_only_pages_there_now(store):
    """The coordinator's next session: a page that left during the last one does not pause
    the new robot (a scripted client may drive it through the API alone)."""
    old = _robot(store, "never")
    desk = OperatorDesk([old])
    desk.operator_joined()
    desk.operator_left()
    assert desk.unavailable() == OPERATOR_LEFT
    new = _robot(store, "always")
    desk.replace_robot(new)
    try:
        assert desk.robot is new and old.status is SessionState.STOPPED
        assert desk.unavailable() is None
        new.start()
        until(lambda: new.help_requested, what="the new robot to ask")
        ticket = desk.submit_action("move_forward")
        assert ticket.done.wait(10) and ticket.status == "recorded"
        assert store.session(old.session_id)["status"] == "stopped"
    finally:
        desk.close()


def test_a_session_ends_once_and_a_failure_leaves_its_recording_open(store):
    robot = _robot(store, "never")
    robot.close()
    life = SessionLifecycle(robot.session_id, store)
    store.reopen_session(robot.session_id)
    assert life.start() and not life.start()  # a second Start is harmless
    assert life.pause("paused") and not life.pause("paused") and life.resume()
    assert life.end(SessionState.FINISHED)
    assert not life.end(SessionState.STOPPED)  # a stop racing the finish does not overwrite it
    assert life.state is SessionState.FINISHED and store.session(robot.session_id)["status"] == "finished"
    with pytest.raises(SessionNotRunning):
        life.start()
    failed = SessionLifecycle(robot.session_id, store)
    store.reopen_session(robot.session_id)
    assert failed.end(SessionState.STOPPED, failure=RuntimeError("broken"), where="episode 1 (attempt 1)")
    assert failed.error == "RuntimeError: broken"
    assert store.session(robot.session_id)["status"] == "running"  # resumable, as after a crash
    with pytest.raises(ValueError):
        failed.end(SessionState.RUNNING)


def test_the_episode_stream_skips_what_the_recording_finished():
    items = plain_plan(pooled_episodes(EXAMPLE), 3, 0, "expert", "never")
    stream = EpisodeStream(items, done={0, 2})
    assert stream.current() is items[1] and stream.upcoming() is items[1]
    assert stream.advance() is items[1] and stream.index == 1
    assert stream.upcoming() is None and stream.advance() is None and stream.current() is None
    with pytest.raises(ValueError):
        EpisodeStream([])
