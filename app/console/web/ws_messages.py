"""What the operator's page sends on ``/ws``: one typed union, parsed once at the edge.

Every message is a JSON object with a ``type``:

- ``{"type": "action", "action": "turn_left", "frame": 17, "robot": 1}``: one discrete
  action. ``frame`` is the number of the frame the page showed when the key was pressed
  (the ``frame_seq`` it was last sent) and ``robot`` the robot that frame is of; an
  action whose frame is older than the robot's last move of its own is refused (see
  :class:`app.console.robot.help_request.StaleInput`). A script that names no frame is not
  checked.
- ``{"type": "hand_back"}``: end the open takeover.
- ``{"type": "take", "robot": 2}``: move to a robot (left out: the next in the help queue).

The action's name becomes an :class:`~app.sim.config.Action` here, once; the desk and
the robot take it as it is.
"""

from __future__ import annotations

import json
from typing import Annotated, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, TypeAdapter, ValidationError

from app.fleets.dealing import MAX_ROBOTS
from app.sim.config import Action

ACTION_NAMES = tuple(a.name.lower() for a in Action)


def _action(value: object) -> object:
    """The action's lower-case name (as the page and the paper spell it) to the enum;
    anything else is left for the enum's own check to refuse."""
    if isinstance(value, str) and value in ACTION_NAMES:
        return Action[value.upper()]
    if isinstance(value, Action):
        return value
    raise ValueError(f"unknown action {value!r}; expected one of {', '.join(ACTION_NAMES)}")


def _whole_number(value: object) -> object:
    """JSON's integers: 5 and 5.0, never true or "5"."""
    if isinstance(value, float) and value.is_integer():
        return int(value)
    return value


Frame = Annotated[int, Field(ge=0, le=2**53), BeforeValidator(_whole_number)]
RobotNumber = Annotated[int, Field(ge=1, le=MAX_ROBOTS), BeforeValidator(_whole_number)]


class ActionMessage(BaseModel):
    model_config = ConfigDict(extra="ignore", frozen=True, strict=True)
    type: Literal["action"]
    action: Annotated[Action, BeforeValidator(_action)]
    frame: Frame | None = None
    robot: RobotNumber | None = None


class HandBackMessage(BaseModel):
    model_config = ConfigDict(extra="ignore", frozen=True)
    type: Literal["hand_back"]


class TakeMessage(BaseModel):
    model_config = ConfigDict(extra="ignore", frozen=True, strict=True)
    type: Literal["take"]
    robot: RobotNumber | None = None


OperatorMessage = Annotated[ActionMessage | HandBackMessage | TakeMessage, Field(discriminator="type")]
_MESSAGE = TypeAdapter(OperatorMessage)
KINDS = ("action", "hand_back", "take")


class BadMessage(ValueError):
    """A message the page could not have sent; its text is the reply's ``detail``."""


def parse_message(raw: str) -> ActionMessage | HandBackMessage | TakeMessage:
    """One message of the page, or BadMessage saying what is wrong with it (never echoing
    more of it than its type)."""
    try:
        data = json.loads(raw)
    except (ValueError, RecursionError):
        raise BadMessage("malformed message") from None
    if not isinstance(data, dict):
        raise BadMessage("malformed message")
    kind = data.get("type")
    if kind not in KINDS:
        shown = kind if isinstance(kind, str) and len(kind) <= 40 else "?"
        raise BadMessage(f"unknown message type {shown!r}")
    try:
        return _MESSAGE.validate_python(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first.get("loc", ())[1:]) or kind
        if where == "action":
            raise BadMessage(f"unknown action; expected one of {', '.join(ACTION_NAMES)}") from None
        if where == "robot":
            raise BadMessage(f"robot must be a whole number from 1 to {MAX_ROBOTS}") from None
        raise BadMessage(f"{where}: {first.get('msg', 'invalid')}") from None
