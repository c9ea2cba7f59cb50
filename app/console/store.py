"""The recording of live sessions: one SQLite file in WAL mode, written as things happen.

Every step is committed when it is recorded, so a crash loses nothing that was
acknowledged; episodes get their summary row when they end. The per-episode CSV has
the headless runner's columns plus the session, timestamps and the operator's
response times to help requests.
"""

from __future__ import annotations

import csv
import io
import sqlite3
import threading
import time
from pathlib import Path

from app.episode import EpisodeRecord, StepRecord
from app.runner import CSV_COLUMNS

SCHEMA = """
CREATE TABLE IF NOT EXISTS sessions (
    session_id TEXT PRIMARY KEY, started_at REAL NOT NULL, ended_at REAL,
    scenario TEXT, agent TEXT, gate TEXT, operator TEXT
);
CREATE TABLE IF NOT EXISTS episodes (
    session_id TEXT NOT NULL, episode_index INTEGER NOT NULL, episode_id TEXT NOT NULL,
    started_at REAL NOT NULL, ended_at REAL, status TEXT NOT NULL DEFAULT 'running',
    row_json TEXT, mean_response_s REAL, max_response_s REAL,
    PRIMARY KEY (session_id, episode_index)
);
CREATE TABLE IF NOT EXISTS steps (
    session_id TEXT NOT NULL, episode_index INTEGER NOT NULL, step INTEGER NOT NULL, t REAL NOT NULL,
    x REAL, y REAL, heading REAL, action TEXT, actor TEXT, help_requested INTEGER, collided INTEGER,
    distance_to_goal REAL, response_s REAL,
    PRIMARY KEY (session_id, episode_index, step)
);
"""

CONSOLE_COLUMNS = ["session_id", "episode_index"] + CSV_COLUMNS + [
    "status", "started_at", "ended_at", "mean_response_s", "max_response_s", "help_responses"]


class SessionStore:
    """Thread-safe writer/reader of one recording file."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()
        self._db = sqlite3.connect(self.path, check_same_thread=False, isolation_level=None)
        self._db.execute("PRAGMA journal_mode=WAL")
        self._db.execute("PRAGMA synchronous=NORMAL")
        self._db.executescript(SCHEMA)

    def journal_mode(self) -> str:
        return self._db.execute("PRAGMA journal_mode").fetchone()[0]

    def _write(self, sql: str, args: tuple) -> None:
        with self._lock:
            self._db.execute("BEGIN")
            try:
                self._db.execute(sql, args)
                self._db.execute("COMMIT")
            except Exception:
                self._db.execute("ROLLBACK")
                raise

    def start_session(self, session_id: str, scenario: str, agent: str, gate: str, operator: str = "") -> None:
        self._write("INSERT OR IGNORE INTO sessions VALUES (?, ?, NULL, ?, ?, ?, ?)",
                    (session_id, time.time(), scenario, agent, gate, operator))

    def end_session(self, session_id: str) -> None:
        self._write("UPDATE sessions SET ended_at = ? WHERE session_id = ?", (time.time(), session_id))

    def start_episode(self, session_id: str, index: int, episode_id: str) -> None:
        self._write("INSERT OR REPLACE INTO episodes (session_id, episode_index, episode_id, started_at, status) "
                    "VALUES (?, ?, ?, ?, 'running')", (session_id, index, episode_id, time.time()))

    def record_step(self, session_id: str, index: int, step: StepRecord, response_s: float | None) -> None:
        self._write("INSERT OR REPLACE INTO steps VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                    (session_id, index, step.step, time.time(), step.x, step.y, step.heading, step.action,
                     step.actor, int(step.help_requested), int(step.collided), step.distance_to_goal, response_s))

    def finish_episode(self, session_id: str, index: int, record: EpisodeRecord, status: str = "finished") -> None:
        import json

        with self._lock:
            rows = self._db.execute("SELECT response_s FROM steps WHERE session_id = ? AND episode_index = ? AND "
                                    "response_s IS NOT NULL", (session_id, index)).fetchall()
        responses = [r[0] for r in rows]
        mean_r = sum(responses) / len(responses) if responses else None
        max_r = max(responses) if responses else None
        self._write("UPDATE episodes SET ended_at = ?, status = ?, row_json = ?, mean_response_s = ?, "
                    "max_response_s = ? WHERE session_id = ? AND episode_index = ?",
                    (time.time(), status, json.dumps(record.row()), mean_r, max_r, session_id, index))

    def episodes(self, session_id: str | None = None, finished_only: bool = True) -> list[dict]:
        import json

        q = ("SELECT session_id, episode_index, episode_id, started_at, ended_at, status, row_json, "
             "mean_response_s, max_response_s FROM episodes")
        conds, args = [], []
        if session_id:
            conds.append("session_id = ?")
            args.append(session_id)
        if finished_only:
            conds.append("status = 'finished'")
        if conds:
            q += " WHERE " + " AND ".join(conds)
        q += " ORDER BY started_at, episode_index"
        with self._lock:
            rows = self._db.execute(q, args).fetchall()
            out = []
            for sid, idx, eid, t0, t1, status, row_json, mean_r, max_r in rows:
                n_resp = self._db.execute("SELECT COUNT(*) FROM steps WHERE session_id = ? AND episode_index = ? "
                                          "AND response_s IS NOT NULL", (sid, idx)).fetchone()[0]
                row = json.loads(row_json) if row_json else {"episode_id": eid}
                row.update({"session_id": sid, "episode_index": idx, "status": status, "started_at": t0,
                            "ended_at": t1, "mean_response_s": mean_r, "max_response_s": max_r,
                            "help_responses": n_resp})
                out.append(row)
        return out

    def steps(self, session_id: str, index: int) -> list[dict]:
        with self._lock:
            cur = self._db.execute("SELECT * FROM steps WHERE session_id = ? AND episode_index = ? ORDER BY step",
                                   (session_id, index))
            cols = [c[0] for c in cur.description]
            return [dict(zip(cols, r)) for r in cur.fetchall()]

    def close(self) -> None:
        with self._lock:
            self._db.close()


def episodes_csv(rows: list[dict]) -> str:
    """The per-episode CSV text; the same bytes from the page, the API and the CLI."""
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=CONSOLE_COLUMNS, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (round(v, 6) if isinstance(v, float) else v) for k, v in r.items()})
    return buf.getvalue()


def export_csv(db_path: str | Path, out: str | Path, session_id: str | None = None) -> int:
    """``askhelp export``: write the CSV of finished episodes; returns the row count."""
    path = Path(db_path)
    if not path.exists():
        raise FileNotFoundError(f"{path}: no such recording")
    store = SessionStore(path)
    try:
        rows = store.episodes(session_id)
    finally:
        store.close()
    Path(out).write_text(episodes_csv(rows))
    return len(rows)
