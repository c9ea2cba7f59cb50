"""The coordinator's routes: start a participant's session under a protocol, watch its
progress on a top-down map, end it, browse and replay recorded episodes, export CSVs.

Coordinators may see the map; operators may not, so none of this is on the operator's
page. Every route needs the driving token when the server is bound off loopback.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from pathlib import Path

import cv2
from fastapi import APIRouter, Depends, HTTPException, Query
from fastapi import Path as PathParam
from fastapi.responses import FileResponse, Response
from pydantic import BaseModel, ConfigDict, Field

from app.console.replay import FrameRenderer, Replay, ReplayError, load_replay, replay_map
from app.console.session import ConsoleSession, SessionNotRunning
from app.console.store import episodes_csv, steps_csv
from app.console.topdown import draw_map
from app.scenarios.bundled import scenarios_root
from app.studies.protocol import StudyError, load_protocol

STUDIES = scenarios_root() / "studies"
STATIC = Path(__file__).resolve().parents[2] / "static"
_ID = r"^[A-Za-z0-9_.-]+$"


class StartBody(BaseModel):
    model_config = ConfigDict(extra="forbid")
    protocol: str = Field(min_length=1, max_length=64, pattern=_ID,
                          description="a protocol's name: its file name in the studies folder, without .yaml")
    participant: str = Field(min_length=1, max_length=64, pattern=_ID)


def _png(img) -> Response:
    ok, buf = cv2.imencode(".png", img[:, :, ::-1])
    return Response(buf.tobytes(), media_type="image/png")


def protocol_files(folder: Path = STUDIES) -> dict[str, Path]:
    return {p.stem: p for p in sorted(folder.glob("*.yaml"))} if folder.is_dir() else {}


def create_coordinator_router(ctx, require_driver: Callable, make_session: Callable[[Path, str], ConsoleSession],
                              studies: Path = STUDIES) -> APIRouter:
    r = APIRouter(dependencies=[Depends(require_driver)], tags=["coordinator"])
    replays: dict[tuple[str, int, int | None], tuple[Replay, FrameRenderer]] = {}
    lock = threading.Lock()

    def replay_for(session_id: str, index: int, attempt: int | None) -> tuple[Replay, FrameRenderer]:
        key = (session_id, index, attempt)
        with lock:
            if key not in replays:
                try:
                    rep = load_replay(ctx.session.store, session_id, index, attempt)
                except ReplayError as exc:
                    raise HTTPException(status_code=404, detail=str(exc)) from None
                if len(replays) >= 4:  # a few simulators at most
                    _, (_, old) = replays.popitem()
                    old.close()
                replays[key] = (rep, FrameRenderer(rep))
            return replays[key]

    @r.get("/coordinator", include_in_schema=False)
    def page() -> FileResponse:
        return FileResponse(STATIC / "coordinator.html")

    @r.get("/api/coordinator/protocols")
    def protocols() -> list[dict]:
        out = []
        for name, path in protocol_files(studies).items():
            try:
                proto = load_protocol(path)
                m = proto.model
                out.append({"name": name, "participants": m.participants,
                            "conditions": [c.name for c in m.conditions], "episodes": len(proto.episodes),
                            "blocks": m.blocks})
            except StudyError as exc:
                out.append({"name": name, "error": str(exc)})
        return out

    @r.post("/api/coordinator/session", responses={409: {"description": "a session is still running"},
                                                  404: {"description": "no such protocol"},
                                                  422: {"description": "invalid protocol or participant"}})
    def start_session(body: StartBody) -> dict:
        path = protocol_files(studies).get(body.protocol)
        if path is None:
            raise HTTPException(status_code=404, detail=f"no protocol {body.protocol!r} in {studies.name}/")
        if ctx.session.status in ("running", "paused"):
            raise HTTPException(status_code=409, detail=f"session {ctx.session.session_id} is {ctx.session.status}: "
                                                        "end it first")
        try:
            session = make_session(path, body.participant)
        except (StudyError, SessionNotRunning) as exc:
            raise HTTPException(status_code=422, detail=str(exc)) from None
        ctx.replace_session(session)
        return session.state()

    @r.post("/api/coordinator/end")
    def end_session() -> dict:
        ctx.session.stop()
        return ctx.session.state()

    @r.get("/api/coordinator/progress")
    def progress() -> dict:
        s = ctx.session
        rows = s.store.episodes(s.session_id)
        done = [e for e in rows if e["status"] == "finished"]
        return {"state": s.state(), "finished": len(done), "successes": sum(bool(e.get("success")) for e in done),
                "success_rate": (sum(bool(e.get("success")) for e in done) / len(done)) if done else None,
                "episodes": [{k: e.get(k) for k in ("episode_index", "attempt", "episode_id", "condition", "block",
                                                     "status", "success", "spl", "steps", "human_steps",
                                                     "interaction_rate")}
                             for e in rows]}

    @r.get("/api/coordinator/map.png", response_class=Response)
    def live_map() -> Response:
        s = ctx.session
        item = s.current_item()
        if item is None:
            raise HTTPException(status_code=409, detail="no episode is being played")
        return _png(draw_map(item.episode, s.trajectory()))

    @r.get("/api/sessions")
    def sessions() -> list[dict]:
        return [{k: v for k, v in row.items() if k != "plan_json"} for row in ctx.session.store.sessions()]

    @r.get("/api/sessions/{session_id}/episodes")
    def session_episodes(session_id: str = PathParam(..., max_length=64, pattern=_ID)) -> list[dict]:
        return ctx.session.store.episodes(session_id)

    @r.get("/api/export.csv", response_class=Response)
    def export(session: str | None = Query(None, max_length=64, pattern=_ID),
               participant: str | None = Query(None, max_length=64, pattern=_ID),
               study: str | None = Query(None, max_length=64, pattern=_ID),
               steps: bool = False) -> Response:
        """Per-episode (or, with ``steps``, per-step) CSV of a session, a participant or a study."""
        store = ctx.session.store
        text = steps_csv(store.step_rows(session, participant, study)) if steps else \
            episodes_csv(store.episodes(session, participant, study))
        return Response(text, media_type="text/csv",
                        headers={"content-disposition": "attachment; filename=askhelp-export.csv"})

    @r.get("/api/replay/{session_id}/{index}")
    def replay(session_id: str = PathParam(..., max_length=64, pattern=_ID),
               index: int = PathParam(..., ge=0, le=100000),
               attempt: int | None = Query(None, ge=1, le=1000)) -> dict:
        rep, _ = replay_for(session_id, index, attempt)
        return rep.summary()

    @r.get("/api/replay/{session_id}/{index}/map.png", response_class=Response)
    def replay_map_png(session_id: str = PathParam(..., max_length=64, pattern=_ID),
                       index: int = PathParam(..., ge=0, le=100000),
                       attempt: int | None = Query(None, ge=1, le=1000)) -> Response:
        rep, _ = replay_for(session_id, index, attempt)
        return _png(replay_map(rep))

    @r.get("/api/replay/{session_id}/{index}/frame/{k}.jpg", response_class=Response)
    def replay_frame(session_id: str = PathParam(..., max_length=64, pattern=_ID),
                     index: int = PathParam(..., ge=0, le=100000), k: int = PathParam(..., ge=0, le=100000),
                     attempt: int | None = Query(None, ge=1, le=1000)) -> Response:
        rep, renderer = replay_for(session_id, index, attempt)
        if k > len(rep.steps):
            raise HTTPException(status_code=404, detail=f"frame {k} is outside 0..{len(rep.steps)}")
        with lock:
            img = renderer.frame(k)
        ok, buf = cv2.imencode(".jpg", img[:, :, ::-1], [cv2.IMWRITE_JPEG_QUALITY, 85])
        return Response(buf.tobytes(), media_type="image/jpeg")

    return r
