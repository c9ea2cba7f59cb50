"""The coordinator's routes: start a participant's session under a protocol, watch its
progress on a top-down map, end it, browse and replay recorded episodes, export CSVs.

Coordinators may see the map; operators may not, so none of this is on the operator's
page. Where tokens are needed (app/console/web/auth.py), every route needs one: the viewer
token to watch and read, the driving token to start or end a session.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Callable
from pathlib import Path
from typing import Any

import cv2
from fastapi import APIRouter, Depends, HTTPException, Query
from fastapi import Path as PathParam
from fastapi.responses import HTMLResponse
from pydantic import BaseModel, ConfigDict, Field

from app import metrics
from app.console.desk.session import Fleet
from app.console.drawing.topdown import draw_map
from app.console.questionnaires.records import QuestionnaireRecords
from app.console.recording.replay import FrameRenderer, Replay, ReplayError, load_replay, replay_map
from app.console.recording.store import episodes_csv, requests_csv, steps_csv
from app.console.robot.session_state import SessionNotRunning
from app.console.web.access import Access
from app.console.web.context import ConsoleContext
from app.console.web.models import ERRORS, STATE, CSVResponse, JPEGResponse, PNGResponse, csv_response
from app.scenarios.bundled import scenarios_root
from app.studies.protocol import StudyError, load_protocol
from app.studies.report import ReportError, StudyNotRecorded, build_report, protocol_for

STUDIES = scenarios_root() / "studies"
_ID = r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$"
"""Ids, names and participants: no path separators, and never ``.`` or ``..``."""
REPLAY_CACHE = 4
"""Replays kept open at once: each holds a simulator."""


class StartBody(BaseModel):
    model_config = ConfigDict(extra="forbid")
    protocol: str = Field(min_length=1, max_length=64, pattern=_ID,
                          description="a protocol's name: its file name in the studies folder, without .yaml")
    participant: str = Field(min_length=1, max_length=64, pattern=_ID)


class TargetBody(BaseModel):
    model_config = ConfigDict(extra="forbid")
    target: float = Field(gt=0, lt=1, description="the success rate the robots' adaptive gates keep from their "
                                                  "next episodes on")


def _png(img) -> PNGResponse:
    ok, buf = cv2.imencode(".png", img[:, :, ::-1])
    return PNGResponse(buf.tobytes())


def protocol_files(folder: Path = STUDIES) -> dict[str, Path]:
    return {p.stem: p for p in sorted(folder.glob("*.yaml"))} if folder.is_dir() else {}


def create_coordinator_router(ctx: ConsoleContext, access: Access, make_session: Callable[[Path, str], Fleet],
                              studies: Path = STUDIES) -> APIRouter:
    """Every route reads (``access.read``); starting and ending a session drive too. The
    coordinator's page itself is app/console/web/page.py's."""
    r = APIRouter(dependencies=[Depends(access.read)], tags=["coordinator"], responses=access.read_responses)
    drive = [Depends(access.drive)]
    guarded = access.drive_responses
    replays: OrderedDict[tuple[str, int, int | None], tuple[Replay, FrameRenderer]] = OrderedDict()
    lock = threading.Lock()
    report_lock = threading.Lock()

    def replay_for(session_id: str, index: int, attempt: int | None) -> tuple[Replay, FrameRenderer]:
        key = (session_id, index, attempt)
        with lock:
            if key in replays:
                replays.move_to_end(key)
                return replays[key]
            try:
                rep = load_replay(ctx.store, session_id, index, attempt)
            except ReplayError as exc:
                raise HTTPException(status_code=404, detail=str(exc)) from None
            while len(replays) >= REPLAY_CACHE:  # the least recently used goes
                _, (_, old) = replays.popitem(last=False)
                old.close()
            replays[key] = (rep, FrameRenderer(rep))
            return replays[key]

    @r.get("/api/coordinator/protocols", response_model=list[dict[str, Any]])
    def protocols() -> list[dict]:
        out = []
        for name, path in protocol_files(studies).items():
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

    @r.post("/api/coordinator/session", **STATE, dependencies=drive,
            responses={**guarded, **ERRORS(400, 404, 409, 413, e404="no such protocol",
                                           e409="a session is still running")})
    def start_session(body: StartBody) -> dict:
        path = protocol_files(studies).get(body.protocol)
        if path is None:
            raise HTTPException(status_code=404, detail=f"no protocol {body.protocol!r} in {studies.name}/")
        live = [r for r in ctx.desk.robots if r.status.live]
        if live:
            raise HTTPException(status_code=409, detail=f"session {live[0].session_id} is {live[0].status}: "
                                                        "end it first")
        try:
            fleet = make_session(path, body.participant)
        except (StudyError, SessionNotRunning) as exc:
            raise HTTPException(status_code=422, detail=str(exc)) from None
        ctx.desk.replace_fleet(fleet.robots, fleet.queue_order, fleet.operators)
        return ctx.desk.state()

    @r.post("/api/coordinator/target", **STATE, dependencies=drive,
            responses={**guarded, **ERRORS(400, 409, 413, e409="the session's gates keep fixed thresholds")})
    def set_target(body: TargetBody) -> dict:
        """A new success target for every robot, from its next episode on; each robot's
        threshold goes on from where it stands."""
        try:
            ctx.desk.set_target(body.target)
        except ValueError as exc:
            raise HTTPException(status_code=409, detail=str(exc)) from None
        return ctx.desk.state()

    @r.post("/api/coordinator/end", **STATE, dependencies=drive, responses=guarded)
    def end_session() -> dict:
        ctx.desk.stop()
        return ctx.desk.state()

    @r.get("/api/coordinator/progress", response_model=dict[str, Any])
    def progress() -> dict:
        rows = ctx.store.episodes(sessions=ctx.desk.session_ids)
        done = [e for e in rows if e["status"] == "finished"]
        return {"state": ctx.desk.state(), "finished": len(done), "successes": sum(bool(e.get("success")) for e in done),
                "success_rate": metrics.success_rate(bool(e.get("success")) for e in done) if done else None,
                "episodes": [{k: e.get(k) for k in ("robot", "episode_index", "attempt", "episode_id", "condition",
                                                     "block", "status", "success", "spl", "steps", "human_steps",
                                                     "interaction_rate")}
                             for e in rows]}

    @r.get("/api/coordinator/map.png", response_class=PNGResponse,
           responses=ERRORS(409, e409="no episode is being played"))
    def live_map() -> PNGResponse:
        """The map of the robot the operator's page shows."""
        robot = ctx.desk.shown()
        item = robot.current_item()
        if item is None:
            raise HTTPException(status_code=409, detail="no episode is being played")
        return _png(draw_map(item.episode, robot.trajectory()))

    @r.get("/api/sessions", response_model=list[dict[str, Any]])
    def sessions() -> list[dict]:
        return [{k: v for k, v in row.items() if k != "plan_json"} for row in ctx.store.sessions()]

    @r.get("/api/sessions/{session_id}/episodes", response_model=list[dict[str, Any]])
    def session_episodes(session_id: str = PathParam(..., max_length=64, pattern=_ID)) -> list[dict]:
        return ctx.store.episodes(session_id)

    @r.get("/api/export.csv", response_class=CSVResponse)
    def export(session: str | None = Query(None, max_length=64, pattern=_ID),
               participant: str | None = Query(None, max_length=64, pattern=_ID),
               study: str | None = Query(None, max_length=64, pattern=_ID),
               steps: bool = False, requests: bool = False) -> CSVResponse:
        """Per-episode (or, with ``steps``, per-step; with ``requests``, per-help-request)
        CSV of a session, a participant or a study."""
        store = ctx.store
        if requests:
            text = requests_csv(store.request_rows(session, participant, study))
        elif steps:
            text = steps_csv(store.step_rows(session, participant, study))
        else:
            text = episodes_csv(store.episodes(session, participant, study))
        return csv_response(text, "askhelp-export.csv")

    @r.get("/api/studies/{name}/report", response_class=HTMLResponse,
           responses=ERRORS(404, 409, e404="no session of this study is recorded",
                            e409="the recording cannot be read for a report"))
    def study_report(name: str = PathParam(..., max_length=64, pattern=_ID)) -> HTMLResponse:
        """The study's report, the page ``askhelp study report`` writes as report.html, made
        from the recording as it is now: a study in progress gets one on what exists."""
        proto, note = protocol_for(name, studies)
        with report_lock:  # one at a time: fits and plots are CPU-bound, and the session loop needs the CPU
            try:
                report = build_report(ctx.store, name, proto, note,
                                      QuestionnaireRecords(ctx.store).pages(protocol=name))
            except StudyNotRecorded as exc:
                raise HTTPException(status_code=404, detail=str(exc)) from None
            except ReportError as exc:
                raise HTTPException(status_code=409, detail=str(exc)) from None
        return HTMLResponse(report.html)

    @r.get("/api/replay/{session_id}/{index}", response_model=dict[str, Any],
           responses=ERRORS(404, e404="no such recorded episode"))
    def replay(session_id: str = PathParam(..., max_length=64, pattern=_ID),
               index: int = PathParam(..., ge=0, le=100000),
               attempt: int | None = Query(None, ge=1, le=1000)) -> dict:
        rep, _ = replay_for(session_id, index, attempt)
        return rep.summary()

    @r.get("/api/replay/{session_id}/{index}/map.png", response_class=PNGResponse,
           responses=ERRORS(404, e404="no such recorded episode"))
    def replay_map_png(session_id: str = PathParam(..., max_length=64, pattern=_ID),
                       index: int = PathParam(..., ge=0, le=100000),
                       attempt: int | None = Query(None, ge=1, le=1000)) -> PNGResponse:
        rep, _ = replay_for(session_id, index, attempt)
        return _png(replay_map(rep))

    @r.get("/api/replay/{session_id}/{index}/frame/{k}.jpg", response_class=JPEGResponse,
           responses=ERRORS(404, e404="no such recorded episode or frame"))
    def replay_frame(session_id: str = PathParam(..., max_length=64, pattern=_ID),
                     index: int = PathParam(..., ge=0, le=100000), k: int = PathParam(..., ge=0, le=100000),
                     attempt: int | None = Query(None, ge=1, le=1000)) -> JPEGResponse:
        rep, renderer = replay_for(session_id, index, attempt)
        if k > len(rep.steps):
            raise HTTPException(status_code=404, detail=f"frame {k} is outside 0..{len(rep.steps)}")
        with lock:
            img = renderer.frame(k)
        ok, buf = cv2.imencode(".jpg", img[:, :, ::-1], [cv2.IMWRITE_JPEG_QUALITY, 85])
        return JPEGResponse(buf.tobytes())

    return r
