"""A study's numbers: who did what, per-participant values, intervals, tests, order effects.

The input is a recording as the console's store serves it (:class:`StudyRecording`:
its sessions, per-episode rows and per-step rows; the same rows ``askhelp export``
writes), so the analysis knows nothing of SQLite files or HTTP. The output
(:class:`StudyAnalysis`) is plain data; :mod:`app.studies.report` draws it.

What counts, and why:

- Only **finished** attempts are analysed. An attempt a crash cut short
  (``interrupted``, or ``running`` in a recording a console left behind) and one the
  coordinator skipped say nothing about the condition's outcome; they are counted and
  listed, never averaged in. If a participant finished the same planned episode twice
  (a session started again), the first finish counts and the repeat is counted.
- Every metric is first averaged per participant and condition over that
  participant's finished episodes, then over participants; intervals resample
  participants (:func:`app.studies.stats.bootstrap_mean`). A participant with more
  episodes does not weigh more.
- The response time of a participant under a condition pools every answered help
  request: the per-episode ``mean_response_s`` weighted by ``help_responses``.
"""

from __future__ import annotations

import json
import sqlite3
from collections import Counter, defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from app.measures.intervals import Interval
from app.studies import stats
from app.studies.protocol import Protocol as StudyProtocol
from app.studies.protocol import StudyError

STATUSES = ("finished", "skipped", "interrupted", "running")
"""Every attempt status a recording holds: only ``finished`` ones are analysed."""


class ReportError(ValueError):
    """The report cannot be made; the message says why (for a person, not a traceback)."""


class StudyNotRecorded(ReportError):
    """The recording holds no session of the study."""


class StudyRecording(Protocol):
    """What the analysis reads: the console's recording store has these methods."""

    path: Path

    def sessions(self) -> list[dict]: ...

    def episodes(self, session_id: str | None = None, participant: str | None = None, protocol: str | None = None,
                 statuses: Iterable[str] = ...) -> list[dict]: ...

    def step_rows(self, session_id: str | None = None, participant: str | None = None,
                  protocol: str | None = None) -> list[dict]: ...


@dataclass(frozen=True)
class Metric:
    key: str
    label: str
    unit: str


METRICS: tuple[Metric, ...] = (
    Metric("success", "success", "fraction of episodes"),
    Metric("spl", "SPL", "0-1, success weighted by path length"),
    Metric("interaction_rate", "interaction rate", "operator actions / all actions"),
    Metric("handovers", "handovers", "per episode"),
    Metric("operator_seconds", "operator time", "s per episode (modelled)"),
    Metric("response_s", "response time", "s from a help request to the operator's first action"),
)
"""The summary's metrics, in the report's order (definitions in app/measures/metrics.py)."""
METRIC = {m.key: m for m in METRICS}
_COLUMN = {"success": "success", "spl": "spl", "interaction_rate": "interaction_rate", "handovers": "help_requests",
           "operator_seconds": "operator_seconds"}
"""The per-episode column behind each metric (response time is pooled, see the module)."""

Key = tuple[int, str, str]
"""A planned item: (block, condition, episode id)."""


@dataclass
class ParticipantStatus:
    """How far one participant got, and what was left out."""

    participant: str
    sessions: int = 0
    sequence: tuple[str, ...] = ()
    """Their condition order (the first block's), as planned."""
    planned: int = 0
    finished: int = 0
    missing: list[Key] = field(default_factory=list)
    """Planned items with no finished attempt (skipped, cut short, or not yet played)."""
    interrupted: int = 0
    """Attempts cut short by a crash (``interrupted``; a console killed before the
    session was resumed leaves its attempt ``running``, counted in ``unfinished``)."""
    unfinished: int = 0
    skipped: int = 0
    repeated: int = 0
    """Finished attempts of an item already finished (left out)."""

    @property
    def started(self) -> bool:
        return self.sessions > 0


@dataclass
class StudyData:
    """The recording of one study, sorted out: what is analysed and what is missing."""

    name: str
    source: str
    protocol: StudyProtocol | None
    conditions: list[str]
    participants: list[ParticipantStatus]
    episodes: list[dict]
    """The analysed rows (finished attempts), each with ``position``: the condition's
    place (1, 2, ...) in that participant's order within its block."""
    responses: list[dict]
    """Every answered help request of an analysed attempt: participant, condition, response_s."""
    blocks: int
    notes: list[str] = field(default_factory=list)


def load_study(recording: StudyRecording, name: str, protocol: StudyProtocol | None = None,
               protocol_note: str = "") -> StudyData:
    """Read study ``name`` from a recording. ``protocol`` (optional) adds the
    participants who have not started and their planned episodes; without it only the
    sessions in the recording are known."""
    source = Path(getattr(recording, "path", "recording")).name
    try:
        sessions = [s for s in recording.sessions() if s.get("protocol") == name]
        if not sessions:
            others = sorted({s.get("protocol") for s in recording.sessions() if s.get("protocol")})
            where = f"studies recorded there: {', '.join(others)}" if others else "it holds no study sessions"
            raise StudyNotRecorded(f"{source}: no sessions of study {name!r} ({where})")
        rows = recording.episodes(protocol=name, statuses=STATUSES)
        steps = [s for s in recording.step_rows(protocol=name) if s.get("response_s") is not None]
        plans = {s["session_id"]: [(int(i["block"]), str(i["condition"]), str(i["episode_id"]))
                                   for i in json.loads(s.get("plan_json") or "[]")] for s in sessions}
    except (sqlite3.DatabaseError, ValueError, KeyError, TypeError) as exc:
        if isinstance(exc, ReportError):
            raise
        raise ReportError(f"{source}: the recording is damaged and cannot be read ({exc.__class__.__name__}: "
                          f"{exc})") from None
    notes = [protocol_note] if protocol_note else []
    if protocol is not None and protocol.name != name:
        raise ReportError(f"{protocol.path}: this protocol is {protocol.name!r}, not {name!r}")

    by_participant: dict[str, list[dict]] = defaultdict(list)
    for s in sessions:
        by_participant[str(s.get("participant") or "")].append(s)
    planned_ids = list(protocol.model.participants) if protocol is not None else []
    ids = planned_ids + sorted(p for p in by_participant if p not in planned_ids)
    conditions = [c.name for c in protocol.conditions] if protocol is not None else []
    for plan in plans.values():
        conditions += [c for _, c, _ in plan if c not in conditions]
    conditions += [str(r["condition"]) for r in rows if r["condition"] not in conditions]
    conditions = list(dict.fromkeys(conditions))

    statuses, used, responses = [], [], []
    rows_of: dict[str, list[dict]] = defaultdict(list)
    for r in rows:
        rows_of[str(r["participant"] or "")].append(r)
    used_attempts: dict[tuple[str, int, int], tuple[str, str]] = {}
    for pid in ids:
        st = ParticipantStatus(pid, sessions=len(by_participant.get(pid, [])))
        plan = _plan_of(pid, protocol, [plans[s["session_id"]] for s in by_participant.get(pid, [])])
        st.planned = len(plan)
        st.sequence = tuple(dict.fromkeys(c for b, c, _ in plan if b == (plan[0][0] if plan else 0)))
        positions = {(b, c): k + 1 for b in {b for b, _, _ in plan}
                     for k, c in enumerate(dict.fromkeys(c for bb, c, _ in plan if bb == b))}
        need, done = Counter(plan), Counter()
        for r in rows_of.get(pid, []):
            status = r["status"]
            if status != "finished":
                if status == "interrupted":
                    st.interrupted += 1
                elif status == "skipped":
                    st.skipped += 1
                else:
                    st.unfinished += 1
                continue
            key = (int(r["block"]), str(r["condition"]), str(r["episode_id"]))
            if done[key] >= max(need[key], 1):
                st.repeated += 1
                continue
            done[key] += 1
            st.finished += 1
            used.append({**r, "participant": pid, "position": positions.get((key[0], key[1]))})
            used_attempts[(r["session_id"], int(r["episode_index"]), int(r["attempt"]))] = (pid, key[1])
        st.missing = sorted((need - done).elements(), key=lambda k: (k[0], conditions.index(k[1])
                                                                       if k[1] in conditions else 99, k[2]))
        statuses.append(st)
    for s in steps:
        who = used_attempts.get((s["session_id"], int(s["episode_index"]), int(s["attempt"])))
        if who is not None:
            responses.append({"participant": who[0], "condition": who[1], "response_s": float(s["response_s"])})
    blocks = max([int(r["block"]) for r in used] + [b for p in plans.values() for b, _, _ in p] + [0]) + 1
    return StudyData(name, source, protocol, conditions, statuses, used, responses, blocks, notes)


def _plan_of(participant: str, protocol: StudyProtocol | None, session_plans: list[list[Key]]) -> list[Key]:
    """What the participant is to do: the protocol's plan for them, else the plan their
    first session recorded."""
    if protocol is not None:
        try:
            return [(it.block, it.condition, it.episode.episode_id) for it in protocol.plan(participant)]
        except StudyError:
            pass  # not one of the protocol's participants: what the recording planned
    return session_plans[0] if session_plans else []


# -- per-participant values ----------------------------------------------------------------

@dataclass(frozen=True)
class Cell:
    """One participant's value of one metric over a group of their episodes."""

    value: float | None
    episodes: int


def _number(v: Any) -> float | None:
    if isinstance(v, str):
        v = {"true": 1.0, "false": 0.0}.get(v.lower(), v)
    try:
        x = float(v)
    except (TypeError, ValueError):
        return None
    return x if np.isfinite(x) else None


def cells(rows: Sequence[dict]) -> dict[str, Cell]:
    """Every metric over one participant's episodes in one group."""
    out = {}
    for key, column in _COLUMN.items():
        vals = [x for x in (_number(r.get(column)) for r in rows) if x is not None]
        out[key] = Cell(float(np.mean(vals)) if vals else None, len(vals))
    weighted, count, eps = 0.0, 0, 0
    for r in rows:
        mean, n = _number(r.get("mean_response_s")), int(_number(r.get("help_responses")) or 0)
        if mean is not None and n > 0:
            weighted, count, eps = weighted + mean * n, count + n, eps + 1
    out["response_s"] = Cell(weighted / count if count else None, eps)
    return out


def group_cells(rows: Sequence[dict], by: str) -> dict[tuple[str, Any], dict[str, Cell]]:
    """(participant, the value of ``by``) -> that participant's metrics over those episodes."""
    groups: dict[tuple[str, Any], list[dict]] = defaultdict(list)
    for r in rows:
        groups[(r["participant"], r.get(by))].append(r)
    return {k: cells(v) for k, v in groups.items()}


# -- the analysis ---------------------------------------------------------------------------

@dataclass(frozen=True)
class Comparison:
    a: str
    b: str
    metric: str
    result: stats.TestResult
    p_holm: float | None = None
    """Holm-adjusted over the pairs of conditions, for this metric."""


@dataclass
class LevelEffect:
    """A metric by a within-participant level (position in the order, or block)."""

    metric: str
    levels: list[tuple[str, Interval]]
    test: stats.TestResult


@dataclass
class StudyAnalysis:
    data: StudyData
    summary: list[dict]
    """summary.csv's rows: per condition and metric."""
    per_participant: dict[tuple[str, str], dict[str, Cell]]
    intervals: dict[tuple[str, str], Interval]
    comparisons: list[Comparison]
    mixed: list[Comparison]
    order: list[LevelEffect]
    blocks: list[LevelEffect]
    sequences: list[dict]
    response_times: dict[str, dict[str, float | int | None]]
    notes: list[str]


SUMMARY_COLUMNS = ["condition", "metric", "unit", "mean", "ci_low", "ci_high", "n_participants", "n_episodes", "sd"]
"""summary.csv: ``mean`` over participants of each participant's mean, the bootstrap
interval (stats.CONFIDENCE, over participants), how many participants and episodes
gave a value, and the standard deviation across participants."""


def analyse(data: StudyData) -> StudyAnalysis:
    """Every number the report shows."""
    rows = data.episodes
    per = group_cells(rows, "condition")
    people = sorted({p for p, _ in per})  # participant-id order: the bootstrap's input order
    notes = list(data.notes) + _progress_notes(data)

    summary, intervals = [], {}
    for cond in data.conditions:
        for m in METRICS:
            present = [per[(p, cond)][m.key] for p in people if (p, cond) in per and
                       per[(p, cond)][m.key].value is not None]
            iv = stats.bootstrap_mean([c.value for c in present])
            intervals[(cond, m.key)] = iv
            summary.append({"condition": cond, "metric": m.key, "unit": m.unit, "mean": iv.value, "ci_low": iv.lo,
                            "ci_high": iv.hi, "n_participants": iv.n,
                            "n_episodes": sum(c.episodes for c in present), "sd": iv.sd})

    comparisons, mixed = [], []
    pairs = [(a, b) for i, a in enumerate(data.conditions) for b in data.conditions[i + 1:]]
    for m in METRICS:
        found = []
        for a, b in pairs:
            both = [p for p in people if per.get((p, a), {}).get(m.key, Cell(None, 0)).value is not None
                    and per.get((p, b), {}).get(m.key, Cell(None, 0)).value is not None]
            found.append((a, b, stats.wilcoxon_paired([per[(p, a)][m.key].value for p in both],
                                                      [per[(p, b)][m.key].value for p in both])))
        adjusted = stats.holm([r.p for _, _, r in found]) if len(found) > 1 else [r.p for _, _, r in found]
        comparisons += [Comparison(a, b, m.key, r, q) for (a, b, r), q in zip(found, adjusted, strict=True)]
    for a, b in pairs:
        sub = [r for r in rows if r["condition"] in (a, b) and _number(r.get("success")) is not None]
        # The model's contrast is b - a; report a - b like the paired tests.
        res = stats.mixed_success([r["participant"] for r in sub], [r["condition"] for r in sub],
                                  [_number(r["success"]) for r in sub], reference=b, other=a)
        mixed.append(Comparison(a, b, "success", res))

    order = [_level_effect(rows, m.key, "position", range(1, len(data.conditions) + 1),
                           lambda k: f"{_ordinal(k)} condition") for m in METRICS] if len(data.conditions) > 1 else []
    blocks = [_level_effect(rows, m.key, "block", range(data.blocks), lambda k: f"block {k + 1}")
              for m in METRICS] if data.blocks > 1 else []
    if len(data.conditions) > 1 and not _balanced(data):
        notes.append("the participants analysed do not cover every condition order equally often: position "
                     "effects below are partly condition effects")

    sequences = []
    by_seq: dict[tuple[str, ...], list[str]] = defaultdict(list)
    for st in data.participants:
        if st.finished:
            by_seq[st.sequence].append(st.participant)
    for seq, who in by_seq.items():
        entry: dict[str, Any] = {"sequence": seq, "participants": who}
        for cond in data.conditions:
            for key in ("success", "operator_seconds"):
                vals = [per[(p, cond)][key].value for p in who if (p, cond) in per and
                        per[(p, cond)][key].value is not None]
                entry[(cond, key)] = float(np.mean(vals)) if vals else None
        sequences.append(entry)

    response_times = {}
    for cond in data.conditions:
        r = np.array([x["response_s"] for x in data.responses if x["condition"] == cond], dtype=float)
        who = {x["participant"] for x in data.responses if x["condition"] == cond}
        response_times[cond] = {"n": len(r), "participants": len(who)} | (
            {k: float(np.percentile(r, q)) for k, q in (("p25", 25), ("median", 50), ("p75", 75), ("p90", 90))}
            | {"max": float(r.max())} if len(r) else {})
    return StudyAnalysis(data, summary, per, intervals, comparisons, mixed, order, blocks, sequences, response_times,
                         notes)


def _ordinal(k: int) -> str:
    return f"{k}{'th' if 10 <= k % 100 <= 20 else {1: 'st', 2: 'nd', 3: 'rd'}.get(k % 10, 'th')}"


def _level_effect(rows: Sequence[dict], metric: str, by: str, levels: Iterable[int], label) -> LevelEffect:
    """The metric per level (over participants) and whether the levels differ, with the
    participants who have every level."""
    levels = list(levels)
    per = group_cells(rows, by)
    people = sorted({p for p, _ in per})
    value = {k: v[metric].value for k, v in per.items()}
    out = [(label(k), stats.bootstrap_mean([value[(p, k)] for p in people if value.get((p, k)) is not None]))
           for k in levels]
    complete = [p for p in people if all(value.get((p, k)) is not None for k in levels)]
    test = stats.repeated_measures([[value[(p, k)] for p in complete] for k in levels], [label(k) for k in levels])
    return LevelEffect(metric, out, test)


def _balanced(data: StudyData) -> bool:
    """Whether the analysed participants' orders put each condition in each position
    equally often (a complete Latin square, or a fixed order over one condition)."""
    counts = Counter((k, c) for st in data.participants if st.finished for k, c in enumerate(st.sequence))
    return len(set(counts.values())) <= 1


def _progress_notes(data: StudyData) -> list[str]:
    notes = []
    people = data.participants
    left = sum(st.interrupted for st in people)
    if left:
        notes.append(f"{left} attempt(s) cut short by a crash are left out (their episodes were played again "
                     "where the session was resumed)")
    for what, n in (("still running, or cut short in a console that was not resumed", sum(s.unfinished
                                                                                         for s in people)),
                    ("skipped by the coordinator", sum(s.skipped for s in people)),
                    ("finished again after an earlier finish (repeats)", sum(s.repeated for s in people))):
        if n:
            notes.append(f"{n} attempt(s) {what} are left out")
    if not data.episodes:
        notes.append("no episode is finished yet: there is nothing to summarise")
    if data.protocol is None:
        notes.append("no protocol file: participants who have not started cannot be listed")
    return notes


def summary_csv(analysis: StudyAnalysis) -> str:
    """summary.csv's text (:data:`SUMMARY_COLUMNS`); empty cells where there is no value."""
    import csv
    import io

    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=SUMMARY_COLUMNS, lineterminator="\n")
    w.writeheader()
    for row in analysis.summary:
        w.writerow({k: ("" if v is None else round(v, 6) if isinstance(v, float) else v) for k, v in row.items()})
    return buf.getvalue()
