"""The top-down map of an episode: the scene's footprints, start, goal and trajectory.

For coordinators and replays only. Operators never see it: the paper's operator gets
what the agent gets (the egocentric view and the goal vector), not a map.
"""

from __future__ import annotations

from collections.abc import Sequence

import cv2
import numpy as np

from app.scenarios.geometry import Circle, Rect, scene_footprints
from app.scenarios.loader import Episode

HUMAN = (40, 110, 255)  # steps the operator took (the console's blue)
AGENT = (230, 40, 40)  # steps the robot took (the console's red)


def draw_map(episode: Episode, positions: Sequence[tuple[float, float]], actors: Sequence[str] | None = None,
             size_px: int = 480) -> np.ndarray:
    """RGB image; ``actors[k]`` colours the segment into ``positions[k + 1]``."""
    sx, sy = episode.scene.size
    scale = (size_px - 20) / max(sx, sy)
    w, h = int(sx * scale) + 20, int(sy * scale) + 20
    img = np.full((h, w, 3), 250, np.uint8)

    def px(x: float, y: float) -> tuple[int, int]:
        return int(round(10 + x * scale)), int(round(h - 10 - y * scale))  # y up

    cv2.rectangle(img, px(0, 0), px(sx, sy), (225, 225, 225), -1)
    for fp in scene_footprints(episode.scene):
        if isinstance(fp, Rect):
            c, s = np.cos(fp.yaw), np.sin(fp.yaw)
            corners = [(fp.cx + c * dx - s * dy, fp.cy + s * dx + c * dy)
                       for dx, dy in ((-fp.hx, -fp.hy), (fp.hx, -fp.hy), (fp.hx, fp.hy), (-fp.hx, fp.hy))]
            cv2.fillPoly(img, [np.array([px(*p) for p in corners], np.int32)], (70, 70, 70))
        elif isinstance(fp, Circle):
            cv2.circle(img, px(fp.cx, fp.cy), max(1, int(fp.r * scale)), (70, 70, 70), -1)
    pts = list(positions)
    for k in range(1, len(pts)):
        color = HUMAN if actors is not None and k - 1 < len(actors) and actors[k - 1] == "human" else AGENT
        cv2.line(img, px(*pts[k - 1]), px(*pts[k]), color, 2, cv2.LINE_AA)
    cv2.circle(img, px(*episode.start), 6, (30, 160, 60), -1)
    cv2.drawMarker(img, px(*episode.goal), (200, 120, 0), cv2.MARKER_STAR, 18, 2)
    if pts:
        cv2.circle(img, px(*pts[-1]), 5, (0, 0, 0), -1)
    return img
