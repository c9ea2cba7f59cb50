"""A fleet's robots in processes of their own (app.console.robot.process_world).

The same robot plays the same episodes to the same recording whether its world runs in
the console's process or in a worker; a worker killed with SIGKILL stops only its own
robot's session, marked interrupted with every step it had recorded, while the other
robots go on; ``--resume`` plays the cut-short episode again. The live version, with the
page showing it, is the Chromium test at the end."""

from __future__ import annotations

import os
import re
import signal

import pytest

from app.console.desk.session import plain_plan
from app.console.recording.store import SessionStore
from app.console.robot.robot import Robot
from app.console.robot.session_state import SessionState
from app.scenarios.bundled import pooled_episodes
from tests.console_harness import EXAMPLE
from tests.waiting import until


def _play(store: SessionStore, process: bool) -> list[tuple]:
    plan = plain_plan(pooled_episodes(EXAMPLE), 2, 0, "expert", "never")
    robot = Robot(plan, store, scenario=str(EXAMPLE), place="process" if process else "here")
    robot.set_step_rate(30)
    try:
        robot.start()
        until(lambda: robot.status is SessionState.FINISHED, timeout=120, what="the session to finish")
        return [(s["episode_index"], s["step"], s["x"], s["y"], s["heading"], s["action"])
                for s in store.step_rows(robot.session_id)]
    finally:
        robot.close()


@pytest.mark.slow
def test_a_robot_in_a_process_records_what_it_records_in_the_console(store):
    here, there = _play(store, False), _play(store, True)
    assert len(here) > 20 and here == there


def test_sigkill_of_one_robot_process_stops_only_its_session_and_loses_nothing(store):
    from app.console.desk.session import resume_robot
    from tests.killed_robot import kill_one_and_check

    plan = plain_plan(pooled_episodes(EXAMPLE), 4, 0, "expert", "always")
    robots = [Robot(plan[k::2], store, scenario=str(EXAMPLE), number=k + 1, fleet="f", place="process")
              for k in range(2)]
    kill_one_and_check(store, robots, lambda r: os.kill(r.sim.pid, signal.SIGKILL), "killed (SIGKILL)",
                       lambda sid: resume_robot(store, sid, place="process"), plan[0].episode.episode_id)


@pytest.mark.browser
@pytest.mark.slow
@pytest.mark.timeout(300)
def test_the_page_shows_a_killed_robot_and_the_others_play_on(tmp_path):
    from tests.console_harness import browser, console

    with console(tmp_path, gate="always", episodes=6, step_rate=4, extra=["--robots", "3"]) as c, browser() as b:
        page = b.new_page(viewport={"width": 1280, "height": 800})
        page.goto(c.url + "/")
        page.wait_for_function("document.querySelectorAll('[data-askhelp-tile]').length === 3", timeout=30000)
        from app.tools.logs import log_file_beside

        log = log_file_beside(c.db).read_text()
        pids = {int(k): int(p) for k, p in re.findall(r"robot (\d) plays in process (\d+)", log)}
        assert sorted(pids) == [1, 2, 3] and len(set(pids.values())) == 3 and os.getpid() not in pids.values()
        c.post("/api/session/start")
        st = c.wait_for(lambda s: s["driven"] is not None and len(s["queue"]) == 2, what="every robot asking")
        driven = st["driven"]
        victim = next(k for k in (1, 2, 3) if k != driven)
        # As an operator would: press once the page shows the robot they are on asking.
        page.wait_for_function(f"window.askhelpState.driven === {driven} && window.askhelpState.help_requested")
        page.keyboard.press("ArrowUp")
        c.wait_for(lambda s: next(t for t in s["robots"] if t["robot"] == driven)["steps"] == 1, what="a step")
        os.kill(pids[victim], signal.SIGKILL)
        c.wait_for(lambda s: next(t for t in s["robots"] if t["robot"] == victim)["status"] == "stopped",
                   what="the killed robot to stop")
        tile = f'.askhelp-tile[data-robot="{victim}"]'
        page.wait_for_function(f"document.querySelector('{tile} .askhelp-tile-detail').textContent"
                               ".includes('killed (SIGKILL)')", timeout=10000)
        assert page.inner_text(f"{tile} .askhelp-tile-title") == f"robot {victim} · stopped"
        st = c.state()
        assert victim not in st["queue"]  # a stopped robot takes no help
        # the others play on: the operator drives on, and Tab takes the last robot
        page.wait_for_function(f"window.askhelpState.robots.find((r) => r.robot === {driven}).steps === 1 "
                               "&& window.askhelpState.help_requested")
        page.keyboard.press("ArrowUp")
        c.wait_for(lambda s: next(t for t in s["robots"] if t["robot"] == driven)["steps"] == 2, what="a step")
        page.keyboard.press("Tab")
        last = next(k for k in (1, 2, 3) if k not in (driven, victim))
        c.wait_for(lambda s: s["driven"] == last, what="Tab to the robot still playing")
        page.wait_for_function(f"window.askhelpState.driven === {last} && window.askhelpState.help_requested")
        page.keyboard.press("ArrowUp")
        c.wait_for(lambda s: next(t for t in s["robots"] if t["robot"] == last)["steps"] == 1, what="its step")
        assert c.get("/api/health").status_code == 200


def test_where_a_fleet_s_robots_run():
    from app.console.settings import robot_place

    assert [robot_place("auto", n) for n in (1, 2)] == ["here", "process"]
    assert (robot_place("on", 1), robot_place("off", 8)) == ("process", "here")
    assert robot_place("auto", 1, ray=True) == robot_place("on", 5, ray=True) == "ray"
    with pytest.raises(ValueError, match="must be one of auto, on, off"):
        robot_place("sometimes", 2)


def test_ray_robots_cannot_also_stay_in_the_console_s_process(tmp_path):
    import subprocess
    import sys

    res = subprocess.run([sys.executable, "-m", "app.cli", "console", "--ray", "local", "--robot-processes", "off",
                          "--db", str(tmp_path / "c.db")], capture_output=True, text=True, timeout=120, check=False)
    assert res.returncode != 0 and "Traceback" not in res.stderr
    assert "--ray puts every robot in a Ray actor: it takes no --robot-processes off" in res.stderr


def test_a_robot_the_operator_is_not_on_yields_the_cpu_and_takes_it_back_when_taken(store):
    """Of two robots asking and one driving itself, the operator's robot's worker runs at
    normal priority and the others at SCHED_IDLE (where this machine allows coming back
    from it); the one taken next comes back to normal before it shows its frame."""
    from app.console.desk.desk import OperatorDesk
    from app.console.robot.priority import may_come_back

    episodes = pooled_episodes(EXAMPLE)
    plans = [plain_plan(episodes, 2, 0, "expert", "always"), plain_plan(episodes, 2, 1, "expert", "always"),
             plain_plan(episodes, 20, 2, "expert", "never")]
    robots = [Robot(plan, store, scenario=str(EXAMPLE), number=k + 1, fleet="f", place="process")
              for k, plan in enumerate(plans)]
    desk = OperatorDesk(robots)
    background = os.SCHED_IDLE if may_come_back() else os.SCHED_OTHER
    try:
        desk.operator_joined()
        for r in robots:
            r.start()
        until(lambda: desk.driven is not None and len(desk.waiting()) == 1, what="one robot driven, one waiting")
        first = desk.driven
        waiting, driving = desk.waiting()[0], robots[2]
        policy = lambda r: os.sched_getscheduler(r.sim.pid)  # noqa: E731 (the worker's main thread)
        until(lambda: [policy(r) for r in (first, waiting, driving)] == [os.SCHED_OTHER, background, background],
              what="the robots the operator is not on idle")
        desk.take(waiting.number)
        until(lambda: policy(waiting) == os.SCHED_OTHER and waiting.frame()[1].shape[1] > 200,
              what="the robot taken back at normal priority, its large frame shown")
        assert policy(driving) == background
    finally:
        desk.close()
