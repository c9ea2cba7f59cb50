"""The recording of live sessions: one SQLite file in WAL mode, written as things happen.

Every step is committed (its own transaction) before it is acknowledged to anyone, so a
crash loses nothing that was acknowledged. An episode is recorded as *attempts*: the
attempt a crash cut short stays in the file, marked ``interrupted`` with its steps,
and the resumed session plays the episode again as the next attempt, so nothing is
dropped and nothing is counted twice.

The per-episode CSV has the headless runner's columns plus the session, its fleet and
robot, participant, condition, block, attempt, timestamps, the operator's response times
to help requests, the robot's waits for the operator and the operator aids the episode
was played with; the per-step CSV has every recorded step, and the per-request CSV every
help request (its wait, response, takeover and the operator's inputs refused as stale). Timestamps are stored as epoch seconds and exported as ISO 8601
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
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from datetime import UTC, datetime
from pathlib import Path

from app.console.recording.columns import (  # re-exported: callers name them here
    CONSOLE_COLUMNS,
    REQUEST_COLUMNS,
    STEP_COLUMNS,
    TIME_COLUMNS,
)
from app.console.recording.help_records import HelpRecord
from app.console.recording.store_rows import RecordingRows
from app.episode.records import EpisodeRecord, StepRecord
from app.measures import metrics
from app.studies.aids import OperatorAids
from app.tools.atomic import write_text_atomic

log = logging.getLogger(__name__)

SCHEMA_VERSION = 7
"""3 added ``episodes.operator_aids``; 4 added the fleet: ``sessions.fleet`` and
``sessions.robot`` (which robot of which fleet played the session), ``steps.wait_s``
and the ``help_requests`` table (each request's wait, response and takeover); 5 added
``help_requests.stale_inputs`` (the operator's actions refused because they acted on a
view the robot had left on its own); 6 added questionnaires: ``sessions.questionnaires`` (a
study session's schedule, app.studies.questionnaires) and the ``questionnaire_pages`` and
``questionnaire_answers`` tables (app.console.questionnaires.records); 7 added the control
room's operators: ``steps.operator`` (who gave a helper's step), ``help_requests.operator``
(who served the request) and ``sessions.operators`` (the operators a protocol fixed,
comma-separated; empty: anyone). An older file is migrated when a console opens it
for writing (the columns and the table are added; the rows already recorded are one
robot's, robot 1, with no waits measured and no stale inputs counted) and read as it is
by export and replay, so recordings from before stay usable."""
READABLE_VERSIONS = (2, 3, 4, 5, 6, 7)
TABLES = frozenset({"sessions", "episodes", "steps"})

SCHEMA = """
CREATE TABLE IF NOT EXISTS sessions (
    session_id TEXT PRIMARY KEY, started_at REAL NOT NULL, ended_at REAL,
    scenario TEXT, agent TEXT, gate TEXT, participant TEXT NOT NULL DEFAULT '',
    protocol TEXT NOT NULL DEFAULT '', plan_json TEXT NOT NULL DEFAULT '[]',
    status TEXT NOT NULL DEFAULT 'running', fleet TEXT NOT NULL DEFAULT '', robot INTEGER NOT NULL DEFAULT 1,
    questionnaires TEXT NOT NULL DEFAULT '', operators TEXT NOT NULL DEFAULT ''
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
    collided INTEGER, distance_to_goal REAL, response_s REAL, wait_s REAL, operator TEXT NOT NULL DEFAULT '',
    PRIMARY KEY (session_id, episode_index, attempt, step)
);
CREATE TABLE IF NOT EXISTS help_requests (
    session_id TEXT NOT NULL, episode_index INTEGER NOT NULL, attempt INTEGER NOT NULL, request INTEGER NOT NULL,
    step INTEGER NOT NULL, opened_at REAL NOT NULL, wait_s REAL NOT NULL, response_s REAL,
    takeover_steps INTEGER NOT NULL, takeover_s REAL NOT NULL, certainty REAL,
    stale_inputs INTEGER NOT NULL DEFAULT 0, operator TEXT NOT NULL DEFAULT '',
    PRIMARY KEY (session_id, episode_index, attempt, request)
);
CREATE TABLE IF NOT EXISTS questionnaire_pages (
    fleet TEXT NOT NULL, due_key TEXT NOT NULL, session_id TEXT NOT NULL, participant TEXT NOT NULL DEFAULT '',
    protocol TEXT NOT NULL DEFAULT '', questionnaire TEXT NOT NULL, kind TEXT NOT NULL, after TEXT NOT NULL,
    block INTEGER, condition TEXT NOT NULL DEFAULT '', definition TEXT NOT NULL, shown_at REAL,
    submitted_at REAL NOT NULL,
    PRIMARY KEY (fleet, due_key)
);
CREATE TABLE IF NOT EXISTS questionnaire_answers (
    fleet TEXT NOT NULL, due_key TEXT NOT NULL, item TEXT NOT NULL, position INTEGER NOT NULL, value TEXT,
    PRIMARY KEY (fleet, due_key, item)
);
"""
MIGRATIONS = (
    (3, "episodes", "operator_aids", "TEXT"),
    (4, "sessions", "fleet", "TEXT NOT NULL DEFAULT ''"),
    (4, "sessions", "robot", "INTEGER NOT NULL DEFAULT 1"),
    (4, "steps", "wait_s", "REAL"),
    (5, "help_requests", "stale_inputs", "INTEGER NOT NULL DEFAULT 0"),
    (6, "sessions", "questionnaires", "TEXT NOT NULL DEFAULT ''"),
    (7, "steps", "operator", "TEXT NOT NULL DEFAULT ''"),
    (7, "help_requests", "operator", "TEXT NOT NULL DEFAULT ''"),
    (7, "sessions", "operators", "TEXT NOT NULL DEFAULT ''"),
)
"""(format, table, column, type): the columns each format added; ``help_requests`` is
made by :data:`SCHEMA` itself (with every column) where it is missing."""




class RecordingError(RuntimeError):
    """The recording file cannot be used (not askhelp's, or from another schema version)."""


class SessionStore(RecordingRows):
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
        if tables and version < SCHEMA_VERSION:
            self._migrate(version)
        self._db.executescript(SCHEMA)
        self._db.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")
        self._version = SCHEMA_VERSION

    def _migrate(self, version: int) -> None:
        """Add the columns formats after ``version`` brought (each only if it is missing)."""
        for since, table, column, kind in MIGRATIONS:
            present = {r[1] for r in self._db.execute(f"PRAGMA table_info({table})")}
            if since > version and present and column not in present:  # a missing table: SCHEMA makes it whole
                self._db.execute(f"ALTER TABLE {table} ADD COLUMN {column} {kind}")
        added = ["operator aids per episode"] * (version < 3) + ["robots, fleets and help requests"] * (version < 4) \
            + ["stale inputs per help request"] * (version < 5) + ["questionnaires"] * (version < 6) \
            + ["operators of steps and requests"]
        log.info("%s: recording format %d migrated to %d (%s)", self.path, version, SCHEMA_VERSION, "; ".join(added))

    @property
    def _has_aids(self) -> bool:
        return self._version >= 3

    @property
    def _has_fleet(self) -> bool:
        return self._version >= 4

    @property
    def _has_stale_inputs(self) -> bool:
        return self._version >= 5

    @property
    def _has_operators(self) -> bool:
        return self._version >= 7

    def has_table(self, name: str) -> bool:
        """Whether the file has this table (a read-only recording from an older format may not)."""
        return bool(self._read("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?", (name,)))

    @contextmanager
    def transaction(self) -> Iterator[sqlite3.Connection]:
        """One write transaction (BEGIN IMMEDIATE ... COMMIT) for records kept beside the
        store's own (a questionnaire page: app.console.questionnaires.records), so a page
        of answers is in the file whole or not at all. Rolled back if the block raises."""
        self._writable()
        with self._lock:
            self._db.execute("BEGIN IMMEDIATE")
            try:
                yield self._db
                self._db.execute("COMMIT")
            except BaseException:
                self._db.execute("ROLLBACK")
                raise

    def rows(self, sql: str, args: tuple = ()) -> list[dict]:
        """A read query's rows as dicts (for the records kept beside the store's own)."""
        with self._lock:
            cur = self._db.execute(sql, args)
            cols = [c[0] for c in cur.description]
            return [dict(zip(cols, r)) for r in cur.fetchall()]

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
            self._version = version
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
                      protocol: str = "", plan: list[dict] | None = None, fleet: str = "", robot: int = 1,
                      questionnaires: str = "", operators: Sequence[str] = ()) -> None:
        """A new session: robot ``robot`` of the fleet ``fleet`` (the sessions that run side
        by side share it) plays ``plan``; ``questionnaires``: the participant's
        questionnaire schedule (JSON, app.studies.questionnaires), if any; ``operators``:
        the only operators who may drive it (a protocol's), if it names them."""
        self._write("INSERT OR IGNORE INTO sessions (session_id, started_at, scenario, agent, gate, participant, "
                    "protocol, plan_json, fleet, robot, questionnaires, operators) "
                    "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                    (session_id, time.time(), scenario, agent, gate, participant, protocol, json.dumps(plan or []),
                     fleet, robot, questionnaires, ",".join(operators)))

    def fleet_sessions(self, session_id: str) -> list[dict]:
        """The sessions of ``session_id``'s fleet, in robot order (just itself when it has
        no fleet, as sessions recorded before fleets have not)."""
        row = self.session(session_id)
        if row is None:
            return []
        if not row.get("fleet"):
            return [row]
        with self._lock:
            cur = self._db.execute("SELECT * FROM sessions WHERE fleet = ? ORDER BY robot", (row["fleet"],))
            cols = [c[0] for c in cur.description]
            return [dict(zip(cols, r)) for r in cur.fetchall()]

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
        # A crashed session still says 'running' (one whose robot process died: 'interrupted');
        # prefer it to one that was stopped.
        rows = self._read("SELECT session_id FROM sessions WHERE status != 'finished' "
                          "ORDER BY status IN ('running', 'interrupted') DESC, started_at DESC LIMIT 1")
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

    def record_step(self, session_id: str, index: int, attempt: int, step: StepRecord, response_s: float | None,
                    wait_s: float | None = None, operator: str = "") -> None:
        """One step; ``response_s`` and ``wait_s`` on the step that first answered a help
        request; ``operator``: who gave a helper's step its action."""
        self._write("INSERT INTO steps (session_id, episode_index, attempt, step, t, x, y, heading, action, actor, "
                    "help_requested, collided, distance_to_goal, response_s, wait_s, operator) "
                    "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                    (session_id, index, attempt, step.step, time.time(), step.x, step.y, step.heading, step.action,
                     step.actor, int(step.help_requested), int(step.collided), step.distance_to_goal, response_s,
                     wait_s, operator))

    def record_request(self, session_id: str, index: int, attempt: int, request: int, rec: HelpRecord) -> None:
        """Help request number ``request`` (from 1) of an attempt, once it closed."""
        self._write("INSERT OR REPLACE INTO help_requests (session_id, episode_index, attempt, request, step, "
                    "opened_at, wait_s, response_s, takeover_steps, takeover_s, certainty, stale_inputs, operator) "
                    "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                    (session_id, index, attempt, request, rec.step, rec.opened_at, rec.wait_s, rec.response_s,
                     rec.helper_steps, rec.takeover_s, rec.certainty, rec.stale_inputs, rec.operator))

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

    def close(self) -> None:
        with self._lock:
            self._db.close()


def iso_utc(t: float | None) -> str | None:
    """Epoch seconds as ISO 8601 UTC with its offset, to the microsecond."""
    if t is None:
        return None
    return datetime.fromtimestamp(t, UTC).isoformat(timespec="microseconds")


def csv_text(rows: list[dict], columns: list[str]) -> str:
    """Rows as CSV text: timestamps as ISO 8601 UTC with their ``*_unix`` twins, floats to 6 places."""
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for r in rows:
        r = dict(r)
        for col, unix in TIME_COLUMNS.items():
            if col in columns and col in r:
                r[unix], r[col] = r[col], iso_utc(r[col])
        w.writerow({k: (round(v, 6) if isinstance(v, float) else v) for k, v in r.items()})
    return buf.getvalue()


def episodes_csv(rows: list[dict]) -> str:
    """The per-episode CSV text; the same bytes from the page, the API and the CLI."""
    return csv_text(rows, CONSOLE_COLUMNS)


def steps_csv(rows: list[dict]) -> str:
    return csv_text(rows, STEP_COLUMNS)


def requests_csv(rows: list[dict]) -> str:
    return csv_text(rows, REQUEST_COLUMNS)


def export_csv(db_path: str | Path, out: str | Path, session_id: str | None = None, participant: str | None = None,
               protocol: str | None = None, per_step: bool = False, per_request: bool = False) -> int:
    """``askhelp export``: write the per-episode (or per-step, or per-help-request) CSV;
    returns the row count."""
    store = SessionStore.open_readonly(db_path)
    try:
        if per_request:
            rows = store.request_rows(session_id, participant, protocol)
            text = requests_csv(rows)
        elif per_step:
            rows = store.step_rows(session_id, participant, protocol)
            text = steps_csv(rows)
        else:
            rows = store.episodes(session_id, participant, protocol)
            text = episodes_csv(rows)
    finally:
        store.close()
    write_text_atomic(out, text)
    return len(rows)
