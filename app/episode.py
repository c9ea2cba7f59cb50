"""The step loop of one semi-autonomous episode, and its record.

Each step: the agent proposes, the gate decides whether to ask for help, then
either the agent's action or the helper's is executed. :class:`EpisodeRun` exposes
that loop one decision at a time, so the headless runner (helper = expert, called
inline) and the console (helper = a person, whose action arrives later over HTTP)
drive the very same code.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from app import metrics
from app.policy_api import Agent, Helper, HelpGate, Observation, Proposal, StepContext
from app.records import EpisodeRecord, StepRecord
from app.scenarios.loader import Episode
from app.sim.config import Action
from app.sim.env import PointNavEnv


@dataclass(frozen=True)
class Decision:
    proposal: Proposal
    help_requested: bool


class EpisodeRun:
    """One episode in progress. Call :meth:`decide`, then :meth:`execute`, until :attr:`done`."""

    def __init__(self, env: PointNavEnv, episode: Episode, seed: int, agent: Agent, gate: HelpGate,
                 helper_name: str = "expert") -> None:
        self.env, self.episode, self.seed = env, episode, seed
        self.agent, self.gate = agent, gate
        self.observation: Observation
        self.observation, self.info = env.reset(seed=seed, options={"episode": episode})
        agent.reset(episode, seed)
        gate.reset(episode, seed)
        st = env.state
        assert st is not None
        self.record = EpisodeRecord(
            episode_id=episode.episode_id, scenario=episode.scenario, split=episode.split, seed=seed,
            agent=agent.name, gate=gate.name, helper=helper_name, geodesic_distance=st.geodesic_start,
            start_x=episode.start[0], start_y=episode.start[1], goal_x=episode.goal[0], goal_y=episode.goal[1],
        )
        self._pending: Decision | None = None
        self._previous_asked = False
        self.done = False

    def context(self) -> StepContext:
        return StepContext(self.episode, self.env.config, self.record.steps, self.env.sim.position, self.env.sim.heading)

    def decide(self) -> Decision:
        """The agent's proposal and the gate's verdict for the current step (idempotent
        until :meth:`execute`, so a console can show it while waiting for a person)."""
        if self.done:
            raise RuntimeError("episode is over")
        if self._pending is None:
            ctx = self.context()
            proposal = self.agent.propose(self.observation, ctx)
            asked = bool(self.gate.ask(self.observation, proposal, ctx))
            self._pending = Decision(proposal, asked)
        return self._pending

    def execute(self, action: Action | None = None) -> StepRecord:
        """Run the step: the agent's proposal, or ``action`` from the helper when help
        was requested. Supplying an action when help was not requested is an error, so
        a person's input outside help mode can never move the robot."""
        decision = self.decide()
        if decision.help_requested:
            if action is None:
                raise ValueError("help was requested: the helper's action is required")
            taken, actor = Action(action), "human"
        else:
            if action is not None:
                raise ValueError("help was not requested: the agent acts this step")
            taken, actor = decision.proposal.action, "agent"
        self._pending = None
        obs, reward, terminated, truncated, info = self.env.step(int(taken))
        self.agent.observe(taken, by_helper=actor == "human")
        rec = self.record
        rec.steps += 1
        rec.human_steps += actor == "human"
        rec.agent_steps += actor == "agent"
        rec.help_requests += decision.help_requested and not self._previous_asked
        self._previous_asked = decision.help_requested
        x, y = info["position"]
        srec = StepRecord(rec.steps, x, y, info["heading"], taken.name.lower(), actor, decision.help_requested,
                          bool(info["collided"]), float(info["distance_to_goal"]), reward)
        rec.trajectory.append(srec)
        self.observation, self.info = obs, info
        if terminated or truncated:
            self._finish()
        return srec

    def _finish(self) -> None:
        st = self.env.state
        assert st is not None
        rec = self.record
        rec.success = st.success
        rec.called_stop = st.called_stop
        rec.path_length = st.path_length
        rec.collisions = st.collisions
        x, y = self.env.sim.position
        rec.final_distance = math.hypot(self.episode.goal[0] - x, self.episode.goal[1] - y)
        rec.spl = metrics.spl(rec.success, rec.geodesic_distance, rec.path_length)
        rec.interaction_rate = metrics.interaction_rate(rec.human_steps, rec.steps)
        self.done = True


def run_episode(env: PointNavEnv, episode: Episode, seed: int, agent: Agent, gate: HelpGate,
                helper: Helper, keep_trajectory: bool = False) -> EpisodeRecord:
    """Play one episode to the end with an inline helper.

    Given the same episode, seed and policies the result is the same: every source of
    randomness is seeded from ``seed`` at reset.
    """
    helper.reset(episode, seed)
    run = EpisodeRun(env, episode, seed, agent, gate, helper_name=helper.name)
    while not run.done:
        decision = run.decide()
        run.execute(helper.act(run.observation, run.context()) if decision.help_requested else None)
    if not keep_trajectory:
        run.record.trajectory = []
    return run.record
