"""A fleet at the console: N robots in one server under one operator, each with its own
share of the episodes and its own recorded session.

Without a server: the dealing, the protocol's ``robots:``, a fleet built from the
console's options and the desk's fleet-wide controls (real robots, pybullet, SQLite).
"""

from __future__ import annotations

import time
from dataclasses import replace

import pytest

from app.console.desk import OperatorDesk
from app.console.session import new_fleet, plain_plan
from app.console.session_state import SessionNotRunning, SessionState
from app.console.settings import ConsoleOptions
from app.console.store import SessionStore
from app.fleet import MAX_ROBOTS, deal
from app.scenarios.bundled import pooled_episodes
from app.studies.protocol import StudyError, load_protocol
from tests.console_harness import EXAMPLE

PROTOCOL = f"""
format: askhelp-study/1
name: fleetstudy
scenario: {EXAMPLE}
episodes: 2
conditions:
  - {{name: manual, gate: always, agent: expert}}
  - {{name: auto, gate: never, agent: expert}}
order: fixed
robots: 2
"""


def _until(predicate, timeout: float = 60.0, what: str = "condition") -> None:
    deadline = time.time() + timeout
    while not predicate():
        if time.time() > deadline:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.02)


@pytest.fixture()
def store(tmp_path):
    s = SessionStore(tmp_path / "fleet.db")
    yield s
    s.close()


def test_deal_is_round_robin_and_refuses_a_robot_without_episodes():
    assert deal(list("abcdefg"), 3) == [list("adg"), list("be"), list("cf")]
    assert deal([1], 1) == [[1]]
    with pytest.raises(ValueError, match="3 robots need at least 3 episodes"):
        deal([1, 2], 3)
    with pytest.raises(ValueError, match=f"between 1 and {MAX_ROBOTS}"):
        deal(list(range(100)), MAX_ROBOTS + 1)


def test_robots_option_deals_the_scenarios_episodes_one_session_per_robot(store):
    opts = ConsoleOptions(scenario=EXAMPLE, agent="expert", gate="never", episodes=7, seed=4, robots=3)
    robots = new_fleet(opts, store)
    try:
        plan = plain_plan(pooled_episodes(EXAMPLE), 7, 4, "expert", "never")
        assert [r.number for r in robots] == [1, 2, 3]
        assert len({r.session_id for r in robots}) == 3 and len({r.fleet for r in robots}) == 1
        for k, r in enumerate(robots):
            assert [(i.episode.episode_id, i.seed) for i in r.plan] == \
                [(i.episode.episode_id, i.seed) for i in plan[k::3]]
            assert store.session(r.session_id) is not None
        again = new_fleet(opts, store)  # the same options deal the same episodes
        assert [[(i.episode.episode_id, i.seed) for i in r.plan] for r in again] == \
            [[(i.episode.episode_id, i.seed) for i in r.plan] for r in robots]
        for r in again:
            r.close()
        with pytest.raises(ValueError, match="need at least"):
            new_fleet(replace(opts, episodes=2), store)
    finally:
        for r in robots:
            r.close()


def test_protocol_robots_field_is_validated_and_deals_each_participants_plan(tmp_path, store):
    path = tmp_path / "fleetstudy.yaml"
    path.write_text(PROTOCOL)
    proto = load_protocol(path)
    assert proto.model.robots == 2
    robots = new_fleet(ConsoleOptions(protocol=path, participant="p1"), store)
    try:
        plan = proto.plan("p1")
        assert [len(r.plan) for r in robots] == [2, 2]
        assert [i.condition for i in robots[0].plan] == [plan[0].condition, plan[2].condition]
        assert all(store.session(r.session_id)["protocol"] == "fleetstudy" for r in robots)
    finally:
        for r in robots:
            r.close()
    for bad, reason in (("robots: 0", "robots: Input should be greater than or equal to 1"),
                        (f"robots: {MAX_ROBOTS + 1}", f"robots: Input should be less than or equal to {MAX_ROBOTS}"),
                        ("robots: two", "robots: Input should be a valid integer"),
                        ("robots: 5", ("robots: 5 robots need at least 5 episodes per participant; the protocol "
                                       "plans 4"))):
            path.write_text(PROTOCOL.replace("robots: 2", bad))
            with pytest.raises(StudyError) as err:
                load_protocol(path)
            assert str(path) in str(err.value) and reason in str(err.value), str(err.value)


def test_the_desk_starts_pauses_and_stops_the_whole_fleet(store):
    opts = ConsoleOptions(scenario=EXAMPLE, agent="expert", gate="never", episodes=4, robots=2, step_rate_hz=30)
    desk = OperatorDesk(new_fleet(opts, store))
    try:
        first, second = desk.robots
        assert desk.status is SessionState.IDLE and desk.session_ids == [first.session_id, second.session_id]
        assert desk.robot_numbered(2) is second and desk.robot_numbered(3) is None
        with pytest.raises(RuntimeError):
            desk.robot  # noqa: B018 (a fleet has no one robot)
        state = desk.state()
        assert state["robot"] == 1 and [t["robot"] for t in state["robots"]] == [1, 2]
        assert all(t["status"] == "idle" and t["frame_seq"] >= 1 for t in state["robots"])  # the ready views
        desk.start()
        _until(lambda: first.state().get("steps", 0) > 0 and second.state().get("steps", 0) > 0,
               what="both robots to drive")
        desk.pause()
        assert desk.status is SessionState.PAUSED and {r.status for r in desk.robots} == {SessionState.PAUSED}
        desk.resume()
        assert desk.status is SessionState.RUNNING
        desk.set_step_rate(10)
        assert {r.settings.step_rate_hz for r in desk.robots} == {10}
        desk.stop()
        assert desk.status is SessionState.STOPPED
        with pytest.raises(SessionNotRunning):
            desk.start()
    finally:
        desk.close()


def test_console_serves_three_robots_and_exports_every_robots_episodes(tmp_path):
    import csv
    import io
    import subprocess
    import sys

    from tests.console_harness import REPO, console

    with console(tmp_path, gate="never", episodes=3, step_rate=30, extra=["--robots", "3"]) as c:
        health = c.http.get("/api/health").json()
        assert health["robots"] == 3 and health["session_status"] == "idle"
        st = c.state()
        assert [t["robot"] for t in st["robots"]] == [1, 2, 3] and len({t["session_id"] for t in st["robots"]}) == 3
        assert all(t["episodes_total"] == 1 for t in st["robots"])
        assert c.post("/api/session/start").status_code == 200
        c.wait_for(lambda s: s["fleet_status"] == "finished", timeout=120, what="every robot to finish")
        rows = list(csv.DictReader(io.StringIO(c.http.get("/api/episodes.csv").text)))
        assert sorted(r["session_id"] for r in rows) == sorted(t["session_id"] for t in st["robots"])
        assert len(c.http.get("/api/episodes").json()) == 3
    res = subprocess.run([sys.executable, "-m", "app.cli", "console", "--resume", "latest", "--robots", "2",
                          "--db", str(tmp_path / "x.db")], capture_output=True, text=True, timeout=60, cwd=REPO)
    assert res.returncode == 2 and "--robots" in res.stderr
