"""What one episode leaves behind: its per-step and per-episode records.

These are plain data with no simulator or policy attached, so the recording store,
the CSV writers and the tables read them without importing the step loop.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import ClassVar


@dataclass(frozen=True)
class StepRecord:
    step: int
    x: float
    y: float
    heading: float
    action: str
    actor: str  # "agent" or "human" (the helper, scripted or real)
    help_requested: bool
    collided: bool
    distance_to_goal: float
    reward: float
    certainty: float | None = None
    """The gate's certainty c_t (0-1) in the decision of this step, for gates that have one."""
    p_ask: float | None = None
    """The gate's P(ask) in that decision (its risk, for an allocation), for gates that have one."""


@dataclass
class EpisodeRecord:
    """One finished episode, with every per-episode metric the runner writes."""

    episode_id: str
    scenario: str
    split: str
    seed: int
    agent: str
    gate: str
    helper: str
    success: bool = False
    spl: float = 0.0
    steps: int = 0
    agent_steps: int = 0
    human_steps: int = 0
    interaction_rate: float = 0.0
    help_requests: int = 0
    """Handovers: times control passed to the helper (consecutive asked steps count once)."""
    geodesic_distance: float = 0.0
    """Metres: the shortest navigable path from start to goal (SPL's l)."""
    path_length: float = 0.0
    """Metres travelled (SPL's p)."""
    final_distance: float = 0.0
    """Metres, straight line, from the final position to the goal."""
    collisions: int = 0
    called_stop: bool = False
    start_x: float = 0.0
    start_y: float = 0.0
    goal_x: float = 0.0
    goal_y: float = 0.0
    takeover: str = "per-step"
    """How help was given: the paper's per-step decisions, or sustained takeovers with their rules."""
    mean_takeover_length: float = 0.0
    """Helper steps per handover (``help_requests`` counts the handovers)."""
    released_by_gate: int = 0
    released_by_helper: int = 0
    """Takeovers the helper ended: the operator's key in the console, the scripted rule headless."""
    released_by_end: int = 0
    """Takeovers still open when the episode ended."""
    operator_seconds: float = 0.0
    """Modelled operator time: handovers x T_switch + helper actions x T_action (app.measures.metrics)."""
    threshold: float | None = None
    """The ask threshold in force for the episode where an online rule sets it (an adaptive
    gate: app.roles.online_threshold); None for a gate whose threshold is fixed."""
    target: float | None = None
    """The success target that threshold was moving to keep (an adaptive gate's; a console
    coordinator may change it between episodes); None with a fixed threshold."""
    stream: int | None = None
    """Which stream (from 0) the episode was played in, where a gate learns online: the
    robot, or the order of the episodes (Table IV's draws); None otherwise."""
    trajectory: list[StepRecord] = field(default_factory=list, repr=False)
    helped: object | None = field(default=None, repr=False, compare=False)
    """The episode's helped steps with their frames (``app.episode.interventions.HelpedEpisode``),
    when the run records interventions; never written to the CSV."""

    CSV_COLUMNS: ClassVar[tuple[str, ...]] = (
        "episode_id", "scenario", "split", "success", "spl", "steps", "agent_steps", "human_steps",
        "interaction_rate", "help_requests", "geodesic_distance", "path_length", "final_distance",
        "collisions", "called_stop", "gate", "agent", "helper", "seed",
        "start_x", "start_y", "goal_x", "goal_y", "takeover", "mean_takeover_length", "released_by_gate",
        "released_by_helper", "released_by_end", "operator_seconds",
    )
    """The per-episode CSV's columns, in order: every field but the trajectory. The
    runner's ``episodes.csv``, the console's export and the tables all write these (and
    :data:`THRESHOLD_COLUMN` after them where a run's gate sets its threshold online)."""

    def row(self) -> dict:
        """The CSV row: every field but the per-step trajectory."""
        helped, self.helped = self.helped, None  # frames: not for asdict to copy
        try:
            d = asdict(self)
        finally:
            self.helped = helped
        d.pop("trajectory")
        d.pop("helped")
        return d


CSV_COLUMNS: list[str] = list(EpisodeRecord.CSV_COLUMNS)
THRESHOLD_COLUMN = "threshold"
"""The last column of a run whose gate moves its threshold online: the one in force."""


TARGET_COLUMN = "target"
"""Beside the threshold: the success target it keeps."""
STREAM_COLUMN = "stream"
"""After the threshold, in a headless run of such a gate: the stream the episode was played in."""


def csv_columns(records: Sequence[EpisodeRecord]) -> list[str]:
    """The columns for these records: :data:`CSV_COLUMNS`, and the threshold in force
    where any record has one, then the stream where any has one (a fixed gate's files
    stay as they always were)."""
    online = any(r.threshold is not None for r in records)
    cols = CSV_COLUMNS + [THRESHOLD_COLUMN, TARGET_COLUMN] if online else CSV_COLUMNS
    return cols + [STREAM_COLUMN] if any(r.stream is not None for r in records) else cols
