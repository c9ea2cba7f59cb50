"""A fleet at the console: N robots in one server under one operator, each with its own
share of the episodes and its own recorded session.

Without a server: the dealing, the protocol's ``robots:``, a fleet built from the
console's options and the desk's fleet-wide controls (real robots, pybullet, SQLite).
"""

from __future__ import annotations

import time
from dataclasses import replace

import pytest

from app.console.desk.desk import OperatorDesk
from app.console.desk.session import new_fleet, plain_plan
from app.console.recording.store import SessionStore
from app.console.robot.session_state import SessionNotRunning, SessionState
from app.console.settings import ConsoleOptions
from app.fleets.dealing import MAX_ROBOTS, deal
from app.scenarios.bundled import pooled_episodes
from app.sim.config import Action
from app.studies.protocol import StudyError, load_protocol
from tests.console_harness import EXAMPLE
from tests.waiting import until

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


def test_deal_is_round_robin_and_refuses_a_robot_without_episodes():
    assert deal(list("abcdefg"), 3) == [list("adg"), list("be"), list("cf")]
    assert deal([1], 1) == [[1]]
    with pytest.raises(ValueError, match="3 robots need at least 3 episodes"):
        deal([1, 2], 3)
    with pytest.raises(ValueError, match=f"between 1 and {MAX_ROBOTS}"):
        deal(list(range(100)), MAX_ROBOTS + 1)


def test_robots_option_deals_the_scenarios_episodes_one_session_per_robot(store):
    opts = ConsoleOptions(scenario=EXAMPLE, agent="expert", gate="never", episodes=7, seed=4, robots=3)
    robots = new_fleet(opts, store).robots
    try:
        plan = plain_plan(pooled_episodes(EXAMPLE), 7, 4, "expert", "never")
        assert [r.number for r in robots] == [1, 2, 3]
        assert len({r.session_id for r in robots}) == 3 and len({r.fleet for r in robots}) == 1
        for k, r in enumerate(robots):
            assert [(i.episode.episode_id, i.seed) for i in r.plan] == \
                [(i.episode.episode_id, i.seed) for i in plan[k::3]]
            assert store.session(r.session_id) is not None
        again = new_fleet(opts, store).robots  # the same options deal the same episodes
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
    fleet = new_fleet(ConsoleOptions(protocol=path, participant="p1"), store)
    robots = fleet.robots
    assert fleet.queue_order == "oldest"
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
    # A slow step rate keeps both robots mid-episode when the pause comes, however late the
    # second one starts on a loaded machine (at 30 Hz the first could finish its share first).
    opts = ConsoleOptions(scenario=EXAMPLE, agent="expert", gate="never", episodes=4, robots=2, step_rate_hz=2)
    desk = OperatorDesk(new_fleet(opts, store).robots)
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
        until(lambda: first.state().get("steps", 0) > 0 and second.state().get("steps", 0) > 0,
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


@pytest.mark.slow
def test_console_serves_three_robots_and_exports_every_robots_episodes(tmp_path):
    import csv
    import io
    import subprocess
    import sys

    from tests.console_harness import REPO, in_process_console

    with in_process_console(tmp_path, gate="never", episodes=3, step_rate=30, robots=3) as c:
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


# -- the fleet's page, in a real Chromium ---------------------------------------------------

def _tile_border(page, robot: int) -> tuple[int, int, int]:
    """Mean colour of a tile's left border strip, as the browser shows it."""
    import cv2
    import numpy as np

    png = page.locator(f'[data-askhelp-tile="{robot}"]').screenshot()
    img = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)[:, :, ::-1].astype(float)
    strip = img[img.shape[0] // 3: 2 * img.shape[0] // 3, 1:4]
    return tuple(int(v) for v in strip.reshape(-1, 3).mean(0))


def _grey(c) -> bool:
    return max(c) - min(c) < 20 and 100 < c[0] < 160


def _blue(c) -> bool:
    return c[2] > 170 and c[0] < 110


def _fleet_page(b, c):
    page = b.new_page(viewport={"width": 1280, "height": 800})
    page.goto(c.url + "/")
    page.wait_for_function("window.askhelpState !== undefined && document.querySelectorAll("
                           "'[data-askhelp-tile]').length === window.askhelpState.robots.length && "
                           "document.querySelector('[data-askhelp-tile]').style.backgroundImage !== ''", timeout=30000)
    return page


@pytest.mark.slow
@pytest.mark.browser
@pytest.mark.timeout(300)
def test_three_robots_the_operator_serves_the_queue_from_the_keyboard(tmp_path):
    """Acceptance: ``--robots 3``; robots ask at once; the operator serves the waiting ones
    from the keyboard in queue order (Tab); a waiting robot does not move; before Start
    every view is its robot's start view with a grey border and "ready"."""
    from tests.console_harness import browser, console

    with console(tmp_path, gate="always", episodes=6, step_rate=4, extra=["--robots", "3"]) as c, \
            browser() as b:
        page = _fleet_page(b, c)
        page.wait_for_timeout(500)
        for k in (1, 2, 3):
            assert _grey(_tile_border(page, k)), (k, _tile_border(page, k))
            assert page.inner_text(f'.askhelp-tile[data-robot="{k}"] .askhelp-tile-title') == f"robot {k} · ready"
        assert page.locator('img[data-askhelp-view="large"]').count() == 1
        large = page.locator('img[data-askhelp-view="large"]').screenshot()
        assert large  # the first robot's start view (its grey border: test_console's ready test)
        assert page.inner_text("#askhelp-mode").startswith("READY")

        assert c.post("/api/session/start").status_code == 200
        st = c.wait_for(lambda s: len(s["queue"]) == 2 and s["driven"] is not None, what="two robots waiting")
        first, (a, b_) = st["driven"], st["queue"]  # the operator is on the first to ask; two wait behind it
        page.wait_for_function(f"window.askhelpState.queue.length === 2 && window.askhelpState.driven === {first}")
        page.wait_for_timeout(400)
        assert _blue(_tile_border(page, a)) and _blue(_tile_border(page, b_))
        assert "waiting" in page.inner_text(f'.askhelp-tile[data-robot="{a}"] .askhelp-tile-title')

        def robot(s, k):
            return next(t for t in s["robots"] if t["robot"] == k)

        page.keyboard.press("KeyA")  # the operator's keys drive the robot they are on
        st = c.wait_for(lambda s: robot(s, first)["steps"] == 1, what="the first robot's step")
        page.wait_for_timeout(1000)  # four autonomous steps' worth: the waiting robots stand still
        st = c.state()
        assert robot(st, a)["steps"] == 0 and robot(st, b_)["steps"] == 0
        assert robot(st, a)["waiting"] and robot(st, b_)["waiting"]

        page.keyboard.press("Tab")  # the head of the queue: the robot waiting longest
        st = c.wait_for(lambda s: s["driven"] == a, what="Tab to take the first waiting robot")
        served_a = time.monotonic()
        assert st["queue"] == [b_, first]  # the robot left while asking goes to the back
        assert st["robot"] == a and st["help_requested"]
        page.wait_for_function(f"window.askhelpState.driven === {a} && window.askhelpState.help_requested")
        assert page.inner_text("#askhelp-mode").startswith(f"HELP REQUESTED: you drive robot {a}")
        assert page.get_attribute(f'.askhelp-tile[data-robot="{a}"]', "data-driven") == "true"
        assert is_blue(border_color_large(page))
        page.keyboard.press("ArrowUp")
        c.wait_for(lambda s: robot(s, a)["steps"] == 1, what="robot a's step")
        page.keyboard.press("Space")  # stop: robot a's first episode ends, its second asks at once
        c.wait_for(lambda s: robot(s, a)["episode_number"] == 2, what="robot a's next episode")
        assert robot(c.state(), b_)["steps"] == 0 and robot(c.state(), first)["steps"] == 1

        page.keyboard.press("Tab")  # the next in the queue
        served_b = time.monotonic()  # b has waited at least from a's serving until now
        st = c.wait_for(lambda s: s["driven"] == b_, what="Tab to take the second waiting robot")
        # robot a asks again once its next episode has begun (in its own process, that may come
        # just after the Tab): either way it waits behind the robot that has waited since the start
        st = c.wait_for(lambda s: s["driven"] == b_ and len(s["queue"]) == 2, what="robot a back in the queue")
        assert st["queue"] == [first, a]
        # As an operator would: press once the page shows the robot they are on asking.
        page.wait_for_function(f"window.askhelpState.driven === {b_} && window.askhelpState.help_requested")
        page.keyboard.press("Space")
        c.wait_for(lambda s: robot(s, b_)["episode_number"] == 2, what="robot b's next episode")
        st = c.state()
        assert robot(st, first)["steps"] == 1  # still waiting where it was left
        assert st["driven"] == b_

        # The recording: both served robots' episodes, each with the robot and its wait.
        import csv
        import io
        import subprocess
        import sys

        from tests.console_harness import REPO

        text = c.http.get("/api/episodes.csv").text
        rows = {int(r["robot"]): r for r in csv.DictReader(io.StringIO(text))}
        assert sorted(rows) == sorted([a, b_]) and all(r["status"] == "finished" for r in rows.values())
        wait_a, wait_b = float(rows[a]["total_wait_s"]), float(rows[b_]["total_wait_s"])
        # b waited on while the operator served a (the robots' asks need not come at the same
        # instant on a loaded machine, so it is the span a was served in that b must have waited)
        assert wait_a >= 1.0 and wait_b >= served_b - served_a - 0.25
        assert rows[a]["max_wait_s"] == rows[a]["total_wait_s"] and int(rows[a]["help_responses"]) == 1
        assert rows[a]["fleet"] == rows[b_]["fleet"] != "" and rows[a]["session_id"] != rows[b_]["session_id"]
        out = tmp_path / "export.csv"
        res = subprocess.run([sys.executable, "-m", "app.cli", "export", "--db", str(c.db), "--out", str(out)],
                             capture_output=True, text=True, timeout=60, cwd=REPO)
        assert res.returncode == 0, res.stderr
        assert out.read_text() == text  # the page's CSV, the API's and the command line's
        requests = list(csv.DictReader(io.StringIO(c.http.get("/api/export.csv?requests=true").text)))
        by_robot = {int(r["robot"]): r for r in requests}
        assert sorted(by_robot) == sorted([a, b_])  # the only requests that closed: their episodes ended
        assert by_robot[a]["takeover_steps"] == "2" and by_robot[b_]["takeover_steps"] == "1"
        assert float(by_robot[a]["wait_s"]) == pytest.approx(wait_a)
        assert 0 <= float(by_robot[a]["response_s"]) < float(by_robot[a]["takeover_s"])
        steps = list(csv.DictReader(io.StringIO(c.http.get("/api/export.csv?steps=true").text)))
        answered = {int(r["robot"]): float(r["wait_s"]) for r in steps if r["wait_s"] and r["episode_index"] == "0"}
        assert answered[a] == pytest.approx(wait_a) and answered[first] < 0.5  # the first asker was served at once


def border_color_large(page) -> tuple[int, int, int]:
    import cv2
    import numpy as np

    png = page.locator('img[data-askhelp-view="large"]').screenshot()
    img = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)[:, :, ::-1].astype(float)
    strip = img[img.shape[0] // 3: 2 * img.shape[0] // 3, 2:9]
    return tuple(int(v) for v in strip.reshape(-1, 3).mean(0))


def is_blue(c) -> bool:
    return _blue(c)


@pytest.mark.slow
@pytest.mark.browser
@pytest.mark.timeout(300)
def test_a_click_on_a_tile_and_a_shoulder_button_take_robots_and_one_robot_has_no_tiles(tmp_path):
    from tests.console_harness import FAKE_GAMEPAD, browser, console, open_console_page

    with console(tmp_path, gate="always", episodes=4, step_rate=4, extra=["--robots", "2"]) as c, \
            browser() as b:
        page = b.new_page(viewport={"width": 1280, "height": 800})
        page.add_init_script(FAKE_GAMEPAD)
        page.goto(c.url + "/")
        page.wait_for_function("document.querySelectorAll('[data-askhelp-tile]').length === 2", timeout=30000)
        c.post("/api/session/start")
        st = c.wait_for(lambda s: len(s["queue"]) == 1 and s["driven"] is not None, what="one robot waiting")
        other = st["queue"][0]
        page.click(f'[data-askhelp-tile="{other}"]')
        st = c.wait_for(lambda s: s["driven"] == other, what="a click to take the other robot")
        back = st["queue"][0]
        page.evaluate("window.__pad.buttons[5] = {pressed: true, value: 1}")  # the right shoulder: the next
        c.wait_for(lambda s: s["driven"] == back, what="the shoulder button to take the next robot")
        page.evaluate("window.__pad.buttons[5] = {pressed: false, value: 0}")
        # the API: a robot that does not exist, and the next when nobody waits
        assert c.post("/api/desk/take", json={"robot": 7}).status_code == 404
        assert c.post("/api/desk/take", json={"robot": True}).status_code == 422
        assert c.post("/api/desk/take", json={"robot": other}).json()["driven"] == other
        foreign = c.post("/api/desk/take", json={"robot": back}, headers={"origin": "http://evil.example"})
        assert foreign.status_code == 403 and c.state()["driven"] == other  # another site's page takes nothing
    with console(tmp_path, gate="always", episodes=1) as c, browser() as b:
        page = open_console_page(b, c)
        assert page.locator("[data-askhelp-tile]").count() == 0
        assert page.locator('img[src^="blob:"]').count() == 1 and page.is_hidden("#askhelp-tiles")
        c.post("/api/session/start")
        c.wait_for(lambda s: s.get("help_requested"), what="help request")
        assert c.post("/api/desk/take", json={}).status_code == 409  # nobody waits behind the one robot
        assert c.state()["queue"] == [] and c.state()["driven"] == 1


# -- the help queue's clocks and order, without robots ---------------------------------------

def test_a_requests_wait_runs_only_while_it_waits_for_the_operator(monkeypatch):
    from app.console.robot import help_request
    from app.console.robot.help_request import HelpRequest

    now = [100.0]
    monkeypatch.setattr(help_request.time, "monotonic", lambda: now[0])
    req = HelpRequest()
    req.attend(False)  # the operator is on another robot
    assert req.ask(step=3, certainty=0.4) and req.waiting and req.queued_at == 100.0
    now[0] = 102.0
    req.hold(True)  # paused: the clock stops
    now[0] = 110.0
    req.hold(False)
    assert req.queued_at == 110.0  # a wait that starts again goes to the back of the queue
    now[0] = 111.0
    req.attend(True)  # taken: served from now on
    assert not req.waiting
    now[0] = 112.5
    req.offer(Action.TURN_LEFT)
    ticket, response, wait = req.take()
    assert ticket is not None and response == pytest.approx(1.5) and wait == pytest.approx(3.0)
    req.offer(Action.MOVE_FORWARD)
    assert req.take()[1:] == (None, None)  # only the first answer has a response time
    now[0] = 115.0
    rec = req.close()
    assert (rec.step, rec.wait_s, rec.response_s, rec.helper_steps, rec.certainty) == (3, 3.0, 1.5, 2, 0.4)
    assert rec.takeover_s == pytest.approx(4.0) and req.close() is None
    req.attend(True)
    req.ask(step=9)  # asked while the operator is on it: no wait at all
    now[0] = 116.0
    assert req.close().wait_s == 0.0


class _FakeRobot:
    """What the desk reads of a robot, to order its queue."""

    def __init__(self, number: int, queued_at: float, certainty: float | None, risk: float | None = None,
                 violation: bool = False) -> None:
        self.number, self.queued_at, self.asking_since, self.certainty = number, queued_at, queued_at, certainty
        self.risk, self.violation = risk, violation
        self.status, self.session_id, self.attended = SessionState.RUNNING, f"s{number}", None

    def asking(self):
        from app.fleets.allocation import Asking

        since = self.queued_at if self.queued_at is not None else self.asking_since
        return None if since is None else Asking(self.number, since, self.certainty, self.risk, self.violation)

    def answer_through(self, line) -> None: ...

    def add_listener(self, fn) -> None: ...

    def attend(self, attended: bool, large: bool | None = None, operator: str = "") -> None:
        self.attended = attended


def test_the_queue_orders_by_waiting_time_or_by_the_gates_certainty():
    from app.console.desk.desk import NobodyWaiting, NoSuchRobot

    robots = [_FakeRobot(1, 5.0, 0.9, 0.1), _FakeRobot(2, 1.0, None), _FakeRobot(3, 3.0, 0.2, 0.5),
              _FakeRobot(4, 2.0, 0.5, 0.9, violation=True)]
    oldest = OperatorDesk(robots)
    assert oldest.driven is robots[1]  # nobody was driven: the desk goes to the robot waiting longest
    assert [r.number for r in oldest.waiting()] == [4, 3, 1] and robots[1].attended and not robots[3].attended
    uncertain = OperatorDesk(robots, queue_order="uncertain")
    uncertain.take(1)
    assert [r.number for r in uncertain.waiting()] == [3, 4, 2]  # least certain first, no certainty last
    cur = OperatorDesk(robots, queue_order="cur")  # C.U.R.: the robot that collided, then the most uncertain
    cur.take(1)
    assert [r.number for r in cur.waiting()] == [4, 3, 2]
    with pytest.raises(NoSuchRobot):
        uncertain.take(9)
    for r in robots:
        r.asking_since = r.queued_at = None
    with pytest.raises(NobodyWaiting):
        oldest.take()
    with pytest.raises(ValueError):
        OperatorDesk(robots, queue_order="loudest")


# -- the recording's format ------------------------------------------------------------------

FORMAT_3 = """
CREATE TABLE sessions (session_id TEXT PRIMARY KEY, started_at REAL NOT NULL, ended_at REAL, scenario TEXT,
    agent TEXT, gate TEXT, participant TEXT NOT NULL DEFAULT '', protocol TEXT NOT NULL DEFAULT '',
    plan_json TEXT NOT NULL DEFAULT '[]', status TEXT NOT NULL DEFAULT 'running');
CREATE TABLE episodes (session_id TEXT NOT NULL, episode_index INTEGER NOT NULL, attempt INTEGER NOT NULL,
    episode_id TEXT NOT NULL, condition TEXT NOT NULL DEFAULT '', block INTEGER NOT NULL DEFAULT 0,
    started_at REAL NOT NULL, ended_at REAL, status TEXT NOT NULL DEFAULT 'running', row_json TEXT,
    mean_response_s REAL, max_response_s REAL, operator_aids TEXT, PRIMARY KEY (session_id, episode_index, attempt));
CREATE TABLE steps (session_id TEXT NOT NULL, episode_index INTEGER NOT NULL, attempt INTEGER NOT NULL,
    step INTEGER NOT NULL, t REAL NOT NULL, x REAL, y REAL, heading REAL, action TEXT, actor TEXT,
    help_requested INTEGER, collided INTEGER, distance_to_goal REAL, response_s REAL,
    PRIMARY KEY (session_id, episode_index, attempt, step));
INSERT INTO sessions (session_id, started_at, scenario, agent, gate) VALUES ('s', 1.0, 'x', 'a', 'g');
INSERT INTO episodes (session_id, episode_index, attempt, episode_id, started_at, ended_at, status, row_json)
    VALUES ('s', 0, 1, 'x/000', 1.0, 2.0, 'finished', '{"steps": 1}');
INSERT INTO steps VALUES ('s', 0, 1, 1, 1.5, 1.0, 1.0, 0.0, 'turn_left', 'human', 1, 0, 3.0, 0.4);
PRAGMA user_version = 3;
"""


def test_a_format_3_recording_reads_as_robot_1_without_waits_and_migrates(tmp_path):
    import csv
    import sqlite3
    import subprocess
    import sys

    from app.console.recording import store as store_module
    from app.console.recording.help_records import HelpRecord
    from tests.console_harness import REPO

    db = tmp_path / "old.db"
    con = sqlite3.connect(db)
    con.executescript(FORMAT_3)
    con.close()
    ro = SessionStore.open_readonly(db)
    (row,) = ro.episodes("s")
    (step,) = ro.step_rows("s")
    assert (row["robot"], row["fleet"], row["total_wait_s"]) == (1, "", None)
    assert (step["robot"], step["wait_s"], step["response_s"]) == (1, None, 0.4) and ro.request_rows() == []
    ro.close()
    for flag, columns in (("", store_module.CONSOLE_COLUMNS), ("--steps", store_module.STEP_COLUMNS),
                          ("--requests", store_module.REQUEST_COLUMNS)):
        out = tmp_path / f"old{flag}.csv"
        res = subprocess.run([sys.executable, "-m", "app.cli", "export", "--db", str(db), "--out", str(out),
                              *([flag] if flag else [])], capture_output=True, text=True, timeout=60, cwd=REPO)
        assert res.returncode == 0, res.stderr
        reader = csv.DictReader(out.open())
        assert reader.fieldnames == columns
        rows = list(reader)
        assert [r["robot"] for r in rows] == ([] if flag == "--requests" else ["1"])
    rw = SessionStore(db)  # a console opening it for writing migrates it
    rw.record_request("s", 0, 1, 1, HelpRecord(1, 1.2, 0.5, 0.3, 1, 0.9, None))
    rw.start_session("t", "x", "a", "g", fleet="f", robot=2)
    assert [r["robot"] for r in rw.fleet_sessions("t")] == [2] and rw.fleet_sessions("s")[0]["robot"] == 1
    assert rw.episodes("s")[0]["total_wait_s"] == 0.5
    # format 6's questionnaires: the column and the tables are there, and empty for the old sessions
    assert rw.session("s")["questionnaires"] == "" and rw.has_table("questionnaire_pages")
    from app.console.questionnaires.records import QuestionnaireRecords

    assert QuestionnaireRecords(rw).pages() == []
    # format 7's operators: old steps and requests name nobody, new ones their operator
    assert rw.session("s")["operators"] == "" and all(r["operator"] == "" for r in rw.step_rows("s"))
    rw.record_request("s", 0, 1, 2, HelpRecord(2, 1.3, 0.0, 0.2, 1, 0.4, None, operator="alice"))
    assert [r["operator"] for r in rw.request_rows("s")] == ["", "alice"]
    rw.close()
    assert sqlite3.connect(db).execute("PRAGMA user_version").fetchone()[0] == store_module.SCHEMA_VERSION == 7


def test_resume_continues_every_unfinished_robot_of_the_fleet(store):
    opts = ConsoleOptions(scenario=EXAMPLE, agent="expert", gate="never", episodes=4, robots=3)
    robots = new_fleet(opts, store).robots
    for r in robots:
        r.close()  # as a console that was stopped leaves them
    done, *rest = robots
    store.end_session(done.session_id, "finished")
    for asked in (rest[1].session_id, done.session_id):
        again = new_fleet(ConsoleOptions(resume=asked), store).robots
        try:
            assert [(r.number, r.session_id, r.fleet) for r in again] == [(r.number, r.session_id, r.fleet)
                                                                          for r in rest]
        finally:
            for r in again:
                r.close()
    for r in rest:
        store.end_session(r.session_id, "finished")
    with pytest.raises(SessionNotRunning):
        new_fleet(ConsoleOptions(resume=done.session_id), store)


def test_a_robot_only_a_tile_shows_renders_small_and_a_taken_one_full_size(store):
    opts = ConsoleOptions(scenario=EXAMPLE, agent="expert", gate="always", episodes=2, robots=2)
    desk = OperatorDesk(new_fleet(opts, store).robots)
    try:
        desk.start()
        until(lambda: desk.driven is not None and len(desk.waiting()) == 1, what="one robot waiting")
        on, waiting = desk.driven, desk.waiting()[0]
        # The robot only a tile shows renders its next frame at the tile's size (a frame it
        # drew while it was the large view's, before the other asked first, stays until
        # then); the robot the operator is on shows its next frame at full size.
        until(lambda: waiting.camera.small and not on.camera.small and not on.camera.shown_small,
               what="the waiting robot set to the tile's size, the driven one's frame at full size")
        # (a tile the worker is writing at the moment of the first read is read at the next)
        until(lambda: waiting.camera.tile()[1] is not None, what="the waiting robot's tile")
        assert waiting.camera.tile()[1].shape[:2] == (144, 192)
        assert waiting.frame()[1].shape == on.frame()[1].shape  # the large view's size either way
        desk.take()
        assert desk.driven is waiting
        until(lambda: not waiting.camera.shown_small, what="the taken robot's frame at full size")
        assert waiting.state()["steps"] == 0  # shown again, not moved
    finally:
        desk.close()
