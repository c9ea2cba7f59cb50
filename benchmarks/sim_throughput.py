"""Simulator throughput, single process, on the bundled splits.

Measures, side by side in one run:
- steps/s for ``env.step`` (move + collision + policy-resolution render), per split
  and policy resolution, along expert routes and along random walks;
- milliseconds per high-resolution display render (640x480 and 320x240);
- expert planning time per episode (the goal's distance and cost fields).

Writes ``benchmarks/results/sim_throughput.json`` and prints a Markdown table.
Run: ``python benchmarks/sim_throughput.py`` (add ``--quick`` for a short smoke run).
Pin to one core with ``taskset -c 0`` for the one-core figure.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from app.expert import ShortestPathExpert
from app.scenarios.bundled import pooled_episodes, split_path
from app.scenarios.navgrid import navgrid_for
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv

RESULTS = Path(__file__).resolve().parent / "results" / "sim_throughput.json"


def _expert_actions(env: PointNavEnv, episode, config: SimConfig) -> list[Action]:
    grid = navgrid_for(episode.scene, episode.scene_key, config.agent_radius_m, config.grid_resolution_m)
    expert = ShortestPathExpert(grid, episode.goal, config)
    env.reset(options={"episode": episode})
    actions = []
    while True:
        a = expert.act(env.sim.position, env.sim.heading)
        actions.append(a)
        _, _, term, trunc, _ = env.step(int(a))
        if term or trunc:
            return actions


def step_rate(episodes, config: SimConfig, steps_per_episode: int, n_episodes: int, route: str,
              seed: int = 0) -> list[float]:
    """Steps/s per episode of ``env.step`` (move, collisions, policy-resolution render).

    ``route="expert"`` replays the expert's actions (how a navigating agent moves: few
    collisions); ``route="random"`` is a random walk of 60 % forward, 20 % each turn,
    which spends much of its time sliding along walls (collision resolution, close-up
    walls filling the frame): a pessimistic bound.
    """
    env = PointNavEnv(episodes, config)
    rng = np.random.default_rng(seed)
    rates = []
    for k in range(n_episodes):
        ep = episodes[k % len(episodes)]
        if route == "expert":
            actions = [a for a in _expert_actions(env, ep, config) if a != Action.STOP]
        else:
            actions = list(rng.choice([Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT],
                                      size=steps_per_episode, p=[0.6, 0.2, 0.2]))
        env.reset(options={"episode": ep})
        t0 = time.perf_counter()
        for a in actions:
            env.step(int(a))
        rates.append(len(actions) / (time.perf_counter() - t0))
    env.close()
    return rates


def render_ms(episodes, config: SimConfig, width: int, height: int, n: int) -> list[float]:
    env = PointNavEnv(episodes, config)
    out = []
    for k in range(n):
        env.reset(options={"episode": episodes[k % len(episodes)]})
        t0 = time.perf_counter()
        env.sim.render(width, height)
        out.append((time.perf_counter() - t0) * 1000)
    env.close()
    return out


def planning_ms(episodes, config: SimConfig, n: int) -> list[float]:
    out = []
    for ep in episodes[:n]:
        grid = navgrid_for(ep.scene, ep.scene_key, config.agent_radius_m, config.grid_resolution_m)
        t0 = time.perf_counter()
        grid.distance_field(ep.goal)
        ShortestPathExpert(grid, ep.goal, config)
        out.append((time.perf_counter() - t0) * 1000)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a few episodes only (smoke test)")
    ap.add_argument("--out", type=Path, default=RESULTS)
    args = ap.parse_args()
    n_eps, n_steps = (2, 40) if args.quick else (12, 150)
    base = SimConfig()
    results: dict = {
        "machine": {"python": platform.python_version(), "cpu_count": os.cpu_count(),
                    "affinity": len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else None,
                    "processor": platform.processor() or platform.machine()},
        "command": "python benchmarks/sim_throughput.py" + (" --quick" if args.quick else ""),
        "step_plus_render_steps_per_s": {}, "display_render_ms": {}, "expert_planning_ms_per_episode": {},
    }
    rows = []
    for split in ("train", "val", "transfer"):
        eps = pooled_episodes(split_path(split))
        rng = np.random.default_rng(0)
        eps = [eps[i] for i in rng.permutation(len(eps))]
        for res in (64, 96, 128):
            cfg = replace(base, rgb_width=res, rgb_height=res)
            for route in ("expert", "random"):
                if res != 64 and route == "random":
                    continue
                rates = step_rate(eps, cfg, n_steps, n_eps if res == 64 else max(2, n_eps // 3), route)
                med = statistics.median(rates)
                results["step_plus_render_steps_per_s"][f"{split}@{res}/{route}"] = {
                    "median": round(med, 1), "min": round(min(rates), 1), "episodes": len(rates)}
                rows.append((split, f"step + render {res}x{res}, {route} route", f"{med:.0f} steps/s",
                             f"{1000 / med:.2f} ms"))
        for w, h in ((640, 480), (320, 240)):
            ms = statistics.median(render_ms(eps, base, w, h, max(3, n_eps)))
            results["display_render_ms"][f"{split}@{w}x{h}"] = round(ms, 2)
            rows.append((split, f"display render {w}x{h}", f"{1000 / ms:.1f} frames/s", f"{ms:.1f} ms"))
        ms = statistics.median(planning_ms(eps, base, max(3, n_eps)))
        results["expert_planning_ms_per_episode"][split] = round(ms, 1)
        rows.append((split, "expert planning / episode", "", f"{ms:.0f} ms"))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(results, indent=2) + "\n")
    print("| split | measure | rate | time |\n|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")
    print(f"\nwrote {args.out}")


if __name__ == "__main__":
    main()
