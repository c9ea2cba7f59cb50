"""Reading a recording's rows: per episode, per step and per help request, as the exports
and the study analysis want them. A mixin of :class:`app.console.recording.store.SessionStore`
(its connection, its lock and the format it opened), kept apart from the writer."""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence

from app.console.recording.columns import ENDED, REQUEST_COLUMNS, STEP_COLUMNS, TIME_COLUMNS
from app.studies.aids import OperatorAids


class RecordingRows:
    """The read queries of a recording (see the module)."""

    def episode_aids(self, session_id: str, index: int, attempt: int) -> OperatorAids | None:
        """The operator aids an attempt was played with; None if it was recorded before
        the aids existed (or is not in the file)."""
        if not self._has_aids:
            return None
        rows = self._read("SELECT operator_aids FROM episodes WHERE session_id = ? AND episode_index = ? AND "
                          "attempt = ?", (session_id, index, attempt))
        return OperatorAids.from_record(rows[0][0]) if rows and rows[0][0] else None

    def completed_indices(self, session_id: str) -> set[int]:
        """Plan positions whose episode was played to its end (finished or skipped)."""
        return {r[0] for r in self._read("SELECT DISTINCT episode_index FROM episodes WHERE session_id = ? AND "
                                         "status IN ('finished', 'skipped')", (session_id,))}

    def episodes(self, session_id: str | None = None, participant: str | None = None, protocol: str | None = None,
                 statuses: Iterable[str] = ENDED, sessions: Sequence[str] | None = None) -> list[dict]:
        """Per-episode rows (one per ended attempt), oldest first, filtered as asked
        (``sessions``: any of these, such as a fleet's). The aid columns are empty for
        attempts recorded before the aids existed."""
        statuses = tuple(statuses)
        aids = "e.operator_aids" if self._has_aids else "NULL"
        of_attempt = ("FROM help_requests h WHERE h.session_id = e.session_id AND h.episode_index = e.episode_index "
                      "AND h.attempt = e.attempt")
        waits = (f"(SELECT SUM(h.wait_s) {of_attempt}), (SELECT AVG(h.wait_s) {of_attempt}), "
                 f"(SELECT MAX(h.wait_s) {of_attempt})") if self._has_fleet else "NULL, NULL, NULL"
        q = (f"SELECT e.session_id, {self._fleet_columns}, s.participant, s.protocol, e.condition, e.block, "
             "e.episode_index, e.attempt, "
             f"e.episode_id, e.started_at, e.ended_at, e.status, e.row_json, e.mean_response_s, e.max_response_s, "
             f"{aids}, "
             "(SELECT COUNT(*) FROM steps t WHERE t.session_id = e.session_id AND t.episode_index = e.episode_index "
             f" AND t.attempt = e.attempt AND t.response_s IS NOT NULL), {waits} "
             "FROM episodes e JOIN sessions s ON s.session_id = e.session_id "
             f"WHERE e.status IN ({', '.join('?' * len(statuses))})")
        args: list = list(statuses)
        q += _filters("e.session_id", session_id, participant, protocol, sessions, args)
        q += " ORDER BY s.started_at, e.episode_index, e.attempt"
        out = []
        for (sid, fleet, robot, part, proto, cond, block, idx, attempt, eid, t0, t1, status, row_json, mean_r, max_r,
             aids_json, n_resp, total_w, mean_w, max_w) in self._read(q, tuple(args)):
            row = json.loads(row_json) if row_json else {}
            row.setdefault("episode_id", eid)
            row.update({"session_id": sid, "fleet": fleet, "robot": robot, "participant": part, "protocol": proto,
                        "condition": cond, "block": block, "episode_index": idx, "attempt": attempt, "status": status,
                        "started_at": t0, "ended_at": t1, "mean_response_s": mean_r, "max_response_s": max_r,
                        "help_responses": n_resp, "total_wait_s": total_w, "mean_wait_s": mean_w,
                        "max_wait_s": max_w})
            if aids_json:
                row.update(OperatorAids.from_record(aids_json).columns())
            out.append(row)
        return out

    def steps(self, session_id: str, index: int, attempt: int | None = None) -> list[dict]:
        """Recorded steps of one attempt (the latest when ``attempt`` is None)."""
        if attempt is None:
            attempt = self._read("SELECT MAX(attempt) FROM episodes WHERE session_id = ? AND episode_index = ?",
                                 (session_id, index))[0][0] or 1
        with self._lock:
            cur = self._db.execute("SELECT * FROM steps WHERE session_id = ? AND episode_index = ? AND attempt = ? "
                                   "ORDER BY step", (session_id, index, attempt))
            cols = [c[0] for c in cur.description]
            return [dict(zip(cols, r)) for r in cur.fetchall()]

    def step_rows(self, session_id: str | None = None, participant: str | None = None,
                  protocol: str | None = None, sessions: Sequence[str] | None = None) -> list[dict]:
        wait = "t.wait_s" if self._has_fleet else "NULL"
        operator = "t.operator" if self._has_operators else "''"
        q = (f"SELECT t.session_id, {self._fleet_columns}, s.participant, s.protocol, e.condition, e.block, "
             "t.episode_index, t.attempt, "
             "e.episode_id, t.step, t.t, t.x, t.y, t.heading, t.action, t.actor, t.help_requested, t.collided, "
             f"t.distance_to_goal, t.response_s, {wait}, {operator} FROM steps t "
             "JOIN episodes e ON e.session_id = t.session_id AND e.episode_index = t.episode_index "
             "AND e.attempt = t.attempt JOIN sessions s ON s.session_id = t.session_id WHERE 1 = 1")
        args: list = []
        q += _filters("t.session_id", session_id, participant, protocol, sessions, args)
        q += " ORDER BY s.started_at, t.episode_index, t.attempt, t.step"
        columns = [c for c in STEP_COLUMNS if c not in TIME_COLUMNS.values()]
        return [dict(zip(columns, r, strict=True)) for r in self._read(q, tuple(args))]

    def request_rows(self, session_id: str | None = None, participant: str | None = None,
                     protocol: str | None = None, sessions: Sequence[str] | None = None) -> list[dict]:
        """One row per recorded help request (none in recordings from before the fleet)."""
        if not self._has_fleet:
            return []
        q = (f"SELECT h.session_id, {self._fleet_columns}, s.participant, s.protocol, e.condition, e.block, "
             "h.episode_index, h.attempt, e.episode_id, h.request, h.step, h.opened_at, h.wait_s, h.response_s, "
             f"h.takeover_steps, h.takeover_s, h.certainty, {'h.stale_inputs' if self._has_stale_inputs else 'NULL'}, "
             f"{'h.operator' if self._has_operators else chr(39) * 2} "
             "FROM help_requests h "
             "JOIN episodes e ON e.session_id = h.session_id AND e.episode_index = h.episode_index "
             "AND e.attempt = h.attempt JOIN sessions s ON s.session_id = h.session_id WHERE 1 = 1")
        args: list = []
        q += _filters("h.session_id", session_id, participant, protocol, sessions, args)
        q += " ORDER BY s.started_at, h.episode_index, h.attempt, h.request"
        columns = [c for c in REQUEST_COLUMNS if c not in TIME_COLUMNS.values()]
        return [dict(zip(columns, r, strict=True)) for r in self._read(q, tuple(args))]

    @property
    def _fleet_columns(self) -> str:
        """The session's fleet and robot: a recording from before fleets is one robot's, robot 1."""
        return "s.fleet, s.robot" if self._has_fleet else "'', 1"


def _filters(session_col: str, session_id: str | None, participant: str | None, protocol: str | None,
             sessions: Sequence[str] | None, args: list) -> str:
    """The WHERE clauses (ANDed, with their arguments appended to ``args``) of a row query."""
    q = ""
    for col, val in ((session_col, session_id), ("s.participant", participant), ("s.protocol", protocol)):
        if val:
            q += f" AND {col} = ?"
            args.append(val)
    if sessions is not None:
        q += f" AND {session_col} IN ({', '.join('?' * len(sessions)) or 'NULL'})"
        args.extend(sessions)
    return q
