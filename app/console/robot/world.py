"""Where a robot's world runs: here, in a process of its own, or in a Ray actor.

The robot's loop makes the same calls on all three (:class:`~app.console.robot.local_world.LocalSim`'s);
this is the one place that picks which answers them.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from app.console.drawing.frame import FrameSettings
from app.console.robot.local_world import LocalSim
from app.console.robot.process_world import ProcessSim
from app.scenarios.loader import Episode
from app.sim.config import SimConfig
from app.studies.protocol import PlanItem

PLACES = ("here", "process", "ray")


def open_world(place: str, first: Episode, config: SimConfig, frame: FrameSettings, name: str,
               plan: Sequence[PlanItem], on_death: Callable[[str], None] | None = None) -> LocalSim | ProcessSim:
    """The world of a robot whose first episode is ``first``, at ``place`` (one of
    :data:`PLACES`); ``on_death`` hears why, if a remote one ends under the robot."""
    if place == "here":
        return LocalSim(first, config, frame)
    if place == "process":
        return ProcessSim(first, config, frame, name, on_death=on_death)
    if place == "ray":
        from app.console.robot.ray_world import RaySim

        return RaySim(first, config, frame, name, plan, on_death=on_death)
    raise ValueError(f"a robot's world runs at one of {', '.join(PLACES)}, not {place!r}")
