"""A headless sweep on a local Ray cluster: the random gate at several asking rates, every run
on the same episodes and seeds, all on one Ray started here for the whole sweep.

askhelp asks one seam, ``app.executors``, where to fan out: ``executors.using(executor)``
puts every run inside the block on that executor, so the runner's episodes go to the cluster
as Ray tasks without any function in between knowing (the command line does the same with
``--ray``). ``connect_ray("local")`` starts a Ray on this machine for this process, on
127.0.0.1 only; give a head node's ``host:port``, or ``auto`` on a node of a cluster started
with ``ray start``, to run on more machines. The results are byte for byte those of a local
run with the same seed: each episode's seed comes from (run seed, its position in the run),
not from where it ran. A run on a cluster adds ``execution.json`` beside its results (the
backend, and how many episodes each node ran). See the docs' "Sweeps on a Ray cluster".

    pip install 'askhelp[ray]'
    python examples/ray_sweep.py --split val --agent nav --episodes 40 --cpus 2 --out runs/ray-sweep
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from app import executors
from app.roles.takeover import TakeoverConfig
from app.runner import RunSpec, run_many
from app.scenarios.bundled import pooled_episodes, split_path


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    where = ap.add_mutually_exclusive_group()
    where.add_argument("--split", default=None, help="a bundled split (default: val)")
    where.add_argument("--scenario", type=Path, default=None, help="a scenario file or folder instead")
    ap.add_argument("--agent", default="nav", help="who drives: nav (the shipped policy), expert, random")
    ap.add_argument("--rates", default="0,0.1,0.3", help="the random gate's asking probabilities, comma-separated")
    ap.add_argument("--episodes", type=int, default=40)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--ray", default="local", help="local (start one here), auto, or a head node's host:port")
    ap.add_argument("--cpus", type=int, default=2, help="CPUs of the local Ray (with --ray local)")
    ap.add_argument("--out", type=Path, default=Path("runs/ray-sweep"))
    args = ap.parse_args()

    pool = pooled_episodes(args.scenario or split_path(args.split or "val"))
    executor = executors.connect_ray(args.ray, num_cpus=args.cpus if args.ray == "local" else None)
    rows = []
    try:
        with executors.using(executor):
            for p in (float(r) for r in args.rates.split(",")):
                gate = f"random:{p:g}"
                spec = RunSpec(args.agent, gate, takeover=TakeoverConfig.parse("per-step"))
                _, summary = run_many(pool, args.episodes, args.seed, spec, args.out / gate.replace(":", "-"))
                rows.append((gate, summary))
    finally:
        executor.close()
    print("| gate | success | SPL | interaction rate | operator s / episode |")
    print("|---|---|---|---|---|")
    for gate, s in rows:
        print(f"| {gate} | {s['success']:.3f} | {s['spl']:.3f} | {s['interaction_rate']:.3f} | "
              f"{s['operator_seconds_per_episode']:.1f} |")
    where_ran = json.loads((args.out / rows[-1][0].replace(":", "-") / "execution.json").read_text())
    print(f"ran on {where_ran.get('backend')}: {where_ran.get('nodes')}")


if __name__ == "__main__":
    main()
