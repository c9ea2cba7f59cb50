"""What a study coordinator does, without HTTP: start a participant's session under a
protocol, set the success target, end it, follow its progress and the live map, and read
the recording (sessions, exports, replays, the study's report).

Coordinators may see the top-down map; operators may not, so none of this reaches the
operator's page. The routes (app.console.web.routes.coordinator) only translate: a request
into one call here, this room's errors into HTTP statuses.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Callable
from pathlib import Path

import numpy as np

from app.console.desk.desk import OperatorDesk
from app.console.desk.session import Fleet
from app.console.drawing.topdown import draw_map
from app.console.questionnaires.records import QuestionnaireRecords
from app.console.recording.replay import FrameRenderer, Replay, load_replay, replay_map
from app.console.recording.store import SessionStore, episodes_csv, requests_csv, steps_csv
from app.measures import metrics
from app.scenarios.bundled import scenarios_root
from app.studies.protocol import StudyError, load_protocol
from app.studies.report import build_report, protocol_for

STUDIES = scenarios_root() / "studies"
"""The studies folder a console's coordinator reads protocols from unless told another."""
REPLAY_CACHE = 4
"""Replays kept open at once: each holds a simulator."""
PROGRESS_FIELDS = ("robot", "episode_index", "attempt", "episode_id", "condition", "block", "status", "success",
                   "spl", "steps", "human_steps", "interaction_rate")


class NoSuchProtocol(LookupError):
    """No protocol of that name in the studies folder."""


class SessionStillRunning(RuntimeError):
    """A session is live: end it before starting another."""


class NothingPlayed(RuntimeError):
    """No episode is being played, so there is no live map."""


class FrameOutOfRange(LookupError):
    """A replay has no frame of that number."""


def protocol_files(folder: Path) -> dict[str, Path]:
    return {p.stem: p for p in sorted(folder.glob("*.yaml"))} if folder.is_dir() else {}


class Coordinator:
    """The coordinator's calls on one console: its desk, its recording and its studies folder.
    Replays are kept in a small LRU (each holds a simulator); reports are made one at a
    time (fits and plots are CPU-bound, and the robots' loops need the CPU)."""

    def __init__(self, desk: OperatorDesk, store: SessionStore, make_session: Callable[[Path, str], Fleet],
                 studies: Path) -> None:
        self.desk, self.store, self.studies = desk, store, studies
        self._make_session = make_session
        self._replays: OrderedDict[tuple[str, int, int | None], tuple[Replay, FrameRenderer]] = OrderedDict()
        self._lock = threading.Lock()
        self._report_lock = threading.Lock()

    # -- the session ------------------------------------------------------------------
    def protocols(self) -> list[dict]:
        """Every protocol of the studies folder, or why it cannot be loaded."""
        out = []
        for name, path in protocol_files(self.studies).items():
            try:
                proto = load_protocol(path)
                m = proto.model
                out.append({"name": name, "participants": m.participants,
                            "conditions": [c.name for c in m.conditions], "episodes": len(proto.episodes),
                            "blocks": m.blocks, "robots": m.robots, "queue": m.queue,
                            "operators": m.operators,
                            "operator_aids": {c.name: proto.aids(c).on() for c in m.conditions}})
            except StudyError as exc:
                out.append({"name": name, "error": str(exc)})
        return out

    def start(self, protocol: str, participant: str) -> dict:
        """A participant's session under ``protocol`` on the desk (not yet started)."""
        path = protocol_files(self.studies).get(protocol)
        if path is None:
            raise NoSuchProtocol(f"no protocol {protocol!r} in {self.studies.name}/")
        live = [r for r in self.desk.robots if r.status.live]
        if live:
            raise SessionStillRunning(f"session {live[0].session_id} is {live[0].status}: end it first")
        fleet = self._make_session(path, participant)
        self.desk.replace_fleet(fleet.robots, fleet.queue_order, fleet.operators)
        return self.desk.state()

    def set_target(self, target: float) -> dict:
        """A success target for every robot from its next episode on (ValueError where
        the session's gates keep fixed thresholds)."""
        self.desk.set_target(target)
        return self.desk.state()

    def end(self) -> dict:
        self.desk.stop()
        return self.desk.state()

    def progress(self) -> dict:
        rows = self.store.episodes(sessions=self.desk.session_ids)
        done = [e for e in rows if e["status"] == "finished"]
        return {"state": self.desk.state(), "finished": len(done),
                "successes": sum(bool(e.get("success")) for e in done),
                "success_rate": metrics.success_rate(bool(e.get("success")) for e in done) if done else None,
                "episodes": [{k: e.get(k) for k in PROGRESS_FIELDS} for e in rows]}

    def live_map(self) -> np.ndarray:
        """The map of the robot the operator's page shows, with its trajectory so far."""
        robot = self.desk.shown()
        item = robot.current_item()
        if item is None:
            raise NothingPlayed("no episode is being played")
        return draw_map(item.episode, robot.trajectory())

    # -- the recording ----------------------------------------------------------------
    def sessions(self) -> list[dict]:
        return [{k: v for k, v in row.items() if k != "plan_json"} for row in self.store.sessions()]

    def session_episodes(self, session_id: str) -> list[dict]:
        return self.store.episodes(session_id)

    def export(self, session: str | None, participant: str | None, study: str | None, steps: bool = False,
               requests: bool = False) -> str:
        """Per-episode (or per-step, or per-help-request) CSV of a session, a participant or a study."""
        if requests:
            return requests_csv(self.store.request_rows(session, participant, study))
        if steps:
            return steps_csv(self.store.step_rows(session, participant, study))
        return episodes_csv(self.store.episodes(session, participant, study))

    def report(self, name: str) -> str:
        """The study's report (HTML) from the recording as it is now: a study in progress
        gets one on what exists (StudyNotRecorded, ReportError)."""
        proto, note = protocol_for(name, self.studies)
        with self._report_lock:
            return build_report(self.store, name, proto, note,
                                QuestionnaireRecords(self.store).pages(protocol=name)).html

    def _replay(self, session_id: str, index: int, attempt: int | None) -> tuple[Replay, FrameRenderer]:
        key = (session_id, index, attempt)
        with self._lock:
            if key in self._replays:
                self._replays.move_to_end(key)
                return self._replays[key]
            rep = load_replay(self.store, session_id, index, attempt)  # ReplayError: no such episode
            while len(self._replays) >= REPLAY_CACHE:  # the least recently used goes
                _, (_, old) = self._replays.popitem(last=False)
                old.close()
            self._replays[key] = (rep, FrameRenderer(rep))
            return self._replays[key]

    def replay(self, session_id: str, index: int, attempt: int | None) -> dict:
        return self._replay(session_id, index, attempt)[0].summary()

    def replay_map(self, session_id: str, index: int, attempt: int | None) -> np.ndarray:
        return replay_map(self._replay(session_id, index, attempt)[0])

    def replay_frame(self, session_id: str, index: int, attempt: int | None, k: int) -> np.ndarray:
        rep, renderer = self._replay(session_id, index, attempt)
        if k > len(rep.steps):
            raise FrameOutOfRange(f"frame {k} is outside 0..{len(rep.steps)}")
        with self._lock:
            return renderer.frame(k)
