"""``askhelp run``'s throughput, this commit against ``--baseline REV``, side by side.

Each configuration (the console's default gate, the handover-aware gate, the nav policy
alone) is run as a user runs it, ``askhelp run --split val --episodes N --seed 0
--workers W`` in a fresh process, start-up included, alternately at this commit and at
REV (a detached worktree of it, removed afterwards): the order flips every repeat (ABBA),
so a drift in the machine's load falls on both. Steps and episodes per second are read
off each run's ``episodes.csv`` and wall time.

Reported per configuration: each version's median steps/s and episodes/s with a 95 %
interval (Student's t over the repeats), the ratio now / baseline as the median of the
paired repeats' ratios with a 95 % interval (t over the log ratios), whether the two
versions' ``episodes.csv`` are identical (and how many episodes differ, with the paired
difference of success and operator seconds), and the renderer's bound: the same runs'
camera frames rendered alone, W processes, nothing else done (steps / render seconds x W).

    python benchmarks/run_throughput.py --baseline aa6eac2
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from benchmarks.worktree import checkout  # noqa: E402

CONFIGS: dict[str, list[str]] = {
    "default": ["--gate", "default"],
    "handover-aware": ["--agent", "nav", "--gate", "learned:gate-ho-lh1.pt:greedy:ask=0.3",
                       "--takeover", "sustained:min=4"],
    "never": ["--agent", "nav", "--gate", "never"],
    "explorer": ["--agent", "nav:nav-deploy.pt", "--gate", "counterfactual:gate-cf.pt:ask=0.0125",
                 "--takeover", "sustained:min=4", "--helper", "explorer"],
}
"""The runs timed: ``--gate default`` (its nav policy and takeovers), Table III's
handover-aware gate at one of its points, the nav policy alone, and the counterfactual
gate at one of Table III's points helped by the explorer (who maps and plans as it goes)."""


def timed_run(repo: Path, args: list[str], out: Path, episodes: int, workers: int, split: str) -> dict:
    """One ``askhelp run`` of ``repo``'s code, timed from start to exit."""
    cmd = [sys.executable, "-m", "app.cli", "run", "--split", split, "--episodes", str(episodes), "--seed", "0",
           "--workers", str(workers), *args, "--out", str(out)]
    env = {**os.environ, "PYTHONPATH": str(repo)}
    t0 = time.perf_counter()
    done = subprocess.run(cmd, cwd=repo, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed in {repo}:\n{done.stderr[-3000:]}")
    with open(out / "episodes.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    steps = sum(int(r["steps"]) for r in rows)
    return {"wall_s": round(wall, 2), "steps": steps, "episodes": len(rows),
            "steps_per_s": round(steps / wall, 1), "episodes_per_s": round(len(rows) / wall, 3)}


def t_interval(values: list[float], log: bool = False) -> list[float]:
    """95 % Student's t interval of the mean (of the logs, back-transformed, if ``log``)."""
    from scipy import stats

    x = [math.log(v) for v in values] if log else list(values)
    if len(x) < 2:
        return [float("nan"), float("nan")]
    m, se = statistics.fmean(x), statistics.stdev(x) / math.sqrt(len(x))
    h = stats.t.ppf(0.975, len(x) - 1) * se
    lo, hi = m - h, m + h
    return [round(math.exp(lo), 3), round(math.exp(hi), 3)] if log else [round(lo, 1), round(hi, 1)]


def compare_csv(now: Path, old: Path) -> dict:
    """Whether two runs' episodes.csv are identical; else how many episodes differ, and the
    paired difference (now - old) of success and operator seconds with a bootstrap interval."""
    a, b = (now / "episodes.csv").read_bytes(), (old / "episodes.csv").read_bytes()
    if a == b:
        return {"identical": True, "episodes_differing": 0}
    from app.measures.intervals import mean_interval

    ra = list(csv.DictReader(a.decode().splitlines()))
    rb = list(csv.DictReader(b.decode().splitlines()))
    out: dict = {"identical": False, "episodes_differing": sum(x != y for x, y in zip(ra, rb))}
    for col in ("success", "spl", "operator_seconds", "steps"):
        def val(r):
            return float(r[col] == "True") if r[col] in ("True", "False") else float(r[col])
        d = mean_interval([val(x) - val(y) for x, y in zip(ra, rb)])
        out[f"{col}_difference"] = {"value": round(d.value, 4), "ci95": [round(d.lo, 4), round(d.hi, 4)]}
    return out


def _render_chunk(job: list[tuple]) -> tuple[int, float]:
    """Render the given poses in a fresh simulator, timing only the camera."""
    from app.sim.config import SimConfig
    from app.sim.simulator import Simulator

    sim = Simulator(SimConfig())
    frames, seconds, loaded = 0, 0.0, None
    for episode, poses in job:
        if loaded != episode.scene_key:
            sim.load_scene(episode.scene, episode.scene_key)
            loaded = episode.scene_key
        t0 = time.perf_counter()
        for pose in poses:
            sim.render(pose=pose)
        seconds += time.perf_counter() - t0
        frames += len(poses)
    sim.close()
    return frames, seconds


def renderer_bound(args: list[str], episodes: int, workers: int, split: str) -> dict:
    """The steps/s of the same episodes if rendering their frames were all there was to
    do: their trajectories (this commit's run), each pose rendered once in ``workers``
    processes, the bound = steps / (render seconds / workers)."""
    from app.roles.takeover import TakeoverConfig
    from app.runner import RunSpec, iter_records
    from app.scenarios.bundled import pooled_episodes, split_path
    from app.scenarios.sampling import select_episodes
    from policies.defaults import with_default_gate

    opts = dict(zip(args[::2], args[1::2]))
    agent, gate, takeover = opts.get("--agent"), opts["--gate"], opts.get("--takeover")
    if gate == "default":
        agent, gate, takeover = with_default_gate(agent, takeover)
    spec = RunSpec(agent or "expert", gate, takeover=TakeoverConfig.parse(takeover or "per-step"),
                   keep_trajectory=True, helper=opts.get("--helper", "expert"))
    plan = select_episodes(pooled_episodes(split_path(split)), episodes, 0)
    jobs = []
    for (episode, _), rec in zip(plan, iter_records(plan, spec, workers=workers)):
        jobs.append((episode, [(s.x, s.y, s.heading) for s in rec.trajectory]))  # the frame after each step
    chunks = [jobs[k::workers] for k in range(workers)]
    with ProcessPoolExecutor(workers) as pool:
        parts = list(pool.map(_render_chunk, chunks))
    frames, seconds = sum(p[0] for p in parts), sum(p[1] for p in parts)
    return {"frames": frames, "render_s": round(seconds, 2), "ms_per_frame": round(1000 * seconds / frames, 3),
            "steps_per_s": round(frames / (seconds / workers), 1)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--baseline", required=True, help="the git revision to compare with")
    ap.add_argument("--episodes", type=int, default=200)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--split", default="val")
    ap.add_argument("--configs", default=",".join(CONFIGS), help="comma-separated names of " + ", ".join(CONFIGS))
    ap.add_argument("--out", type=Path, default=REPO / "benchmarks" / "results" / "run_throughput.json")
    a = ap.parse_args()
    head = subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"], capture_output=True,
                          text=True).stdout.strip()
    dirty = bool(subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "--untracked-files=no"],
                                capture_output=True, text=True).stdout.strip())
    result: dict = {"commit": head + ("+changes" if dirty else ""), "baseline": a.baseline, "split": a.split,
                    "episodes": a.episodes, "workers": a.workers, "repeats": a.repeats, "cpus": os.cpu_count(),
                    "method": "wall time of `askhelp run` in a fresh process, start-up included; ABBA order; "
                              "medians; 95 % t intervals over repeats (ratios: over log ratios of the pairs)",
                    "configs": {}}
    with checkout(a.baseline) as base, tempfile.TemporaryDirectory() as tmp:
        for name in a.configs.split(","):
            args = CONFIGS[name]
            runs: dict[str, list[dict]] = {"now": [], "baseline": []}
            for r in range(a.repeats):
                order = [("now", REPO), ("baseline", base)]
                for which, repo in (order if r % 2 == 0 else order[::-1]):
                    out = Path(tmp) / f"{name}-{which}-{r}"
                    runs[which].append(timed_run(repo, args, out, a.episodes, a.workers, a.split))
                    print(name, which, r, runs[which][-1], flush=True)
            same = compare_csv(Path(tmp) / f"{name}-now-0", Path(tmp) / f"{name}-baseline-0")
            ratios = [n["steps_per_s"] / b["steps_per_s"] for n, b in zip(runs["now"], runs["baseline"])]
            bound = renderer_bound(args, a.episodes, a.workers, a.split)
            now_sps = [x["steps_per_s"] for x in runs["now"]]
            cfg = {"args": args, "runs": runs, "results_compared": same,
                   **{f"{w}_steps_per_s": {"median": round(statistics.median([x["steps_per_s"] for x in runs[w]]), 1),
                                           "ci95": t_interval([x["steps_per_s"] for x in runs[w]])}
                      for w in runs},
                   **{f"{w}_episodes_per_s": {"median": round(statistics.median([x["episodes_per_s"] for x in runs[w]]),
                                                              3),
                                              "ci95": [round(v / 10, 3) for v in t_interval(
                                                  [10 * x["episodes_per_s"] for x in runs[w]])]}
                      for w in runs},
                   "ratio_now_over_baseline": {"median": round(statistics.median(ratios), 3),
                                               "ci95": t_interval(ratios, log=True)},
                   "renderer_bound": bound,
                   "fraction_of_renderer_bound": round(statistics.median(now_sps) / bound["steps_per_s"], 3)}
            result["configs"][name] = cfg
            print(name, json.dumps({k: v for k, v in cfg.items() if k not in ("runs", "args")}), flush=True)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(result, indent=1) + "\n")
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
