"""``askhelp study report``: a study's results as one HTML file and a CSV a coordinator can use.

The report answers the questions every study asks of its per-episode CSV: per
condition, success, SPL, interaction rate, handovers, operator time and the
operators' response times, with intervals over participants; how they spread across
participants; whether condition order (the Latin square) or the block mattered; and
whether one condition differs from another with each participant compared with
themselves; and, where the protocol asks questionnaires, what participants said
(NASA-TLX and SUS scores per condition, with the same intervals and paired tests:
:mod:`app.studies.questionnaire_analysis`). It works on a study in progress (it says who and what is missing) and
leaves out attempts a crash cut short, counting them.

``report.html`` is self-contained (inline styles, plots as base64 PNG, no script), so
it can be mailed or archived with the data; ``summary.csv`` holds the per-condition
numbers. The same recording gives the same bytes: the intervals use a fixed seed and
nothing in the report depends on the clock. Everything taken from the recording is
HTML-escaped (participant, study and condition names are whatever people typed).

This module makes the report and writes it; the page's sections are
:mod:`app.studies.report_page`'s, its figures :mod:`app.studies.report_plots`' and the
way each value is written into a table :mod:`app.studies.report_cells`'.
"""

from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path

from app.studies import analysis
from app.studies.analysis import ReportError, StudyAnalysis, StudyNotRecorded
from app.studies.protocol import Protocol
from app.studies.questionnaire_analysis import QuestionnaireAnalysis, analyse_questionnaires
from app.studies.questionnaires import SCORE_LABELS
from app.studies.report_page import render_html
from app.tools.atomic import write_text_atomic

__all__ = ["ReportError", "StudyNotRecorded", "StudyReport", "build_report", "protocol_for", "render_html",
           "write_report"]


@dataclass(frozen=True)
class StudyReport:
    analysis: StudyAnalysis
    html: str
    summary_csv: str
    questionnaires: QuestionnaireAnalysis | None = None

    def headline(self) -> str:
        """One line for the terminal: how much of the study the report covers."""
        d = self.analysis.data
        started = [p for p in d.participants if p.started]
        missing = sum(len(p.missing) for p in d.participants)
        left = sum(p.interrupted + p.unfinished + p.skipped + p.repeated for p in d.participants)
        return (f"{d.name}: {len(d.episodes)} finished episode(s) from {len(started)} of {len(d.participants)} "
                f"participant(s); {missing} planned episode(s) missing, {left} attempt(s) left out")


def build_report(recording: analysis.StudyRecording, name: str, protocol: Protocol | None = None,
                 protocol_note: str = "", questionnaire_pages: list[dict] | None = None) -> StudyReport:
    """The report of study ``name`` in ``recording`` (the console's store, read-only is
    enough). ``protocol`` lists the participants who have not started yet;
    ``questionnaire_pages``: the study's recorded questionnaire pages
    (app.console.questionnaires.records), whose scores the report adds."""
    result = analysis.analyse(analysis.load_study(recording, name, protocol, protocol_note))
    said = _questionnaires(result, protocol, questionnaire_pages or [])
    return StudyReport(result, render_html(result, said), analysis.summary_csv(result) + _score_rows(said), said)


def _questionnaires(a: StudyAnalysis, protocol: Protocol | None, pages: list[dict]) -> QuestionnaireAnalysis | None:
    asked = [(q.id, q.after) for q in protocol.model.questionnaires] if protocol is not None else \
        list(dict.fromkeys((str(p["questionnaire"]), str(p["after"])) for p in pages))
    if not asked and not pages:
        return None
    played: dict[str, set[str]] = {}
    for r in a.data.episodes:
        played.setdefault(str(r["participant"]), set()).add(str(r["condition"]))
    finished = [p.participant for p in a.data.participants if p.started and not p.missing]
    return analyse_questionnaires(pages, a.data.conditions, played, asked, finished)


def _score_rows(q: QuestionnaireAnalysis | None) -> str:
    """summary.csv's rows of the questionnaire scores (``n_episodes`` empty: a score is a
    participant's, not an episode's; ``condition`` is ``session`` or ``block K`` for a
    score asked after the session or a block)."""
    if q is None:
        return ""
    import csv

    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=analysis.SUMMARY_COLUMNS, lineterminator="\n")
    cells = [(c, s, iv) for s in q.scores for c in q.conditions for iv in [q.intervals[(s, c)]]]
    cells += [(what, s, iv) for s, what, iv in q.overall]
    for cond, score, iv in cells:
        row = {"condition": cond, "metric": score, "unit": SCORE_LABELS.get(score, (score, ""))[1], "mean": iv.value,
               "ci_low": iv.lo, "ci_high": iv.hi, "n_participants": iv.n, "n_episodes": None, "sd": iv.sd}
        w.writerow({k: ("" if v is None else round(v, 6) if isinstance(v, float) else v) for k, v in row.items()})
    return buf.getvalue()


def write_report(report: StudyReport, out: Path) -> tuple[Path, Path]:
    """``out/report.html`` and ``out/summary.csv``, each written atomically."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    page, table = out / "report.html", out / "summary.csv"
    write_text_atomic(page, report.html)
    write_text_atomic(table, report.summary_csv)
    return page, table


def protocol_for(name: str, folder: Path) -> tuple[Protocol | None, str]:
    """The protocol of study ``name`` in ``folder`` (``<name>.yaml``), if there and valid,
    with a note for the report when it is not: the report is still made without it."""
    from app.studies.protocol import StudyError, load_protocol

    path = Path(folder) / f"{name}.yaml"
    if not path.is_file():
        return None, ""
    try:
        proto = load_protocol(path)
    except StudyError as exc:
        first = str(exc).splitlines()[0]
        return None, f"protocol {path.name} cannot be used ({first}); the recording's own plans are used"
    if proto.name != name:
        return None, f"protocol {path.name} is named {proto.name!r}, not {name!r}; it is not used"
    return proto, ""

