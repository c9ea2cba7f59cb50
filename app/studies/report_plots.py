"""The study report's figures, each a PNG as base64 text for an inline ``<img>``: the
behaviour metrics per condition, the operators' response times and the questionnaire
scores.

The figures are drawn without pyplot (no global state, so a server can draw one per
request) and saved without software or date, so the same data gives the same bytes.
"""

from __future__ import annotations

import base64
import io

import numpy as np

from app.studies import stats
from app.studies.analysis import METRIC, StudyAnalysis
from app.studies.questionnaire_analysis import QuestionnaireAnalysis, sus_reference
from app.studies.questionnaires import SCORE_LABELS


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

