"""How far apart two re-fits of the same gate to the same nav policy land, by PPO seed,
with a constant and with a linearly decaying step size (``--anneal-lr``).

``askhelp improve`` re-fits the gate each round by 100,000 PPO steps and keeps the last
iterate. Two runs with the same settings and the same round-1 deployment gave round-1
gates 9 operator-s per episode apart at their deploy-chosen points (README, "Keeping a
round's fine-tune only if it is better on deploy"), more than the 30 % the loop is judged
by. This measures that spread on deploy only (never val): the re-fit exactly as
``askhelp improve`` runs it (``refit_config``: the gate's card's settings, on deploy, from
its weights, with the stop check, at ``--lambda-h``), for each seed and schedule, then each gate run on
the same 100 deploy calibration episodes (seed 1001, round 1's) at its sampled decisions
and at greedy ask > 0.5, with ``sustained:min=4``.

Run: ``python benchmarks/refit_spread.py --nav results/improve-guard/rounds/round-1/nav.pt``
(about 7 min per re-fit and 2 min per point on 2 cores; resumes: a gate or a point
already in ``--work-dir`` is not redone). Writes ``benchmarks/results/refit_spread.json``.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results" / "refit_spread.json"
POINTS = ("+stop-check", ":greedy:ask=0.5+stop-check")


def main() -> None:
    from app.experiments.improve import ImproveConfig, refit_config
    from app.roles.takeover import TakeoverConfig
    from app.runner import RunSpec, run_many
    from app.scenarios.bundled import split_episodes
    from app.sim.config import SimConfig
    from app.tools.atomic import write_text_atomic
    from policies.gate.ppo import train_gate
    from policies.resources import shipped_or_given

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--nav", required=True, help="the nav checkpoint the gate is re-fitted to")
    ap.add_argument("--gate", default="gate-ho-lh1.pt", help="the gate re-fitted (its card's settings; a shipped "
                                                             "checkpoint's name or a path)")
    ap.add_argument("--lambda-h", type=float, default=2.0)
    ap.add_argument("--seeds", default="0,1")
    ap.add_argument("--steps", type=int, default=100_000)
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1001, help="the calibration episodes' seed (round 1's)")
    ap.add_argument("--work-dir", default="runs/refit-var")
    ap.add_argument("--out", default=str(RESULTS))
    args = ap.parse_args()

    gate = str(shipped_or_given(args.gate))
    work = Path(args.work_dir)
    rows = []
    for seed in (int(s) for s in args.seeds.split(",")):
        for anneal in (False, True):
            d = work / f"seed{seed}-{'anneal' if anneal else 'const'}"
            g = d / "gate.pt"
            if not g.exists():
                loop = ImproveConfig(split="deploy", refit_steps=args.steps, workers=2, stop_check=True,
                                     refit_lambda_h=args.lambda_h, gate_overrides={"seed": seed, "anneal_lr": anneal})
                train_gate(refit_config(loop, gate, args.nav, str(g), d / "ppo"), resume=True)
            for point in POINTS:
                f = d / f"eval{point.replace(':', '_').replace('=', '')}.json"
                if not f.exists():
                    _, s = run_many(split_episodes("deploy"), args.episodes, args.seed,
                                    RunSpec(f"nav:{args.nav}", f"learned:{g}{point}", SimConfig(),
                                            TakeoverConfig.parse("sustained:min=4")), None, workers=2)
                    write_text_atomic(f, json.dumps({k: s[k] for k in ("success", "interaction_rate",
                                                                      "handovers_per_episode",
                                                                      "operator_seconds_per_episode")}))
                rows.append({"seed": seed, "anneal_lr": anneal, "point": point, **json.loads(f.read_text())})
                print(json.dumps(rows[-1]), flush=True)
    doc = {"command": "python benchmarks/refit_spread.py " + " ".join(
               f"--{k.replace('_', '-')} {v}" for k, v in vars(args).items() if k != "out"),
           "episodes": args.episodes, "calibration_seed": args.seed, "rows": rows}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(Path(args.out), json.dumps(doc, indent=2) + "\n")


if __name__ == "__main__":
    main()
