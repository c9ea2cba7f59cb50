"""Console latency in a real headless Chromium against the real servers.

- key press -> the new frame shown: the page's <img> gets a new blob URL (a
  MutationObserver timestamps it), measured from the moment the key is pressed, over
  N trials while help is requested (the expert agent, the ``always`` gate), with a
  seeded random mix of forward / left / right presses. Measured twice: at an
  operator's pace (each press ``--gap-ms`` after the previous frame appeared; 250 ms
  is the page's own repeat interval for a held key), and back to back (the next press
  the instant the frame appears, so no view can have been rendered ahead);
- frames per second shown while the robot drives (``never`` gate, 15 steps/s asked).

Writes ``benchmarks/results/console_latency.json``.
Run: ``python benchmarks/console_latency.py [--trials 60]``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.console_harness import browser, console, open_console_page  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "console_latency.json"

OBSERVER = """
window.__frames = [];
const seen = new WeakSet();
const watch = (img) => new MutationObserver(() => window.__frames.push(performance.now()))
    .observe(img, {attributes: true, attributeFilter: ['src']});
for (const img of document.querySelectorAll('img[src^="blob:"]')) watch(img);
"""


def key_to_frame(trials: int, tmp: Path, gap_ms: int, seed: int = 0) -> list[float]:
    import random

    rng = random.Random(seed)
    out = []
    with console(tmp, gate="always", episodes=50) as c, browser() as b:
        page = open_console_page(b, c)
        c.post("/api/session/start")
        c.wait_for(lambda s: s.get("help_requested"), what="help")
        page.wait_for_function("window.askhelpState.help_requested === true")
        page.evaluate(OBSERVER)
        for k in range(trials + 3):
            key = rng.choice(["KeyW", "KeyA", "KeyD"])  # never stop: that would end the episode
            n = page.evaluate("window.__frames.length")
            t0 = page.evaluate("performance.now()")
            page.keyboard.press(key)
            page.wait_for_function(f"window.__frames.length > {n}", timeout=10000)
            t1 = page.evaluate(f"window.__frames[{n}]")
            if k >= 3:  # warm-up
                out.append(t1 - t0)
            if gap_ms:
                page.wait_for_timeout(gap_ms)
    return out


def _stats(lat: list[float]) -> dict:
    s = sorted(lat)
    return {"p50": round(statistics.median(s), 1), "p95": round(s[max(0, int(0.95 * len(s)) - 1)], 1),
            "max": round(s[-1], 1), "trials": len(s)}


def driving_fps(seconds: float, tmp: Path) -> float:
    with console(tmp, gate="never", step_rate=15, episodes=50) as c, browser() as b:
        page = open_console_page(b, c)
        page.evaluate(OBSERVER)
        c.post("/api/session/start")
        page.wait_for_timeout(1000)
        n0 = page.evaluate("window.__frames.length")
        t0 = time.time()
        page.wait_for_timeout(int(seconds * 1000))
        n1 = page.evaluate("window.__frames.length")
        return (n1 - n0) / (time.time() - t0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=60)
    ap.add_argument("--gap-ms", type=int, default=250, help="operator pace: ms from a frame to the next press")
    ap.add_argument("--out", type=Path, default=RESULTS)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        paced = key_to_frame(args.trials, Path(d), args.gap_ms)
        back_to_back = key_to_frame(args.trials, Path(d), 0)
        fps = driving_fps(8.0, Path(d))
    extra = (f" --trials {args.trials}" if args.trials != 60 else "") + (
        f" --gap-ms {args.gap_ms}" if args.gap_ms != 250 else "")
    res = {"command": "python benchmarks/console_latency.py" + extra,
           "key_to_frame_ms": {**_stats(paced), "gap_ms": args.gap_ms},
           "key_to_frame_back_to_back_ms": _stats(back_to_back),
           "frames_per_s_while_driving": round(fps, 2), "asked_step_rate_hz": 15}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
