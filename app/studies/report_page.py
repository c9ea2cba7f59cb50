"""The study report's page: its style and its sections, in the order a reader meets
them (what was run, how complete it is, the notes, the metrics per condition, what
participants said, the comparisons, each participant, condition order and blocks,
response times, how to read it all).

The page is self-contained (inline styles, plots as base64 PNG, no script), so it can be
mailed or archived with the data. Every text taken from the recording is escaped
(:func:`app.studies.report_cells.escape`).
"""

from __future__ import annotations

from app.studies import analysis, stats
from app.studies.analysis import METRIC, METRICS, StudyAnalysis
from app.studies.questionnaire_analysis import QuestionnaireAnalysis, sus_reference
from app.studies.questionnaires import SCORE_LABELS
from app.studies.report_cells import (
    escape,
    metric_difference,
    metric_interval,
    metric_value,
    number,
    p_value,
    score_interval,
    table,
)
from app.studies.report_plots import condition_plot, response_plot, score_plot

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
    parts = [f"<h1>Study report: {escape(d.name)}</h1>", _overview(d), _status(d)]
    notes = a.notes + (said.notes if said is not None else [])
    if notes:
        parts.append("<h2>Notes</h2><ul class=notes>" + "".join(f"<li>{escape(n)}</li>" for n in notes) + "</ul>")
    parts += [_per_condition(a), _said(said), _comparisons(a), _participants(a), _order(a), _responses(a),
              _reading()]
    return ("<!doctype html><html lang=en><head><meta charset=utf-8>"
            "<meta name=viewport content='width=device-width, initial-scale=1'>"
            "<link rel=icon href='data:,'>"
            f"<title>askhelp study report: {escape(d.name)}</title><style>{STYLE}</style></head><body>"
            + "\n".join(parts) + "</body></html>\n")


def _overview(d: analysis.StudyData) -> str:
    lines = [f"recording <b>{escape(d.source)}</b>"]
    if d.protocol is not None:
        m = d.protocol.model
        lines.append(f"protocol <b>{escape(d.protocol.path.name)}</b>: {len(d.protocol.episodes)} episode(s) × "
                     f"{len(m.conditions)} condition(s) × {m.blocks} block(s), order {escape(m.order)}")
        conds = [f"<b>{escape(c.name)}</b> (gate {escape(c.gate)}, agent {escape(c.agent)}, "
                 f"takeover {escape(c.takeover)})" for c in d.protocol.conditions]
        lines.append("conditions: " + "; ".join(conds))
    else:
        lines.append("conditions: " + ", ".join(f"<b>{escape(c)}</b>" for c in d.conditions))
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
        what = "; ".join(f"{escape(c)}{f' (block {b + 1})' if d.blocks > 1 else ''}: {n}"
                         for (b, c), n in groups.items())
        state = "not started" if not p.started else ("complete" if not p.missing else "in progress")
        left = ", ".join(f"{n} {w}" for n, w in ((p.interrupted, "cut short by a crash"), (p.skipped, "skipped"),
                                                 (p.unfinished, "unfinished"), (p.repeated, "repeated")) if n)
        rows.append([escape(p.participant), state, f"{p.finished} of {p.planned}", what or "—", left or "—"])
    return ("<div class=status><b>In progress</b>: this report covers what is recorded so far. "
            f"{sum(not p.started for p in people)} participant(s) not started, "
            f"{sum(len(p.missing) for p in people)} planned episode(s) missing."
            + table(["participant", "state", "finished episodes", "missing episodes, per condition",
                      "attempts left out"], rows) + "</div>")


def _per_condition(a: StudyAnalysis) -> str:
    conds = a.data.conditions
    rows = []
    for m in METRICS:
        cells = [f"{metric_interval(m.key, a.intervals[(c, m.key)])}<br><span class=small>n = "
                 f"{a.intervals[(c, m.key)].n}, sd {metric_value(m.key, a.intervals[(c, m.key)].sd)}</span>"
                 for c in conds]
        rows.append([f"{escape(m.label)}<br><span class=small>{escape(m.unit)}</span>", *cells])
    out = ["<h2>Per condition</h2>",
           ("<p class=small>Mean over participants of each participant's mean, "
           f"[{stats.CONFIDENCE:.0%} interval]; n participants; sd across participants. Also in summary.csv.</p>"),
           table(["metric", *[escape(c) for c in conds]], rows)]
    plot = condition_plot(a)
    if plot:
        out.append(f"<p><img alt='success and operator time per condition, one line per participant' "
                   f"src='data:image/png;base64,{plot}'></p>")
    return "\n".join(out)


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
        rows = [[escape(SCORE_LABELS.get(s, (s, ""))[0]),
                 *[f"{score_interval(q.intervals[(s, c)])}<br><span class=small>n = {q.intervals[(s, c)].n}</span>"
                   for c in q.conditions]] for s in q.scores]
        out.append(table(["score", *[escape(c) for c in q.conditions]], rows))
        if len(q.conditions) > 1:
            crows = [[escape(SCORE_LABELS.get(c.score, (c.score, ""))[0]), f"{escape(c.a)} − {escape(c.b)}",
                      str(c.result.n),
                      "—" if c.result.estimate is None else f"{c.result.estimate:+.1f}", escape(c.result.test),
                      number(c.result.statistic), p_value(c.result.p), p_value(c.p_holm),
                      f"<span class=note>{escape(c.result.note)}</span>"] for c in q.comparisons]
            out.append("<h3>Paired comparisons of the scores</h3><p class=small>As for the behaviour metrics: each "
                       "participant compared with themselves; Holm's adjustment over the pairs of conditions for "
                       "each score.</p>")
            out.append(table(["score", "difference", "n", "mean difference", "test", "statistic", "p", "p (Holm)",
                               "note"], crows))
    if q.overall:
        rows = []
        for s, what, iv in q.overall:
            ref = sus_reference(s)
            rows.append([escape(SCORE_LABELS.get(s, (s, ""))[0]), escape(what), score_interval(iv), str(iv.n),
                         f"published average {ref:.0f}" if ref is not None else ""])
        out.append("<h3>Asked after a block or the session</h3>")
        out.append(table(["score", "covers", "mean", "n", "reference"], rows))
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
        rows.append([escape(METRIC[c.metric].label), f"{escape(c.a)} − {escape(c.b)}", str(r.n),
                     metric_difference(c.metric, r.estimate), escape(r.test), number(r.statistic), p_value(r.p),
                     p_value(c.p_holm), f"<span class=note>{escape(r.note)}</span>"])
    mixed = [[f"{escape(c.a)} − {escape(c.b)}", str(c.result.n), metric_difference("success", c.result.estimate),
              escape(c.result.test), number(c.result.statistic), p_value(c.result.p),
              f"<span class=note>{escape(c.result.note)}</span>"]
             for c in a.mixed]
    return "\n".join([
        "<h2>Comparisons between conditions</h2>",
        ("<p class=small>Each participant compared with themselves: the difference of their values under the two "
        "conditions (n = participants with both). p is two-sided; Holm's adjustment is over the pairs of "
        "conditions for that metric.</p>"),
        table(["metric", "difference", "n", "mean difference", "test", "statistic", "p", "p (Holm)", "note"], rows),
        "<h3>Success with the participant as a random effect</h3>",
        "<p class=small>Fitted on the episodes (n = episodes); the estimate is the difference in success rate.</p>",
        table(["difference", "n", "estimate", "test", "z", "p", "note"], mixed)])


def _participants(a: StudyAnalysis) -> str:
    d = a.data
    rows = []
    for p in d.participants:
        for i, c in enumerate(d.conditions):
            cell = a.per_participant.get((p.participant, c))
            n = cell["success"].episodes if cell else 0
            vals = [metric_value(m.key, cell[m.key].value) if cell else "—" for m in METRICS]
            rows.append([escape(p.participant) if i == 0 else "", escape(" → ".join(p.sequence)) if i == 0 else "",
                         escape(c), str(n), *vals])
    return "\n".join(["<h2>Participants</h2>",
                      ("<p class=small>Each participant's mean over their finished episodes under each condition; "
                      "order: their condition order.</p>"),
                      table(["participant", "order", "condition", "episodes", *[escape(m.label) for m in METRICS]],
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
        cells = [f"{metric_value('success', s[(c, 'success')])} / "
                 f"{metric_value('operator_seconds', s[(c, 'operator_seconds')])}" for c in d.conditions]
        rows.append([escape(" → ".join(s["sequence"])), escape(", ".join(s["participants"])), *cells])
    out.append("<h3>By order (the rows of the Latin square)</h3><p class=small>success / operator time per "
               "condition, over the participants with that order.</p>")
    out.append(table(["order", "participants", *[escape(c) for c in d.conditions]], rows))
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
        rows.append([escape(METRIC[eff.metric].label), *[metric_interval(eff.metric, iv) for _, iv in eff.levels],
                     escape(t.test), str(t.n), p_value(t.p), f"<span class=note>{escape(t.note)}</span>"])
    return table(["metric", *[escape(lbl) for lbl in labels], "test", "n", "p", "note"], rows)


def _responses(a: StudyAnalysis) -> str:
    out = ["<h2>Response times</h2>",
           ("<p class=small>Every answered help request in a finished episode: seconds from the request to the "
           "operator's first action.</p>")]
    rows = []
    for c in a.data.conditions:
        r = a.response_times[c]
        if not r["n"]:
            rows.append([escape(c), "0", "0", "—", "—", "—", "no help request was answered under this condition"])
            continue
        rows.append([escape(c), str(r["n"]), str(r["participants"]), metric_value("response_s", r["median"]),
                     f"{metric_value('response_s', r['p25'])} – {metric_value('response_s', r['p75'])}",
                     metric_value("response_s", r["p90"]), f"max {metric_value('response_s', r['max'])}"])
    out.append(table(["condition", "responses", "participants", "median", "quartiles", "90th percentile", ""],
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

