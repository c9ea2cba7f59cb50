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
from app.sensing.occupancy import OccupancyMap
from app.sim.config import Action, SimConfig

MARGIN_M = 3.0
"""Unknown space kept around what the map knows, so the plan can run past its edge."""
COMFORT_MARGIN_M = 0.15
"""The expert's cost field slows near walls out to this beyond the agent's radius
(app.scenarios.navgrid.NavGrid.cost_field's default)."""


class MapGrid(NavGrid):
    """A navigation grid made from the robot's own map instead of a scene: clearance is
    the distance to the nearest sensed wall (unknown counts as free). Its metric frame is
    the map's start frame shifted by ``origin``, so the expert's greedy rule runs on it
    unchanged."""

    def __init__(self, occupancy: OccupancyMap, agent_radius: float, extra: list[tuple[float, float]]) -> None:
        res = occupancy.resolution
        extra_cells = [occupancy.cell(*p) for p in extra]
        bounds = occupancy.bounds or (*extra_cells[0], *extra_cells[0])
        pad = int(math.ceil(MARGIN_M / res))
        i0 = min([bounds[0]] + [c[0] for c in extra_cells]) - pad
        j0 = min([bounds[1]] + [c[1] for c in extra_cells]) - pad
        self.nx = max([bounds[2]] + [c[0] for c in extra_cells]) + pad - i0 + 1
        self.ny = max([bounds[3]] + [c[1] for c in extra_cells]) + pad - j0 + 1
        self.cell0 = (i0, j0)
        self.origin = (i0 * res, j0 * res)
        walls = np.zeros((self.ny, self.nx), dtype=bool)
        if occupancy.wall_log:
            ij = np.array(occupancy.wall_log, dtype=np.int64)
            walls[ij[:, 1] - j0, ij[:, 0] - i0] = True
        # A wall cell is a block of the cell's size: its surface lies half a cell from its centre.
        clearance = (distance_transform_edt(~walls) - 0.5) * res if walls.any() else np.full(walls.shape, 1e3)
        self.agent_radius = agent_radius
        self.resolution = res
        self.clearance = clearance
        self.solid = walls
        self.navigable = clearance >= agent_radius

    def add_walls(self, cells: list[tuple[int, int]]) -> None:
        """Walls sensed after the grid was made, into its clearance (the distance transform's
        minimum over walls, updated where a new wall is nearer) and navigability."""
        res = self.resolution
        r = int(math.ceil(self.agent_radius / res)) + 1
        for ci, cj in cells:
            i, j = ci - self.cell0[0], cj - self.cell0[1]
            if not (0 <= i < self.nx and 0 <= j < self.ny):
                continue
            i0, i1, j0, j1 = max(i - r, 0), min(i + r + 1, self.nx), max(j - r, 0), min(j + r + 1, self.ny)
            di = np.arange(i0, i1) - i
            dj = np.arange(j0, j1) - j
            near = (np.hypot(di[None, :], dj[:, None]) - 0.5) * res
            block = self.clearance[j0:j1, i0:i1]
            np.minimum(block, near, out=block)
            self.solid[j, i] = True
            self.navigable[j0:j1, i0:i1] = block >= self.agent_radius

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
        self._plan: Plan | None = None

    def reset(self, episode: Episode, seed: int) -> None:
        self.mapper = Mapper(self.config.hfov_deg)
        self._handovers = 0
        self._looking = 0
        self._last_step = -2
        self._plan = None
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
        """The expert's greedy action on a grid made from the map: the plan made when it
        was last needed, or a new one when what has been sensed since says it is stale."""
        if self.map.goal is None:
            raise RuntimeError("observe() before act(): the explorer has not sensed the goal yet")
        x, y, heading = self.mapper.pose
        if self._plan is None or self._plan.stale(self.map, (x, y)):
            self._plan = Plan(self.map, self.config, (x, y))
        return self._plan.expert.act(self._plan.grid.local(x, y), heading)


class Plan:
    """A route on the map as it stood, kept while it stays the route the map would give.

    Why: planning (a clearance transform and a fast-marching field over the whole map)
    costs about 10 ms, and a new wall is sensed at almost every step, but most of them lie
    away from the route. Walls only ever appear (a wall stays a wall, and unknown space was
    already taken as free), so travel costs only grow: while no new wall brings a cell of
    the route nearer a wall than it was, where nearness slows the expert (within the
    agent's radius and the comfort margin), the kept route costs what it did and is still
    the cheapest; the walls beside it enter the grid's clearance at once
    (:meth:`MapGrid.add_walls`), so the greedy rule never steps into one. The goal moving
    (as placed from the goal vector), the robot leaving the route (a slip) or nearing the
    grid's edge also makes a new plan, as does a plan that found no route.
    """

    def __init__(self, occupancy: OccupancyMap, config: SimConfig, robot: tuple[float, float]) -> None:
        self.grid = MapGrid(occupancy, config.agent_radius_m, [robot, occupancy.goal])
        self.expert = ShortestPathExpert(self.grid, self.grid.local(*occupancy.goal), config)
        self.goal = occupancy.goal
        self.walls_seen = len(occupancy.wall_log)
        self.reach = config.agent_radius_m + COMFORT_MARGIN_M
        self.route = self._route(robot)

    def _route(self, robot: tuple[float, float]) -> np.ndarray | None:
        """The route's cells (metric centres in the map's start frame): steepest descent
        on the field from the robot's cell to the goal's disc; None when there is none."""
        values, res = self.expert.cost.values, self.grid.resolution
        lx, ly = self.grid.local(*robot)
        i, j = int(lx // res), int(ly // res)
        ny, nx = values.shape
        if not (0 <= i < nx and 0 <= j < ny) or not np.isfinite(values[j, i]):
            return None
        path = [(i, j)]
        for _ in range(nx * ny):
            if values[j, i] <= 0.0:
                break
            lo_j, lo_i = max(j - 1, 0), max(i - 1, 0)
            window = values[lo_j:j + 2, lo_i:i + 2]
            k = int(np.argmin(window))
            nj, ni = lo_j + k // window.shape[1], lo_i + k % window.shape[1]
            if not values[nj, ni] < values[j, i]:
                break
            i, j = ni, nj
            path.append((i, j))
        ij = np.array(path, dtype=np.int64)
        self.route_clearance = self.grid.clearance[ij[:, 1], ij[:, 0]].copy()
        return (ij + 0.5) * res + np.array(self.grid.origin)

    def stale(self, occupancy: OccupancyMap, robot: tuple[float, float]) -> bool:
        if self.route is None or math.dist(occupancy.goal, self.goal) > occupancy.resolution / 2:
            return True  # the goal as placed from the goal vector has moved
        lx, ly = self.grid.local(*robot)
        edge = min(lx, ly, self.grid.nx * self.grid.resolution - lx, self.grid.ny * self.grid.resolution - ly)
        if edge < MARGIN_M / 2:
            return True
        if np.hypot(self.route[:, 0] - robot[0], self.route[:, 1] - robot[1]).min() > self.reach:
            return True  # off the route (a slip): its own way to the goal may pass the new walls
        new = occupancy.wall_log[self.walls_seen:]
        if new:
            w = (np.array(new, dtype=np.float64) + 0.5) * occupancy.resolution
            d = np.hypot(w[:, None, 0] - self.route[None, :, 0], w[:, None, 1] - self.route[None, :, 1])
            d -= 0.5 * occupancy.resolution  # to the wall cell's surface, as MapGrid measures clearance
            if ((d < self.route_clearance[None, :]) & (d < self.reach)).any():
                return True  # a route cell is now nearer a wall where nearness slows or blocks
            self.grid.add_walls(new)
            self.walls_seen = len(occupancy.wall_log)
        return False


def look_presses(settle_s: float, model: OperatorModel = OPERATOR) -> int:
    """Turning presses that fill a settle-in of ``settle_s`` beyond the handover's T_switch."""
    return max(0, round((settle_s - model.t_switch_s) / model.t_action_s))
