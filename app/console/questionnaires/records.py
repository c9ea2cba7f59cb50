"""Questionnaire answers in the recording: one transaction per submitted page.

A page (one questionnaire, asked once: :class:`app.studies.questionnaires.Due`) is
written whole in one transaction (its definition, who answered it and when, and every
item's value), and the page is acknowledged only after the commit: a console killed
mid-questionnaire keeps every page submitted before, and asks the one not submitted
again on ``--resume``. A page is keyed by the participant's fleet (the sessions that run
side by side share it; a session of one robot has its own) and the due key, so a page
submitted twice (a double click, a page that reconnected) is recorded once: the second
submission writes nothing and is told so.

The export (``askhelp export --questionnaires``) has one row per answer and one per
score (raw and weighted TLX, SUS), scored by :mod:`app.studies.questionnaires` from
the recorded answers and the definition recorded with them, so it needs no protocol file.
"""

from __future__ import annotations

import json
import time
from collections.abc import Mapping

from app.console.recording.store import SessionStore, csv_text
from app.studies.questionnaires import Due, Questionnaire
from app.tools.atomic import write_text_atomic

QUESTIONNAIRE_COLUMNS = ["row", "fleet", "session_id", "participant", "protocol", "questionnaire", "kind", "after",
                         "block", "condition", "due_key", "item", "position", "value", "item_text", "shown_at",
                         "submitted_at", "shown_at_unix", "submitted_at_unix"]
"""``askhelp export --questionnaires``: ``row`` is ``answer`` (``item`` an item id,
``value`` what was answered, empty for an optional item left blank) or ``score``
(``item`` the score's name: raw_tlx, weighted_tlx, sus; ``value`` the score)."""


class QuestionnaireRecords:
    """The questionnaire pages of one recording (a :class:`SessionStore`'s file)."""

    def __init__(self, store: SessionStore) -> None:
        self.store = store

    def _present(self) -> bool:
        return self.store.has_table("questionnaire_pages")

    def answered(self, fleet: str) -> set[str]:
        """The due keys of the pages this fleet's participant has submitted."""
        if not self._present():
            return set()
        return {r["due_key"] for r in self.store.rows("SELECT due_key FROM questionnaire_pages WHERE fleet = ?",
                                                      (fleet,))}

    def record_page(self, fleet: str, due: Due, answers: Mapping[str, object], session_id: str,
                    participant: str = "", protocol: str = "", shown_at: float | None = None) -> bool:
        """Check and record one submitted page in one transaction. Returns False (and
        writes nothing) when this page was recorded already; raises AnswerError naming
        every item that is missing or invalid (nothing is written then either)."""
        q = due.questionnaire
        values = q.check(answers)
        with self.store.transaction() as db:
            if db.execute("SELECT 1 FROM questionnaire_pages WHERE fleet = ? AND due_key = ?",
                          (fleet, due.key)).fetchone():
                return False
            db.execute("INSERT INTO questionnaire_pages (fleet, due_key, session_id, participant, protocol, "
                       "questionnaire, kind, after, block, condition, definition, shown_at, submitted_at) "
                       "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                       (fleet, due.key, session_id, participant, protocol, q.id, q.kind, q.after, due.block,
                        due.condition, json.dumps(q.to_dict()), shown_at, time.time()))
            db.executemany("INSERT INTO questionnaire_answers (fleet, due_key, item, position, value) "
                           "VALUES (?, ?, ?, ?, ?)",
                           [(fleet, due.key, item.id, k, None if values[item.id] is None
                             else json.dumps(values[item.id])) for k, item in enumerate(q.items)])
        return True

    def pages(self, protocol: str | None = None, participant: str | None = None) -> list[dict]:
        """Every recorded page, oldest first, each with its ``answers`` (item id -> value)
        and its ``scores``."""
        if not self._present():
            return []
        q = "SELECT * FROM questionnaire_pages WHERE 1 = 1"
        args: list = []
        for col, val in (("protocol", protocol), ("participant", participant)):
            if val:
                q += f" AND {col} = ?"
                args.append(val)
        pages = self.store.rows(q + " ORDER BY submitted_at, due_key", tuple(args))
        answers = self.store.rows("SELECT fleet, due_key, item, position, value FROM questionnaire_answers "
                                  "ORDER BY fleet, due_key, position")
        by_page: dict[tuple[str, str], dict] = {}
        for a in answers:
            by_page.setdefault((a["fleet"], a["due_key"]), {})[a["item"]] = \
                None if a["value"] is None else json.loads(a["value"])
        for p in pages:
            p["answers"] = by_page.get((p["fleet"], p["due_key"]), {})
            p["questionnaire_def"] = Questionnaire.from_dict(json.loads(p["definition"]))
            p["scores"] = p["questionnaire_def"].scores(p["answers"])
        return pages

    def export_rows(self, protocol: str | None = None, participant: str | None = None,
                    session_id: str | None = None) -> list[dict]:
        """The export's rows (:data:`QUESTIONNAIRE_COLUMNS`): a page's answers in item
        order, then its scores."""
        out = []
        for p in self.pages(protocol, participant):
            if session_id and p["session_id"] != session_id:
                continue
            base = {k: p[k] for k in ("fleet", "session_id", "participant", "protocol", "questionnaire", "kind",
                                      "after", "block", "condition", "due_key", "shown_at", "submitted_at")}
            for k, item in enumerate(p["questionnaire_def"].items):
                out.append({**base, "row": "answer", "item": item.id, "position": k, "value": p["answers"].get(item.id),
                            "item_text": item.text})
            for name, score in p["scores"].items():
                out.append({**base, "row": "score", "item": name, "position": None, "value": score, "item_text": ""})
        return out


def questionnaires_csv(rows: list[dict]) -> str:
    return csv_text(rows, QUESTIONNAIRE_COLUMNS)


def export_questionnaires(db_path: str, out: str, session_id: str | None = None, participant: str | None = None,
                          protocol: str | None = None) -> int:
    """``askhelp export --questionnaires``: write the answers-and-scores CSV; returns the row count."""
    store = SessionStore.open_readonly(db_path)
    try:
        rows = QuestionnaireRecords(store).export_rows(protocol, participant, session_id)
    finally:
        store.close()
    write_text_atomic(out, questionnaires_csv(rows))
    return len(rows)
