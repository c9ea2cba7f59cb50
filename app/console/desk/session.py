"""Making a console session: the plan a robot plays, and the robot that plays it.

A session is one robot's recorded run through a plan: a plain one over a scenario, a
participant's under a study protocol, or one rebuilt from its recording to resume it
after a crash. The robot (:mod:`app.console.robot.robot`) plays it; the operator desk
(:mod:`app.console.desk.desk`) puts the operator's input to it.
"""

from __future__ import annotations

import json
import logging
import uuid
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from app.console.questionnaires.desk import QuestionnaireDesk
from app.console.questionnaires.records import QuestionnaireRecords
from app.console.recording.store import SessionStore
from app.console.robot import priority as robot_priority
from app.console.robot.robot import Robot, RobotSettings
from app.console.robot.session_state import SessionNotRunning
from app.console.settings import ConsoleOptions, robot_place
from app.fleets.dealing import deal
from app.roles.success_targets import keeps_target, with_target
from app.roles.takeover import TakeoverConfig
from app.scenarios.bundled import pooled_episodes, scenarios_root, split_path
from app.scenarios.loader import Episode
from app.scenarios.sampling import select_episodes
from app.studies.aids import OperatorAids
from app.studies.protocol import PlanItem, StudyError, load_protocol
from app.studies.questionnaires import Schedule
from policies.defaults import CONSOLE_TAKEOVER, nav_for_gate, with_default_gate

log = logging.getLogger("app.console")

DEFAULT_SCENARIO = "transfer/stata-fixed.yaml"  # the paper puts its human on the Stata Center episodes

ConsoleSession = Robot
"""A console session is one robot's run through its plan; the name stays for callers
that knew the session before the console ran robots."""


def plain_plan(episodes: Sequence[Episode], n: int | None, seed: int, agent: str, gate: str,
               takeover: str = "per-step") -> list[PlanItem]:
    """A session without a protocol: ``n`` episodes drawn with ``seed``, one condition."""
    TakeoverConfig.parse(takeover)  # a bad spec fails here, before the session starts
    return [PlanItem(ep, s, agent, gate, takeover=takeover)
            for ep, s in select_episodes(list(episodes), n or len(episodes), seed)]


def resume_robot(store: SessionStore, session_id: str, **kwargs) -> Robot:
    """The robot that continues the recorded, unfinished session ``session_id``, its
    plan rebuilt from the recording."""
    row = store.session(session_id)
    if row is None:
        raise SessionNotRunning(f"no session {session_id!r} in {store.path}")
    if row["status"] == "finished":
        raise SessionNotRunning(f"session {session_id} is already finished")
    by_id = {e.episode_id: e for e in pooled_episodes(row["scenario"])}
    specs = json.loads(row["plan_json"])
    missing = sorted({s["episode_id"] for s in specs} - set(by_id))
    if missing:
        raise SessionNotRunning(f"session {session_id}: episodes not in {row['scenario']}: {', '.join(missing)}")
    # A plan recorded before the operator aids existed was begun without any: it goes on so.
    plan = [PlanItem(by_id[s["episode_id"]], int(s["seed"]), s["agent"], s["gate"], s["condition"], s["block"],
                     s.get("takeover", "per-step"),
                     OperatorAids.from_record(s["operator_aids"]) if "operator_aids" in s else OperatorAids.none())
            for s in specs]
    return Robot(plan, store, scenario=row["scenario"], session_id=session_id, participant=row["participant"],
                 protocol=row["protocol"], resume=True, number=int(row.get("robot") or 1), fleet=row.get("fleet") or "",
                 operators=recorded_operators(row), **kwargs)


def recorded_operators(row: dict) -> tuple[str, ...]:
    """The operators a recorded session was fixed to (none before format 7)."""
    return tuple(n for n in (row.get("operators") or "").split(",") if n)


@dataclass(frozen=True)
class Fleet:
    """The robots a console serves, and how their help queue is ordered."""

    robots: list[Robot]
    queue_order: str = "oldest"
    operators: tuple[str, ...] = ()
    """The only operators who may drive it (a protocol's); empty: anyone."""


def resume_fleet(store: SessionStore, session_id: str, **kwargs) -> list[Robot]:
    """The robots that continue ``session_id``'s fleet: every one of its sessions that is
    not finished (a robot that finished its share stays done), each as :func:`resume_robot`."""
    if store.session(session_id) is None:
        raise SessionNotRunning(f"no session {session_id!r} in {store.path}")
    rows = store.fleet_sessions(session_id)
    unfinished = [row["session_id"] for row in rows if row["status"] != "finished"]
    if not unfinished:
        raise SessionNotRunning(f"session {session_id} is already finished")
    questions = recorded_questions(store, rows)
    made: list[Robot] = []
    try:
        for sid in unfinished:
            made.append(resume_robot(store, sid, questions=questions, **kwargs))
    except Exception:
        for robot in made:
            robot.close()
        raise
    return made


def recorded_questions(store: SessionStore, rows: Sequence[dict]) -> QuestionnaireDesk | None:
    """The questionnaire desk of a recorded fleet (``rows``: its sessions), with what its
    participant has answered already; None when the sessions ask nothing."""
    text = next((r.get("questionnaires") for r in rows if r.get("questionnaires")), "")
    if not text:
        return None
    first = rows[0]
    return QuestionnaireDesk(Schedule.from_json(text), QuestionnaireRecords(store),
                             first.get("fleet") or first["session_id"], first.get("participant") or "",
                             first.get("protocol") or "")


def new_fleet(opts: ConsoleOptions, store: SessionStore) -> Fleet:
    """The robots the options ask for, each with its own session: a fleet resumed from the
    recording, a participant's under a study protocol (as many robots as it names), or
    a plain run over a scenario (``--robots``, default 1). A plan is dealt out among
    the robots round-robin (:func:`app.fleets.dealing.deal`)."""
    settings = RobotSettings(step_rate_hz=opts.step_rate_hz)
    if opts.resume:
        sid = store.latest_unfinished() if opts.resume == "latest" else opts.resume
        if sid is None:
            raise SessionNotRunning(f"{store.path}: no unfinished session to resume")
        rows = [r for r in store.fleet_sessions(sid) if r["status"] != "finished"] if store.session(sid) else []
        robots = resume_fleet(store, sid, settings=settings,
                              place=robot_place(opts.robot_processes, max(1, len(rows)), opts.ray is not None))
        _retarget(robots, opts.target)
        return Fleet(robots, opts.queue or "oldest", robots[0].operators)
    fleet = uuid.uuid4().hex[:12]
    if opts.protocol:
        if not opts.participant:
            raise StudyError("--protocol needs --participant")
        proto = load_protocol(opts.protocol)
        plan, robots, queue = proto.plan(opts.participant), proto.model.robots, proto.model.queue
        operators = tuple(proto.model.operators)
        schedule = proto.schedule(opts.participant)
        questions = QuestionnaireDesk(schedule, QuestionnaireRecords(store), fleet, opts.participant,
                                      proto.name) if schedule else None
        kwargs = {"scenario": str(proto.scenario_path), "participant": opts.participant, "protocol": proto.name,
                  "questions": questions, "operators": operators}
    else:
        path = opts.scenario or (split_path(opts.split) if opts.split else scenarios_root() / DEFAULT_SCENARIO)
        if opts.gate and opts.gate != "default":  # another gate: per-step help unless told otherwise
            # (an adaptive gate moves a gate read with the console's takeovers: it keeps them)
            adaptive = keeps_target(opts.gate)
            agent, gate = opts.agent or nav_for_gate(opts.gate), opts.gate
            takeover = CONSOLE_TAKEOVER if adaptive else "per-step"
        else:  # the default gate drives with the nav policy it was fitted to
            agent, gate, takeover = with_default_gate(opts.agent, None)
            gate = "default" if opts.target is not None else gate
        if opts.target is not None:  # the default (or adaptive) gate keeping the target online
            gate = with_target(gate, opts.target)
        plan = plain_plan(pooled_episodes(path), opts.episodes, opts.seed, agent, gate, opts.takeover or takeover)
        robots, queue, operators = opts.robots or 1, opts.queue or "oldest", ()
        kwargs = {"scenario": str(Path(path).resolve()), "participant": opts.participant or ""}
    shares = deal(plan, robots)
    place = robot_place(opts.robot_processes, len(shares), opts.ray is not None)
    if place == "process" and len(shares) > 1:
        log.info(robot_priority.explain())
    made: list[Robot] = []
    try:
        for k, share in enumerate(shares):
            made.append(Robot(share, store, settings=settings, number=k + 1, fleet=fleet, place=place, **kwargs))
        if opts.protocol:
            _retarget(made, opts.target)
    except Exception:
        for robot in made:
            robot.close()
        raise
    return Fleet(made, queue, operators)


def _retarget(robots: Sequence[Robot], target: float | None) -> None:
    """``--target`` over a protocol's or a resumed session's own: every robot from its next episode on."""
    if target is not None:
        for robot in robots:
            robot.set_target(target)
