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
"""

from __future__ import annotations

import base64
import html
import io
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from app.measures.intervals import Interval
from app.studies import analysis, stats
from app.studies.analysis import METRIC, METRICS, ReportError, StudyAnalysis, StudyNotRecorded
from app.studies.protocol import Protocol
from app.studies.questionnaire_analysis import QuestionnaireAnalysis, analyse_questionnaires, sus_reference
from app.studies.questionnaires import SCORE_LABELS
from app.tools.atomic import write_text_atomic

__all__ = ["ReportError", "StudyNotRecorded", "StudyReport", "build_report", "protocol_for", "write_report"]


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


# -- formatting -------------------------------------------------------------------------------

def _e(x: object) -> str:
    return html.escape(str(x), quote=True)


def _fmt(metric: str, v: float | None) -> str:
    if v is None or not math.isfinite(v):
        return "—"
    if metric in ("success", "interaction_rate"):
        return f"{100 * v:.1f} %"
    if metric in ("operator_seconds", "response_s"):
        return f"{v:.2f} s"
    return f"{v:.2f}"


def _interval(metric: str, iv: Interval) -> str:
    if iv.value is None:
        return "—"
    if iv.lo is None:
        return _fmt(metric, iv.value)
    return f"{_fmt(metric, iv.value)} <span class=ci>[{_fmt(metric, iv.lo)}, {_fmt(metric, iv.hi)}]</span>"


def _p(p: float | None) -> str:
    if p is None:
        return "—"
    return "&lt; 0.001" if p < 0.001 else f"{p:.3f}"


def _num(v: float | None, digits: int = 3) -> str:
    return "—" if v is None or not math.isfinite(v) else f"{v:.{digits}g}"


def _table(head: list[str], rows: list[list[str]], cls: str = "") -> str:
    """Cells are HTML already (escaped where they came from the data)."""
    th = "".join(f"<th>{h}</th>" for h in head)
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table class='{cls}'><thead><tr>{th}</tr></thead><tbody>{body}</tbody></table>"


# -- plots ------------------------------------------------------------------------------------

def _label(name: object) -> str:
    """A name as plot text: matplotlib reads ``$...$`` as mathematics, and a recorded
    condition may hold a dollar sign."""
    return str(name).replace("$", r"\$")


def _png(fig) -> str:
    buf = io.BytesIO()
    # No software or date in the file: the same data gives the same bytes.
    fig.savefig(buf, format="png", dpi=100, metadata={"Software": None}, bbox_inches="tight")
    return base64.b64encode(buf.getvalue()).decode("ascii")


def _figure(width: float, height: float, ncols: int = 1):
    """A figure without pyplot: no global state, so a server can draw one per request."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height))
    FigureCanvasAgg(fig)
    return fig, fig.subplots(1, ncols, squeeze=False)[0]


def condition_plot(a: StudyAnalysis) -> str | None:
    """Success and operator time per condition: one thin line per participant, the
    mean over participants with its interval in black."""
    conds = a.data.conditions
    people = sorted({p for p, _ in a.per_participant})
    if not people or not conds:
        return None
    fig, axes = _figure(10, 3.8, 2)
    x = np.arange(len(conds))
    spread = np.linspace(-0.12, 0.12, len(people)) if len(people) > 1 else [0.0]
    for ax, key in zip(axes, ("success", "operator_seconds"), strict=True):
        scale = 100 if key == "success" else 1
        for off, p in zip(spread, people, strict=True):
            y = [a.per_participant.get((p, c), {}).get(key) for c in conds]
            y = [np.nan if c is None or c.value is None else c.value * scale for c in y]
            ax.plot(x + off, y, "-o", color="#8aa4c8", lw=1, ms=3.5, alpha=0.8, zorder=1,
                    label="one line per participant" if p == people[0] else None)
        for i, c in enumerate(conds):
            iv = a.intervals[(c, key)]
            if iv.value is None:
                continue
            lo = iv.value - iv.lo if iv.lo is not None else 0
            hi = iv.hi - iv.value if iv.hi is not None else 0
            ax.errorbar([i + 0.22], [iv.value * scale], yerr=[[lo * scale], [hi * scale]], fmt="o", color="black",
                        ms=6, capsize=4, lw=1.6, zorder=3, label=f"mean, {stats.CONFIDENCE:.0%} interval" if i == 0
                        else None)
        ax.set_xticks(x, [_label(c) for c in conds])
        ax.set_xlim(-0.5, len(conds) - 0.3)
        ax.set_title(f"{METRIC[key].label} per condition")
        ax.set_ylabel("success (%)" if key == "success" else "operator time per episode (s)")
        if key == "success":
            ax.set_ylim(-5, 105)
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(loc="best", fontsize=8, frameon=False)
    return _png(fig)


def response_plot(a: StudyAnalysis) -> str | None:
    """Every answered help request per condition: a box (quartiles, whiskers at 1.5 IQR)
    and the responses themselves, spread sideways (seeded, so the picture repeats)."""
    conds = [c for c in a.data.conditions if a.response_times[c]["n"]]
    if not conds:
        return None
    fig, (ax,) = _figure(6.5, 3.6)
    data = [[r["response_s"] for r in a.data.responses if r["condition"] == c] for c in conds]
    ax.boxplot(data, positions=range(len(conds)), widths=0.5, showfliers=False,
               medianprops={"color": "black"})
    rng = np.random.default_rng(0)
    for i, d in enumerate(data):
        ax.scatter(i + rng.uniform(-0.18, 0.18, len(d)), d, s=9, color="#3569b0", alpha=0.5, zorder=3)
    ax.set_xticks(range(len(conds)), [_label(c) for c in conds])
    ax.set_ylabel("response time (s)")
    ax.set_title("operators' response times to help requests")
    ax.grid(axis="y", alpha=0.3)
    return _png(fig)


# -- the page ---------------------------------------------------------------------------------

STYLE = """
body { font: 14px/1.45 system-ui, sans-serif; margin: 24px auto; max-width: 1100px; color: #222; padding: 0 16px; }
h1 { font-size: 22px; } h2 { font-size: 17px; margin-top: 28px; border-bottom: 1px solid #ddd; }
h3 { font-size: 15px; margin-top: 18px; }
table { border-collapse: collapse; margin: 8px 0; } th, td { padding: 3px 9px; border-bottom: 1px solid #eee;
text-align: left; vertical-align: top; } th { background: #f5f5f5; } td.num { text-align: right; }
.ci { color: #666; font-size: 12px; } .note { color: #8a4b00; } .small { color: #555; font-size: 12px; }
.status { background: #fff8e6; border: 1px solid #f0d79a; padding: 8px 12px; border-radius: 6px; }
.done { background: #eef8ee; border-color: #b6dcb6; } img { max-width: 100%; }
ul.notes li { color: #8a4b00; }
"""


def render_html(a: StudyAnalysis, said: QuestionnaireAnalysis | None = None) -> str:
    """The whole report page."""
    d = a.data
    parts = [f"<h1>Study report: {_e(d.name)}</h1>", _overview(d), _status(d)]
    notes = a.notes + (said.notes if said is not None else [])
    if notes:
        parts.append("<h2>Notes</h2><ul class=notes>" + "".join(f"<li>{_e(n)}</li>" for n in notes) + "</ul>")
    parts += [_per_condition(a), _said(said), _comparisons(a), _participants(a), _order(a), _responses(a),
              _reading()]
    return ("<!doctype html><html lang=en><head><meta charset=utf-8>"
            "<meta name=viewport content='width=device-width, initial-scale=1'>"
            "<link rel=icon href='data:,'>"
            f"<title>askhelp study report: {_e(d.name)}</title><style>{STYLE}</style></head><body>"
            + "\n".join(parts) + "</body></html>\n")


def _overview(d: analysis.StudyData) -> str:
    lines = [f"recording <b>{_e(d.source)}</b>"]
    if d.protocol is not None:
        m = d.protocol.model
        lines.append(f"protocol <b>{_e(d.protocol.path.name)}</b>: {len(d.protocol.episodes)} episode(s) × "
                     f"{len(m.conditions)} condition(s) × {m.blocks} block(s), order {_e(m.order)}")
        conds = [f"<b>{_e(c.name)}</b> (gate {_e(c.gate)}, agent {_e(c.agent)}, takeover {_e(c.takeover)})"
                 for c in d.protocol.conditions]
        lines.append("conditions: " + "; ".join(conds))
    else:
        lines.append("conditions: " + ", ".join(f"<b>{_e(c)}</b>" for c in d.conditions))
    lines.append(f"intervals: {stats.CONFIDENCE:.0%} percentile bootstrap over participants "
                 f"({stats.BOOTSTRAP_RESAMPLES} resamples, seed {stats.BOOTSTRAP_SEED})")
    return "<p>" + "<br>".join(lines) + "</p>"


def _status(d: analysis.StudyData) -> str:
    people = d.participants
    missing = [p for p in people if p.missing]
    if not missing and all(p.started for p in people):
        return (f"<p class='status done'>Complete: {len(people)} participant(s), {len(d.episodes)} finished "
                "episode(s), nothing missing.</p>")
    rows = []
    for p in people:
        groups: dict[tuple[int, str], int] = {}
        for block, cond, _ in p.missing:
            groups[(block, cond)] = groups.get((block, cond), 0) + 1
        what = "; ".join(f"{_e(c)}{f' (block {b + 1})' if d.blocks > 1 else ''}: {n}" for (b, c), n in groups.items())
        state = "not started" if not p.started else ("complete" if not p.missing else "in progress")
        left = ", ".join(f"{n} {w}" for n, w in ((p.interrupted, "cut short by a crash"), (p.skipped, "skipped"),
                                                 (p.unfinished, "unfinished"), (p.repeated, "repeated")) if n)
        rows.append([_e(p.participant), state, f"{p.finished} of {p.planned}", what or "—", left or "—"])
    return ("<div class=status><b>In progress</b>: this report covers what is recorded so far. "
            f"{sum(not p.started for p in people)} participant(s) not started, "
            f"{sum(len(p.missing) for p in people)} planned episode(s) missing."
            + _table(["participant", "state", "finished episodes", "missing episodes, per condition",
                      "attempts left out"], rows) + "</div>")


def _per_condition(a: StudyAnalysis) -> str:
    conds = a.data.conditions
    rows = []
    for m in METRICS:
        cells = [f"{_interval(m.key, a.intervals[(c, m.key)])}<br><span class=small>n = "
                 f"{a.intervals[(c, m.key)].n}, sd {_fmt(m.key, a.intervals[(c, m.key)].sd)}</span>" for c in conds]
        rows.append([f"{_e(m.label)}<br><span class=small>{_e(m.unit)}</span>", *cells])
    out = ["<h2>Per condition</h2>",
           ("<p class=small>Mean over participants of each participant's mean, "
           f"[{stats.CONFIDENCE:.0%} interval]; n participants; sd across participants. Also in summary.csv.</p>"),
           _table(["metric", *[_e(c) for c in conds]], rows)]
    plot = condition_plot(a)
    if plot:
        out.append(f"<p><img alt='success and operator time per condition, one line per participant' "
                   f"src='data:image/png;base64,{plot}'></p>")
    return "\n".join(out)


def _score(v: float | None) -> str:
    return "—" if v is None or not math.isfinite(v) else f"{v:.1f}"


def _score_interval(iv: Interval) -> str:
    if iv.value is None:
        return "—"
    if iv.lo is None:
        return _score(iv.value)
    return f"{_score(iv.value)} <span class=ci>[{_score(iv.lo)}, {_score(iv.hi)}]</span>"


def score_plot(q: QuestionnaireAnalysis) -> str | None:
    """Each condition-level score per condition (one thin line per participant, the mean
    with its interval in black), and the session's scores with SUS's published average."""
    panels = [("cond", s) for s in q.scores] + [("overall", s) for s in dict.fromkeys(s for s, _, _ in q.overall)]
    if not panels:
        return None
    fig, axes = _figure(3.6 * len(panels), 3.6, len(panels))
    for ax, (kind, score) in zip(axes, panels, strict=True):
        label = SCORE_LABELS.get(score, (score, ""))[0]
        if kind == "cond":
            conds = q.conditions
            people = sorted({w for s, w, _ in q.per_participant if s == score})
            x = np.arange(len(conds))
            for p in people:
                ax.plot(x, [q.per_participant.get((score, p, c), np.nan) for c in conds], "-o", color="#8aa4c8",
                        lw=1, ms=3.5, alpha=0.8, zorder=1, label="one line per participant" if p == people[0] else None)
            for i, c in enumerate(conds):
                iv = q.intervals[(score, c)]
                if iv.value is None:
                    continue
                err = [[iv.value - (iv.lo if iv.lo is not None else iv.value)],
                       [(iv.hi if iv.hi is not None else iv.value) - iv.value]]
                ax.errorbar([i + 0.15], [iv.value], yerr=err, fmt="o", color="black", ms=6, capsize=4, lw=1.6,
                            zorder=3, label=f"mean, {stats.CONFIDENCE:.0%} interval" if i == 0 else None)
            ax.set_xticks(x, [_label(c) for c in conds])
            ax.set_xlim(-0.5, len(conds) - 0.3)
            ax.set_title(f"{label} per condition")
        else:
            rows = [(what, iv) for s, what, iv in q.overall if s == score and iv.value is not None]
            for i, (what, iv) in enumerate(rows):
                err = [[iv.value - (iv.lo if iv.lo is not None else iv.value)],
                       [(iv.hi if iv.hi is not None else iv.value) - iv.value]]
                ax.errorbar([i], [iv.value], yerr=err, fmt="o", color="black", ms=6, capsize=4, lw=1.6)
            ax.set_xticks(range(len(rows)), [_label(w) for w, _ in rows])
            ax.set_xlim(-0.7, max(len(rows), 1) - 0.3)
            ref = sus_reference(score)
            if ref is not None:
                ax.axhline(ref, color="#b05a35", ls="--", lw=1, label=f"published average ({ref:.0f})")
            ax.set_title(label)
        ax.set_ylim(-5, 105)
        ax.set_ylabel(f"{label} (0-100)")
        ax.grid(axis="y", alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(loc="best", fontsize=8, frameon=False)
    return _png(fig)


def _said(q: QuestionnaireAnalysis | None) -> str:
    if q is None:
        return ""
    out = ["<h2>What participants said</h2>"]
    if q.empty:
        return out[0] + "<p>No questionnaire is answered yet.</p>"
    out.append("<p class=small>Questionnaire scores (0-100): raw TLX is the mean of the six NASA-TLX ratings "
               "(higher: more workload), weighted TLX weighs them by the 15 pairwise comparisons, SUS is Brooke's "
               f"score (higher: more usable; {SUS_AVERAGE_TEXT}). Mean over participants of each participant's "
               f"score, [{stats.CONFIDENCE:.0%} interval over participants]; n participants. The answers "
               "themselves: <code>askhelp export --questionnaires</code>.</p>")
    if q.scores:
        rows = [[_e(SCORE_LABELS.get(s, (s, ""))[0]),
                 *[f"{_score_interval(q.intervals[(s, c)])}<br><span class=small>n = {q.intervals[(s, c)].n}</span>"
                   for c in q.conditions]] for s in q.scores]
        out.append(_table(["score", *[_e(c) for c in q.conditions]], rows))
        if len(q.conditions) > 1:
            crows = [[_e(SCORE_LABELS.get(c.score, (c.score, ""))[0]), f"{_e(c.a)} − {_e(c.b)}", str(c.result.n),
                      "—" if c.result.estimate is None else f"{c.result.estimate:+.1f}", _e(c.result.test),
                      _num(c.result.statistic), _p(c.result.p), _p(c.p_holm),
                      f"<span class=note>{_e(c.result.note)}</span>"] for c in q.comparisons]
            out.append("<h3>Paired comparisons of the scores</h3><p class=small>As for the behaviour metrics: each "
                       "participant compared with themselves; Holm's adjustment over the pairs of conditions for "
                       "each score.</p>")
            out.append(_table(["score", "difference", "n", "mean difference", "test", "statistic", "p", "p (Holm)",
                               "note"], crows))
    if q.overall:
        rows = []
        for s, what, iv in q.overall:
            ref = sus_reference(s)
            rows.append([_e(SCORE_LABELS.get(s, (s, ""))[0]), _e(what), _score_interval(iv), str(iv.n),
                         f"published average {ref:.0f}" if ref is not None else ""])
        out.append("<h3>Asked after a block or the session</h3>")
        out.append(_table(["score", "covers", "mean", "n", "reference"], rows))
    plot = score_plot(q)
    if plot:
        out.append(f"<p><img alt='questionnaire scores per condition, one line per participant' "
                   f"src='data:image/png;base64,{plot}'></p>")
    return "\n".join(out)


SUS_AVERAGE_TEXT = "68 is the published average"


def _comparisons(a: StudyAnalysis) -> str:
    if len(a.data.conditions) < 2:
        return "<h2>Comparisons</h2><p>One condition only: nothing to compare.</p>"
    rows = []
    for c in a.comparisons:
        r = c.result
        rows.append([_e(METRIC[c.metric].label), f"{_e(c.a)} − {_e(c.b)}", str(r.n), _fmt_diff(c.metric, r.estimate),
                     _e(r.test), _num(r.statistic), _p(r.p), _p(c.p_holm), f"<span class=note>{_e(r.note)}</span>"])
    mixed = [[f"{_e(c.a)} − {_e(c.b)}", str(c.result.n), _fmt_diff("success", c.result.estimate), _e(c.result.test),
              _num(c.result.statistic), _p(c.result.p), f"<span class=note>{_e(c.result.note)}</span>"]
             for c in a.mixed]
    return "\n".join([
        "<h2>Comparisons between conditions</h2>",
        ("<p class=small>Each participant compared with themselves: the difference of their values under the two "
        "conditions (n = participants with both). p is two-sided; Holm's adjustment is over the pairs of "
        "conditions for that metric.</p>"),
        _table(["metric", "difference", "n", "mean difference", "test", "statistic", "p", "p (Holm)", "note"], rows),
        "<h3>Success with the participant as a random effect</h3>",
        "<p class=small>Fitted on the episodes (n = episodes); the estimate is the difference in success rate.</p>",
        _table(["difference", "n", "estimate", "test", "z", "p", "note"], mixed)])


def _fmt_diff(metric: str, v: float | None) -> str:
    if v is None or not math.isfinite(v):
        return "—"
    if metric in ("success", "interaction_rate"):
        return f"{100 * v:+.1f} points"
    return f"{v:+.2f}" + (" s" if metric in ("operator_seconds", "response_s") else "")


def _participants(a: StudyAnalysis) -> str:
    d = a.data
    rows = []
    for p in d.participants:
        for i, c in enumerate(d.conditions):
            cell = a.per_participant.get((p.participant, c))
            n = cell["success"].episodes if cell else 0
            vals = [_fmt(m.key, cell[m.key].value) if cell else "—" for m in METRICS]
            rows.append([_e(p.participant) if i == 0 else "", _e(" → ".join(p.sequence)) if i == 0 else "", _e(c),
                         str(n), *vals])
    return "\n".join(["<h2>Participants</h2>",
                      ("<p class=small>Each participant's mean over their finished episodes under each condition; "
                      "order: their condition order.</p>"),
                      _table(["participant", "order", "condition", "episodes", *[_e(m.label) for m in METRICS]],
                             rows)])


def _order(a: StudyAnalysis) -> str:
    d = a.data
    out = ["<h2>Condition order and blocks</h2>"]
    if len(d.conditions) < 2:
        return out[0] + "<p>One condition only: no order to examine.</p>"
    out.append("<p class=small>Each metric by the place a condition had in a participant's order (pooled over "
               "conditions; a balanced Latin square puts every condition in every place equally often). A "
               "difference between places is a learning or fatigue effect, not a condition effect.</p>")
    out.append(_levels(a.order))
    rows = []
    for s in a.sequences:
        cells = [f"{_fmt('success', s[(c, 'success')])} / {_fmt('operator_seconds', s[(c, 'operator_seconds')])}"
                 for c in d.conditions]
        rows.append([_e(" → ".join(s["sequence"])), _e(", ".join(s["participants"])), *cells])
    out.append("<h3>By order (the rows of the Latin square)</h3><p class=small>success / operator time per "
               "condition, over the participants with that order.</p>")
    out.append(_table(["order", "participants", *[_e(c) for c in d.conditions]], rows))
    out.append("<h3>Blocks</h3>")
    out.append(_levels(a.blocks) if a.blocks else "<p>One block: no block effect to estimate.</p>")
    return "\n".join(out)


def _levels(effects: list) -> str:
    if not effects:
        return ""
    labels = [label for label, _ in effects[0].levels]
    rows = []
    for eff in effects:
        t = eff.test
        rows.append([_e(METRIC[eff.metric].label), *[_interval(eff.metric, iv) for _, iv in eff.levels], _e(t.test),
                     str(t.n), _p(t.p), f"<span class=note>{_e(t.note)}</span>"])
    return _table(["metric", *[_e(lbl) for lbl in labels], "test", "n", "p", "note"], rows)


def _responses(a: StudyAnalysis) -> str:
    out = ["<h2>Response times</h2>",
           ("<p class=small>Every answered help request in a finished episode: seconds from the request to the "
           "operator's first action.</p>")]
    rows = []
    for c in a.data.conditions:
        r = a.response_times[c]
        if not r["n"]:
            rows.append([_e(c), "0", "0", "—", "—", "—", "no help request was answered under this condition"])
            continue
        rows.append([_e(c), str(r["n"]), str(r["participants"]), _fmt("response_s", r["median"]),
                     f"{_fmt('response_s', r['p25'])} – {_fmt('response_s', r['p75'])}",
                     _fmt("response_s", r["p90"]), f"max {_fmt('response_s', r['max'])}"])
    out.append(_table(["condition", "responses", "participants", "median", "quartiles", "90th percentile", ""],
                      rows))
    plot = response_plot(a)
    if plot:
        out.append(f"<p><img alt='response times per condition' src='data:image/png;base64,{plot}'></p>")
    return "\n".join(out)


def _reading() -> str:
    return """<h2>How to read this report</h2>
<ul class=small>
<li>Only finished episodes count. Attempts cut short by a crash, skipped ones and repeats are left out and counted
above; a planned episode without a finished attempt is missing.</li>
<li>Every metric is averaged per participant first, so a participant with more episodes does not weigh more;
intervals resample participants. With a handful of participants the intervals describe these people and are
narrower than a population interval would be.</li>
<li>The paired tests compare each participant with themselves. A p-value needs enough participants to be small
at all: with 4 participants the Wilcoxon test cannot go below 0.125, whatever the data.</li>
<li>The mixed model reads success per episode with one random intercept per participant; "singular" or
"boundary" notes mean the data cannot support it (for example every episode of a condition succeeded).</li>
<li>Metric definitions: success, SPL, interaction rate, handovers and operator time as in askhelp's per-episode
CSV (askhelp's docs, "Metrics").</li>
</ul>"""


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
