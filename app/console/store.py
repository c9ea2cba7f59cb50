"""The recording of live sessions: one SQLite file in WAL mode, written as things happen.

Every step is committed (its own transaction) before it is acknowledged to anyone, so a
crash loses nothing that was acknowledged. An episode is recorded as *attempts*: the
attempt a crash cut short stays in the file, marked ``interrupted`` with its steps,
and the resumed session plays the episode again as the next attempt, so nothing is
dropped and nothing is counted twice.

The per-episode CSV has the headless runner's columns plus the session, participant,
condition, block, attempt, timestamps, the operator's response times to help
requests and the operator aids the episode was played with; the per-step CSV has
every recorded step. Timestamps are stored as epoch seconds and exported as ISO 8601
UTC (``2026-12-13T08:25:54.123456+00:00``), which every spreadsheet and
``datetime.fromisoformat`` reads without a guess at the time zone; the epoch seconds
follow as ``*_unix`` columns at the end of the row.

Export and replay open the file read-only (:meth:`SessionStore.open_readonly`): they
run no schema statements and cannot change a recording a console is still writing,
or one kept as study data.
"""

from __future__ import annotations

import csv
import io
import json
import logging
import sqlite3
import threading
import time
from collections.abc import Iterable, Sequence
from datetime import UTC, datetime
from pathlib import Path

from app import metrics
from app.atomic import write_text_atomic
from app.records import CSV_COLUMNS, EpisodeRecord, StepRecord
from app.studies.aids import AID_COLUMNS, OperatorAids

log = logging.getLogger(__name__)

SCHEMA_VERSION = 3
"""3 added ``episodes.operator_aids``. A format-2 file is migrated when a console opens it
for writing (the column is added, empty for the attempts already recorded) and read as
it is by export and replay, so recordings made before the aids existed stay usable."""
READABLE_VERSIONS = (2, 3)
TABLES = frozenset({"sessions", "episodes", "steps"})

SCHEMA = """
CREATE TABLE IF NOT EXISTS sessions (
    session_id TEXT PRIMARY KEY, started_at REAL NOT NULL, ended_at REAL,
    scenario TEXT, agent TEXT, gate TEXT, participant TEXT NOT NULL DEFAULT '',
    protocol TEXT NOT NULL DEFAULT '', plan_json TEXT NOT NULL DEFAULT '[]',
    status TEXT NOT NULL DEFAULT 'running'
);
CREATE TABLE IF NOT EXISTS episodes (
    session_id TEXT NOT NULL, episode_index INTEGER NOT NULL, attempt INTEGER NOT NULL,
    episode_id TEXT NOT NULL, condition TEXT NOT NULL DEFAULT '', block INTEGER NOT NULL DEFAULT 0,
    started_at REAL NOT NULL, ended_at REAL, status TEXT NOT NULL DEFAULT 'running',
    row_json TEXT, mean_response_s REAL, max_response_s REAL, operator_aids TEXT,
    PRIMARY KEY (session_id, episode_index, attempt)
);
CREATE TABLE IF NOT EXISTS steps (
    session_id TEXT NOT NULL, episode_index INTEGER NOT NULL, attempt INTEGER NOT NULL, step INTEGER NOT NULL,
    t REAL NOT NULL, x REAL, y REAL, heading REAL, action TEXT, actor TEXT, help_requested INTEGER,
    collided INTEGER, distance_to_goal REAL, response_s REAL,
    PRIMARY KEY (session_id, episode_index, attempt, step)
);
"""

ENDED = ("finished", "skipped", "interrupted")
"""Attempt statuses that get a CSV row; a ``running`` attempt is still being played."""

CONSOLE_COLUMNS = ["session_id", "participant", "protocol", "condition", "block", "episode_index", "attempt"] + [
    c for c in CSV_COLUMNS] + ["status", "started_at", "ended_at", "mean_response_s", "max_response_s",
                               "help_responses", *AID_COLUMNS, "started_at_unix", "ended_at_unix"]

STEP_COLUMNS = ["session_id", "participant", "protocol", "condition", "block", "episode_index", "attempt",
                "episode_id", "step", "t", "x", "y", "heading", "action", "actor", "help_requested", "collided",
                "distance_to_goal", "response_s", "t_unix"]

_TIME_COLUMNS = {"started_at": "started_at_unix", "ended_at": "ended_at_unix", "t": "t_unix"}
"""Timestamp columns (ISO 8601 UTC in the CSV) and the epoch-seconds column each gets."""


class RecordingError(RuntimeError):
    """The recording file cannot be used (not askhelp's, or from another schema version)."""


class SessionStore:
    """Thread-safe writer/reader of one recording file.

    ``readonly=True`` opens an existing recording for reading only (SQLite's
    ``mode=ro``): nothing is created, no schema statement runs, and every write raises
    :class:`RecordingError`."""

    def __init__(self, path: str | Path, readonly: bool = False) -> None:
        self.path = Path(path)
        self.readonly = readonly
        self._lock = threading.Lock()
        if readonly:
            self._db = self._connect_readonly()
            return
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._db = sqlite3.connect(self.path, check_same_thread=False, isolation_level=None)
        try:
            self._db.execute("PRAGMA journal_mode=WAL")
            # NORMAL in WAL mode: a committed transaction survives a process crash (the
            # risk this file guards against); only a power cut can lose the last ones.
            self._db.execute("PRAGMA synchronous=NORMAL")
            version = self._db.execute("PRAGMA user_version").fetchone()[0]
            tables = {r[0] for r in self._db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        except sqlite3.DatabaseError as exc:
            self._db.close()
            raise RecordingError(f"{self.path}: not an askhelp recording ({exc})") from None
        if tables and version not in READABLE_VERSIONS:
            self._db.close()
            raise RecordingError(f"{self.path}: recording format {version}, this askhelp reads {SCHEMA_VERSION}; "
                                 f"record to a new file (--db)")
        if tables and version == 2:
            self._db.execute("ALTER TABLE episodes ADD COLUMN operator_aids TEXT")
            log.info("%s: recording format 2 migrated to %d (operator aids per episode)", self.path, SCHEMA_VERSION)
        self._db.executescript(SCHEMA)
        self._db.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")
        self._has_aids = True

    @classmethod
    def open_readonly(cls, path: str | Path) -> SessionStore:
        return cls(path, readonly=True)

    def _connect_readonly(self) -> sqlite3.Connection:
        """A ``mode=ro`` connection, checked to be an askhelp recording of this version.

        A WAL-mode file read this way needs its ``-shm`` file writable, or creatable in
        the folder; SQLite then reads the committed rows still in ``-wal`` (a console
        that was killed leaves them there). In a folder this process cannot write, a
        file with no ``-wal`` holds every committed row itself and is read as immutable;
        one with a ``-wal`` cannot be read without losing rows, so that is an error."""
        if not self.path.is_file():
            raise RecordingError(f"{self.path}: no such recording")
        uri = self.path.resolve().as_uri()
        wal = self.path.with_name(self.path.name + "-wal")
        attempts = [f"{uri}?mode=ro"] + ([] if wal.exists() else [f"{uri}?mode=ro&immutable=1"])
        reason = ""
        for target in attempts:
            db = None
            try:
                db = sqlite3.connect(target, uri=True, check_same_thread=False, isolation_level=None)
                version = db.execute("PRAGMA user_version").fetchone()[0]
                tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
            except sqlite3.DatabaseError as exc:
                if db is not None:
                    db.close()
                reason = str(exc)
                if isinstance(exc, sqlite3.OperationalError) and "readonly" in reason:
                    continue  # no writable -shm: try the immutable form, if it is safe
                raise RecordingError(f"{self.path}: not an askhelp recording ({exc})") from None
            if not TABLES <= tables:
                db.close()
                raise RecordingError(f"{self.path}: not an askhelp recording (it has no sessions, episodes and "
                                     f"steps tables)")
            if version not in READABLE_VERSIONS:
                db.close()
                raise RecordingError(f"{self.path}: recording format {version}, this askhelp reads {SCHEMA_VERSION}")
            self._has_aids = version >= 3
            log.debug("opened %s read-only (%s)", self.path, target.split("?", 1)[1])
            return db
        raise RecordingError(f"{self.path}: cannot be read without write access to its folder: it was not closed "
                             f"cleanly and {wal.name} holds committed rows ({reason})")

    def journal_mode(self) -> str:
        return self._db.execute("PRAGMA journal_mode").fetchone()[0]

    def _writable(self) -> None:
        if self.readonly:
            raise RecordingError(f"{self.path}: opened read-only; nothing can be written to it")

    def _write(self, sql: str, args: tuple) -> None:
        self._writable()
        with self._lock:
            self._db.execute("BEGIN IMMEDIATE")
            try:
                self._db.execute(sql, args)
                self._db.execute("COMMIT")
            except Exception:
                self._db.execute("ROLLBACK")
                raise

    def _read(self, sql: str, args: tuple = ()) -> list[tuple]:
        with self._lock:
            return self._db.execute(sql, args).fetchall()

    # -- sessions -------------------------------------------------------------------
    def start_session(self, session_id: str, scenario: str, agent: str, gate: str, participant: str = "",
                      protocol: str = "", plan: list[dict] | None = None) -> None:
        self._write("INSERT OR IGNORE INTO sessions (session_id, started_at, scenario, agent, gate, participant, "
                    "protocol, plan_json) VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                    (session_id, time.time(), scenario, agent, gate, participant, protocol, json.dumps(plan or [])))

    def end_session(self, session_id: str, status: str = "finished") -> None:
        self._write("UPDATE sessions SET ended_at = ?, status = ? WHERE session_id = ?",
                    (time.time(), status, session_id))

    def reopen_session(self, session_id: str) -> None:
        self._write("UPDATE sessions SET ended_at = NULL, status = 'running' WHERE session_id = ?", (session_id,))

    def session(self, session_id: str) -> dict | None:
        with self._lock:
            cur = self._db.execute("SELECT * FROM sessions WHERE session_id = ?", (session_id,))
            row = cur.fetchone()
            return dict(zip([c[0] for c in cur.description], row)) if row else None

    def sessions(self) -> list[dict]:
        with self._lock:
            cur = self._db.execute("SELECT * FROM sessions ORDER BY started_at")
            cols = [c[0] for c in cur.description]
            return [dict(zip(cols, r)) for r in cur.fetchall()]

    def latest_unfinished(self) -> str | None:
        # A crashed session still says 'running'; prefer it to one that was stopped.
        rows = self._read("SELECT session_id FROM sessions WHERE status != 'finished' "
                          "ORDER BY status = 'running' DESC, started_at DESC LIMIT 1")
        return rows[0][0] if rows else None

    # -- episodes and steps -----------------------------------------------------------
    def start_episode(self, session_id: str, index: int, episode_id: str, condition: str = "", block: int = 0,
                      aids: OperatorAids | None = None) -> int:
        """Open a new attempt at episode ``index``, played with the operator ``aids``;
        returns its attempt number (1, 2, ...)."""
        self._writable()
        with self._lock:
            self._db.execute("BEGIN IMMEDIATE")
            try:
                prev = self._db.execute("SELECT MAX(attempt) FROM episodes WHERE session_id = ? AND "
                                        "episode_index = ?", (session_id, index)).fetchone()[0]
                attempt = (prev or 0) + 1
                self._db.execute("INSERT INTO episodes (session_id, episode_index, attempt, episode_id, condition, "
                                 "block, started_at, status, operator_aids) VALUES (?, ?, ?, ?, ?, ?, ?, 'running', ?)",
                                 (session_id, index, attempt, episode_id, condition, block, time.time(),
                                  (aids or OperatorAids()).model_dump_json()))
                self._db.execute("COMMIT")
            except Exception:
                self._db.execute("ROLLBACK")
                raise
        return attempt

    def record_step(self, session_id: str, index: int, attempt: int, step: StepRecord, response_s: float | None
                    ) -> None:
        self._write("INSERT INTO steps VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                    (session_id, index, attempt, step.step, time.time(), step.x, step.y, step.heading, step.action,
                     step.actor, int(step.help_requested), int(step.collided), step.distance_to_goal, response_s))

    def _responses(self, session_id: str, index: int, attempt: int) -> list[float]:
        return [r[0] for r in self._read("SELECT response_s FROM steps WHERE session_id = ? AND episode_index = ? "
                                         "AND attempt = ? AND response_s IS NOT NULL", (session_id, index, attempt))]

    def finish_episode(self, session_id: str, index: int, attempt: int, record: EpisodeRecord,
                       status: str = "finished") -> None:
        responses = self._responses(session_id, index, attempt)
        self._write("UPDATE episodes SET ended_at = ?, status = ?, row_json = ?, mean_response_s = ?, "
                    "max_response_s = ? WHERE session_id = ? AND episode_index = ? AND attempt = ?",
                    (time.time(), status, json.dumps(record.row()),
                     sum(responses) / len(responses) if responses else None, max(responses) if responses else None,
                     session_id, index, attempt))

    def mark_interrupted(self, session_id: str) -> list[tuple[int, int]]:
        """Mark the session's open attempts as interrupted (after a crash), with what their
        recorded steps say; returns their (episode index, attempt)."""
        open_ = self._read("SELECT episode_index, attempt FROM episodes WHERE session_id = ? AND status = 'running'",
                           (session_id,))
        for index, attempt in open_:
            rows = self._read("SELECT actor, help_requested, collided, x, y, distance_to_goal, step FROM steps "
                              "WHERE session_id = ? AND episode_index = ? AND attempt = ? ORDER BY step",
                              (session_id, index, attempt))
            human = sum(1 for r in rows if r[0] == "human")
            partial = {"steps": len(rows), "human_steps": human, "agent_steps": len(rows) - human,
                       "interaction_rate": metrics.interaction_rate(human, len(rows)),
                       "collisions": sum(r[2] for r in rows), "success": False, "spl": 0.0,
                       "final_distance": rows[-1][5] if rows else None}
            responses = self._responses(session_id, index, attempt)
            last_t = self._read("SELECT MAX(t) FROM steps WHERE session_id = ? AND episode_index = ? AND attempt = ?",
                                (session_id, index, attempt))[0][0]
            self._write("UPDATE episodes SET status = 'interrupted', ended_at = ?, row_json = ?, mean_response_s = ?, "
                        "max_response_s = ? WHERE session_id = ? AND episode_index = ? AND attempt = ?",
                        (last_t, json.dumps(partial), sum(responses) / len(responses) if responses else None,
                         max(responses) if responses else None, session_id, index, attempt))
        return [(int(i), int(a)) for i, a in open_]

    def episode_aids(self, session_id: str, index: int, attempt: int) -> OperatorAids | None:
        """The operator aids an attempt was played with; None if it was recorded before
        the aids existed (or is not in the file)."""
        if not self._has_aids:
            return None
        rows = self._read("SELECT operator_aids FROM episodes WHERE session_id = ? AND episode_index = ? AND "
                          "attempt = ?", (session_id, index, attempt))
        return OperatorAids.model_validate_json(rows[0][0]) if rows and rows[0][0] else None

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
        q = ("SELECT e.session_id, s.participant, s.protocol, e.condition, e.block, e.episode_index, e.attempt, "
             f"e.episode_id, e.started_at, e.ended_at, e.status, e.row_json, e.mean_response_s, e.max_response_s, "
             f"{aids}, "
             "(SELECT COUNT(*) FROM steps t WHERE t.session_id = e.session_id AND t.episode_index = e.episode_index "
             " AND t.attempt = e.attempt AND t.response_s IS NOT NULL) "
             "FROM episodes e JOIN sessions s ON s.session_id = e.session_id "
             f"WHERE e.status IN ({', '.join('?' * len(statuses))})")
        args: list = list(statuses)
        q += _filters("e.session_id", session_id, participant, protocol, sessions, args)
        q += " ORDER BY s.started_at, e.episode_index, e.attempt"
        out = []
        for (sid, part, proto, cond, block, idx, attempt, eid, t0, t1, status, row_json, mean_r, max_r, aids_json,
             n_resp) in self._read(q, tuple(args)):
            row = json.loads(row_json) if row_json else {}
            row.setdefault("episode_id", eid)
            row.update({"session_id": sid, "participant": part, "protocol": proto, "condition": cond,
                        "block": block, "episode_index": idx, "attempt": attempt, "status": status,
                        "started_at": t0, "ended_at": t1, "mean_response_s": mean_r, "max_response_s": max_r,
                        "help_responses": n_resp})
            if aids_json:
                row.update(OperatorAids.model_validate_json(aids_json).columns())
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
        q = ("SELECT t.session_id, s.participant, s.protocol, e.condition, e.block, t.episode_index, t.attempt, "
             "e.episode_id, t.step, t.t, t.x, t.y, t.heading, t.action, t.actor, t.help_requested, t.collided, "
             "t.distance_to_goal, t.response_s FROM steps t "
             "JOIN episodes e ON e.session_id = t.session_id AND e.episode_index = t.episode_index "
             "AND e.attempt = t.attempt JOIN sessions s ON s.session_id = t.session_id WHERE 1 = 1")
        args: list = []
        q += _filters("t.session_id", session_id, participant, protocol, sessions, args)
        q += " ORDER BY s.started_at, t.episode_index, t.attempt, t.step"
        columns = [c for c in STEP_COLUMNS if c not in _TIME_COLUMNS.values()]
        return [dict(zip(columns, r, strict=True)) for r in self._read(q, tuple(args))]

    def close(self) -> None:
        with self._lock:
            self._db.close()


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


def iso_utc(t: float | None) -> str | None:
    """Epoch seconds as ISO 8601 UTC with its offset, to the microsecond."""
    if t is None:
        return None
    return datetime.fromtimestamp(t, UTC).isoformat(timespec="microseconds")


def _csv(rows: list[dict], columns: list[str]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for r in rows:
        r = dict(r)
        for col, unix in _TIME_COLUMNS.items():
            if col in columns and col in r:
                r[unix], r[col] = r[col], iso_utc(r[col])
        w.writerow({k: (round(v, 6) if isinstance(v, float) else v) for k, v in r.items()})
    return buf.getvalue()


def episodes_csv(rows: list[dict]) -> str:
    """The per-episode CSV text; the same bytes from the page, the API and the CLI."""
    return _csv(rows, CONSOLE_COLUMNS)


def steps_csv(rows: list[dict]) -> str:
    return _csv(rows, STEP_COLUMNS)


def export_csv(db_path: str | Path, out: str | Path, session_id: str | None = None, participant: str | None = None,
               protocol: str | None = None, per_step: bool = False) -> int:
    """``askhelp export``: write the per-episode (or per-step) CSV; returns the row count."""
    store = SessionStore.open_readonly(db_path)
    try:
        if per_step:
            rows = store.step_rows(session_id, participant, protocol)
            text = steps_csv(rows)
        else:
            rows = store.episodes(session_id, participant, protocol)
            text = episodes_csv(rows)
    finally:
        store.close()
    write_text_atomic(out, text)
    return len(rows)
