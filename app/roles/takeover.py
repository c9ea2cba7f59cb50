"""Takeovers: how long the helper keeps control once the robot has asked.

The paper decides every step anew whether the human acts (``per-step``), so help comes
as many one- or two-step summonses. A person pays for each summons with a context
switch (notice the request, orient in the frame, press), so help a person can give
comes in a few sustained takeovers instead (``sustained``): a request opens a takeover
that lasts until control is handed back,

- by the **helper**: in the console the operator's hand-back key; headless, the
  scripted expert's release rule (LazyDAgger-style: once the robot's own proposed
  action has matched the expert's for ``match`` consecutive steps, or after ``after``
  steps);
- or by the **gate**, for gates that have a release decision (hysteresis thresholds,
  a gate trained to release),

and never before ``min`` helper steps. A takeover still open when the episode ends is
counted as ended by the episode.
"""

from __future__ import annotations

from dataclasses import dataclass

PER_STEP, SUSTAINED = "per-step", "sustained"
RELEASERS = ("gate", "helper", "end")
"""Who ended a takeover: the gate's release decision, the helper (the operator's key,
or the scripted expert's rule headless), or the end of the episode."""


@dataclass(frozen=True)
class TakeoverConfig:
    """``per-step`` (the paper's mode, Table I) or ``sustained`` with its rules."""

    mode: str = PER_STEP
    min_steps: int = 1
    """Helper steps a takeover lasts at least before anyone may hand back."""
    release_after: int | None = None
    """The scripted helper hands back after this many steps (None: no limit)."""
    release_match: int | None = None
    """The scripted helper hands back once the robot's proposals have matched its own
    actions this many steps in a row (None: not used)."""

    def __post_init__(self) -> None:
        if self.mode not in (PER_STEP, SUSTAINED):
            raise ValueError(f"takeover mode must be {PER_STEP!r} or {SUSTAINED!r}, got {self.mode!r}")
        for name in ("min_steps", "release_after", "release_match"):
            value = getattr(self, name)
            if value is not None and (not isinstance(value, int) or value < 1):
                raise ValueError(f"takeover {name} must be a whole number >= 1, got {value!r}")
        if self.mode == PER_STEP and (self.min_steps != 1 or self.release_after or self.release_match):
            raise ValueError("per-step help has no takeover rules; use mode 'sustained'")

    @property
    def sustained(self) -> bool:
        return self.mode == SUSTAINED

    @classmethod
    def parse(cls, spec: str) -> TakeoverConfig:
        """``per-step``, ``sustained`` or ``sustained:min=2,after=8,match=3``."""
        mode, _, opts = spec.strip().partition(":")
        keys = {"min": "min_steps", "after": "release_after", "match": "release_match"}
        kwargs: dict[str, int] = {}
        for part in filter(None, (p.strip() for p in opts.split(","))):
            key, eq, value = part.partition("=")
            if key not in keys or not eq:
                raise ValueError(f"takeover option {part!r}: expected one of min=N, after=N, match=N")
            try:
                kwargs[keys[key]] = int(value)
            except ValueError:
                raise ValueError(f"takeover option {part!r}: {value!r} is not a whole number") from None
        return cls(mode, **kwargs)

    def spec(self) -> str:
        """The inverse of :meth:`parse` (what the CSV and cards record)."""
        if not self.sustained:
            return PER_STEP
        opts = [f"min={self.min_steps}"] if self.min_steps != 1 else []
        opts += [f"after={self.release_after}"] if self.release_after else []
        opts += [f"match={self.release_match}"] if self.release_match else []
        return SUSTAINED + (":" + ",".join(opts) if opts else "")


@dataclass
class Takeover:
    """One open takeover: how long it has lasted and how the robot's proposals compare
    with what the helper did."""

    opened_at: int
    """The episode step (1-based) at which the helper first acted."""
    steps: int = 0
    matched_run: int = 0
    """Consecutive helper steps, most recent last, at which the robot proposed the same action."""

    def record(self, helper_action: int, proposed_action: int) -> None:
        self.steps += 1
        self.matched_run = self.matched_run + 1 if helper_action == proposed_action else 0

    def rule_releases(self, cfg: TakeoverConfig) -> bool:
        """The scripted helper's release rule, checked before the next step."""
        if self.steps < cfg.min_steps:
            return False
        if cfg.release_after is not None and self.steps >= cfg.release_after:
            return True
        return cfg.release_match is not None and self.matched_run >= cfg.release_match

    def may_release(self, cfg: TakeoverConfig) -> bool:
        return self.steps >= cfg.min_steps
