"""How a study report writes a value into its tables: metrics in their units, intervals
with their bounds, p-values, questionnaire scores, and the table itself.

Every text that comes from the recording passes :func:`escape` before it reaches the page
(participant, study and condition names are whatever people typed); the other helpers
write numbers only. A value that is missing or not finite is shown as "—", never as
``nan``.
"""

from __future__ import annotations

import html
import math

from app.measures.intervals import Interval


def escape(x: object) -> str:
    """Any text from the recording, made safe for the page (quotes too: it may land in an attribute)."""
    return html.escape(str(x), quote=True)


def metric_value(metric: str, v: float | None) -> str:
    """A behaviour metric in its unit: rates in percent, times in seconds."""
    if v is None or not math.isfinite(v):
        return "—"
    if metric in ("success", "interaction_rate"):
        return f"{100 * v:.1f} %"
    if metric in ("operator_seconds", "response_s"):
        return f"{v:.2f} s"
    return f"{v:.2f}"


def metric_difference(metric: str, v: float | None) -> str:
    """A difference between two conditions, signed: rates in percentage points, so a
    difference of rates is not read as a relative change."""
    if v is None or not math.isfinite(v):
        return "—"
    if metric in ("success", "interaction_rate"):
        return f"{100 * v:+.1f} points"
    return f"{v:+.2f}" + (" s" if metric in ("operator_seconds", "response_s") else "")


def metric_interval(metric: str, iv: Interval) -> str:
    """A mean with its interval in brackets; the mean alone where one participant gives no interval."""
    if iv.value is None:
        return "—"
    if iv.lo is None:
        return metric_value(metric, iv.value)
    low, high = metric_value(metric, iv.lo), metric_value(metric, iv.hi)
    return f"{metric_value(metric, iv.value)} <span class=ci>[{low}, {high}]</span>"


def p_value(p: float | None) -> str:
    """A p-value to three places, and below 0.001 as such: smaller digits claim a precision the test lacks."""
    if p is None:
        return "—"
    return "&lt; 0.001" if p < 0.001 else f"{p:.3f}"


def number(v: float | None, digits: int = 3) -> str:
    """A test's statistic, to ``digits`` significant digits."""
    return "—" if v is None or not math.isfinite(v) else f"{v:.{digits}g}"


def table(head: list[str], rows: list[list[str]], cls: str = "") -> str:
    """An HTML table. Cells are HTML already (escaped where they came from the data)."""
    th = "".join(f"<th>{h}</th>" for h in head)
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table class='{cls}'><thead><tr>{th}</tr></thead><tbody>{body}</tbody></table>"


def score_value(v: float | None) -> str:
    """A questionnaire score (0-100) to one place: finer than the scales' own steps says nothing."""
    return "—" if v is None or not math.isfinite(v) else f"{v:.1f}"


def score_interval(iv: Interval) -> str:
    """A mean score with its interval in brackets, as :func:`metric_interval` for a metric."""
    if iv.value is None:
        return "—"
    if iv.lo is None:
        return score_value(iv.value)
    return f"{score_value(iv.value)} <span class=ci>[{score_value(iv.lo)}, {score_value(iv.hi)}]</span>"

