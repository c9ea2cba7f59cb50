"""A robot's world: its simulator, its policies and its camera, in the console's process.

The robot's loop (:mod:`app.console.robot.loop`) plays its episodes through these few
calls: show the next episode's start view, build a condition's policies, begin an
episode (an :class:`~app.episode.loop.EpisodeRun` it then steps), read the robot's pose,
and the camera's. :class:`LocalSim` answers them here; a fleet's robots answer them from
a process each (:class:`app.console.robot.process_world.ProcessSim`), with the same calls, so
the loop is one piece of code whichever it is.
"""

from __future__ import annotations

import logging

from app.console.drawing.camera import DisplayCamera
from app.console.drawing.frame import FrameSettings
from app.episode.loop import EpisodeRun
from app.episode.records import EpisodeRecord
from app.roles.agents import build_agent
from app.roles.gates import build_gate
from app.roles.protocols import Agent, HelpGate
from app.roles.takeover import TakeoverConfig
from app.scenarios.loader import Episode, ScenarioError
from app.sim.config import SimConfig
from app.sim.env import PointNavEnv
from app.studies.protocol import PlanItem

log = logging.getLogger("app.console.robot")


def steer(gate: HelpGate, item: PlanItem) -> None:
    """Tell a gate that calibrates itself online (an adaptive gate) what the robot's loop
    knows and it does not: a target set while the session runs, and, after a resume, the
    last recorded threshold and outcome to go on from. Other gates ignore both."""
    if item.target is not None and callable(getattr(gate, "retarget", None)):
        gate.retarget(item.target)  # type: ignore[attr-defined]
    if item.resume_from is not None and callable(getattr(gate, "resume_after", None)):
        gate.resume_after(*item.resume_from)  # type: ignore[attr-defined]


class LocalSim:
    """The robot's world in this process (a console of one robot, or ``--robot-processes off``)."""

    in_process = True

    def __init__(self, first: Episode, config: SimConfig, frame: FrameSettings) -> None:
        self.config = config
        self.env = PointNavEnv([first], config)
        self.camera = DisplayCamera(self.env, frame)
        self._policies: dict[tuple[str, str], tuple[Agent, HelpGate]] = {}

    def prepare(self, item: PlanItem) -> tuple[Agent, HelpGate]:
        """The item's agent and gate, built once per (agent, gate) and kept: loading a
        checkpoint takes a while, so the loop builds the next condition's ahead."""
        key = (item.agent, item.gate)
        if key not in self._policies:
            self._policies[key] = (build_agent(item.agent, self.config), build_gate(item.gate, self.config))
        return self._policies[key]

    def ready(self, item: PlanItem) -> bool:
        """Show ``item``'s start view with the grey "ready" border; False (logged) when
        its scene cannot be loaded (the loop reports it when it reaches the episode)."""
        try:
            self.env.reset(seed=item.seed, options={"episode": item.episode})
        except ScenarioError as exc:
            log.warning("no start view for %s: %s", item.episode.episode_id, exc)
            return False
        goal = self.env.pointgoal()
        self.camera.map_aid(item.aids.map)
        self.camera.show("ready", (float(goal[0]), float(goal[1])) if item.aids.bearing else None)
        return True

    def begin(self, item: PlanItem) -> EpisodeRun:
        """A new episode of ``item``, its start view not yet shown."""
        agent, gate = self.prepare(item)
        steer(gate, item)
        self.camera.forget()
        run = EpisodeRun(self.env, item.episode, item.seed, agent, gate, helper_name="human",
                         takeover=TakeoverConfig.parse(item.takeover), scripted_helper=False)
        self.camera.map_aid(item.aids.map)  # at the start pose: the episode's map begins here
        return run

    @staticmethod
    def record_of(run: EpisodeRun) -> EpisodeRecord:
        """The episode's record as it stands (to record an episode skipped before its end)."""
        return run.record

    def pose(self) -> tuple[float, float, float]:
        """The robot's position (metres) and heading (radians) now."""
        sim = self.env.sim
        return (*sim.position, sim.heading)

    def close(self) -> None:
        self.env.close()

