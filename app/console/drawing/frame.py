"""The egocentric frame as the operator sees it: scaled up, with the border of the mode and,
when that aid is on, the goal's bearing.

Everything is drawn into the pixels rather than laid over them by the page, so the
frame the operator saw, a replay's frame and a screenshot are one and the same image.

- **Border**: grey before the session starts (the first episode's start view, "READY"),
  red while the robot drives, blue with "HELP REQUESTED" while it asks. A fleet's tiles
  (:func:`draw_tile`) are the same view, smaller, with the same border colours.
- **Goal bearing** (:attr:`app.studies.aids.OperatorAids.bearing`): a dial in the lower
  right corner whose arrow points at the goal relative to the robot's heading (straight
  up: ahead; left: the goal is to the left), with the distance beside it. It draws the
  robot's own GPS+compass reading (``pointgoal_with_gps_compass``: distance, angle
  counter-clockwise from the heading) and nothing else, so the operator is told no more
  than the robot senses; a person reads a direction from an arrow at a glance where the
  HUD's coordinates need trigonometry.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import cv2
import numpy as np

from app.sim.config import SimConfig
from app.sim.simulator import Simulator

FrameMode = Literal["ready", "autonomous", "help"]

RED = (230, 40, 40)  # the robot drives
BLUE = (40, 110, 255)  # help requested
GREY = (128, 128, 128)  # before the start
BORDER = {"ready": GREY, "autonomous": RED, "help": BLUE}
BEARING_ARROW = (255, 196, 0)
"""The bearing arrow's colour: amber, unlike the borders and far from any colour the dial's
dark disc leaves of the scene behind it (tests find the arrow by this colour)."""
_DIAL_BACKGROUND = (18, 18, 22)
_DIAL_OPACITY = 0.72
_WHITE = (255, 255, 255)


@dataclass(frozen=True)
class FrameSettings:
    """How the display frame is made from the simulator's render."""

    render_width: int = 320
    render_height: int = 240
    """The display is rendered at this size and scaled up: pybullet's TinyRenderer takes
    ~180 ms at 640x480 but ~45 ms at 320x240, which keeps input-to-frame latency low."""
    display_height: int = SimConfig.display_height
    border_px: int = 14
    sharp_width: int = 480
    sharp_height: int = 360
    """Once the robot has stood still under the operator for :data:`SHARP_AFTER_S`, its
    view is rendered again at this size (about 100 ms, too slow for every press, fine
    for a look around while the operator decides) and shown in place of the fast one."""


SHARP_AFTER_S = 0.5
"""How long the robot stands still under the operator before its view is shown sharp:
past a held key's 0.25 s repeat, so a driving operator's presses never wait for it."""


@dataclass(frozen=True)
class Dial:
    """Where the bearing dial sits on a frame of a given size (pixels)."""

    cx: int
    cy: int
    radius: int

    @classmethod
    def for_frame(cls, width: int, height: int, border_px: int) -> Dial:
        """Lower right, clear of the border: the floor just ahead of the robot, which the
        operator watches for obstacles, stays uncovered in the lower middle."""
        radius = max(12, round(height * 0.11))
        margin = border_px + 10
        return cls(width - margin - radius, height - margin - radius, radius)

    def direction(self, angle_rad: float) -> tuple[float, float]:
        """The unit vector on the image (x right, y down) for a sensor angle (counter-
        clockwise from the heading): 0 points up, +90° left."""
        return -math.sin(angle_rad), -math.cos(angle_rad)


def render_view(sim: Simulator, pose: tuple[float, float, float], settings: FrameSettings,
                size: tuple[int, int] | None = None) -> np.ndarray:
    """The simulator's view at ``pose`` at the render size (or ``size``, width and height),
    before :func:`decorate` scales it up: the live console and a replay render their
    frames alike."""
    width, height = size or (settings.render_width, settings.render_height)
    return sim.render(width, height, pose=pose)


def decorate(frame: np.ndarray, mode: FrameMode, settings: FrameSettings,
             pointgoal: tuple[float, float] | None = None) -> np.ndarray:
    """Scale the render to the display size and draw the border of ``mode`` (and its
    banner); with ``pointgoal`` (the sensor's distance in metres and angle in radians),
    the bearing dial too."""
    h = settings.display_height
    w = round(frame.shape[1] * h / frame.shape[0])
    img = cv2.resize(frame, (w, h), interpolation=cv2.INTER_LINEAR)
    color = BORDER[mode]
    b = settings.border_px
    img[:b], img[-b:], img[:, :b], img[:, -b:] = color, color, color, color
    if mode == "help":
        _banner(img, b, "HELP REQUESTED", BLUE)
    elif mode == "ready":
        _banner(img, b, "READY: press Start", GREY)
    if pointgoal is not None:
        draw_bearing(img, float(pointgoal[0]), float(pointgoal[1]), Dial.for_frame(w, h, b))
    return img


TILE_SIZE = (192, 144)
"""A fleet tile's frame, in pixels (width, height): the render scaled down, 4:3."""
TILE_BORDER_PX = 6


def draw_tile(frame: np.ndarray, mode: FrameMode) -> np.ndarray:
    """A robot's tile in a fleet: the render scaled down with the border of ``mode``
    (red, blue, grey), thicker than a scaled-down display border would be so that it
    reads at a glance. No banner and no dial: the tile's caption says the rest."""
    img = cv2.resize(frame, TILE_SIZE, interpolation=cv2.INTER_AREA)
    color, b = BORDER[mode], TILE_BORDER_PX
    img[:b], img[-b:], img[:, :b], img[:, -b:] = color, color, color, color
    return img


def _banner(img: np.ndarray, b: int, text: str, color: tuple[int, int, int]) -> None:
    w = img.shape[1]
    cv2.rectangle(img, (b, b), (w - b, b + 44), color, -1)
    (tw, _), _ = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, 1.0, 2)
    cv2.putText(img, text, ((w - tw) // 2, b + 32), cv2.FONT_HERSHEY_SIMPLEX, 1.0, _WHITE, 2, cv2.LINE_AA)


def draw_bearing(img: np.ndarray, distance_m: float, angle_rad: float, dial: Dial) -> None:
    """The dial: a dark disc with a tick at the top (ahead), the arrow towards the goal,
    and the distance to its left. Drawn in place."""
    r, cx, cy = dial.radius, dial.cx, dial.cy
    x0, y0, x1, y1 = cx - r - 2, cy - r - 2, cx + r + 3, cy + r + 3
    roi = img[y0:y1, x0:x1]
    disc = np.zeros(roi.shape[:2], np.uint8)
    cv2.circle(disc, (cx - x0, cy - y0), r, 255, -1, cv2.LINE_AA)
    alpha = (disc.astype(np.float32) / 255.0 * _DIAL_OPACITY)[:, :, None]
    roi[:] = (roi * (1 - alpha) + np.array(_DIAL_BACKGROUND, np.float32) * alpha).astype(np.uint8)
    cv2.circle(img, (cx, cy), r, _WHITE, 2, cv2.LINE_AA)
    tick = np.array([(cx, cy - r + 2), (cx - 6, cy - r + 11), (cx + 6, cy - r + 11)], np.int32)
    cv2.fillConvexPoly(img, tick, _WHITE, cv2.LINE_AA)
    dx, dy = dial.direction(angle_rad)
    tip = (round(cx + dx * r * 0.78), round(cy + dy * r * 0.78))
    cv2.arrowedLine(img, (cx, cy), tip, BEARING_ARROW, max(3, r // 10), cv2.LINE_AA, tipLength=0.42)
    cv2.circle(img, (cx, cy), max(3, r // 12), BEARING_ARROW, -1, cv2.LINE_AA)
    label = f"goal {distance_m:.1f} m"
    (tw, th), base = cv2.getTextSize(label, cv2.FONT_HERSHEY_SIMPLEX, 0.6, 2)
    lx, ly = cx - r - 12 - tw, cy + r - 4
    cv2.rectangle(img, (lx - 6, ly - th - 6), (lx + tw + 6, ly + base + 2), _DIAL_BACKGROUND, -1)
    cv2.putText(img, label, (lx, ly), cv2.FONT_HERSHEY_SIMPLEX, 0.6, _WHITE, 2, cv2.LINE_AA)
