"""The help people gave in the console, as interventions (``askhelp interventions export``).

A recording keeps poses and actions, not frames, and not what the agent proposed. Both
come back by replaying: each ended episode is played again from its seed with the
recorded actions in a fresh simulator (which is deterministic; every position must come
out equal to the recorded one, or the episode is refused), while the session's agent,
reset with the same seed, proposes at every step as it did live. The frames are the
policy camera's, the labels the operator's actions on the steps they drove.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path

from app.console.recording.replay import ReplayError, load_replay
from app.console.recording.store import SessionStore
from app.episode.interventions import START_ACTION, InterventionWriter, StepLog
from app.roles.agents import build_agent
from app.roles.protocols import StepContext
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv

log = logging.getLogger(__name__)


@dataclass
class ExportReport:
    episodes: int = 0
    helped_episodes: int = 0
    interventions: int = 0
    refused: list[str] = field(default_factory=list)
    """Episodes that could not be replayed exactly, with why."""


def export_interventions(db: str | Path, out: str | Path, session_id: str | None = None,
                         config: SimConfig | None = None) -> ExportReport:
    """Every ended episode of the recording (or of one session) with a helped step, into
    the interventions folder ``out``."""
    cfg = config or SimConfig()
    store = SessionStore.open_readonly(db)
    report = ExportReport()
    agents: dict[str, object] = {}
    try:
        rows = store.episodes(session_id=session_id)
        with InterventionWriter(Path(out), source_db=str(db)) as writer:
            for row in rows:
                sid, index, attempt = row["session_id"], int(row["episode_index"]), int(row["attempt"])
                where = f"session {sid} episode {index} attempt {attempt}"
                report.episodes += 1
                try:
                    replay = load_replay(store, sid, index, attempt, cfg)
                except ReplayError as exc:
                    report.refused.append(f"{where}: {exc}")
                    continue
                if not replay.matches:
                    report.refused.append(f"{where}: the replay does not retrace the recorded positions")
                    continue
                if not any(s["actor"] == "human" for s in replay.steps):
                    continue
                spec = store.session(sid)["agent"] or "nav"
                if spec not in agents:
                    agents[spec] = build_agent(spec, cfg)
                helped = _relive(replay, agents[spec], cfg)
                helped.origin, helped.episode_index = sid, index
                helped.success = bool(row.get("success") in (True, "True", 1, "1"))
                writer.add(helped)
                report.helped_episodes += 1
                report.interventions += int(helped.helped.sum())
    finally:
        store.close()
    for why in report.refused:
        log.warning("not exported: %s", why)
    return report


def _relive(replay, agent, cfg: SimConfig):
    """Play the recorded actions again with the agent proposing at every step."""
    ep = replay.episode
    env = PointNavEnv([ep], cfg)
    try:
        obs, _ = env.reset(seed=replay.seed, options={"episode": ep})
        agent.reset(ep, replay.seed)
        steps = StepLog()
        prev = START_ACTION
        for k, s in enumerate(replay.steps):
            ctx = StepContext(ep, cfg, k, env.sim.position, env.sim.heading)
            proposal = agent.propose(obs, ctx)
            action = Action.parse(s["action"])
            human = s["actor"] == "human"
            steps.add(obs, prev, int(proposal.action), bool(s["help_requested"]), int(action) if human else None)
            obs, *_ = env.step(int(action))
            agent.observe(action, by_helper=human)
            prev = int(action)
    finally:
        env.close()
    out = steps.episode(source="session", origin=replay.session_id, episode_id=ep.episode_id, seed=replay.seed)
    assert out is not None  # the caller checked that a step was helped
    return out
