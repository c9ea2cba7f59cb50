"""A robot's state, declared once: what the page, the API and the robot's tile show.

:class:`RobotState` is the one declaration of what a robot reports. The robot builds it
(:meth:`app.console.robot.robot.Robot.state`), the OpenAPI document describes the console's
state with it (``ConsoleState`` extends it with the desk's fields, in
:mod:`app.console.web.models`), and a fleet's tiles show the fields marked ``tile``
(:data:`TILE_FIELDS`), so the three cannot drift apart. The episode's fields are set
only while an episode is being played.
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field

TILE = {"tile": True}
"""A field the robot's tile shows too."""


class RobotState(BaseModel):
    """One robot's session as the page sees it."""

    model_config = ConfigDict(extra="forbid")
    session_id: str = Field(json_schema_extra=TILE)
    robot: int = Field(description="the number (1, 2, ...) of the robot these fields describe", json_schema_extra=TILE)
    status: str = Field(description="idle, running, paused, finished or stopped", json_schema_extra=TILE)
    pause_reason: str | None = Field(None, json_schema_extra=TILE)
    mode: str = Field(description="help or autonomous", json_schema_extra=TILE)
    help_requested: bool = Field(json_schema_extra=TILE)
    episode_number: int = Field(json_schema_extra=TILE)
    episodes_total: int = Field(json_schema_extra=TILE)
    participant: str
    protocol: str
    condition: str
    block: int
    attempt: int
    agent: str
    gate: str
    step_rate_hz: float
    frame_seq: int = Field(json_schema_extra=TILE)
    last_episode: dict[str, Any] | None = None
    error: str | None = Field(None, json_schema_extra=TILE)
    takeover: dict[str, Any] | None = Field(None, description="how help is given (mode), whether a takeover is "
                                                              "open and its steps so far, who ended the last")
    operator_aids: dict[str, bool] | None = Field(None, description="the operator aids of the episode being "
                                                                    "played (before the start: of the first)")
    waiting: bool = Field(description="asking while the operator is on another robot: it stands still in the "
                                      "help queue", json_schema_extra=TILE)
    waiting_since: float | None = Field(None, description="when its current wait began, epoch seconds",
                                        json_schema_extra=TILE)
    certainty: float | None = Field(None, description="the gate's certainty c_t (0-1) when the open request "
                                                      "began, for gates that have one", json_schema_extra=TILE)
    calibration: dict[str, Any] | None = Field(
        None, description="with an adaptive gate: the success target in force (and one set for the next episode), "
                          "the success of the finished episodes with its 95 % Wilson interval, the threshold in force "
                          "against the first, and whether the gate asks more or less than at the start")
    episode_id: str | None = Field(None, json_schema_extra=TILE)
    position: list[float] | None = Field(None, description="metres, world frame")
    heading_deg: float | None = None
    goal: list[float] | None = Field(None, description="metres, world frame")
    distance_to_goal: float | None = Field(None, description="metres, from the robot's GPS+compass sensor",
                                           json_schema_extra=TILE)
    goal_angle_deg: float | None = Field(None, description="degrees, the goal's direction from the robot's "
                                                           "heading, counter-clockwise (positive: to the left), "
                                                           "from the same sensor")
    steps: int | None = Field(None, json_schema_extra=TILE)
    human_steps: int | None = None
    interaction_rate: float | None = None


TILE_FIELDS: tuple[str, ...] = tuple(name for name, f in RobotState.model_fields.items()
                                     if isinstance(f.json_schema_extra, dict) and f.json_schema_extra.get("tile"))
"""The fields a robot's tile shows, in declaration order."""
