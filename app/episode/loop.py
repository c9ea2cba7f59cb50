"""The step loop of one semi-autonomous episode, and its record.

Each step: the agent proposes, the gate decides whether to ask for help, then
either the agent's action or the helper's is executed. :class:`EpisodeRun` exposes
that loop one decision at a time, so the headless runner (helper = expert, called
inline, many episodes in lockstep: :mod:`app.episode.lockstep`), the console (helper = a person, whose action arrives later over HTTP) and
the gate's PPO rollouts drive the very same code.

With sustained takeovers (:mod:`app.roles.takeover`) a request opens a takeover in which the
helper acts every step until the helper or the gate hands control back; the agent
still proposes every step (its memory follows what happened, and the release rule
compares its proposals with the helper's actions).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from app.episode.records import EpisodeRecord, StepRecord
from app.measures import metrics
from app.roles.protocols import Agent, HelpGate, Observation, Proposal, StepContext
from app.roles.recent_progress import RecentProgress
from app.roles.takeover import Takeover, TakeoverConfig
from app.scenarios.loader import Episode
from app.sim.config import Action
from app.sim.env import PointNavEnv


@dataclass(frozen=True)
class Decision:
    proposal: Proposal
    help_requested: bool


def gate_reading(gate: object) -> tuple[float | None, float | None]:
    """The gate's certainty c_t and P(ask) in its last decision, where it has them (a
    learned gate does; a heuristic does not): what an allocation ranks robots by."""
    out = []
    for name in ("last_certainty", "last_p_ask"):
        v = getattr(gate, name, None)
        out.append(float(v) if v is not None and math.isfinite(v) else None)
    return out[0], out[1]


RECORD_FIELDS = ("steps", "human_steps", "success", "threshold", "target")
"""The record's fields an episode's :class:`RunProgress` carries while it plays."""


@dataclass(frozen=True)
class RunProgress:
    """What a console reads of an episode while it plays, in one declaration: a robot
    playing in this process reads it off the :class:`EpisodeRun`, one in a worker process
    or a Ray actor is sent it after every call (app.console.robot.process_world), so a new
    field is added here and nowhere else."""

    steps: int
    human_steps: int
    success: bool
    threshold: float | None
    target: float | None
    done: bool
    pointgoal: tuple[float, float]
    """The goal's distance and bearing from the robot's GPS + compass."""
    takeover: tuple[int, bool] | None
    """The open takeover's steps so far and whether the helper may hand back now; None if none is open."""
    last_released_by: str | None
    certainty: float | None
    risk: float | None
    """The gate's certainty c_t and P(ask) in its last decision (:func:`gate_reading`)."""

    @classmethod
    def of(cls, run: EpisodeRun) -> RunProgress:
        rec, take = run.record, run.open_takeover
        certainty, risk = gate_reading(run.gate)
        goal = run.observation["pointgoal_with_gps_compass"]
        return cls(**{name: getattr(rec, name) for name in RECORD_FIELDS}, done=run.done,
                   pointgoal=(float(goal[0]), float(goal[1])),
                   takeover=None if take is None else (take.steps, take.may_release(run.takeover_config)),
                   last_released_by=run.last_released_by, certainty=certainty, risk=risk)


class EpisodeRun:
    """One episode in progress. Call :meth:`decide`, then :meth:`execute`, until :attr:`done`."""

    def __init__(self, env: PointNavEnv, episode: Episode, seed: int, agent: Agent, gate: HelpGate,
                 helper_name: str = "expert", takeover: TakeoverConfig | None = None,
                 scripted_helper: bool = True) -> None:
        """``scripted_helper``: the helper's release rule applies (headless); a person
        hands back with :meth:`hand_back` instead."""
        self.env, self.episode, self.seed = env, episode, seed
        self.agent, self.gate = agent, gate
        self.takeover_config = takeover or TakeoverConfig()
        self.scripted_helper = scripted_helper
        self.observation: Observation
        self.observation, self.info = env.reset(seed=seed, options={"episode": episode})
        agent.reset(episode, seed)
        gate.reset(episode, seed)
        threshold = getattr(gate, "threshold_in_force", None)  # a gate that sets its threshold online
        st = env.state
        assert st is not None
        self.record = EpisodeRecord(
            episode_id=episode.episode_id, scenario=episode.scenario, split=episode.split, seed=seed,
            agent=agent.name, gate=gate.name, helper=helper_name, takeover=self.takeover_config.spec(),
            geodesic_distance=st.geodesic_start,
            start_x=episode.start[0], start_y=episode.start[1], goal_x=episode.goal[0], goal_y=episode.goal[1],
            threshold=None if threshold is None else float(threshold),
            target=None if threshold is None else float(getattr(gate, "target", math.nan)),
        )
        self._pending: Decision | None = None
        self._proposal: Proposal | None = None
        self._previous_asked = False
        self.recent = RecentProgress()
        self.recent.start(self.observation["pointgoal_with_gps_compass"])
        self.open_takeover: Takeover | None = None
        self.last_released_by: str | None = None
        """Who ended the most recent takeover (see :data:`app.roles.takeover.RELEASERS`)."""
        self.done = False

    def context(self) -> StepContext:
        take = self.open_takeover
        return StepContext(self.episode, self.env.config, self.record.steps, self.env.sim.position,
                           self.env.sim.heading, recent=self.recent, takeover_steps=take.steps if take else 0,
                           depth_camera=self.env.sim.render_depth)

    def propose(self) -> Proposal:
        """The agent's proposal for the current step (idempotent until :meth:`execute`).
        A batched player reads every slot's proposal first, so the gates of all slots can
        be prepared in one forward pass before any of them decides."""
        if self.done:
            raise RuntimeError("episode is over")
        if self._proposal is None:
            self._proposal = self.agent.propose(self.observation, self.context())
        return self._proposal

    def decide(self) -> Decision:
        """The agent's proposal and the gate's verdict for the current step (idempotent
        until :meth:`execute`, so a console can show it while waiting for a person)."""
        if self.done:
            raise RuntimeError("episode is over")
        if self._pending is None:
            ctx = self.context()
            proposal = self.propose()
            if not self.takeover_config.sustained:
                asked = bool(self.gate.ask(self.observation, proposal, ctx))
            elif self.open_takeover is not None:
                asked = not self._released(proposal, ctx)
            else:
                asked = bool(self.gate.ask(self.observation, proposal, ctx))
                if asked:
                    self.open_takeover = Takeover(opened_at=self.record.steps + 1)
            self._pending = Decision(proposal, asked)
        return self._pending

    def _released(self, proposal: Proposal, ctx: StepContext) -> bool:
        """Whether the open takeover ends before this step (the robot then drives it):
        the scripted helper's rule first, then the gate's release decision."""
        take = self.open_takeover
        assert take is not None
        cfg = self.takeover_config
        if self.scripted_helper and take.rule_releases(cfg):
            self._close_takeover("helper")
            return True
        release = getattr(self.gate, "release", None)
        if release is not None and take.may_release(cfg) and release(self.observation, proposal, ctx):
            self._close_takeover("gate")
            return True
        return False

    def _close_takeover(self, by: str) -> None:
        rec = self.record
        if by == "gate":
            rec.released_by_gate += 1
        elif by == "helper":
            rec.released_by_helper += 1
        else:
            rec.released_by_end += 1
        self.open_takeover = None
        self.last_released_by = by

    def hand_back(self) -> str | None:
        """The helper hands control back before the next step (the operator's key).
        Returns why it cannot, or None when it did: the robot drives the next step."""
        if self.done:
            return "the episode is over"
        take = self.open_takeover
        if take is None:
            return "no takeover is open: the robot is driving" if self.takeover_config.sustained else \
                "help is decided step by step here: there is no takeover to hand back"
        if not take.may_release(self.takeover_config):
            return f"a takeover lasts at least {self.takeover_config.min_steps} steps"
        self._close_takeover("helper")
        if self._pending is not None:  # keep the proposal: the agent must not propose twice
            self._pending = Decision(self._pending.proposal, False)
        return None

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
        self._pending = self._proposal = None
        if self.open_takeover is not None and actor == "human":
            self.open_takeover.record(int(taken), int(decision.proposal.action))
        obs, reward, terminated, truncated, info = self.env.step(int(taken))
        self.agent.observe(taken, by_helper=actor == "human")
        self.recent.update(obs["pointgoal_with_gps_compass"], taken)
        rec = self.record
        rec.steps += 1
        rec.human_steps += actor == "human"
        rec.agent_steps += actor == "agent"
        rec.help_requests += decision.help_requested and not self._previous_asked
        if not self.takeover_config.sustained and self._previous_asked and not decision.help_requested:
            self._close_takeover("gate")  # per step: the gate stopped asking
        self._previous_asked = decision.help_requested
        self._update_rates()
        x, y = info["position"]
        srec = StepRecord(rec.steps, x, y, info["heading"], taken.name.lower(), actor, decision.help_requested,
                          bool(info["collided"]), float(info["distance_to_goal"]), reward, *gate_reading(self.gate))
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
        if self.open_takeover is not None or (not self.takeover_config.sustained and self._previous_asked):
            self._close_takeover("end")
        self._update_rates()
        self.done = True
        ended = getattr(self.gate, "episode_ended", None)
        if ended is not None:  # a gate that learns from outcomes (an adaptive threshold) hears this one
            ended(rec.success)

    def _update_rates(self) -> None:
        """The per-episode rates, kept current after every step so that an episode ended
        early (skipped in the console) is recorded with them too."""
        rec = self.record
        rec.interaction_rate = metrics.interaction_rate(rec.human_steps, rec.steps)
        rec.mean_takeover_length = metrics.mean_takeover_length(rec.human_steps, rec.help_requests)
        rec.operator_seconds = metrics.operator_seconds(rec.help_requests, rec.human_steps)
