"""How long ``askhelp study report`` takes on the pilot study with six scripted participants.

The recording is made first, headless (tests/study_recording.py): each of the pilot
protocol's six participants plays their whole plan (6 episodes x 3 conditions, in
their Latin-square order) with the shipped policies, the shortest-path expert as their
hands, a seeded chance of slipping per action and seeded response times. It is kept
in ``--work`` and reused on the next run (``--fresh`` records it again; so does a change
to the pilot protocol). Each scripted participant answers the protocol's questionnaires
(NASA-TLX after each condition, SUS at the end) with seeded answers, so the report holds
the questionnaire section a real pilot's would. The figure is
the wall time of the command a coordinator runs, start to finish in a new process
(imports, reading the recording, the statistics, the plots, writing both files),
median of ``--repeats`` runs.

Writes ``benchmarks/results/study_report.json``; ``--screenshot docs/study-report.png``
also renders the report in headless Chromium (the README's picture).
Run: ``python benchmarks/study_report.py [--repeats 3] [--screenshot docs/study-report.png]``.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.console_harness import REPO, browser  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "study_report.json"
PILOT = REPO / "scenarios" / "studies" / "pilot.yaml"
LIMIT_S = 30.0
"""What a coordinator should wait at most for a report of a pilot-sized study."""


def record(db: Path, max_slip: float) -> float:
    """The six participants' recording; returns the seconds it took."""
    from app.studies.protocol import load_protocol
    from tests.study_recording import record_study

    db.parent.mkdir(parents=True, exist_ok=True)
    for suffix in ("", "-wal", "-shm"):
        Path(f"{db}{suffix}").unlink(missing_ok=True)
    t0 = time.perf_counter()
    record_study(db, load_protocol(PILOT), max_slip=max_slip)
    return time.perf_counter() - t0


def report_once(db: Path, out: Path) -> tuple[float, str]:
    t0 = time.perf_counter()
    res = subprocess.run([sys.executable, "-m", "app.cli", "study", "report", "--db", str(db), "--study", "pilot",
                          "--out", str(out)], capture_output=True, text=True, cwd=REPO, timeout=600,
                         env={**os.environ, "PYTHONPATH": str(REPO)})
    wall = time.perf_counter() - t0
    if res.returncode != 0:
        raise SystemExit(res.stderr)
    return wall, res.stdout.splitlines()[0]


def scores(summary: Path) -> list[dict]:
    """The report's questionnaire rows (raw TLX per condition, SUS for the session), with
    their 95 % intervals over participants, as summary.csv holds them."""
    with summary.open() as f:
        rows = [r for r in csv.DictReader(f) if r["metric"] in ("raw_tlx", "weighted_tlx", "sus")]
    return [{"condition": r["condition"], "score": r["metric"], "mean": round(float(r["mean"]), 1),
             "ci": [round(float(r["ci_low"]), 1), round(float(r["ci_high"]), 1)] if r["ci_low"] else None,
             "participants": int(r["n_participants"])} for r in rows]


def screenshot(page_html: Path, png: Path) -> None:
    with browser() as b:
        page = b.new_page(viewport={"width": 1200, "height": 900})
        page.goto(page_html.resolve().as_uri())
        png.parent.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(png), full_page=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--work", type=Path, default=REPO / "runs" / "bench-study-report",
                    help="where the recording and the report go")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--max-slip", type=float, default=0.15, help="participants slip with a chance in [0, this)")
    ap.add_argument("--fresh", action="store_true", help="record the participants again")
    ap.add_argument("--screenshot", type=Path, default=None, help="also render the report to this PNG")
    ap.add_argument("--out", type=Path, default=RESULTS)
    args = ap.parse_args()
    db = args.work / "pilot.db"
    # A recording of another version of the pilot protocol (other conditions, no
    # questionnaires) is not this benchmark's: record it again.
    made_for = args.work / "pilot.sha1"
    protocol_sha = hashlib.sha1(PILOT.read_bytes()).hexdigest()
    stale = not made_for.exists() or made_for.read_text().strip() != protocol_sha
    recording_s = record(db, args.max_slip) if args.fresh or stale or not db.exists() else None
    made_for.write_text(protocol_sha + "\n")
    walls, headline = [], ""
    for _ in range(args.repeats):
        wall, headline = report_once(db, args.work / "report")
        walls.append(wall)
    if args.screenshot:
        screenshot(args.work / "report" / "report.html", args.screenshot)
    extra = (f" --repeats {args.repeats}" if args.repeats != 3 else "") + (
        f" --max-slip {args.max_slip}" if args.max_slip != 0.15 else "")
    res = {"command": "python benchmarks/study_report.py" + extra,
           "measured": "askhelp study report --db pilot.db --study pilot --out DIR (a new process, wall time)",
           "study": headline,
           "report_wall_s": {"median": round(statistics.median(walls), 2), "max": round(max(walls), 2),
                             "runs": [round(w, 2) for w in walls]},
           "limit_s": LIMIT_S, "within_limit": max(walls) <= LIMIT_S,
           "report_html_bytes": (args.work / "report" / "report.html").stat().st_size,
           "questionnaire_scores": scores(args.work / "report" / "summary.csv"),
           "cpu_cores": os.cpu_count(), "load_average_1min": round(os.getloadavg()[0], 1)}
    # The load says how busy the machine was: on shared cores the figure moves with it.
    if args.screenshot:
        res["screenshot"] = os.path.relpath(args.screenshot.resolve(), REPO)
    if recording_s is not None:
        res["recording_s"] = round(recording_s, 1)
    elif args.out.exists():
        previous = json.loads(args.out.read_text()).get("recording_s")
        if previous is not None:
            res["recording_s"] = previous
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
