"""The scenario file format, ``askhelp-scenario/1``, as pydantic models.

One file holds one scene and the episodes played in it. The models are strict
(unknown keys are rejected) so that a typo in a hand-written file is reported
instead of silently ignored.
"""

from __future__ import annotations

import re
from typing import Annotated, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

FORMAT_ID = "askhelp-scenario/1"

Point2 = tuple[float, float]
_HEX_COLOR = re.compile(r"^#[0-9a-fA-F]{6}$")


def _check_color(value: str | None) -> str | None:
    if value is not None and not _HEX_COLOR.match(value):
        raise ValueError(f"colour must look like '#rrggbb', got {value!r}")
    return value


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Texture(_Strict):
    """A procedural texture, generated at load time (nothing is downloaded)."""

    kind: Literal["checker", "stripes", "noise", "tiles", "planks"]
    color2: str = "#000000"
    scale: float = Field(1.0, gt=0, description="texture repeats per metre (roughly)")

    _c2 = field_validator("color2")(_check_color)


class BoxObstacle(_Strict):
    shape: Literal["box"]
    center: Point2
    size: tuple[float, float, float] = Field(description="x, y, z extents in metres")
    yaw_deg: float = 0.0
    color: str = "#7b4a2a"
    texture: Texture | None = None

    _c = field_validator("color")(_check_color)

    @field_validator("size")
    @classmethod
    def _positive(cls, v: tuple[float, float, float]) -> tuple[float, float, float]:
        if min(v) <= 0:
            raise ValueError("every box size must be > 0")
        return v


class CylinderObstacle(_Strict):
    shape: Literal["cylinder"]
    center: Point2
    radius: float = Field(gt=0)
    height: float = Field(gt=0)
    color: str = "#335577"
    texture: Texture | None = None

    _c = field_validator("color")(_check_color)


Obstacle = Annotated[Union[BoxObstacle, CylinderObstacle], Field(discriminator="shape")]


class SceneSpec(_Strict):
    size: Point2
    wall_height: float = Field(2.5, gt=0)
    wall_thickness: float = Field(0.15, gt=0)
    floor_color: str = "#8a8a8a"
    wall_color: str = "#d9d4c7"
    ceiling_color: str | None = Field(None, description="omit for no ceiling")
    floor_texture: Texture | None = None
    wall_texture: Texture | None = None
    walls: list[tuple[Point2, Point2]] = Field(default_factory=list)
    obstacles: list[Obstacle] = Field(default_factory=list)

    _colors = field_validator("floor_color", "wall_color", "ceiling_color")(_check_color)

    @field_validator("size")
    @classmethod
    def _positive_size(cls, v: Point2) -> Point2:
        if v[0] <= 0 or v[1] <= 0:
            raise ValueError("scene size must be positive in x and y")
        return v


class EpisodeSpec(_Strict):
    start: Point2
    goal: Point2
    start_heading_deg: float = 0.0
    id: str | None = Field(None, description="stable id; defaults to '<scenario>/<index>'")


class ScenarioFile(_Strict):
    format: Literal["askhelp-scenario/1"]
    name: str = Field(min_length=1)
    split: str = Field(min_length=1)
    scene: SceneSpec
    episodes: list[EpisodeSpec] = Field(min_length=1)

    @model_validator(mode="after")
    def _inside_floor(self) -> "ScenarioFile":
        sx, sy = self.scene.size
        for i, ep in enumerate(self.episodes):
            for label, pt in (("start", ep.start), ("goal", ep.goal)):
                if not (0 <= pt[0] <= sx and 0 <= pt[1] <= sy):
                    raise ValueError(
                        f"episodes[{i}].{label} {list(pt)} lies outside the floor [0, {sx}] x [0, {sy}]"
                    )
        return self
