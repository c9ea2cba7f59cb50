"""Fleet simulation: N robots and one operator, headless, in simulated time.

How far does one person's help go when they serve several robots? The episodes are
played headless first, as ``askhelp run`` plays them (the nav policy driving, the gate
asking, the scripted expert helping), keeping who acted at every step; the same
episodes are then dealt out round-robin to N robots (:func:`app.fleets.dealing.deal`, as the
console deals them) and the fleet is simulated, event by event, with one operator:

- a robot drives at the console's autonomous rate: one step takes ``step_s`` seconds
  (0.25 s at the console's default 4 steps/s);
- a help request (a run of consecutive helper steps: one handover) costs the operator
  the operator-time model's context switch, T_switch, then T_action per helper action
  (:class:`app.measures.metrics.OperatorModel`, the figures behind ``operator_seconds``); the
  robot stands still meanwhile;
- a request that comes while the operator is busy with another robot waits in the help
  queue, standing still, and the operator serves the queue oldest first (the console's
  ``--queue oldest``), each request to its end;
- an episode's end and the next one's start take no time.

The episodes are the same whatever N (a request's helper actions do not depend on how
long it waited), so every N has the same successes, and N changes only the time they
take. Reported per N:

- ``successes_per_operator_hour``: successes over the operator's shift, the time from
  the start until the last robot has finished its share (so a robot that waits costs
  the operator's hour too);
- ``robot_time_waiting_fraction``: the robots' time standing in the queue over their
  time at work (each robot from the start to the end of its own share);
- ``mean_wait_s`` and ``p95_wait_s`` over every help request (0 for one robot: the
  operator is never busy with another);
- ``operator_busy_fraction``: the operator's time helping over the shift.

Deterministic for a seed: the episodes and their seeds come from the seed, the
simulation has no randomness, and ties are broken by robot number.
"""

from __future__ import annotations

import csv
import heapq
import json
import logging
import re
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from app.episode.records import EpisodeRecord
from app.experiments.cached_runs import helper_suffix, run_key
from app.fleets.allocation import stuck
from app.fleets.dealing import deal
from app.measures import metrics
from app.measures.intervals import SEED, Interval, percentile_interval, resample_indices
from app.roles.takeover import TakeoverConfig
from app.runner import RunSpec, iter_records
from app.scenarios.bundled import split_episodes
from app.scenarios.sampling import select_episodes
from app.sim.config import SimConfig
from app.tools.atomic import atomic_write, save_atomic, write_text_atomic

log = logging.getLogger(__name__)

FLEET_INTERVALS = ("success_rate", "successes_per_operator_hour", "operator_busy_fraction",
                   "robot_time_waiting_fraction", "mean_wait_s", "p95_wait_s")
"""The figures given a 95 % interval, from bootstrapping episodes through the simulation."""
FLEET_RESAMPLES = 1_000
"""Resamples of the episodes, each simulated again at every fleet size. The simulation is a
pure function of the outlines, so the interval covers the whole figure (queueing
included), but one simulation of 200 episodes takes about 10 ms here with a per-step gate
(a request per helped step), so the 10,000 resamples of the other tables would take 20
minutes on two cores for the three gates at four sizes. With 1,000, the ends of the
committed table's intervals moved by up to about 6 % of their width between resampling
seeds 0 and 1 (their own Monte Carlo error), well inside the intervals."""

COLUMNS = ["gate", "takeover", "robots", "episodes", "successes", "success_rate", "help_requests", "shift_h",
           "operator_busy_fraction", "successes_per_operator_hour", "robot_time_waiting_fraction", "mean_wait_s",
           "p95_wait_s"] + [f"{k}_{end}" for k in FLEET_INTERVALS for end in ("lo", "hi")]
"""``fleet.csv``: one row per gate and fleet size (units in the README), each figure of
:data:`FLEET_INTERVALS` with its 95 % interval (``_lo``, ``_hi``) after the figures."""


@dataclass(frozen=True)
class EpisodeOutline:
    """What the simulation needs of a played episode: whether it succeeded, and its steps
    as alternating runs, robot first: autonomous steps, helper actions, autonomous steps, ..."""

    episode_id: str
    success: bool
    runs: tuple[int, ...]
    requests: tuple[tuple[bool, float | None, float | None], ...] = ()
    """Each help request (a helper run, in order) as an allocation sees it when it asks:
    (constraint violation: the robot collided on the step before, or is stuck; the gate's
    certainty c_t; its P(ask)). Empty in outlines cached before requests were kept."""

    @classmethod
    def of(cls, record: EpisodeRecord) -> EpisodeOutline:
        runs, actor, requests = [0], "agent", []
        distances: list[float] = []
        previous = None
        for step in record.trajectory:
            if step.actor != actor:
                runs.append(0)
                actor = step.actor
                if actor == "human":
                    violation = bool(previous is not None and previous.collided) or stuck(distances)
                    requests.append((violation, step.certainty, step.p_ask))
            runs[-1] += 1
            distances.append(step.distance_to_goal)
            previous = step
        return cls(record.episode_id, record.success, tuple(runs), tuple(requests))

    def segments(self) -> Iterator[tuple[str, int]]:
        """("drive", steps) and ("help", actions), in order, empty runs left out."""
        for k, n in enumerate(self.runs):
            if n:
                yield ("drive" if k % 2 == 0 else "help"), n


@dataclass(frozen=True)
class FleetTimes:
    """The clock of the simulation, in seconds."""

    step_s: float = 0.25
    """One autonomous step (the console's default 4 steps/s)."""
    operator: metrics.OperatorModel = metrics.OPERATOR


@dataclass(frozen=True)
class FleetResult:
    robots: int
    episodes: int
    successes: int
    help_requests: int
    shift_s: float
    operator_busy_s: float
    robot_time_s: float
    """The robots' time at work, summed (each from the start to the end of its share)."""
    waiting_s: float
    waits: tuple[float, ...]

    def row(self) -> dict:
        waits = np.asarray(self.waits, dtype=float)
        return {"robots": self.robots, "episodes": self.episodes, "successes": self.successes,
                "success_rate": self.successes / self.episodes if self.episodes else float("nan"),
                "help_requests": self.help_requests, "shift_h": self.shift_s / 3600,
                "operator_busy_fraction": self.operator_busy_s / self.shift_s if self.shift_s else 0.0,
                "successes_per_operator_hour": self.successes / (self.shift_s / 3600) if self.shift_s else 0.0,
                "robot_time_waiting_fraction": self.waiting_s / self.robot_time_s if self.robot_time_s else 0.0,
                "mean_wait_s": float(waits.mean()) if len(waits) else 0.0,
                "p95_wait_s": float(np.percentile(waits, 95)) if len(waits) else 0.0}


def simulate(outlines: Sequence[EpisodeOutline], robots: int, times: FleetTimes = FleetTimes()) -> FleetResult:
    """The fleet of ``robots`` robots, the outlines dealt out round-robin, and one
    operator serving the help queue oldest first."""
    shares = deal(list(outlines), robots)
    plans = [[seg for ep in share for seg in ep.segments()] for share in shares]
    position = [0] * robots
    clock = [0.0] * robots
    finished = [0.0] * robots
    queue: list[tuple[float, int, int]] = []  # (asked at, robot, helper actions)

    def drive_on(r: int) -> None:
        """Robot ``r`` drives until its next request (queued) or the end of its share."""
        plan = plans[r]
        while position[r] < len(plan):
            kind, n = plan[position[r]]
            position[r] += 1
            if kind == "help":
                heapq.heappush(queue, (clock[r], r, n))
                return
            clock[r] += n * times.step_s
        finished[r] = clock[r]

    for r in range(robots):
        drive_on(r)
    free, busy, waits = 0.0, 0.0, []
    while queue:
        asked, r, actions = heapq.heappop(queue)  # the oldest request (ties: the lower robot number)
        start = max(free, asked)
        served = times.operator.t_switch_s + actions * times.operator.t_action_s
        waits.append(start - asked)
        free = start + served
        busy += served
        clock[r] = free
        drive_on(r)
    return FleetResult(robots, len(outlines), sum(o.success for o in outlines), len(waits), max(finished), busy,
                       sum(finished), sum(waits), tuple(waits))


# -- the episodes, played once per gate ------------------------------------------------------

def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", text).strip("-")


OUTLINE_FORMAT = 2
"""2 keeps each request's reading for the allocations (EpisodeOutline.requests): a cache
of format 1 lacks it and is played again."""


def play_outlines(split: str, agent: str, gate: str, takeover: str, episodes: int, seed: int, workers: int,
                  cache: Path | None = None, helper: str = "expert") -> list[EpisodeOutline]:
    """The episodes of ``split`` (``episodes`` drawn with ``seed``) played headless with
    ``helper`` helping (the scripted expert, or the explorer: app.roles.helpers), as outlines; cached in ``cache/<spec>.json`` when given, so a
    second table (another list of fleet sizes) reuses them. The file is named by the specs
    and keyed as every cached run is (:func:`app.experiments.cached_runs.run_key`: the SHA-1
    of every file the policies read), so new weights shipped under an old name play again."""
    spec = {"split": split, "agent": agent, "gate": gate, "takeover": takeover, "episodes": episodes, "seed": seed}
    name = _slug('-'.join(str(v) for v in spec.values())) + helper_suffix(helper)
    path = cache / f"{name}.json" if cache is not None else None
    key = {**run_key(agent, gate, takeover, split, episodes, seed, helper=helper), "outline": OUTLINE_FORMAT}
    if path is not None and path.exists():
        data = json.loads(path.read_text())
        if data.get("spec") == key:
            return [EpisodeOutline(o["episode_id"], o["success"], tuple(o["runs"]),
                                   tuple(tuple(q) for q in o.get("requests", ()))) for o in data["outlines"]]
    plan = select_episodes(split_episodes(split), episodes, seed)
    run = RunSpec(agent, gate, SimConfig(), TakeoverConfig.parse(takeover), keep_trajectory=True, helper=helper)
    outlines = [EpisodeOutline.of(rec) for rec in iter_records(plan, run, workers)]
    if path is not None:
        write_text_atomic(path, json.dumps({"spec": key, "outlines": [asdict(o) for o in outlines]}) + "\n")
    return outlines


@dataclass(frozen=True)
class GateRun:
    """A gate as the fleet simulation runs it: its spec, its takeover rules and its name in the table."""

    gate: str
    takeover: str = "per-step"
    name: str = ""
    agent: str | None = None
    """Who drives with this gate, when not the table's agent (a learned gate's own nav policy)."""

    @property
    def label(self) -> str:
        return self.name or self.gate


def fleet_table(gates: Sequence[GateRun], robots: Sequence[int], split: str, agent: str, episodes: int, seed: int,
                workers: int, out: Path, times: FleetTimes = FleetTimes(), helper: str = "expert") -> list[dict]:
    """Every gate at every fleet size: ``out/fleet.csv``, ``out/fleet.md`` (with each figure's
    95 % interval from bootstrapping episodes through the simulation, :func:`resampled_rows`)
    and ``out/fleet.png``; returns the rows. Another ``helper`` than the expert plays its own
    episodes and writes ``fleet-HELPER.*`` (:func:`app.experiments.cached_runs.helper_suffix`)."""
    rows, resampled = [], {}
    for g in gates:
        outlines = play_outlines(split, g.agent or agent, g.gate, g.takeover, episodes, seed, workers, out / "fleet-runs",
                                 helper)
        stats = resampled_rows(outlines, robots, times)
        for n in robots:
            res = simulate(outlines, n, times)
            rows.append({"gate": g.label, "takeover": g.takeover, **res.row()})
            for k in FLEET_INTERVALS:
                rows[-1][f"{k}_lo"], rows[-1][f"{k}_hi"] = percentile_interval(stats[n][k])
            resampled[(g.label, n)] = stats[n]
            log.info("%s, %d robot(s): %.1f successes per operator-hour, waiting %.0f %% of robot time", g.label, n,
                     rows[-1]["successes_per_operator_hour"], 100 * rows[-1]["robot_time_waiting_fraction"])
    out.mkdir(parents=True, exist_ok=True)
    stem = "fleet" + helper_suffix(helper)
    with atomic_write(out / f"{stem}.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: round(v, 6) if isinstance(v, float) else v for k, v in r.items()})
    write_text_atomic(out / f"{stem}.md", fleet_markdown(rows, resampled))
    plot_fleet(rows, out / f"{stem}.png")
    return rows


def resampled_rows(outlines: Sequence[EpisodeOutline], robots: Sequence[int], times: FleetTimes = FleetTimes(),
                   resamples: int = FLEET_RESAMPLES, seed: int = SEED) -> dict[int, dict[str, np.ndarray]]:
    """Every figure of :data:`FLEET_INTERVALS` on each resample of the episodes, per fleet
    size: the episodes are drawn with replacement (``app.measures.intervals.resample_indices``: the
    same draws for every gate over as many episodes, so gates are compared on the same
    resampled episodes), dealt out in the order drawn, and the fleet simulated again."""
    idx = resample_indices(len(outlines), resamples, seed)
    out = {n: {k: np.empty(resamples) for k in FLEET_INTERVALS} for n in robots}
    for b, row in enumerate(idx):
        drawn = [outlines[i] for i in row]
        for n in robots:
            figs = simulate(drawn, n, times).row()
            for k in FLEET_INTERVALS:
                out[n][k][b] = figs[k]
    return out


def fleet_markdown(rows: Sequence[dict], resampled: Mapping[tuple[str, int], Mapping[str, np.ndarray]]) -> str:
    """The fleet table with each figure's 95 % interval, and every gate's successes per
    operator-hour against the first gate's at the same fleet size: their ratio, paired
    (both simulated on the same resampled episodes)."""
    def iv(r: dict, k: str, digits: int, scale: float = 1.0) -> str:
        return Interval(r[k] * scale, r[f"{k}_lo"] * scale, r[f"{k}_hi"] * scale).text(digits, digits if digits < 2
                                                                                     else None)

    lines = ["| gate | robots | success | successes per operator-hour | operator busy (%) | robot time waiting (%) | "
             "mean wait (s) | p95 wait (s) |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['gate']} | {r['robots']} | {iv(r, 'success_rate', 3)} | "
                     f"{iv(r, 'successes_per_operator_hour', 1)} | {iv(r, 'operator_busy_fraction', 0, 100)} | "
                     f"{iv(r, 'robot_time_waiting_fraction', 0, 100)} | {iv(r, 'mean_wait_s', 1)} | "
                     f"{iv(r, 'p95_wait_s', 1)} |")
    gates = list(dict.fromkeys(r["gate"] for r in rows))
    if len(gates) > 1:
        first = gates[0]
        lines += ["", f"Successes per operator-hour against {first}, at the same fleet size (ratio, paired: both "
                      f"gates simulated on the same resampled episodes):", "",
                  "| gate | robots | ratio |", "|---|---|---|"]
        by = {(r["gate"], r["robots"]): r for r in rows}
        for g in gates[1:]:
            for n in sorted({r["robots"] for r in rows if r["gate"] == g}):
                if (first, n) not in by:
                    continue
                a, b = resampled[(g, n)]["successes_per_operator_hour"], resampled[(first, n)]["successes_per_operator_hour"]
                with np.errstate(divide="ignore", invalid="ignore"):
                    ratios = a / b
                value = by[(g, n)]["successes_per_operator_hour"] / by[(first, n)]["successes_per_operator_hour"] \
                    if by[(first, n)]["successes_per_operator_hour"] else float("nan")
                ratios = ratios[~np.isnan(ratios)]
                bounds = percentile_interval(ratios) if len(ratios) else (None, None)
                lines.append(f"| {g} | {n} | {Interval(value, *bounds).text(2, 2)} |")
    lines += ["", f"Intervals: 95 % percentile bootstrap over episodes ({FLEET_RESAMPLES:,} resamples, seed {SEED}; "
                  f"`app/measures/intervals.py`), each resample's episodes dealt out and the fleet simulated again."]
    return "\n".join(lines) + "\n"


def saturation(rows: Sequence[dict], gate: str, gain: float = 0.05) -> int | None:
    """The smallest fleet size past which successes per operator-hour grow by less than
    ``gain`` (5 %) with the next size: where the operator's hour stops stretching."""
    ours = sorted((r for r in rows if r["gate"] == gate), key=lambda r: r["robots"])
    for a, b in zip(ours, ours[1:]):
        if b["successes_per_operator_hour"] < a["successes_per_operator_hour"] * (1 + gain):
            return a["robots"]
    return None


def plot_fleet(rows: Sequence[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for gate in dict.fromkeys(r["gate"] for r in rows):
        ours = sorted((r for r in rows if r["gate"] == gate), key=lambda r: r["robots"])
        n = [r["robots"] for r in ours]
        ax1.plot(n, [r["successes_per_operator_hour"] for r in ours], marker="o", label=gate)
        ax2.plot(n, [100 * r["robot_time_waiting_fraction"] for r in ours], marker="o", label=gate)
    for ax, title in ((ax1, "successes per operator-hour"), (ax2, "robot time spent waiting (%)")):
        ax.set_xscale("log", base=2)
        ax.set_xticks(sorted({r["robots"] for r in rows}), [str(k) for k in sorted({r["robots"] for r in rows})])
        ax.set_xlabel("robots per operator")
        ax.set_title(title)
        ax.grid(alpha=0.3)
    ax1.legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    save_atomic(path, lambda f: fig.savefig(f, format="png", dpi=110))
    plt.close(fig)
