"""Plug in your own gate: a help gate of your own, run through ``askhelp run`` beside a random
gate that asks as often, on the same episodes.

A gate is any object with a ``name``, ``reset(episode, seed)`` (called at each episode's start)
and ``ask(observation, proposal, ctx) -> bool`` (called at every step: should the helper act
now?); see ``app/roles/protocols.py: HelpGate``. It sees what the robot senses (the observation: the
RGB frame and the GPS+compass goal vector), what the agent proposes (``proposal.action``, and its
action distribution and features where the agent has them) and the loop's record of the robot's
sensed recent progress (``ctx.recent``).

Gates are built by name from a spec ``NAME[:ARG]`` (``app/tools/registry.py``). This script registers
its gate in-process, so it runs with ``--workers 1``. To offer a gate to every ``askhelp``
command, from the shell and in worker processes, declare its factory in your package's
``pyproject.toml`` and install the package:

    [project.entry-points."askhelp.gates"]
    bumps = "my_package.gates:build_bump_gate"     # then: askhelp run --gate bumps:2 ...

The factory is called as ``factory(arg, config)``: ``arg`` is the text after the first ``:``
(None without one), ``config`` the run's ``SimConfig``.

    python examples/custom_gate.py --split val --episodes 20 --out runs/custom-gate
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from app.cli import app
from app.roles.gates import GATES
from app.roles.protocols import Observation, Proposal, StepContext
from app.scenarios.loader import Episode
from app.sim.config import SimConfig


class BumpGate:
    """Asks for help once the robot has bumped into something ``bumps`` times within its
    last ``window`` steps: a robot pressing against a wall is one that needs a hand. Bumps
    are sensed (a forward step that brings the goal nearer by less than it should), not read
    from the simulator, so the same gate could run on a real robot."""

    def __init__(self, bumps: int = 2, window: int = 10) -> None:
        if bumps < 1:
            raise ValueError(f"the bump gate asks after at least 1 bump, got {bumps}")
        self.bumps, self.window = bumps, window
        self.name = f"bumps:{bumps}"

    def reset(self, episode: Episode, seed: int) -> None:
        pass  # nothing carried between episodes; the loop resets ctx.recent itself

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        return ctx.recent is not None and ctx.recent.recent_bumps(self.window) >= self.bumps


def build_bump_gate(arg: str | None, config: SimConfig) -> BumpGate:
    """The factory a registry calls for ``bumps`` or ``bumps:K``."""
    return BumpGate(int(arg) if arg else 2)


def askhelp_run(args: list[str]) -> dict:
    """``askhelp run ARGS`` in this process (so it sees the gate registered here); its summary."""
    app(["run", *args], standalone_mode=False)
    out = Path(args[args.index("--out") + 1])
    return json.loads((out / "summary.json").read_text())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    where = ap.add_mutually_exclusive_group()
    where.add_argument("--split", default=None, help="a bundled split (default: val)")
    where.add_argument("--scenario", default=None, help="a scenario file or folder instead")
    ap.add_argument("--agent", default="nav", help="who drives: nav (the shipped policy), expert, random")
    ap.add_argument("--bumps", type=int, default=2)
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", type=Path, default=Path("runs/custom-gate"))
    args = ap.parse_args()

    GATES.register("bumps", build_bump_gate)
    where = ["--scenario", args.scenario] if args.scenario else ["--split", args.split or "val"]
    common = [*where, "--agent", args.agent, "--episodes", str(args.episodes), "--seed", str(args.seed)]
    mine = askhelp_run([*common, "--gate", f"bumps:{args.bumps}", "--out", str(args.out / "bumps")])
    # The control: random help at the rate the bump gate asked, over the same episodes and seeds.
    rate = round(mine["interaction_rate_pooled"], 3)
    control = askhelp_run([*common, "--gate", f"random:{rate}", "--out", str(args.out / "random")])
    for label, s in ((f"bumps:{args.bumps}", mine), (f"random:{rate}", control)):
        print(f"{label:>14}: success {s['success']:.3f}, SPL {s['spl']:.3f}, "
              f"interaction rate {s['interaction_rate']:.3f}, {s['help_requests_per_episode']:.1f} requests/episode")


if __name__ == "__main__":
    main()
