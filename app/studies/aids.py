"""Operator aids: what the console does to help a person notice a help request and find the goal.

A study may compare conditions that differ only in these, so each is a protocol option
(``operator_aids:`` at the top of a protocol, and per condition to override it), and the
aids that were on are recorded with every episode and exported with it. They are
defined once, here; the console's frame drawing, its page and the recording read them.
"""

from __future__ import annotations

import json
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, StrictBool, model_validator


class OperatorAids(BaseModel):
    """Which aids the operator gets. The defaults are what a console without a protocol gives."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    bearing: StrictBool = Field(True, description="the goal's direction and distance drawn on the frame, from the "
                                                  "robot's GPS+compass sensor")
    sound: StrictBool = Field(True, description="a short chime when help is requested (the operator can mute it)")
    title: StrictBool = Field(True, description="the tab's title and icon change while help is requested")
    map: StrictBool = Field(True, description="the robot's own map beside the frame: what its depth camera has seen "
                                              "of the building (free floor, walls, the frontier), its trail and the "
                                              "goal, never the building's true map")
    notification: StrictBool = Field(False, description="a desktop notification while help is requested and the "
                                                        "page is not in front; the browser asks the operator's "
                                                        "permission once, so it is off unless a protocol asks")

    @model_validator(mode="before")
    @classmethod
    def _known_aids(cls, data: Any) -> Any:
        """An unknown aid is a typo that would silently leave an aid at its default, so
        it is refused by name, with the names that exist."""
        if isinstance(data, dict):
            unknown = [k for k in data if k not in cls.model_fields]
            if unknown:
                raise ValueError(f"unknown aid {unknown[0]!r} (known: {', '.join(cls.model_fields)})")
        return data

    @classmethod
    def none(cls) -> OperatorAids:
        """Every aid off: what a recording from before the aids existed was played with."""
        return cls(**{name: False for name in cls.model_fields})

    @classmethod
    def from_record(cls, data: str | dict) -> OperatorAids:
        """The aids a recording says an episode was played with. An aid the recording does
        not name did not exist when it was made, so it was off, not at today's default."""
        named = json.loads(data) if isinstance(data, str) else dict(data)
        return cls(**{name: False for name in cls.model_fields} | named)

    def over(self, base: OperatorAids) -> OperatorAids:
        """These aids where they were given explicitly, ``base``'s elsewhere: a condition's
        ``operator_aids`` overrides only the aids it names."""
        return base.model_copy(update={name: getattr(self, name) for name in self.model_fields_set})

    def on(self) -> list[str]:
        """The names of the aids that are on, in their declared order."""
        return [name for name in type(self).model_fields if getattr(self, name)]

    def columns(self) -> dict[str, bool]:
        """The per-episode CSV's aid columns (:data:`AID_COLUMNS`) for these aids."""
        return {f"aid_{name}": getattr(self, name) for name in type(self).model_fields}


AID_COLUMNS: list[str] = [f"aid_{name}" for name in OperatorAids.model_fields]
"""``aid_bearing``, ``aid_sound``, ... in the per-episode CSV: ``True``/``False``, the aids
that were on while the episode was played."""
