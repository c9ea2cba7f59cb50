"""Episodes per second on a Ray cluster against the local process pool, and what that
makes of Table I's wall time on N nodes.

Measures, side by side in one run, on Table I's workload (the nav policy driving, the
learned lambda_h = 0.5 gate asking, the scripted expert helping, val episodes):

- the local pool with 1 and 2 worker processes (``askhelp run --workers K``);
- a Ray cluster started on this machine with 1 and 2 CPUs (``--ray local``), its
  worker processes kept from one run to the next as they are through a table's runs.

Each configuration plays the same episodes (``--episodes``, seed 0) once to warm up
and then ``--repeats`` times; the figures are medians. A local run with 2 workers
starts its pool every run, as every ``run_many`` does. The ratios: Ray's 2 CPUs over
its 1 (the scaling, to be at least 1.6) and Ray over the local pool at equal CPUs (the
overhead: Ray at most 10 % slower).

Table I's wall time on N nodes is estimated from the steps Table I's runs take (the
committed ``results/runs/*/summary.json``: episodes x mean steps) over N times the
2-CPU Ray rate, i.e. for nodes like this machine, scaling across nodes as it does
across this machine's CPUs.

Writes ``benchmarks/results/ray_scaling.json`` and prints a Markdown table.
Run: ``python benchmarks/ray_scaling.py`` (about 7 minutes on two cores; with 16-episode
runs the local pool's start-up every run makes it look slower than it is); a smoke
run: ``--episodes 4 --repeats 1 --max-steps 30 --out /tmp/ray_scaling.json``.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import platform
import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path

from app import executors
from app.runner import RunSpec, run_many
from app.scenarios.bundled import split_episodes
from app.sim.config import SimConfig

RESULTS = Path(__file__).resolve().parent / "results" / "ray_scaling.json"
TABLE1_RESULTS = Path(__file__).resolve().parents[1] / "results"
NODES = (1, 2, 4, 8)


def _timed(pool, episodes: int, spec: RunSpec, workers: int) -> tuple[float, int]:
    t0 = time.perf_counter()
    records, _ = run_many(pool, episodes, 0, spec, None, workers=workers)
    return time.perf_counter() - t0, sum(r.steps for r in records)


def measure(pool, episodes: int, spec: RunSpec, repeats: int, cpus: int, ray: bool) -> dict:
    """One configuration: a warm-up run, then ``repeats`` timed runs of the same episodes."""
    executor = executors.connect_ray("local", num_cpus=cpus) if ray else None
    try:
        with executors.using(executor) if executor else contextlib.nullcontext():
            _timed(pool, episodes, spec, cpus)
            runs = [_timed(pool, episodes, spec, cpus) for _ in range(repeats)]
    finally:
        if executor:
            executor.close()
    wall = statistics.median(w for w, _ in runs)
    steps = runs[0][1]
    return {"backend": "ray" if ray else "local", "cpus": cpus, "episodes": episodes, "steps": steps,
            "wall_s": [round(w, 2) for w, _ in runs], "median_wall_s": round(wall, 2),
            "episodes_per_s": round(episodes / wall, 3), "steps_per_s": round(steps / wall, 1)}


def table1_steps(results: Path) -> dict | None:
    """Steps in Table I's runs, from the committed cached runs (None where absent)."""
    from app.experiments.table1 import LAMBDAS, MATCHED_DRAWS, RANDOM_RATES

    thresholds_file = results / "thresholds.json"
    if not thresholds_file.exists():
        return None
    thresholds = json.loads(thresholds_file.read_text())["thresholds"]
    names = ["autonomous", *[f"learned-lh{lam:g}" for lam in LAMBDAS],
             *[f"learned-lh0.5-draw{k}" for k in range(1, MATCHED_DRAWS)],
             "random-matched", *[f"random-matched-draw{k}" for k in range(1, MATCHED_DRAWS)],
             *[f"random-{q:g}" for q in RANDOM_RATES],
             *[f"{kind}-{t:g}" for kind, ts in thresholds.items() for t in ts]]
    steps = episodes = 0
    for name in names:
        summary = results / "runs" / name / "summary.json"
        if not summary.exists():
            return None
        s = json.loads(summary.read_text())
        episodes += s["n_episodes"]
        steps += round(s["n_episodes"] * s["mean_steps"])
    return {"runs": len(names), "episodes": episodes, "steps": steps}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=64,
                    help="episodes per run (a multiple of 8 keeps chunks even; 64: long enough that a pool's start-up weighs as little as in a table's 200-episode runs)")
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--max-steps", type=int, default=SimConfig.max_episode_steps, help="step limit per episode")
    ap.add_argument("--out", type=Path, default=RESULTS)
    args = ap.parse_args()
    spec = RunSpec("nav", "learned", replace(SimConfig(), max_episode_steps=args.max_steps))
    pool = split_episodes("val")
    rows = {}
    for cpus in (1, 2):  # equal CPUs side by side, so a drift in the machine's load hits both alike
        for ray in (False, True):
            row = measure(pool, args.episodes, spec, args.repeats, cpus, ray)
            rows[f"{row['backend']}-{cpus}cpu"] = row
            print(f"{row['backend']} {cpus} CPU: {row['episodes_per_s']} episodes/s", file=sys.stderr)
    ratios = {
        "ray_2cpu_over_1cpu": round(rows["ray-2cpu"]["episodes_per_s"] / rows["ray-1cpu"]["episodes_per_s"], 3),
        "ray_over_local_1cpu": round(rows["ray-1cpu"]["episodes_per_s"] / rows["local-1cpu"]["episodes_per_s"], 3),
        "ray_over_local_2cpu": round(rows["ray-2cpu"]["episodes_per_s"] / rows["local-2cpu"]["episodes_per_s"], 3),
    }
    # Ray's overhead: at most 10 % slower than the pool (its warm workers may make it faster).
    checks = {"Ray's 2 CPUs >= 1.6x its one": ratios["ray_2cpu_over_1cpu"] >= 1.6,
              "Ray within 10 % of the local pool at 1 CPU": ratios["ray_over_local_1cpu"] >= 0.90,
              "Ray within 10 % of the local pool at 2 CPUs": ratios["ray_over_local_2cpu"] >= 0.90}
    results: dict = {
        "machine": {"python": platform.python_version(), "cpu_count": os.cpu_count(),
                    "affinity": len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else None,
                    "processor": platform.processor() or platform.machine()},
        "command": " ".join(["python benchmarks/ray_scaling.py", *sys.argv[1:]]),
        "workload": {"split": "val", "agent": spec.agent, "gate": spec.gate, "seed": 0,
                     "max_episode_steps": args.max_steps},
        "runs": rows, "ratios": ratios, "checks": checks,
    }
    table1 = table1_steps(TABLE1_RESULTS)
    if table1 is not None:
        rate = rows["ray-2cpu"]["steps_per_s"]
        table1["wall_s_on_nodes_like_this_one"] = {str(n): round(table1["steps"] / (n * rate)) for n in NODES}
        results["table1_estimate"] = table1
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(results, indent=2) + "\n")
    print("| backend | CPUs | episodes/s | steps/s | median wall (s) |\n|---|---|---|---|---|")
    for row in rows.values():
        print(f"| {row['backend']} | {row['cpus']} | {row['episodes_per_s']:.3f} | {row['steps_per_s']:.1f} | "
              f"{row['median_wall_s']:.1f} |")
    print("\n" + "\n".join(f"- {k}: {v}" for k, v in ratios.items()))
    print("\n".join(f"- {k}: {'yes' if ok else 'NO'}" for k, ok in checks.items()))
    if table1 is not None:
        print("- Table I (" + f"{table1['runs']} runs, {table1['steps']} steps) on N nodes: " +
              ", ".join(f"{n}: {s / 60:.0f} min" for n, s in table1["wall_s_on_nodes_like_this_one"].items()))
    print(f"\nwrote {args.out}")


if __name__ == "__main__":
    main()
