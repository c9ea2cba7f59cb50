"""Scripted participants, recorded headless: a study recording without a browser or a server.

Each scripted participant plays their protocol plan through the real step loop
(:class:`app.episode.loop.EpisodeRun`) with the shortest-path expert as their hands, and
every step is written to a real recording (:class:`app.console.recording.store.SessionStore`)
the way the console writes it: sessions with their plans, attempts, steps, and a
response time on the first action after each help request. Response times are drawn
from a log-normal distribution with a per-participant median, and each participant slips
(a random move instead of the expert's) with their own small probability, both seeded,
so participants differ the way people do and the recording is the same on every run. Where
the protocol asks questionnaires, each participant answers them when they are due, with
seeded answers that follow what they went through (more workload where they drove more);
each page is recorded as the console records it. A crash can be
staged: an attempt is begun, a few steps are recorded, and the attempt is marked
interrupted as ``--resume`` would mark it.

For tests and benchmarks; the console itself records through :mod:`app.console.robot.robot`.
"""

from __future__ import annotations

import uuid
from pathlib import Path

import numpy as np

from app.console.questionnaires.records import QuestionnaireRecords
from app.console.recording.store import SessionStore
from app.episode.loop import EpisodeRun
from app.roles.agents import build_agent
from app.roles.gates import build_gate
from app.roles.helpers import ExpertHelper
from app.roles.takeover import TakeoverConfig
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv
from app.studies.protocol import Protocol
from app.studies.questionnaires import Questionnaire

_MOVES = (Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT)


def record_participant(store: SessionStore, protocol: Protocol, participant: str, seed: int = 0,
                       episodes: int | None = None, crash_after_steps: int | None = None,
                       median_response_s: float | None = None, slip: float | None = None) -> str:
    """Play ``participant``'s plan (its first ``episodes`` items, or all) into ``store``;
    returns the session id. ``crash_after_steps``: the next item is begun and cut short
    after that many steps, as a killed console leaves it, then marked interrupted.
    ``slip``: the chance of a random move per operator action (default 0: the expert's
    action every time)."""
    plan = protocol.plan(participant)
    rng = np.random.default_rng([seed, sum(map(ord, participant))])
    median = median_response_s if median_response_s is not None else float(rng.uniform(0.6, 1.8))
    config = SimConfig()
    sid = uuid.uuid4().hex[:12]
    schedule = protocol.schedule(participant)
    store.start_session(sid, str(protocol.scenario_path), plan[0].agent, plan[0].gate, participant, protocol.name,
                        [it.spec() for it in plan], questionnaires=schedule.to_json() if schedule else "")
    records = QuestionnaireRecords(store)
    driven: dict[str, list[float]] = {}
    env = PointNavEnv([plan[0].episode], config)
    helper = ExpertHelper(config)
    policies: dict = {}
    n = len(plan) if episodes is None else min(episodes, len(plan))
    try:
        for index in range(n + (crash_after_steps is not None and n < len(plan))):
            item = plan[index]
            key = (item.agent, item.gate)
            if key not in policies:
                policies[key] = (build_agent(item.agent, config), build_gate(item.gate, config))
            agent, gate = policies[key]
            attempt = store.start_episode(sid, index, item.episode.episode_id, item.condition, item.block, item.aids)
            helper.reset(item.episode, item.seed)
            run = EpisodeRun(env, item.episode, item.seed, agent, gate, helper_name="human",
                             takeover=TakeoverConfig.parse(item.takeover))
            asked_before = False
            cut = index >= n
            while not run.done and not (cut and run.record.steps >= crash_after_steps):
                decision = run.decide()
                response = None
                if decision.help_requested and not asked_before:
                    response = float(median * rng.lognormal(0.0, 0.35))
                asked_before = decision.help_requested
                action = helper.act(run.observation, run.context()) if decision.help_requested else None
                if action is not None and slip and rng.random() < slip:
                    action = _MOVES[int(rng.integers(len(_MOVES)))]
                store.record_step(sid, index, attempt, run.execute(action), response)
            if not cut:
                store.finish_episode(sid, index, attempt, run.record)
                driven.setdefault(item.condition, []).append(run.record.human_steps / max(run.record.steps, 1))
                here = schedule.segment_of(item.block, item.condition)
                nxt = schedule.segment_of(plan[index + 1].block, plan[index + 1].condition) \
                    if index + 1 < len(plan) else len(schedule.segments)
                for due in schedule.due:
                    if here <= due.boundary < nxt:
                        share = float(np.mean(driven.get(due.condition, [0.0]))) if due.condition else None
                        records.record_page(sid, due, scripted_answers(due.questionnaire, rng, share), sid,
                                            participant, protocol.name)
        if crash_after_steps is not None and n < len(plan):
            store.mark_interrupted(sid)
        elif n == len(plan):
            store.end_session(sid, "finished")
    finally:
        env.close()
    return sid


def scripted_answers(q: Questionnaire, rng: np.random.Generator, driven: float | None) -> dict:
    """A scripted participant's answers: TLX ratings that rise with the share of steps
    they drove (``driven``; None after a block or the session), SUS ratings leaning
    positive, the first option of a choice and a short text; all seeded."""
    base = 25.0 + 50.0 * (driven if driven is not None else 0.3)
    out: dict = {}
    for item in q.items:
        if item.type == "rating":
            out[item.id] = int(np.clip(round((base + rng.normal(0, 10)) / 5) * 5, 0, 100))
        elif item.type == "likert":
            negative = item.id.startswith("sus") and int(item.id[3:]) % 2 == 0  # SUS's even items
            lean = 2 if negative else 4  # agree with the positive items, disagree with the negative ones
            out[item.id] = int(np.clip(lean + rng.integers(-1, 2), 1, item.scale))
        elif item.type == "choice":
            out[item.id] = (item.options or [""])[int(rng.integers(len(item.options or [""])))]
        else:
            out[item.id] = None if item.optional else "scripted"
    return out


def record_study(db: Path, protocol: Protocol, participants: list[str] | None = None, seed: int = 0,
                 max_slip: float = 0.0) -> Path:
    """Every listed participant (default: the protocol's) plays their whole plan, each
    slipping with a chance drawn between 0 and ``max_slip``."""
    store = SessionStore(db)
    rng = np.random.default_rng(seed)
    try:
        for p in participants if participants is not None else protocol.model.participants:
            record_participant(store, protocol, p, seed, slip=float(rng.uniform(0, max_slip)))
    finally:
        store.close()
    return db
