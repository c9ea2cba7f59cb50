"""A robot's success target: what it keeps, how it stands, and where it goes on from.

Why: an adaptive gate (``adaptive:TARGET``, policies.gate.adaptive) moves its ask
threshold after every episode to keep a success target in whatever building it is in.
The console lets a coordinator change that target while a session runs, shows the
operator the target beside the success so far, and after a crash goes on from the
threshold the recording holds rather than from the start. Each robot is its own stream
(its gate, its threshold, its outcomes): robots of a fleet may sit in different parts of
a building, and one robot's failures should not make another ask more.

Only the robot's loop thread calls :meth:`SuccessTarget.steer` and
:meth:`SuccessTarget.finished`; the robot's lock is held around every call.
"""

from __future__ import annotations

from dataclasses import replace

from statsmodels.stats.proportion import proportion_confint

from app.episode.records import EpisodeRecord
from app.roles.success_targets import keeps_target
from app.studies.protocol import PlanItem


class SuccessTarget:
    """One robot's target, its outcomes so far and the threshold it stands at."""

    def __init__(self) -> None:
        self.target: float | None = None
        """A target set while the session runs (None: the gate's own, from its spec)."""
        self.resume_from: tuple[float, bool] | None = None
        """The recorded threshold and outcome the next episode goes on from (after a resume)."""
        self.outcomes: list[bool] = []
        """Successes of this session's finished episodes played with an adaptive gate."""
        self.start: float | None = None
        """The threshold of the first such episode (this session's, or the resumed stream's)."""
        self.threshold: float | None = None
        """The threshold in force (the episode being played, else the last one)."""
        self.in_force: float | None = None
        """The target in force (the last begun episode's)."""

    def set(self, target: float) -> None:
        if not 0.0 < float(target) < 1.0:
            raise ValueError(f"a success target must be between 0 and 1, got {target}")
        self.target = float(target)

    def resume(self, rows: list[dict]) -> None:
        """Go on from a recorded session's finished episodes (their rows, in play order):
        its outcomes, its first threshold, and the last one with its outcome."""
        played = [r for r in rows if r.get("threshold") is not None]
        if not played:
            return
        self.outcomes = [bool(r["success"]) for r in played]
        self.start = float(played[0]["threshold"])
        last = played[-1]
        self.threshold, self.in_force = float(last["threshold"]), last.get("target")
        self.resume_from = (float(last["threshold"]), bool(last["success"]))
        if last.get("target") is not None:
            self.target = float(last["target"])

    def steer(self, item: PlanItem) -> PlanItem:
        """The item to begin: with the target and resume point the gate should hear."""
        if not keeps_target(item.gate):
            return item
        steered = replace(item, target=self.target, resume_from=self.resume_from)
        self.resume_from = None
        return steered

    def begun(self, record: EpisodeRecord) -> None:
        """An episode began: the threshold and target it is played at."""
        if record.threshold is None:
            return
        self.threshold, self.in_force = record.threshold, record.target
        if self.start is None:
            self.start = record.threshold

    def finished(self, record: EpisodeRecord, status: str) -> None:
        """An episode ended; only one played to its end counts (a skipped one taught the gate nothing)."""
        if record.threshold is not None and status == "finished":
            self.outcomes.append(bool(record.success))

    def state(self) -> dict | None:
        """What the operator's page shows: the target, the success so far with its 95 %
        Wilson interval, the threshold against the start and whether the gate asks more or
        less than it began with. None when the robot plays no adaptive gate."""
        if self.threshold is None:
            return None
        n, k = len(self.outcomes), sum(self.outcomes)
        lo, hi = proportion_confint(k, n, alpha=0.05, method="wilson") if n else (None, None)
        start, now = self.start, self.threshold
        # The gate asks when its score exceeds the threshold: a lower one asks more.
        asking = "as at the start" if start is None or abs(now - start) < 1e-9 else (
            "more than at the start" if now < start else "less than at the start")
        return {"target": self.in_force, "next_target": self.target, "episodes": n,
                "success": k / n if n else None, "success_lo": lo, "success_hi": hi,
                "threshold": round(now, 6), "threshold_start": None if start is None else round(start, 6),
                "asking": asking}
