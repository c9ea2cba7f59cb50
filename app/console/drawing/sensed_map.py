"""The operator's map: what the robot has sensed of the building, drawn beside the frame.

Why: a person new to a building sees only the egocentric frame, and after a few presses
no longer knows which corridor leads on. This map is the robot's own occupancy map
(:mod:`app.sensing.occupancy`, from its depth rays and odometry), never the scene's true
map, so the operator knows what the robot knows and no more. It is drawn centred on the
robot with the start's heading up (so it does not spin as the robot turns): free floor
light, walls dark, unknown grey, the frontier where the known ends, the trail, the goal
(pinned to the edge with its bearing when outside the window) and the robot's heading.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from app.sensing.occupancy import OccupancyMap

UNKNOWN_RGB = (120, 120, 124)
FREE_RGB = (236, 236, 230)
WALL_RGB = (30, 30, 34)
FRONTIER_RGB = (250, 170, 40)
TRAIL_RGB = (40, 110, 255)
GOAL_RGB = (30, 170, 70)
ROBOT_RGB = (230, 40, 40)


def panel_size(display_height: int) -> int:
    """The map's side beside a frame ``display_height`` tall: 0.45 of it, the legend under
    it, so frame, map and the page's side panel fit a 1280-pixel-wide screen side by side."""
    return display_height * 9 // 20


WINDOW_M = 12.0
"""The width of ground the panel shows: a room and the doors out of it, at a glance."""


def _window(centre: tuple[float, float], res: float, window_m: float) -> tuple[int, int, int]:
    """The first cell (x, y) of the window around ``centre`` and its width in cells."""
    n = max(8, int(round(window_m / res)))
    return math.floor((centre[0] - window_m / 2) / res), math.floor((centre[1] - window_m / 2) / res), n


def map_pixel(x: float, y: float, centre: tuple[float, float], res: float, size_px: int,
              window_m: float = WINDOW_M) -> tuple[int, int]:
    """Where a point of the map's frame falls on a panel drawn around ``centre`` (y up)."""
    i0, j0, n = _window(centre, res, window_m)
    scale = size_px / (n * res)
    return int(round((x - i0 * res) * scale)), int(round(size_px - (y - j0 * res) * scale))


def draw_sensed_map(occupancy: OccupancyMap, pose: tuple[float, float, float], size_px: int = 240,
                    window_m: float = WINDOW_M, robot: bool = True) -> np.ndarray:
    """RGB (size_px, size_px, 3) of a ``window_m``-wide square around ``pose`` (x, y,
    heading in the map's start frame). Pure: the same map and pose give the same image.
    ``robot`` False leaves the robot out (the console draws it at its newest pose)."""
    res = occupancy.resolution
    i0, j0, n = _window(pose[:2], res, window_m)
    grid = np.zeros((n + 2, n + 2), np.uint8)  # 0 unknown, 1 free, 2 wall, 3 frontier; a cell of margin
    if occupancy.cells:
        ij = np.array(list(occupancy.cells), np.int64) - (i0 - 1, j0 - 1)
        v = np.fromiter(occupancy.cells.values(), np.uint8, len(occupancy.cells))
        inside = (ij >= 0).all(axis=1) & (ij < n + 2).all(axis=1)
        grid[ij[inside, 1], ij[inside, 0]] = v[inside]
    known = grid > 0
    open_side = np.zeros_like(known)
    open_side[1:-1, 1:-1] = ~known[:-2, 1:-1] | ~known[2:, 1:-1] | ~known[1:-1, :-2] | ~known[1:-1, 2:]
    grid[(grid == 1) & open_side] = 3  # free beside unknown: the frontier (the margin decides the edge cells)
    grid = grid[1:-1, 1:-1]
    palette = np.array([UNKNOWN_RGB, FREE_RGB, WALL_RGB, FRONTIER_RGB], np.uint8)
    img = np.ascontiguousarray(palette[grid][::-1])  # row 0 at the top: y up
    img = cv2.resize(img, (size_px, size_px), interpolation=cv2.INTER_NEAREST)

    def px(x: float, y: float) -> tuple[int, int]:
        return map_pixel(x, y, pose[:2], res, size_px, window_m)

    trail = [px(x, y) for x, y in occupancy.trail]
    if len(trail) > 1:
        cv2.polylines(img, [np.array(trail, np.int32)], False, TRAIL_RGB, 2, cv2.LINE_AA)
    if occupancy.goal is not None:
        _draw_goal(img, px(*occupancy.goal), px(pose[0], pose[1]), size_px)
    if robot:
        draw_robot(img, pose, pose[:2], res, size_px, window_m)
    cv2.rectangle(img, (0, 0), (size_px - 1, size_px - 1), WALL_RGB, 1)
    return img


def draw_robot(img: np.ndarray, pose: tuple[float, float, float], centre: tuple[float, float], res: float,
               size_px: int, window_m: float = WINDOW_M) -> None:
    """The robot at ``pose`` as a red arrowhead on a panel drawn around ``centre``."""
    x, y = map_pixel(pose[0], pose[1], centre, res, size_px, window_m)
    r, heading = max(6, size_px // 24), pose[2]
    tip = (x + r * math.cos(heading), y - r * math.sin(heading))
    left = (x + 0.6 * r * math.cos(heading + 2.5), y - 0.6 * r * math.sin(heading + 2.5))
    right = (x + 0.6 * r * math.cos(heading - 2.5), y - 0.6 * r * math.sin(heading - 2.5))
    cv2.fillPoly(img, [np.array([tip, left, right], np.int32)], ROBOT_RGB, cv2.LINE_AA)


def _draw_goal(img: np.ndarray, goal: tuple[int, int], robot: tuple[int, int], size_px: int) -> None:
    gx, gy = goal
    if 0 <= gx < size_px and 0 <= gy < size_px:
        cv2.drawMarker(img, goal, GOAL_RGB, cv2.MARKER_STAR, max(10, size_px // 16), 2)
        return
    # outside the window: a dot on the edge along the bearing, so the direction is never lost
    dx, dy = gx - robot[0], gy - robot[1]
    half = size_px / 2 - 6
    t = half / max(abs(dx), abs(dy), 1e-9)
    edge = (int(round(size_px / 2 + dx * t)), int(round(size_px / 2 + dy * t)))
    cv2.circle(img, edge, max(4, size_px // 40), GOAL_RGB, -1)


LEGEND = (("free floor", FREE_RGB), ("wall", WALL_RGB), ("not seen yet", UNKNOWN_RGB),
          ("frontier", FRONTIER_RGB), ("trail", TRAIL_RGB), ("goal", GOAL_RGB), ("robot", ROBOT_RGB))


def map_column(panel: np.ndarray, height: int) -> np.ndarray:
    """The column beside the frame: the map's square ``panel`` on top, a legend under it
    (the colours are the project's own, so a newcomer needs them named)."""
    w = panel.shape[1]
    col = np.full((height, w, 3), 250, np.uint8)
    col[: panel.shape[0]] = panel[:height]
    y = panel.shape[0] + 18
    cv2.putText(col, "what the robot has seen", (8, y), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (40, 40, 40), 1, cv2.LINE_AA)
    for k, (name, rgb) in enumerate(LEGEND):
        x, yy = 8, y + 20 + k * 19
        if yy + 4 > height:
            break
        cv2.rectangle(col, (x, yy - 10), (x + 12, yy + 2), rgb, -1)
        cv2.rectangle(col, (x, yy - 10), (x + 12, yy + 2), (90, 90, 90), 1)
        cv2.putText(col, name, (x + 18, yy), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (40, 40, 40), 1, cv2.LINE_AA)
    return col
