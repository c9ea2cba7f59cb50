"""Console latency in a real headless Chromium against the real servers.

- key press -> the new frame shown: the page's <img> gets a new blob URL (a
  MutationObserver timestamps it), measured from the moment the key is pressed, over
  N trials while help is requested (the expert agent, the ``always`` gate);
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


def key_to_frame(trials: int, tmp: Path) -> list[float]:
    out = []
    with console(tmp, gate="always", episodes=50) as c, browser() as b:
        page = open_console_page(b, c)
        c.post("/api/session/start")
        c.wait_for(lambda s: s.get("help_requested"), what="help")
        page.wait_for_function("window.askhelpState.help_requested === true")
        page.evaluate(OBSERVER)
        keys = ["KeyA", "KeyD"]  # turning never ends an episode
        for k in range(trials + 3):
            n = page.evaluate("window.__frames.length")
            t0 = page.evaluate("performance.now()")
            page.keyboard.press(keys[k % 2])
            page.wait_for_function(f"window.__frames.length > {n}", timeout=10000)
            t1 = page.evaluate(f"window.__frames[{n}]")
            if k >= 3:  # warm-up
                out.append(t1 - t0)
            page.wait_for_timeout(60)
    return out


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
    ap.add_argument("--out", type=Path, default=RESULTS)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        lat = key_to_frame(args.trials, Path(d))
        fps = driving_fps(8.0, Path(d))
    lat_sorted = sorted(lat)
    res = {"command": "python benchmarks/console_latency.py" + (f" --trials {args.trials}" if args.trials != 60 else ""),
           "key_to_frame_ms": {"p50": round(statistics.median(lat), 1),
                               "p95": round(lat_sorted[max(0, int(0.95 * len(lat)) - 1)], 1),
                               "max": round(max(lat), 1), "trials": len(lat)},
           "frames_per_s_while_driving": round(fps, 2), "asked_step_rate_hz": 15}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
