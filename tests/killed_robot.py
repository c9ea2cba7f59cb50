"""One check for a robot whose world is killed under it, wherever that world runs (a local
worker process, a Ray actor): only its session stops, marked interrupted with every step
it had acknowledged, the other robot goes on, and ``--resume`` plays the episode again."""

from __future__ import annotations

from collections.abc import Callable

from app.console.recording.store import SessionStore
from app.console.robot.robot import Robot
from app.console.robot.session_state import SessionState
from tests.waiting import until


def kill_one_and_check(store: SessionStore, robots: list[Robot], kill: Callable[[Robot], None], why: str,
                       resume: Callable[[str], Robot], first_episode: str) -> None:
    """``robots``: two robots asking at every step; ``kill`` kills the first one's world,
    whose error must then name ``why``; ``resume(session_id)`` builds its resumed robot."""
    victim, other = robots
    try:
        for r in robots:
            r.set_step_rate(30)
            r.start()
        for _ in range(3):
            until(lambda: victim.help_requested, what="the robot to ask")
            assert victim.submit_action("move_forward").done.wait(10)
        kill(victim)
        until(lambda: victim.status.ended, timeout=30, what="the killed robot's session to stop")
        st = victim.state()
        assert st["status"] == "stopped" and "RobotProcessDied" in st["error"] and why in st["error"], st["error"]
        assert store.session(victim.session_id)["status"] == "interrupted"
        (attempt,) = store.episodes(victim.session_id)
        assert attempt["status"] == "interrupted" and attempt["steps"] == 3  # every acknowledged step is there
        for _ in range(3):  # the other robot goes on
            until(lambda: other.help_requested, what="the other robot to ask")
            ticket = other.submit_action("turn_left")
            assert ticket.done.wait(10) and ticket.status == "recorded"
        assert other.status is SessionState.RUNNING
    finally:
        for r in robots:
            r.close()
    again = resume(victim.session_id)
    try:
        assert again.interrupted == [] and again.current_item().episode.episode_id == first_episode
        again.start()
        until(lambda: again.help_requested, what="the resumed robot to ask")
        assert store.episodes(victim.session_id, statuses=("running",))[0]["attempt"] == 2
    finally:
        again.close()
