"""What ``askhelp fleet-sim`` does, apart from parsing: check the fleet sizes, the control
room's operators and allocations, name the gates it compares, build the simulated
operator's times, run the fleet table or the control room, and say what it found.

The checks are the domain's (a fleet needs an episode per robot, an allocation must be one
the desk knows), so they live here, beside the simulations, and the command only parses.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from app.experiments.cached_runs import helper_suffix
from app.experiments.fleet_room import most_robots_per_operator, paired_difference, room_table, write_room
from app.experiments.fleet_sim import FleetTimes, GateRun, fleet_table, play_outlines, saturation
from app.fleets.allocation import ALLOCATIONS
from app.fleets.dealing import MAX_ROBOTS
from app.measures.metrics import OPERATOR, OperatorModel
from app.roles.takeover import TakeoverConfig
from app.sim.config import SimConfig
from policies.defaults import default_policies, nav_for_gate

SIMULATED_FLEET_MAX = 64
"""The largest fleet simulated (the console itself serves up to :data:`app.fleets.dealing.MAX_ROBOTS`)."""
SHOWN = ("gate", "robots", "success_rate", "successes_per_operator_hour", "robot_time_waiting_fraction",
         "mean_wait_s", "p95_wait_s", "operator_busy_fraction")


def counts(text: str, option: str) -> list[int]:
    """Whole numbers separated by commas (``--robots 1,2,4``), sorted, once each."""
    try:
        return sorted({int(k) for k in text.split(",") if k.strip()})
    except ValueError:
        raise ValueError(f"{option} wants whole numbers separated by commas, got {text!r}") from None


def check_room(operators: Sequence[int], allocations: Sequence[str], sizes: Sequence[int], episodes: int) -> None:
    bad = [a for a in allocations if a not in ALLOCATIONS]
    if not operators or min(operators) < 1 or bad or not allocations:
        raise ValueError(f"--operators: counts from 1; --allocation: {', '.join(ALLOCATIONS)}"
                         + (f" (not {', '.join(bad)})" if bad else ""))
    if not sizes or max(sizes) > episodes or min(sizes) < 1:
        raise ValueError(f"--robots: from 1 to --episodes ({episodes}): every robot needs an episode")


def check_fleet(sizes: Sequence[int]) -> None:
    if not sizes or not all(1 <= k <= SIMULATED_FLEET_MAX for k in sizes):
        raise ValueError(f"--robots: fleet sizes from 1 to {SIMULATED_FLEET_MAX} (the console itself serves up to "
                         f"{MAX_ROBOTS})")


def gate_runs(specs: Sequence[str], agent: str) -> list[GateRun]:
    """``default`` (the console's gate with its nav policy and takeovers) or ``GATE[@TAKEOVER]``
    each, checked by building them (a bad spec fails before any episode)."""
    from app.roles.agents import build_agent
    from app.roles.gates import build_gate

    runs = []
    for spec in specs:
        if spec == "default":
            d_agent, g, takeover = default_policies()
            shown = g if d_agent == "nav" else f"{d_agent}, {g}"  # the old default's label, so its rows reproduce
            runs.append(GateRun(g, takeover, f"default ({shown}, {takeover})", agent=d_agent))
        else:
            g, _, takeover = spec.partition("@")
            own = nav_for_gate(g)  # a shipped pair's gate drives with its own nav policy
            runs.append(GateRun(g, takeover or "per-step", f"{g} ({takeover})" if takeover else "",
                                agent=None if own == "nav" else own))
    build_agent(agent, SimConfig())
    for r in runs:
        build_agent(r.agent or agent, SimConfig()), build_gate(r.gate, SimConfig())
        TakeoverConfig.parse(r.takeover)
    return runs


def fleet_times(step_rate: float, t_switch: float | None, t_action: float | None) -> FleetTimes:
    """The simulated clock: one autonomous step every ``1 / step_rate`` s, and the operator's
    cost per handover and per action (None: the operator-time model's T_switch, T_action)."""
    return FleetTimes(1.0 / step_rate, OperatorModel(OPERATOR.t_switch_s if t_switch is None else t_switch,
                                                     OPERATOR.t_action_s if t_action is None else t_action))


def fleet_sim(robots: str, split: str, gates: Sequence[str], agent: str, episodes: int, seed: int, workers: int,
              out: Path, step_rate: float, t_switch: float | None = None, t_action: float | None = None,
              operators: str | None = None, allocation: str = "oldest", shift_h: float = 1.0,
              resamples: int = 100, helper: str = "expert") -> list[str]:
    """Run the fleet table (or, with ``operators``, the control room) and return the lines
    to print (ValueError: input that makes no simulation). ``step_rate``, ``t_switch`` and
    ``t_action``: the simulated clock (:func:`fleet_times`); ``helper``: who the simulated
    operator is (app.roles.helpers: the expert, or the explorer, who knows only the map)."""
    from app.roles.helpers import build_helper

    build_helper(helper, SimConfig())  # a malformed helper fails before any episode
    times = fleet_times(step_rate, t_switch, t_action)
    suffix = helper_suffix(helper)
    sizes = counts(robots, "--robots")
    if operators is not None:
        room = counts(operators, "--operators")
        allocs = [a.strip() for a in allocation.split(",") if a.strip()]
        check_room(room, allocs, sizes, episodes)
        return control_room(gate_runs(gates, agent), room, sizes, allocs, split, agent, episodes, seed, workers,
                            out, times, shift_h, resamples, helper)
    check_fleet(sizes)
    runs = gate_runs(gates, agent)
    rows = fleet_table(runs, sizes, split, agent, episodes, seed, workers, out, times, helper)
    lines = ["| " + " | ".join(SHOWN) + " |", "|" + "---|" * len(SHOWN)]
    lines += ["| " + " | ".join(f"{r[k]:.3f}" if isinstance(r[k], float) else str(r[k]) for k in SHOWN) + " |"
              for r in rows]
    for r in runs:
        n = saturation(rows, r.label)
        lines.append(f"{r.label}: successes per operator-hour " +
                     (f"stop growing (by 5 % or more) past {n} robot(s)" if n else "still grow at the largest fleet"))
    lines.append(f"wrote {out / f'fleet{suffix}.csv'} and {out / f'fleet{suffix}.png'}")
    return lines


def control_room(runs: Sequence[GateRun], operators: Sequence[int], robots: Sequence[int],
                 allocations: Sequence[str], split: str, agent: str, episodes: int, seed: int, workers: int,
                 out: Path, times: FleetTimes, shift_h: float, resamples: int, helper: str = "expert") -> list[str]:
    """``fleet-sim --operators``: the control-room table (app.experiments.fleet_room), and what it
    says; another ``helper`` than the expert writes ``fleet-room-HELPER.*``."""
    named = [(r.label, play_outlines(split, r.agent or agent, r.gate, r.takeover, episodes, seed, workers,
                                     out / "fleet-runs", helper)) for r in runs]
    rows, draws = room_table(named, operators, robots, allocations, shift_h * 3600, times, resamples, workers)
    stem = "fleet-room" + helper_suffix(helper)
    write_room(rows, draws, out, stem)
    lines = []
    for name, _ in named:
        for alloc in allocations:
            most = most_robots_per_operator(rows, name, alloc)
            if most["rows"]:
                served = f"up to {most['largest']} robot(s)" if most["largest"] else "none of the fleet sizes"
                lines.append(f"{name}, {alloc}: one operator serves {served} in the table with each robot waiting "
                             f"at most 25 % of its time")
        if {"cur", "oldest"} <= set(allocations) and max(operators) <= max(robots):
            cell = (max(operators), max(robots))
            d = paired_difference(draws, rows, name, (*cell, "cur"), (*cell, "oldest"), "rohe")
            lines.append(f"{name}, {cell[0]} x {cell[1]}: ROHE C.U.R. - oldest = {1000 * d.value:+.3f} x 1e-3 "
                         f"[{1000 * d.lo:+.3f}, {1000 * d.hi:+.3f}]")
    lines.append(f"wrote {out / f'{stem}.csv'}, {out / f'{stem}.md'} and {out / f'{stem}.png'}")
    return lines
