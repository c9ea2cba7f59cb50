"""Where a headless worker's time goes: one process, episodes in lockstep, each part timed.

The parts of a step are wrapped with wall-clock timers (the camera, the physics of a move,
the nav policy's batched forward pass, the gates' batched pass, an episode's reset with its
scene load and distance field (its first frame is the camera's), the expert's planning and actions) and reported in
milliseconds per step, beside the whole; what is left is the step loop itself (observations,
records, Python). One worker, so nothing else shares its core.

    python benchmarks/run_profile.py --gate default --episodes 100 --batch 16
"""

from __future__ import annotations

import argparse
import collections
import json
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from app import lockstep  # noqa: E402
from app.episode.loop import EpisodeRun  # noqa: E402
from app.roles.helpers import ExpertHelper  # noqa: E402
from app.roles.takeover import TakeoverConfig  # noqa: E402
from app.runner import RunSpec, run_many  # noqa: E402
from app.scenarios.bundled import pooled_episodes, split_path  # noqa: E402
from app.sim.env import PointNavEnv  # noqa: E402
from app.sim.simulator import Simulator  # noqa: E402
from policies.defaults import with_default_gate  # noqa: E402

SPENT: collections.Counter[str] = collections.Counter()


def _timed(owner, name: str, label: str) -> None:
    inner = getattr(owner, name)

    def timed(*args, **kwargs):
        t0 = time.perf_counter()
        try:
            return inner(*args, **kwargs)
        finally:
            SPENT[label] += time.perf_counter() - t0
    setattr(owner, name, timed)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--gate", default="default", help="default, or a gate spec driven by --agent nav")
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--split", default="val")
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args()
    if a.gate == "default":
        agent, gate, takeover = with_default_gate(None, None)
        spec = RunSpec(agent, gate, takeover=TakeoverConfig.parse(takeover))
    else:
        spec = RunSpec("nav", a.gate)
    for owner, name, label in ((Simulator, "render", "camera (getCameraImage)"), (Simulator, "step", "physics"),
                               (lockstep, "prepare_agents", "nav policy, batched"),
                               (lockstep, "prepare_gates", "gates, batched"),
                               (PointNavEnv, "_begin", "episode start (scene, distance field)"),
                               (ExpertHelper, "act", "expert (planning and actions)"),
                               (EpisodeRun, "decide", "gate decisions")):
        _timed(owner, name, label)
    pool = pooled_episodes(split_path(a.split))
    run_many(pool, 2, 5, spec, None, batch=a.batch)  # warm: imports, the policies, caches
    SPENT.clear()
    t0 = time.perf_counter()
    records, _ = run_many(pool, a.episodes, 0, spec, None, batch=a.batch)
    wall = time.perf_counter() - t0
    steps = sum(r.steps for r in records)
    parts = {k: round(1000 * v / steps, 3) for k, v in SPENT.most_common()}
    parts["the rest (step loop, observations, records)"] = round(1000 * wall / steps - sum(parts.values()), 3)
    result = {"gate": a.gate, "split": a.split, "episodes": a.episodes, "batch": a.batch, "steps": steps,
              "wall_s": round(wall, 2), "steps_per_s": round(steps / wall, 1), "ms_per_step": round(1000 * wall / steps, 3),
              "ms_per_step_by_part": parts}
    print(json.dumps(result, indent=1))
    if a.out:
        a.out.parent.mkdir(parents=True, exist_ok=True)
        a.out.write_text(json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    main()
