"""The console's own path, without a page: an operator's action to the robot's new frame.

At the desk (app.console.desk.desk), with real robots: robot 1 asks at every step (the
expert with the ``always`` gate) and the action goes in through ``submit_action``; the
time is taken until the robot's camera shows the frame it led to (its frame number
grows), whether the robot's world runs in the console's process or in a worker of its
own. The other robots of a fleet drive themselves at 4 steps/s (``never``), or (``all
ask``) ask too and stand in the help queue. Presses come 250 ms apart, at an operator's
pace, from a seeded mix of forward and turns. What is left out is everything after the
frame: viser, the proxy and the browser (``console_latency.py`` measures the whole path).

Writes ``benchmarks/results/desk_latency.json``. Run: ``python benchmarks/desk_latency.py``.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from app.console.desk.desk import OperatorDesk  # noqa: E402
from app.console.desk.session import plain_plan  # noqa: E402
from app.console.recording.store import SessionStore  # noqa: E402
from app.console.robot.robot import Robot  # noqa: E402
from app.scenarios.bundled import pooled_episodes  # noqa: E402
from benchmarks.console_latency import _stats  # noqa: E402  (one reading of p50, p95 and max)
from tests.console_harness import EXAMPLE  # noqa: E402
from tests.waiting import until  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "desk_latency.json"
WARM_UP = 3
CASES = (("1 robot, in the console's process", 1, False, False), ("8 robots, each in its process", 8, True, False),
         ("8 robots, in the console's process", 8, False, False),
         ("8 robots, each in its process, all asking", 8, True, True))


def measure(robots: int, process: bool, all_ask: bool, trials: int, seed: int = 0) -> list[float]:
    with tempfile.TemporaryDirectory() as d:
        store = SessionStore(Path(d) / "desk.db")
        episode = [e for e in pooled_episodes(EXAMPLE) if e.episode_id == "small-flat/002"]
        asks = plain_plan(episode, 1, 0, "expert", "always") * 40
        others = plain_plan(episode, 1, 0, "expert", "always" if all_ask else "never") * 40
        fleet = [Robot(asks, store, scenario=str(EXAMPLE), number=1, place="process" if process else "here")] + [
            Robot(others, store, scenario=str(EXAMPLE), number=k, place="process" if process else "here") for k in range(2, robots + 1)]
        desk = OperatorDesk(fleet)
        try:
            for r in fleet:
                r.set_step_rate(4)
            first = fleet[0]
            first.start()
            until(lambda: first.help_requested and desk.driven is first, what="robot 1 asking")
            for r in fleet[1:]:
                r.start()
            rng, out = random.Random(seed), []
            for k in range(trials + WARM_UP):
                time.sleep(0.25)
                until(lambda: first.help_requested, what="robot 1 asking again")
                seq, t0 = first.camera.seq, time.perf_counter()
                desk.submit_action(rng.choice(["move_forward", "turn_left", "turn_right"]))
                while first.camera.seq <= seq:
                    time.sleep(0.0005)
                if k >= WARM_UP:
                    out.append((time.perf_counter() - t0) * 1000)
            return out
        finally:
            desk.close()
            store.close()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=60)
    args = ap.parse_args()
    res = {"command": "python benchmarks/desk_latency.py" + (f" --trials {args.trials}" if args.trials != 60 else ""),
           "gap_ms": 250, "cases": {}}
    for name, robots, process, all_ask in CASES:
        res["cases"][name] = _stats(measure(robots, process, all_ask, args.trials))
        print(name, res["cases"][name], flush=True)
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(res, indent=2) + "\n")


if __name__ == "__main__":
    main()
