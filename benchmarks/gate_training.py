"""Wall time of the interaction policy's PPO training (250,000 steps, the paper's budget).

Two modes, both writing ``benchmarks/results/gate_training.json``:

- ``python benchmarks/gate_training.py --steps 250000`` runs a full training (2 rollout
  workers, the shipped nav policy) into a scratch folder and times it;
- ``python benchmarks/gate_training.py --from-cards`` records the wall times that the
  committed checkpoints' own training runs measured (``policies/checkpoints/gate-*.json``,
  the handover-aware ones included).

Either way the figure is seconds on this machine for the whole run, rollouts and
updates together.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from dataclasses import replace
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results" / "gate_training.json"
CHECKPOINTS = Path(__file__).resolve().parents[1] / "policies" / "checkpoints"


def from_cards() -> dict:
    runs = {}
    for card in sorted(CHECKPOINTS.glob("gate-*.json")):
        t = json.loads(card.read_text())["training"]
        runs[card.stem] = {"steps": t["steps"], "wall_time_s": t["wall_time_s"],
                           "steps_per_s": round(t["steps"] / t["wall_time_s"], 1), "command": t.get("command")}
    return {"source": "the committed checkpoints' training cards", "runs": runs}


def timed_run(steps: int, workers: int) -> dict:
    from policies.gate.ppo import GatePPOConfig, train_gate

    with tempfile.TemporaryDirectory() as d:
        cfg = replace(GatePPOConfig(), total_steps=steps, workers=workers, work_dir=str(Path(d) / "w"),
                      out=str(Path(d) / "gate.pt"))
        t0 = time.perf_counter()
        record = train_gate(cfg, resume=False)
        wall = time.perf_counter() - t0
    return {"source": "a timed run of this script", "runs": {"benchmark": {
        "steps": record["steps"], "wall_time_s": round(wall, 1), "steps_per_s": round(record["steps"] / wall, 1),
        "workers": workers}}}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=250_000)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--from-cards", action="store_true")
    ap.add_argument("--out", type=Path, default=RESULTS)
    args = ap.parse_args()
    res = from_cards() if args.from_cards else timed_run(args.steps, args.workers)
    res.update({"command": "python benchmarks/gate_training.py" + (" --from-cards" if args.from_cards else
                                                                   f" --steps {args.steps} --workers {args.workers}"),
                "machine": f"{platform.machine()}, {os.cpu_count()} cores", "target_s": 1200})
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
