"""Fitting the operator-time model (:class:`app.measures.metrics.OperatorModel`) to a person.

The defaults of T_switch and T_action come from the Keystroke-Level Model; a console
recording holds what a real operator did, so headless results can be recomputed with
that person's figures:

- **T_switch**, the context switch a handover costs: the recorded response time of each
  help request (from the moment the request was shown to the operator's first action);
- **T_action**, one helper action: the interval between consecutive helper actions
  within one stretch of help.

Both are medians, so one coffee break during a request does not set the figure.
"""

from __future__ import annotations

import statistics
from dataclasses import dataclass
from pathlib import Path

from app.console.recording.store import SessionStore
from app.measures.metrics import OPERATOR, OperatorModel

MAX_ACTION_GAP_S = 10.0
"""Intervals longer than this between two helper actions are pauses, not actions."""


@dataclass(frozen=True)
class OperatorFit:
    model: OperatorModel
    requests: int
    """Help requests with a recorded response (the T_switch sample)."""
    intervals: int
    """Action intervals used (the T_action sample)."""

    def summary(self) -> dict:
        return {"t_switch_s": round(self.model.t_switch_s, 3), "t_action_s": round(self.model.t_action_s, 3),
                "requests": self.requests, "action_intervals": self.intervals,
                "defaults": {"t_switch_s": OPERATOR.t_switch_s, "t_action_s": OPERATOR.t_action_s}}


def fit_operator_model(db: str | Path, session: str | None = None, participant: str | None = None,
                       study: str | None = None) -> OperatorFit:
    """Medians of the recording's response times and helper-action intervals; raises
    ValueError when the recording holds no help to fit from."""
    store = SessionStore.open_readonly(db)
    try:
        rows = store.step_rows(session, participant, study)
    finally:
        store.close()
    responses = [r["response_s"] for r in rows if r["response_s"] is not None]
    intervals: list[float] = []
    prev = None
    for r in rows:
        key = (r["session_id"], r["episode_index"], r["attempt"])
        human = r["actor"] == "human"
        if human and prev is not None and prev[0] == key and prev[1] == r["step"] - 1:
            gap = r["t"] - prev[2]
            if 0 < gap <= MAX_ACTION_GAP_S:
                intervals.append(gap)
        prev = (key, r["step"], r["t"]) if human else None
    if not responses and not intervals:
        raise ValueError(f"{db}: no helper actions recorded to fit an operator model from")
    model = OperatorModel(statistics.median(responses) if responses else OPERATOR.t_switch_s,
                          statistics.median(intervals) if intervals else OPERATOR.t_action_s)
    return OperatorFit(model, len(responses), len(intervals))
