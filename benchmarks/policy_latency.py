"""Navigation-policy inference cost: per-step latency at batch 1 (the console's case,
one thread) and batched throughput (rollouts, training data collection).

Writes ``benchmarks/results/policy_latency.json``.
Run: ``taskset -c 1 python benchmarks/policy_latency.py [--checkpoint PATH] [--quick]``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from pathlib import Path

import torch

from policies.nav.checkpoint import DEFAULT_CHECKPOINT, load_checkpoint
from policies.nav.network import NavNetConfig, NavPolicy

RESULTS = Path(__file__).resolve().parent / "results" / "policy_latency.json"


def time_steps(policy: NavPolicy, batch: int, n: int, warmup: int = 10) -> list[float]:
    size = policy.cfg.image_size
    rgb = torch.randint(0, 255, (batch, size, size, 3), dtype=torch.uint8)
    pg = torch.rand(batch, 2)
    prev = torch.zeros(batch, dtype=torch.long)
    hidden = policy.initial_hidden(batch)
    out = []
    with torch.inference_mode():
        for k in range(warmup + n):
            t0 = time.perf_counter()
            o = policy.step(rgb, pg, prev, hidden)
            hidden = o.hidden
            o.probs.numpy()  # include reading the distribution out, as the agent does
            if k >= warmup:
                out.append(time.perf_counter() - t0)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkpoint", type=Path, default=DEFAULT_CHECKPOINT)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", type=Path, default=RESULTS)
    args = ap.parse_args()
    policy = load_checkpoint(args.checkpoint) if args.checkpoint.exists() else NavPolicy(NavNetConfig()).eval()
    n = 30 if args.quick else 300
    torch.set_num_threads(1)
    b1 = time_steps(policy, 1, n)
    results = {
        "command": "python benchmarks/policy_latency.py" + (" --quick" if args.quick else ""),
        "checkpoint": args.checkpoint.name if args.checkpoint.exists() else None,
        "machine": {"python": platform.python_version(), "torch": torch.__version__, "cpu_count": os.cpu_count(),
                    "affinity": len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else None},
        "batch1_one_thread_ms": {"median": round(statistics.median(b1) * 1000, 3),
                                 "p95": round(sorted(b1)[int(0.95 * len(b1)) - 1] * 1000, 3), "n": len(b1)},
        "batched_one_thread_steps_per_s": {},
    }
    for batch in (8, 32):
        ts = time_steps(policy, batch, max(5, n // 10))
        results["batched_one_thread_steps_per_s"][str(batch)] = round(batch / statistics.median(ts), 1)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(results, indent=2) + "\n")
    print(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
