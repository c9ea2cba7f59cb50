"""Dataclass fields that carry their own help text and limits.

A settings dataclass (the console's options, the training configs) is the one place a
setting's default, meaning and limits are written. Its fields declared with
:func:`setting` say what they are in their metadata, and readers such as the command
line (:mod:`app.cli.options`) take everything from there instead of restating it.
"""

from __future__ import annotations

from dataclasses import MISSING, field
from typing import Any

HELP = "help"
LIMITS = "limits"


def setting(default: Any = MISSING, help: str = "", *, min: float | None = None, max: float | None = None,
            default_factory: Any = MISSING) -> Any:
    """A dataclass field with its help text and, for numbers, its inclusive bounds."""
    limits = {k: v for k, v in (("min", min), ("max", max)) if v is not None}
    return field(default=default, default_factory=default_factory, metadata={HELP: help, LIMITS: limits})
