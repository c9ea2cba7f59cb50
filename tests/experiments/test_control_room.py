"""Several operators at one desk: a control room over a fleet (issue: the control room).

Real robots (pybullet, the policies, a SQLite recording) at the desk, as in
tests/console/test_console_desk.py; two or three named operators serve their help queue. The
live two-page version, in Chromium, is tests/console/test_control_room_live.py."""

from __future__ import annotations

import threading

import pytest

from app.console.desk.desk import OperatorDesk, RobotTaken
from app.console.desk.seats import OperatorNotAllowed
from app.console.desk.session import plain_plan
from app.console.recording.store import SessionStore
from app.console.robot.robot import Robot
from app.console.robot.session_state import SessionState
from app.fleets.operator_names import BadOperatorName, check_operator, check_operators
from app.scenarios.bundled import pooled_episodes
from app.sim.config import Action
from tests.console_harness import EXAMPLE
from tests.waiting import until


def _fleet(store: SessionStore, n: int) -> list[Robot]:
    plan = plain_plan(pooled_episodes(EXAMPLE), n, 0, "expert", "always")
    robots = [Robot([item], store, scenario=str(EXAMPLE), number=k + 1, fleet="f") for k, item in enumerate(plan)]
    for r in robots:
        r.set_step_rate(30)
    return robots


def _start_asking(desk: OperatorDesk) -> None:
    for robot in desk.robots:
        robot.start()
        until(lambda robot=robot: robot.help_requested, what=f"robot {robot.number} to ask")


def test_two_operators_each_take_a_robot_and_never_the_same_one(store):
    desk = OperatorDesk(_fleet(store, 4))
    try:
        desk.operator_joined("alice")
        desk.operator_joined("bob")
        _start_asking(desk)
        until(lambda: desk.driven_by("alice") is not None and desk.driven_by("bob") is not None,
              what="both operators on a robot")
        a, b = desk.driven_by("alice"), desk.driven_by("bob")
        assert a is not b  # a free operator takes the head of the queue, one robot each
        assert {r.number for r in desk.waiting()} == {1, 2, 3, 4} - {a.number, b.number}
        st = desk.state("alice")
        assert st["operator"] == "alice" and st["driven"] == a.number and st["robot"] == a.number
        assert st["operator_names"] == ["alice", "bob"] and st["operators"] == 2
        tiles = {t["robot"]: t for t in st["robots"]}
        assert tiles[a.number]["driven_by"] == "alice" and tiles[b.number]["driven_by"] == "bob"
        assert tiles[a.number]["driven"] and not tiles[b.number]["driven"]
        # bob may not take alice's robot (by number), and Tab never gives him a robot someone is on
        with pytest.raises(RobotTaken, match="driven by alice"):
            desk.take(a.number, "bob")
        assert desk.take(None, "bob") not in (a, b)
        b = desk.driven_by("bob")

        # both press at the same moment, many times: each input lands on the pressing operator's robot
        barrier = threading.Barrier(2)
        tickets: dict[str, list] = {"alice": [], "bob": []}

        def press(name: str, robot: Robot) -> None:
            for _ in range(3):
                barrier.wait(timeout=10)
                until(lambda: robot.help_requested, what="the robot to ask again")
                ticket = desk.submit_action(Action.TURN_LEFT, operator=name)
                tickets[name].append(ticket)
                assert ticket.done.wait(10)

        threads = [threading.Thread(target=press, args=(n, r)) for n, r in (("alice", a), ("bob", b))]
        for t in threads:
            t.start()
        for t in threads:
            t.join(30)
        assert all(t.status == "recorded" for ts in tickets.values() for t in ts)
        steps = store.step_rows(sessions=[r.session_id for r in desk.robots])
        by_robot: dict[int, set] = {}
        for s in steps:
            if s["actor"] == "human":
                by_robot.setdefault(s["robot"], set()).add(s["operator"])
        assert by_robot == {a.number: {"alice"}, b.number: {"bob"}}  # no robot driven by both
        assert all(s["operator"] == "" for s in steps if s["actor"] == "agent")
    finally:
        desk.close()


def test_an_operator_who_leaves_puts_their_robot_at_the_head_of_the_queue(store):
    desk = OperatorDesk(_fleet(store, 3))
    try:
        desk.operator_joined("alice")
        _start_asking(desk)
        until(lambda: desk.driven_by("alice") is not None, what="alice on a robot")
        desk.operator_joined("bob")
        until(lambda: desk.driven_by("bob") is not None, what="bob on a robot")
        a, b = desk.driven_by("alice"), desk.driven_by("bob")
        (left_waiting,) = desk.waiting()  # the third robot has waited longest
        ticket = desk.submit_action(Action.TURN_RIGHT, operator="bob")
        assert ticket.done.wait(10) and ticket.status == "recorded"
        desk.operator_left("bob")
        assert desk.driven_by("bob") is None
        assert desk.waiting() == [b, left_waiting]  # bob's robot first, though the other waited longer
        until(lambda: b.waiting, what="bob's robot to wait")  # nobody is on it: its wait clock runs
        assert desk.take(None, "alice") is b  # the next Tab of anyone present takes it
        assert desk.waiting() == [left_waiting, a]
        desk.operator_joined("carol")  # a free operator takes the head of the queue at once
        assert desk.driven_by("carol") is left_waiting
        assert desk.state("carol")["operator_names"] == ["alice", "carol"]
        for r in desk.robots:
            r.stop()
        rows = {(r["robot"], r["operator"]) for r in store.request_rows(sessions=[r.session_id for r in desk.robots])}
        assert (b.number, "bob") in rows  # the request bob served names him, though alice had it after
    finally:
        desk.close()


def test_a_protocol_fixes_the_operators_and_names_are_checked(store):
    desk = OperatorDesk(_fleet(store, 2), operators=("alice", "bob"))
    try:
        desk.operator_joined("alice")
        with pytest.raises(OperatorNotAllowed, match="alice, bob"):
            desk.operator_joined("mallory")
        assert desk.operator_names() == ["alice"] and desk.operators == 1
        for k in range(50):  # reading the state under any name makes no seat: the desk does not grow
            assert desk.state(f"reader{k}")["driven"] is None
        assert [s.name for s in desk._seats] == ["operator", "alice"]
    finally:
        desk.close()
    assert check_operator(None) == check_operator("") == "operator"
    for bad in ("<b>x</b>", "a b", "-x", "x" * 33, "al\nice", "ä"):
        with pytest.raises(BadOperatorName):
            check_operator(bad)
    with pytest.raises(BadOperatorName, match="twice"):
        check_operators(["alice", "alice"])


def test_a_one_robot_console_goes_to_whichever_operator_is_there(store):
    (robot,) = _fleet(store, 1)
    desk = OperatorDesk([robot])
    try:
        assert desk.driven is robot  # the API client's, with no page at all
        desk.operator_joined("alice")
        assert desk.driven_by("alice") is robot and desk.driven is None
        desk.operator_joined("bob")
        assert desk.driven_by("bob") is None and desk.shown("bob") is robot
        desk.operator_left("alice")
        assert desk.driven_by("bob") is robot
        desk.operator_left("bob")
        assert desk.driven is robot and desk.unavailable() is not None  # nobody's page: a robot that asks pauses
        robot.start()
        until(lambda: robot.status is SessionState.PAUSED, what="the robot to pause with nobody there")
    finally:
        desk.close()
