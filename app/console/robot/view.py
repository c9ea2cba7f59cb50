"""What a robot shows: its state as the page and the API report it, its tile's line and
its trajectory for the coordinator's map. A mixin of :class:`app.console.robot.robot.Robot`,
whose lock (``_cv``) and state it reads."""

from __future__ import annotations

import math

from app.console.robot.state import TILE_FIELDS
from app.episode.loop import EpisodeRun
from app.measures import metrics
from app.studies.protocol import PlanItem


class RobotView:
    """The reading half of a robot (its attributes are the robot's)."""

    def trajectory(self) -> list[tuple[float, float]]:
        """The current episode's positions so far (the coordinator's map; never the operator's)."""
        run = self._run
        if run is None:
            return []
        return [tuple(run.episode.start)] + [(s.x, s.y) for s in list(run.record.trajectory)]

    def state(self) -> dict:
        """The session as the page and the API report it (without the desk's fields): the
        fields of :class:`~app.console.robot.state.RobotState`, as JSON-ready data. Built as
        a plain dict: it is rebuilt for every pushed frame, and validating it there would
        cost the operator's frame path for nothing a test cannot check once."""
        with self._cv:
            run = self._run
            item = self._stream.current()
            shown = item or self._stream.first
            st = {"session_id": self.session_id, "robot": self.number, "status": self._life.state.value,
                  "pause_reason": self._life.pause_reason,
                  "mode": "help" if self._help.open else "autonomous", "help_requested": self._help.open,
                  "episode_number": self._stream.index + 1, "episodes_total": len(self._stream),
                  "participant": self.participant, "protocol": self.protocol,
                  "condition": item.condition if item else "", "block": item.block if item else 0,
                  "attempt": self._stream.attempt, "agent": shown.agent, "gate": shown.gate,
                  "step_rate_hz": self.settings.step_rate_hz, "frame_seq": self.camera.seq,
                  "last_episode": self._last_summary, "error": self._life.error,
                  "takeover": self._takeover_state(run, shown), "operator_aids": self._aids.model_dump(),
                  "waiting": self._help.waiting, "waiting_since": self._help.queued_at_unix,
                  "certainty": None if self._help.certainty is None else round(self._help.certainty, 3),
                  "calibration": self.calibration.state()}
            if run is not None:
                rec = run.record
                x, y, heading = self.sim.pose()
                distance, angle = (float(v) for v in run.observation["pointgoal_with_gps_compass"])
                st.update({"episode_id": run.episode.episode_id, "position": [round(x, 3), round(y, 3)],
                           "heading_deg": round(math.degrees(heading), 1),
                           "goal": list(run.episode.goal),
                           "distance_to_goal": round(distance, 3),
                           "goal_angle_deg": round(math.degrees(angle), 1),
                           "steps": rec.steps, "human_steps": rec.human_steps,
                           "interaction_rate": round(metrics.interaction_rate(rec.human_steps, rec.steps), 3)})
        return st  # RobotState's fields (tests/console/test_console_desk.py validates it against the declaration)

    def tile_state(self) -> dict:
        """The robot's line in the fleet: what its tile on the page shows."""
        st = self.state()
        return {k: st[k] for k in TILE_FIELDS if k in st}

    @staticmethod
    def _takeover_state(run: EpisodeRun | None, item: PlanItem) -> dict:
        """How help is given in this episode, and the takeover the helper is in."""
        take = run.open_takeover if run is not None else None
        last = run.last_released_by if run is not None else None
        return {"mode": item.takeover, "open": take is not None, "steps": take.steps if take else 0,
                "last_released_by": {"helper": "operator"}.get(last, last)}
        # No running time here: the state is pushed whenever it changes, and a clock would
        # change it every tenth of a second; the page keeps the takeover's time itself.
