"""The columns of a recording's CSV exports, in order (their units: docs, "CSV columns")."""

from __future__ import annotations

from app.episode.records import CSV_COLUMNS
from app.studies.aids import AID_COLUMNS

ENDED = ("finished", "skipped", "interrupted")
"""Attempt statuses that get a CSV row; a ``running`` attempt is still being played."""

CONSOLE_COLUMNS = ["session_id", "fleet", "robot", "participant", "protocol", "condition", "block", "episode_index",
                   "attempt"] + [c for c in CSV_COLUMNS] + ["threshold", "target"] + [
    "status", "started_at", "ended_at", "mean_response_s", "max_response_s", "help_responses", "total_wait_s",
    "mean_wait_s", "max_wait_s", *AID_COLUMNS, "started_at_unix", "ended_at_unix"]

STEP_COLUMNS = ["session_id", "fleet", "robot", "participant", "protocol", "condition", "block", "episode_index",
                "attempt", "episode_id", "step", "t", "x", "y", "heading", "action", "actor", "help_requested",
                "collided", "distance_to_goal", "response_s", "wait_s", "operator", "t_unix"]

REQUEST_COLUMNS = ["session_id", "fleet", "robot", "participant", "protocol", "condition", "block", "episode_index",
                   "attempt", "episode_id", "request", "step", "opened_at", "wait_s", "response_s", "takeover_steps",
                   "takeover_s", "certainty", "stale_inputs", "operator", "opened_at_unix"]
"""One row per help request (``askhelp export --requests``)."""

TIME_COLUMNS = {"started_at": "started_at_unix", "ended_at": "ended_at_unix", "t": "t_unix",
                 "opened_at": "opened_at_unix", "shown_at": "shown_at_unix", "submitted_at": "submitted_at_unix"}
"""Timestamp columns (ISO 8601 UTC in the CSV) and the epoch-seconds column each gets."""
