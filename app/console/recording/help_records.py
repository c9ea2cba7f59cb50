"""What the recording keeps of one help request once it closed.

The robot's open request (:class:`app.console.robot.help_request.HelpRequest`) closes as
this record; the store writes it as a row of ``help_requests``. It lives with the
recording, whose shape it is, so the recording never imports a live robot's parts.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class HelpRecord:
    """One help request, once it closed: what the recording keeps of it (seconds throughout)."""

    step: int
    """The episode step (from 1) the robot asked for."""
    opened_at: float
    """When the request opened (epoch seconds)."""
    wait_s: float
    """How long the robot stood waiting for the operator: asking, running, and not the
    robot the operator was on (a robot in a fleet's help queue). 0 for a robot whose
    operator was on it when it asked, as a console of one robot always is."""
    response_s: float | None
    """From the moment the operator was on the asking robot to their first action; None
    when the request closed unanswered."""
    helper_steps: int
    """The helper's actions while it was open: the takeover's length in steps."""
    takeover_s: float
    """From the moment the operator was on the asking robot to the request's end (0 if never)."""
    certainty: float | None
    """The gate's certainty c_t when it asked (gates that have one: the learned gate), else None."""
    stale_inputs: int = 0
    """The operator's actions refused while it was open because they acted on a view the
    robot had left on its own (:class:`StaleInput`)."""
    operator: str = ""
    """The operator who served it: who sent its last action, else who was on the robot
    when it closed (empty: nobody named)."""
