"""The explorer: a simulated helper held to what a person at the console knows.

Why: the shortest-path expert plans on the scene's true map, which no operator new to a
building has. The explorer sees only what the robot has sensed: every step (the robot's
and its own) it adds the robot's depth row, placed by GPS + compass odometry, to an
occupancy map (:mod:`app.sensing.occupancy`, the map the console draws as an aid). When
help is asked it plans on that map, walls as sensed and unknown cells taken as free until
a ray says otherwise (optimistic planning: the path bends as walls appear), and follows
the plan with the expert's greedy rule (:class:`app.expert.ShortestPathExpert`).

A person also needs time to take the picture in. The operator model already charges
each handover T_switch (3.1 s, app.measures.metrics: noticing the request, homing onto
the keys, reading the frame), within the 2-5 s drivers take to respond to a takeover
request. Regaining the picture of a scene takes longer, about 10 s (Merat, Jamson, Lai,
Daly and Carsten, "Transition to manual: driver behaviour when resuming control from a
highly automated vehicle", Transportation Research Part F 27, 2014). The explorer spends
the difference looking around: at its first handover in an episode it turns in place for
``round((settle_s - T_switch) / T_action)`` presses (13 at the defaults, 130 degrees at
10 degrees a turn) before its first driving press. At later handovers of the same
episode the console's map aid and the frame it has just seen keep it in the picture, so
it settles for ``resettle_s`` (by default T_switch: no extra look). Both are parameters
(``explorer:settle=S,resettle=S``) so a table can be read under other assumptions.

It never reads the scene file, the navigation grid or the robot's true pose beyond what
GPS + compass give: the pose it places rays with is the robot's offset from its start,
in the start's frame.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.ndimage import distance_transform_edt

from app.expert import ShortestPathExpert
from app.measures.metrics import OPERATOR, OperatorModel
from app.roles.protocols import Observation, StepContext
from app.roles.slips import Slips
from app.scenarios.loader import Episode
from app.scenarios.navgrid import NavGrid
from app.sensing.mapper import Mapper
from app.sensing.occupancy import WALL, OccupancyMap
from app.sim.config import Action, SimConfig

MARGIN_M = 3.0
"""Unknown space kept around what the map knows, so the plan can run past its edge."""


class MapGrid(NavGrid):
    """A navigation grid made from the robot's own map instead of a scene: clearance is
    the distance to the nearest sensed wall (unknown counts as free). Its metric frame is
    the map's start frame shifted by ``origin``, so the expert's greedy rule runs on it
    unchanged."""

    def __init__(self, occupancy: OccupancyMap, agent_radius: float, extra: list[tuple[float, float]]) -> None:
        res = occupancy.resolution
        cells = list(occupancy.cells) + [occupancy.cell(*p) for p in extra]
        pad = int(math.ceil(MARGIN_M / res))
        i0 = min(c[0] for c in cells) - pad
        j0 = min(c[1] for c in cells) - pad
        self.nx = max(c[0] for c in cells) + pad - i0 + 1
        self.ny = max(c[1] for c in cells) + pad - j0 + 1
        self.origin = (i0 * res, j0 * res)
        walls = np.zeros((self.ny, self.nx), dtype=bool)
        for (i, j), v in occupancy.cells.items():
            if v == WALL:
                walls[j - j0, i - i0] = True
        # A wall cell is a block of the cell's size: its surface lies half a cell from its centre.
        clearance = (distance_transform_edt(~walls) - 0.5) * res if walls.any() else np.full(walls.shape, 1e3)
        self.agent_radius = agent_radius
        self.resolution = res
        self.clearance = clearance
        self.solid = walls
        self.navigable = clearance >= agent_radius

    def local(self, x: float, y: float) -> tuple[float, float]:
        """A start-frame point in this grid's metric frame."""
        return (x - self.origin[0], y - self.origin[1])

    def is_navigable(self, x: float, y: float) -> bool:
        i, j = self.cell(x, y)
        return bool(self.navigable[i, j])


class ExplorerHelper:
    """Plans on the robot's own map; settles in before its first press; may slip."""

    def __init__(self, config: SimConfig, settle_s: float = 10.0, resettle_s: float | None = None,
                 wrong: float = 0.0, model: OperatorModel = OPERATOR) -> None:
        resettle_s = model.t_switch_s if resettle_s is None else resettle_s
        for what, v in (("settle", settle_s), ("resettle", resettle_s)):
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"the explorer's {what} time must be seconds >= 0, got {v}")
        self.config = config
        self.settle_s, self.resettle_s = settle_s, resettle_s
        self.first_look = look_presses(settle_s, model)
        self.later_look = look_presses(resettle_s, model)
        self.slips = Slips(wrong)
        parts = [f"settle={settle_s:g}"] if settle_s != 10.0 else []
        parts += [f"resettle={resettle_s:g}"] if resettle_s != model.t_switch_s else []
        parts += [f"wrong={wrong:g}"] if wrong else []
        self.name = "explorer" + (":" + ",".join(parts) if parts else "")
        self.mapper = Mapper(config.hfov_deg)
        self._handovers = 0
        self._looking = 0
        self._last_step = -2

    def reset(self, episode: Episode, seed: int) -> None:
        self.mapper = Mapper(self.config.hfov_deg)
        self._handovers = 0
        self._looking = 0
        self._last_step = -2
        self.slips.reset(seed)

    def observe(self, observation: Observation, ctx: StepContext) -> None:
        """One step's sensing, whoever drives: the console draws this map for the person."""
        if ctx.depth_camera is None:
            raise RuntimeError("the explorer needs the robot's depth camera (StepContext.depth_camera)")
        self.mapper.observe(ctx.position, ctx.heading, ctx.depth_camera, observation["pointgoal_with_gps_compass"])

    @property
    def map(self) -> OccupancyMap:
        return self.mapper.map

    def act(self, observation: Observation, ctx: StepContext) -> Action:
        if ctx.step != self._last_step + 1:  # not the step after its last press: a new handover, settle in
            self._looking = self.first_look if self._handovers == 0 else self.later_look
            self._handovers += 1
        self._last_step = ctx.step
        if self._looking > 0:
            self._looking -= 1
            return Action.TURN_LEFT
        return self.slips.apply(self.plan_action())

    def plan_action(self) -> Action:
        """The expert's greedy action on a grid made from the map as it stands now."""
        if self.map.goal is None:
            raise RuntimeError("observe() before act(): the explorer has not sensed the goal yet")
        x, y, heading = self.mapper.pose
        grid = MapGrid(self.map, self.config.agent_radius_m, [(x, y), self.map.goal])
        expert = ShortestPathExpert(grid, grid.local(*self.map.goal), self.config)
        return expert.act(grid.local(x, y), heading)


def look_presses(settle_s: float, model: OperatorModel = OPERATOR) -> int:
    """Turning presses that fill a settle-in of ``settle_s`` beyond the handover's T_switch."""
    return max(0, round((settle_s - model.t_switch_s) / model.t_action_s))
