"""Which asking robot an operator takes next: the allocation policies of a control room.

One implementation serves the live operator desk (:mod:`app.console.desk.desk`) and the fleet
simulation (:mod:`app.experiments.fleet_room`), so what the simulation reports is what
the console does. An allocation orders the robots that ask now; a free operator takes
the first.

- ``oldest``: the robot that has waited longest first (a first-come queue).
- ``uncertain``: the robot whose gate was least certain when it asked (lowest c_t) first;
  robots whose gate has no certainty come after, oldest first.
- ``cur``: Fleet-DAgger's C.U.R. (Hoque et al., "Fleet-DAgger: Interactive Robot Fleet
  Learning with Scalable Human Supervision", CoRL 2022; ``CURAllocation`` in
  BerkeleyAutomation/ifl_benchmark): robots in **c**onstraint violation first (here: the
  robot collided on its last step, or is stuck: :func:`stuck`), then by the gate's
  **u**ncertainty (1 - c_t), then by its **r**isk (P(ask)); a robot whose gate has no
  reading counts 0 there, and ties go to the robot waiting longest. Their thresholds
  below which uncertainty and risk count as zero, and their warm-up penalty, are left
  out: the gates here ask by their own threshold already.

Fleet-DAgger also keeps a person on a robot for at least ``min_int_time`` steps once
assigned (5 in their benchmark), so attention is not thrashed between robots: see
:data:`MIN_INT_STEPS` and where each caller applies it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

MIN_INT_STEPS = 5
"""Fleet-DAgger's ``min_int_time``: steps an operator stays on a robot once on it."""
STUCK_WINDOW = 10
STUCK_PROGRESS_M = 0.25
"""A robot is stuck when its distance to the goal fell by less than this over the last
:data:`STUCK_WINDOW` steps (the stuck gate's rule, app.roles.gates.StuckGate)."""


@dataclass(frozen=True)
class Asking:
    """A robot that asks for help now, as an allocation sees it."""

    robot: int
    since: float
    """When its request (or its wait in the queue) began: the queue order."""
    certainty: float | None = None
    """The gate's c_t when it asked (0-1), for gates that have one."""
    risk: float | None = None
    """The gate's P(ask) when it asked, for gates that have one."""
    violation: bool = False
    """It collided on its last step, or is stuck."""


def _oldest(a: Asking) -> tuple:
    return (a.since, a.robot)


def _uncertain(a: Asking) -> tuple:
    return (a.certainty is None, a.certainty if a.certainty is not None else 0.0, a.since, a.robot)


def _cur(a: Asking) -> tuple:
    uncertainty = 1.0 - a.certainty if a.certainty is not None else 0.0
    risk = a.risk if a.risk is not None else 0.0
    return (not a.violation, -uncertainty, -risk, a.since, a.robot)


ALLOCATIONS: dict[str, Callable[[Asking], tuple]] = {"oldest": _oldest, "uncertain": _uncertain, "cur": _cur}
"""Each allocation's sort key: the smallest key is served first."""


def check_allocation(name: str) -> str:
    if name not in ALLOCATIONS:
        raise ValueError(f"allocation must be one of {', '.join(ALLOCATIONS)}, got {name!r}")
    return name


def order(asking: Sequence[Asking], allocation: str) -> list[Asking]:
    """The asking robots in the order ``allocation`` serves them."""
    return sorted(asking, key=ALLOCATIONS[check_allocation(allocation)])


def stuck(distances: Sequence[float], window: int = STUCK_WINDOW, progress_m: float = STUCK_PROGRESS_M) -> bool:
    """Whether the last ``window`` steps brought the robot less than ``progress_m`` closer
    to its goal (``distances``: its distance to the goal after each step, oldest first)."""
    if len(distances) <= window:
        return False
    return distances[-window - 1] - distances[-1] < progress_m
