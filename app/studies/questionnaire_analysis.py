"""What participants said: questionnaire scores per condition, with intervals and paired tests.

The input is the recorded pages (:meth:`app.console.questionnaires.records.QuestionnaireRecords.pages`:
one dict per submitted page, with its participant, what it followed and its ``scores``)
and the study as :func:`app.studies.analysis.load_study` sorted it out. The rules are
the behaviour metrics' (:mod:`app.studies.analysis`), so the two halves of a report read
alike:

- A score asked after each condition is averaged per participant and condition (over
  blocks, when there are several), then over participants; the interval resamples
  participants (:func:`app.studies.stats.bootstrap_mean`).
- Conditions are compared pairwise within participants (Wilcoxon signed-rank on the
  participants who answered under both), Holm-adjusted over the pairs of conditions for
  each score, as the behaviour metrics are.
- A score asked after a block or the session belongs to no condition: it is reported
  over participants (per block, or for the session), SUS beside its published average.
- A questionnaire the protocol asks but a participant has not answered where it was due
  (they played the condition, or the whole session) is named in the notes; nothing is
  filled in for it.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from app.measures.intervals import Interval
from app.studies import stats
from app.studies.questionnaires import SCORE_LABELS, SUS_AVERAGE


@dataclass(frozen=True)
class ScoreComparison:
    score: str
    a: str
    b: str
    result: stats.TestResult
    p_holm: float | None = None


@dataclass
class QuestionnaireAnalysis:
    scores: list[str]
    """The condition-level scores (raw_tlx, weighted_tlx, sus, ...), in the order met."""
    conditions: list[str]
    per_participant: dict[tuple[str, str, str], float]
    """(score, participant, condition) -> that participant's value."""
    intervals: dict[tuple[str, str], Interval]
    """(score, condition) -> the mean over participants with its interval."""
    comparisons: list[ScoreComparison]
    overall: list[tuple[str, str, Interval]]
    """Scores asked after a block or the session: (score, what it covers, interval)."""
    pages: int = 0
    notes: list[str] = field(default_factory=list)

    @property
    def empty(self) -> bool:
        return not self.pages


def _label(score: str) -> str:
    return SCORE_LABELS.get(score, (score, ""))[0]


def analyse_questionnaires(pages: Sequence[dict], conditions: Sequence[str], played: dict[str, set[str]],
                           asked: Sequence[tuple[str, str]] = (), finished: Sequence[str] = ()) -> QuestionnaireAnalysis:
    """The questionnaire half of a report.

    ``played``: participant -> the conditions they finished at least one episode of (a
    condition questionnaire is due there); ``asked``: the protocol's questionnaires as
    (id, after); ``finished``: the participants who played their whole plan (a session
    questionnaire is due from them)."""
    notes: list[str] = []
    cond_vals: dict[tuple[str, str, str], list[float]] = defaultdict(list)
    overall_vals: dict[tuple[str, str], dict[str, list[float]]] = defaultdict(lambda: defaultdict(list))
    answered: set[tuple[str, str, str]] = set()  # (participant, questionnaire, condition or '')
    scores: list[str] = []
    for p in pages:
        who, cond, after = str(p.get("participant") or ""), str(p.get("condition") or ""), str(p["after"])
        answered.add((who, str(p["questionnaire"]), cond if after == "condition" else ""))
        for name, value in p.get("scores", {}).items():
            if after == "condition":
                cond_vals[(name, who, cond)].append(float(value))
                if name not in scores:
                    scores.append(name)
            else:
                what = "session" if after == "session" else f"block {int(p['block']) + 1}"
                overall_vals[(name, what)][who].append(float(value))

    conds = list(conditions) + sorted({c for _, _, c in cond_vals} - set(conditions))
    per = {k: float(np.mean(v)) for k, v in cond_vals.items()}
    intervals, comparisons = {}, []
    for score in scores:
        people = sorted({w for s, w, _ in per if s == score})  # participant-id order, as the metrics
        for c in conds:
            intervals[(score, c)] = stats.bootstrap_mean([per[(score, w, c)] for w in people
                                                          if (score, w, c) in per])
        pairs = [(a, b) for i, a in enumerate(conds) for b in conds[i + 1:]]
        found = []
        for a, b in pairs:
            both = [w for w in people if (score, w, a) in per and (score, w, b) in per]
            found.append((a, b, stats.wilcoxon_paired([per[(score, w, a)] for w in both],
                                                      [per[(score, w, b)] for w in both])))
        adjusted = stats.holm([r.p for _, _, r in found]) if len(found) > 1 else [r.p for _, _, r in found]
        comparisons += [ScoreComparison(score, a, b, r, q) for (a, b, r), q in zip(found, adjusted, strict=True)]

    overall = []
    for (name, what), by_who in sorted(overall_vals.items(), key=lambda kv: (kv[0][1] != "session", kv[0])):
        overall.append((name, what, stats.bootstrap_mean([float(np.mean(by_who[w])) for w in sorted(by_who)])))

    for qid, after in asked:
        if after == "condition":
            for who in sorted(played):
                gaps = [c for c in conds if c in played[who] and (who, qid, c) not in answered]
                if gaps:
                    notes.append(f"questionnaire {qid!r} is missing for participant {who} after "
                                 f"{', '.join(gaps)}")
        elif after == "session":
            for who in sorted(finished):
                if (who, qid, "") not in answered:
                    notes.append(f"questionnaire {qid!r} is missing for participant {who}, who finished the session")
    for score in scores:
        for c in conds:
            if intervals[(score, c)].n == 0:
                notes.append(f"no {_label(score)} score under condition {c}: nobody answered it there")
    return QuestionnaireAnalysis(scores, conds, per, intervals, comparisons, overall, len(pages), notes)


def sus_reference(score: str) -> float | None:
    """The published average to read a score against (SUS: 68), or None."""
    return SUS_AVERAGE if score == "sus" else None


SCORE_SUMMARY_UNIT = {k: v[1] for k, v in SCORE_LABELS.items()}
