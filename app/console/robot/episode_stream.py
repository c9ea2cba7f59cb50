"""The episodes a robot plays: its session's plan, in order, and where it is in it.

A resumed session skips the episodes the recording already holds as finished; the one a
crash cut short is played again (the recording numbers it as the next attempt).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from app.studies.protocol import PlanItem


class EpisodeStream:
    """A plan and the position in it. Only the robot's loop thread moves it, under the
    robot's lock; readers of :meth:`current` may be on any thread."""

    def __init__(self, plan: Sequence[PlanItem], done: Iterable[int] = ()) -> None:
        if not plan:
            raise ValueError("a session needs at least one episode")
        self.plan = list(plan)
        self.done = set(done)
        """Indices into the plan already finished in the recording (a resumed session)."""
        self.index = -1
        """The episode being played; -1 before the start, ``len(plan)`` once all are played."""
        self.attempt = 0
        """The recording's attempt number of the episode being played (from 1)."""

    def __len__(self) -> int:
        return len(self.plan)

    @property
    def first(self) -> PlanItem:
        return self.plan[0]

    def current(self) -> PlanItem | None:
        """The item being played; before the start, the one that will be played first."""
        if self.index < 0:
            return self.upcoming()
        return self.plan[self.index] if self.index < len(self.plan) else None

    def upcoming(self) -> PlanItem | None:
        """The item :meth:`advance` would move to, or None when none is left."""
        i = self._next_index()
        return self.plan[i] if i < len(self.plan) else None

    def advance(self) -> PlanItem | None:
        """Move to the next episode not yet done; None once the plan is played."""
        self.index = self._next_index()
        return self.plan[self.index] if self.index < len(self.plan) else None

    def _next_index(self) -> int:
        i = self.index + 1
        while i in self.done:
            i += 1
        return min(i, len(self.plan))
