"""The coordinator's routes: each turns a request into one call of the coordinator
(app.console.desk.coordinator, which knows nothing of HTTP) and its errors into statuses.

Coordinators may see the map; operators may not, so none of this is on the operator's
page. Where tokens are needed (app/console/web/auth.py), every route needs one: the viewer
token to watch and read, the driving token to start or end a session.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from fastapi import APIRouter, Depends, Query
from fastapi import Path as PathParam
from fastapi.responses import HTMLResponse
from pydantic import BaseModel, ConfigDict, Field

from app.console.desk.coordinator import (
    STUDIES,
    Coordinator,
    FrameOutOfRange,
    NoSuchProtocol,
    NothingPlayed,
    SessionStillRunning,
)
from app.console.desk.session import Fleet
from app.console.recording.replay import ReplayError
from app.console.robot.session_state import SessionNotRunning
from app.console.web.access import Access
from app.console.web.context import ConsoleContext
from app.console.web.models import ERRORS, STATE, CSVResponse, JPEGResponse, PNGResponse, csv_response, statuses
from app.studies.protocol import StudyError
from app.studies.report import ReportError, StudyNotRecorded

_ID = r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$"
"""Ids, names and participants: no path separators, and never ``.`` or ``..``."""
NOT_RECORDED = ((ReplayError, FrameOutOfRange), 404)
"""A replay's errors: no such recorded episode, or no such frame of it."""


class StartBody(BaseModel):
    model_config = ConfigDict(extra="forbid")
    protocol: str = Field(min_length=1, max_length=64, pattern=_ID,
                          description="a protocol's name: its file name in the studies folder, without .yaml")
    participant: str = Field(min_length=1, max_length=64, pattern=_ID)


class TargetBody(BaseModel):
    model_config = ConfigDict(extra="forbid")
    target: float = Field(gt=0, lt=1, description="the success rate the robots' adaptive gates keep from their "
                                                  "next episodes on")


def _png(img: np.ndarray) -> PNGResponse:
    ok, buf = cv2.imencode(".png", img[:, :, ::-1])
    return PNGResponse(buf.tobytes())


def _jpeg(img: np.ndarray) -> JPEGResponse:
    ok, buf = cv2.imencode(".jpg", img[:, :, ::-1], [cv2.IMWRITE_JPEG_QUALITY, 85])
    return JPEGResponse(buf.tobytes())


def create_coordinator_router(ctx: ConsoleContext, access: Access, make_session: Callable[[Path, str], Fleet],
                              studies: Path = STUDIES) -> APIRouter:
    """Every route reads (``access.read``); starting and ending a session drive too. The
    coordinator's page itself is app/console/web/routes/page.py's."""
    r = APIRouter(dependencies=[Depends(access.read)], tags=["coordinator"], responses=access.read_responses)
    co = Coordinator(ctx.desk, ctx.store, make_session, studies)
    _session(r, co, access)
    _recording(r, co)
    _replays(r, co)
    return r


def _session(r: APIRouter, co: Coordinator, access: Access) -> None:
    """A participant's session: the protocols, starting and ending it, its target, its progress."""
    drive = [Depends(access.drive)]
    guarded = access.drive_responses

    @r.get("/api/coordinator/protocols", response_model=list[dict[str, Any]])
    def protocols() -> list[dict]:
        return co.protocols()

    @r.post("/api/coordinator/session", **STATE, dependencies=drive,
            responses={**guarded, **ERRORS(400, 404, 409, 413, e404="no such protocol",
                                           e409="a session is still running")})
    def start_session(body: StartBody) -> dict:
        with statuses((NoSuchProtocol, 404), (SessionStillRunning, 409), ((StudyError, SessionNotRunning), 422)):
            return co.start(body.protocol, body.participant)

    @r.post("/api/coordinator/target", **STATE, dependencies=drive,
            responses={**guarded, **ERRORS(400, 409, 413, e409="the session's gates keep fixed thresholds")})
    def set_target(body: TargetBody) -> dict:
        """A new success target for every robot, from its next episode on; each robot's
        threshold goes on from where it stands."""
        with statuses((ValueError, 409)):
            return co.set_target(body.target)

    @r.post("/api/coordinator/end", **STATE, dependencies=drive, responses=guarded)
    def end_session() -> dict:
        return co.end()

    @r.get("/api/coordinator/progress", response_model=dict[str, Any])
    def progress() -> dict:
        return co.progress()

    @r.get("/api/coordinator/map.png", response_class=PNGResponse,
           responses=ERRORS(409, e409="no episode is being played"))
    def live_map() -> PNGResponse:
        """The map of the robot the operator's page shows."""
        with statuses((NothingPlayed, 409)):
            return _png(co.live_map())


def _recording(r: APIRouter, co: Coordinator) -> None:
    """What is recorded: the sessions, their episodes, the exports, a study's report."""

    @r.get("/api/sessions", response_model=list[dict[str, Any]])
    def sessions() -> list[dict]:
        return co.sessions()

    @r.get("/api/sessions/{session_id}/episodes", response_model=list[dict[str, Any]])
    def session_episodes(session_id: str = PathParam(..., max_length=64, pattern=_ID)) -> list[dict]:
        return co.session_episodes(session_id)

    @r.get("/api/export.csv", response_class=CSVResponse)
    def export(session: str | None = Query(None, max_length=64, pattern=_ID),
               participant: str | None = Query(None, max_length=64, pattern=_ID),
               study: str | None = Query(None, max_length=64, pattern=_ID),
               steps: bool = False, requests: bool = False) -> CSVResponse:
        """Per-episode (or, with ``steps``, per-step; with ``requests``, per-help-request)
        CSV of a session, a participant or a study."""
        return csv_response(co.export(session, participant, study, steps, requests), "askhelp-export.csv")

    @r.get("/api/studies/{name}/report", response_class=HTMLResponse,
           responses=ERRORS(404, 409, e404="no session of this study is recorded",
                            e409="the recording cannot be read for a report"))
    def study_report(name: str = PathParam(..., max_length=64, pattern=_ID)) -> HTMLResponse:
        """The study's report, the page ``askhelp study report`` writes as report.html, made
        from the recording as it is now: a study in progress gets one on what exists."""
        with statuses((StudyNotRecorded, 404), (ReportError, 409)):
            return HTMLResponse(co.report(name))


def _replays(r: APIRouter, co: Coordinator) -> None:
    """A recorded episode replayed: its summary, its map and its frames."""

    @r.get("/api/replay/{session_id}/{index}", response_model=dict[str, Any],
           responses=ERRORS(404, e404="no such recorded episode"))
    def replay(session_id: str = PathParam(..., max_length=64, pattern=_ID),
               index: int = PathParam(..., ge=0, le=100000),
               attempt: int | None = Query(None, ge=1, le=1000)) -> dict:
        with statuses(NOT_RECORDED):
            return co.replay(session_id, index, attempt)

    @r.get("/api/replay/{session_id}/{index}/map.png", response_class=PNGResponse,
           responses=ERRORS(404, e404="no such recorded episode"))
    def replay_map_png(session_id: str = PathParam(..., max_length=64, pattern=_ID),
                       index: int = PathParam(..., ge=0, le=100000),
                       attempt: int | None = Query(None, ge=1, le=1000)) -> PNGResponse:
        with statuses(NOT_RECORDED):
            return _png(co.replay_map(session_id, index, attempt))

    @r.get("/api/replay/{session_id}/{index}/frame/{k}.jpg", response_class=JPEGResponse,
           responses=ERRORS(404, e404="no such recorded episode or frame"))
    def replay_frame(session_id: str = PathParam(..., max_length=64, pattern=_ID),
                     index: int = PathParam(..., ge=0, le=100000), k: int = PathParam(..., ge=0, le=100000),
                     attempt: int | None = Query(None, ge=1, le=1000)) -> JPEGResponse:
        with statuses(NOT_RECORDED):
            return _jpeg(co.replay_frame(session_id, index, attempt, k))
