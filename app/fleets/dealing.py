"""A fleet: several robots under their operators, and how a session's episodes are dealt among them.

The console serves up to :data:`MAX_ROBOTS` robots; each plays its own share of the
plan, in its own simulator, and is recorded as its own session. The share is dealt out
round-robin (robot 1 gets the plan's 1st, (N+1)th, (2N+1)th, ... item), which needs
no randomness: the same plan and the same N give every robot the same episodes, and
each robot meets the plan's conditions in the plan's order, interleaved with the others.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TypeVar

T = TypeVar("T")

MAX_ROBOTS = 64
"""Robots one console serves at most. A fleet's robots each run in a process of their own
(app.console.robot.process_world), about 100 MB of memory apiece (PSS, measured with four
robots): 64 fit a 24 GiB machine many times over; what limits a fleet is the CPU its
robots' renders and policies take, which the control-room benchmark measures
(``benchmarks/console_latency.py --robots N``)."""


def deal(plan: Sequence[T], robots: int) -> list[list[T]]:
    """The plan dealt out round-robin to ``robots`` robots; every robot gets at least one item."""
    if not 1 <= robots <= MAX_ROBOTS:
        raise ValueError(f"robots must be between 1 and {MAX_ROBOTS}, got {robots}")
    if robots > len(plan):
        raise ValueError(f"{robots} robots need at least {robots} episodes; the plan has {len(plan)}")
    return [list(plan[k::robots]) for k in range(robots)]
