"""A control room in simulated time: M operators, N robots, an allocation, one shift.

Fleet-DAgger's interactive-fleet-learning benchmark asks what a room of people gets out
of a fleet: robots work for a fixed time, ask for help when their gate says so, and the
humans are allocated to the asking robots. This module plays that game with askhelp's
episodes, exactly:

- The episodes are played once per gate, headless, as ``askhelp run`` plays them (the
  scripted expert helping), on the local pool or Ray: :func:`app.experiments.fleet_sim.play_outlines`.
  Each is kept as its **outline**: its runs of autonomous steps and helper actions, and for
  each help request what an allocation reads (a collision or being stuck, the gate's
  certainty, its P(ask)).
- The episodes are dealt out round-robin to N robots (as :func:`app.fleets.dealing.deal` deals the
  console's); each robot plays its share over and over until the shift ends.
- A robot drives at the console's rate (``step_s`` per step). When it asks, a free
  operator takes it at once; otherwise it **waits, standing still** (the console's
  rule), in the help queue, and the next operator to come free takes the robot the
  allocation (:mod:`app.fleets.allocation`: oldest, uncertain or C.U.R.) puts first. A robot
  that waits stands still, so its episode goes on exactly as it was played: only its
  clock moves. (A robot that kept driving on its own while it waited would play another
  episode than the one recorded; that choice is not modelled here.)
- An operator taking a robot pays the operator-time model's T_switch, then T_action per
  helper action (:class:`app.measures.metrics.OperatorModel`), and stays on the robot at least
  ``min_int_steps`` helper actions' time (Fleet-DAgger's ``min_int_time``): a request the
  robot makes meanwhile is theirs at once, with no switch.
- Only what happens before the shift's end counts: successes of episodes that ended in
  it, help given in it, waits as far as they reached into it.

Reported per gate, allocation, operators and robots (:data:`COLUMNS`), each with a 95 %
interval from bootstrapping episodes through the whole simulation (:func:`resampled`):

- ``successes_per_operator_hour``: successes / (M x shift hours);
- ``rohe``: **return on human effort**, as Fleet-DAgger defines it (Hoque et al.,
  "Fleet-DAgger: Interactive Robot Fleet Learning with Scalable Human Supervision", CoRL
  2022, Section 3): ROHE = (M / N) x sum_t sum_i r_t^i / (1 + sum_t sum_i ||alpha_t^i||),
  the fleet's reward over the shift scaled by humans per robot, over one plus the human
  effort. Here the reward r is 1 per successful episode (PointNav's success) and the
  effort counts the robot steps (of ``step_s``) during which an operator was assigned to
  a robot (their T_switch, their actions and the rest of their minimum time on it);
- ``operator_utilisation``: the operators' assigned time over M x shift;
- ``robot_idle_fraction``: the robots' time waiting for a free operator over N x shift;
- ``handovers_per_hour``: requests taken by an operator, per shift hour (the room's);
- ``switches_per_hour``: an operator moving to another robot than the one they left;
- ``p95_wait_s``: the 95th percentile of the waits of the requests taken.

Deterministic for a seed: the simulation has no randomness, ties go to the lower robot
and operator number, and the resamples are drawn with :mod:`app.measures.intervals`' seed.
"""

from __future__ import annotations

import csv
import heapq
import logging
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from app.experiments.fleet_sim import EpisodeOutline, FleetTimes
from app.fleets.allocation import ALLOCATIONS, MIN_INT_STEPS, Asking, check_allocation
from app.measures.intervals import SEED, Interval, percentile_interval, resample_indices
from app.tools.atomic import atomic_write, save_atomic, write_text_atomic

log = logging.getLogger(__name__)

ROOM_FIGURES = ("success_rate", "successes_per_operator_hour", "rohe", "operator_utilisation",
                "robot_idle_fraction", "handovers_per_hour", "switches_per_hour", "p95_wait_s")
"""The figures given a 95 % interval."""
ROOM_RESAMPLES = 100
"""Resamples of the episodes, each simulated again in every cell of the grid. A cell of
100 robots is up to 0.5 s of simulation here, so the 10,000 resamples of the other
tables would take days for a grid of gates, allocations and room sizes; with 100, an
interval's ends carry their own Monte Carlo error (a 2.5th percentile read from 100
draws moves by a sizeable part of the interval's width between resampling seeds), which
the table says beside it."""
COLUMNS = ["gate", "allocation", "operators", "robots", "shift_h", "episodes_finished", "successes",
           *ROOM_FIGURES, *[f"{k}_{end}" for k in ROOM_FIGURES for end in ("lo", "hi")]]


@dataclass(frozen=True)
class RoomResult:
    operators: int
    robots: int
    shift_s: float
    episodes_finished: int
    successes: int
    effort_steps: float
    assigned_s: float
    idle_s: float
    handovers: int
    switches: int
    waits: tuple[float, ...]

    def row(self) -> dict:
        h = self.shift_s / 3600
        waits = np.asarray(self.waits, dtype=float)
        return {"operators": self.operators, "robots": self.robots, "shift_h": h,
                "episodes_finished": self.episodes_finished, "successes": self.successes,
                "success_rate": self.successes / self.episodes_finished if self.episodes_finished else float("nan"),
                "successes_per_operator_hour": self.successes / (self.operators * h),
                "rohe": rohe(self.successes, self.effort_steps, self.operators, self.robots),
                "operator_utilisation": self.assigned_s / (self.operators * self.shift_s),
                "robot_idle_fraction": self.idle_s / (self.robots * self.shift_s),
                "handovers_per_hour": self.handovers / h, "switches_per_hour": self.switches / h,
                "p95_wait_s": float(np.percentile(waits, 95)) if len(waits) else 0.0}


def rohe(reward: float, effort_steps: float, operators: int, robots: int) -> float:
    """Fleet-DAgger's return on human effort: (M / N) x reward / (1 + effort)."""
    return (operators / robots) * reward / (1.0 + effort_steps)


class _Robot:
    __slots__ = ("share", "episode", "segment", "segments", "asking_since", "request", "requests")

    def __init__(self, share: Sequence[EpisodeOutline]) -> None:
        self.share = share
        self.episode = -1
        self.segments: list[tuple[str, int]] = []
        self.requests: list[tuple[bool, float | None, float | None]] = []
        self.segment = 0
        self.request = 0
        self.asking_since = 0.0


def simulate_room(outlines: Sequence[EpisodeOutline], robots: int, operators: int, allocation: str = "oldest",
                  shift_s: float = 3600.0, times: FleetTimes = FleetTimes(),
                  min_int_steps: int = MIN_INT_STEPS) -> RoomResult:
    """One shift of ``operators`` operators over ``robots`` robots (see the module)."""
    key = ALLOCATIONS[check_allocation(allocation)]
    if operators < 1 or robots < 1:
        raise ValueError("a room needs at least one operator and one robot")
    if robots > len(outlines):
        raise ValueError(f"{robots} robots need at least {robots} episodes; there are {len(outlines)}")
    shares = [list(outlines[k::robots]) for k in range(robots)]  # app.fleets.dealing.deal's rule, past the console's cap
    shift = _Shift([_Robot(share) for share in shares], operators, key, shift_s, times, min_int_steps)
    shift.play()
    return shift.result()


_ASK, _DONE, _FREE = 0, 1, 2
"""The kinds of event: a robot asks, a robot's request is served, an operator's minimum time on a robot is over."""


class _Shift:
    """One shift in progress: the events still to come, the robots, the operators, and the
    tallies :class:`RoomResult` reports. An event is (time, kind, robot or operator, order):
    the order it was pushed in breaks ties, so the same outlines always play the same shift."""

    def __init__(self, fleet: list[_Robot], operators: int, key: Callable[[Asking], Any], shift_s: float,
                 times: FleetTimes, min_int_steps: int) -> None:
        self.fleet, self.operators, self.key, self.shift_s = fleet, operators, key, shift_s
        self.t_switch, self.t_action, self.step_s = times.operator.t_switch_s, times.operator.t_action_s, times.step_s
        self.min_int_steps = min_int_steps
        self.events: list[tuple[float, int, int, int]] = []
        self.seq = 0
        self.succ = self.finished = self.handovers = self.switches = 0
        self.effort_s = 0.0
        self.waits: list[float] = []  # of the requests an operator took (those still waiting at the end: idle time only)
        self.waiting: dict[int, Asking] = {}
        self.op_free = [True] * operators
        self.op_robot = [-1] * operators  # the robot each operator is on (or was last on)
        self.op_hold = [0.0] * operators  # until when an operator stays on it (its minimum time)
        self.op_started = [0.0] * operators
        self.serving: dict[int, tuple[int, int]] = {}  # robot -> (operator, helper actions of the open request)
        self.holder: dict[int, int] = {}  # robot -> the operator on it (until they are free)

    def play(self) -> None:
        for r in range(len(self.fleet)):
            self.drive_on(r, 0.0)
        while self.events:
            t, kind, who, _ = heapq.heappop(self.events)
            if t >= self.shift_s:
                break
            if kind == _ASK:
                self.ask(who, t)
            elif kind == _DONE:
                self.served(who, t)
            elif not self.op_free[who] and self.op_robot[who] not in self.serving:  # _FREE, with no request open
                self.release(who, t)
                self.dispatch(t)

    def result(self) -> RoomResult:
        """The shift's figures, with the time still running at its end: operators on a robot, robots waiting."""
        shift_s = self.shift_s
        for k in range(self.operators):
            if not self.op_free[k]:
                self.effort_s += shift_s - min(self.op_started[k], shift_s)
        idle_s = float(sum(self.waits)) + sum(shift_s - a.since for a in self.waiting.values())
        return RoomResult(self.operators, len(self.fleet), shift_s, self.finished, self.succ,
                          self.effort_s / self.step_s, self.effort_s, idle_s, self.handovers, self.switches,
                          tuple(self.waits))

    def push(self, t: float, kind: int, who: int) -> None:
        heapq.heappush(self.events, (t, kind, who, self.seq))
        self.seq += 1

    def drive_on(self, r: int, t: float) -> None:
        """Robot ``r`` drives from ``t`` until its next request (an ASK event) or the shift's end."""
        rb = self.fleet[r]
        while t < self.shift_s:
            if rb.segment >= len(rb.segments):
                if rb.episode >= 0:
                    self.finished += 1
                    self.succ += rb.share[rb.episode % len(rb.share)].success
                rb.episode += 1
                ep = rb.share[rb.episode % len(rb.share)]
                rb.segments, rb.requests = list(ep.segments()), list(ep.requests)
                rb.segment = rb.request = 0
                continue
            kind, n = rb.segments[rb.segment]
            if kind == "help":
                self.push(t, _ASK, r)
                return
            rb.segment += 1
            t += n * self.step_s

    def ask(self, r: int, t: float) -> None:
        """Robot ``r`` asks at ``t``: its operator takes it at once if still on it, else it waits."""
        rb = self.fleet[r]
        held = self.holder.get(r)
        if held is not None and r not in self.serving and self.op_hold[held] > t:  # no switch
            _, n = rb.segments[rb.segment]
            self.serving[r] = (held, n)
            self.handovers += 1
            self.waits.append(0.0)
            self.push(t + n * self.t_action, _DONE, r)
            return
        req = rb.requests[rb.request] if rb.request < len(rb.requests) else (False, None, None)
        self.waiting[r] = Asking(r, t, req[1], req[2], req[0])
        self.dispatch(t)

    def served(self, r: int, t: float) -> None:
        """Robot ``r``'s request is served at ``t``: it drives on, and its operator is free
        once their minimum time on it is over."""
        op, _ = self.serving.pop(r)
        rb = self.fleet[r]
        rb.segment += 1
        rb.request += 1
        self.drive_on(r, t)
        if self.op_hold[op] > t:
            self.push(self.op_hold[op], _FREE, op)
        else:
            self.release(op, t)
            self.dispatch(t)

    def begin(self, op: int, r: int, t: float) -> None:
        """Operator ``op`` takes robot ``r`` at ``t`` (its open request)."""
        rb = self.fleet[r]
        _, n = rb.segments[rb.segment]
        self.handovers += 1
        op_robot, holder = self.op_robot, self.holder
        if op_robot[op] != r and op_robot[op] != -1:
            self.switches += 1
        if op_robot[op] in holder and holder[op_robot[op]] == op:
            del holder[op_robot[op]]
        self.op_free[op], op_robot[op], self.op_started[op] = False, r, t
        holder[r] = op
        self.op_hold[op] = t + self.t_switch + self.min_int_steps * self.t_action
        self.serving[r] = (op, n)
        self.push(t + self.t_switch + n * self.t_action, _DONE, r)

    def dispatch(self, t: float) -> None:
        """Free operators take the waiting robots, the allocation's first first."""
        waiting = self.waiting
        while waiting:
            free = [k for k in range(self.operators) if self.op_free[k]]
            if not free:
                return
            first = min(waiting.values(), key=self.key)
            r = first.robot
            del waiting[r]
            self.waits.append(t - first.since)
            self.begin(free[0], r, t)

    def release(self, op: int, t: float) -> None:
        """The operator's time on their robot is over at ``t``: they are free."""
        self.effort_s += min(t, self.shift_s) - min(self.op_started[op], self.shift_s)
        self.op_free[op] = True
        if self.holder.get(self.op_robot[op]) == op:
            del self.holder[self.op_robot[op]]


def _simulate_draws(outlines: Sequence[EpisodeOutline], rows: np.ndarray, cells: Sequence[tuple[int, int, str]],
                    shift_s: float, times: FleetTimes) -> list[dict[tuple[int, int, str], dict[str, float]]]:
    """The figures of every cell on each of ``rows`` (resampled episode indices)."""
    out = []
    for row in rows:
        drawn = [outlines[i] for i in row]
        out.append({(m, n, a): simulate_room(drawn, n, m, a, shift_s, times).row() for m, n, a in cells})
    return out


def resampled(outlines: Sequence[EpisodeOutline], cells: Sequence[tuple[int, int, str]], shift_s: float,
              times: FleetTimes, resamples: int = ROOM_RESAMPLES, seed: int = SEED,
              workers: int = 1) -> dict[tuple[int, int, str], dict[str, np.ndarray]]:
    """Every figure of :data:`ROOM_FIGURES` on each resample of the episodes, per cell
    (operators, robots, allocation): the episodes drawn with replacement
    (``app.measures.intervals.resample_indices``: the same draws for every gate and allocation, so
    comparisons are paired), dealt out in the order drawn, and the room simulated again.
    ``workers`` processes share the resamples; each resample's draw is fixed beforehand, so
    the result does not depend on how many."""
    idx = resample_indices(len(outlines), resamples, seed)
    if workers > 1 and resamples > 1:
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor

        parts = np.array_split(idx, min(workers, resamples))
        with ProcessPoolExecutor(len(parts), mp_context=mp.get_context("spawn")) as pool:
            figures = [f for part in pool.map(_simulate_draws, [outlines] * len(parts), parts,
                                              [cells] * len(parts), [shift_s] * len(parts), [times] * len(parts))
                       for f in part]
    else:
        figures = _simulate_draws(outlines, idx, cells, shift_s, times)
    return {c: {k: np.array([f[c][k] for f in figures], dtype=float) for k in ROOM_FIGURES} for c in cells}


def room_table(named: Sequence[tuple[str, Sequence[EpisodeOutline]]], operators: Sequence[int],
               robots: Sequence[int], allocations: Sequence[str], shift_s: float, times: FleetTimes,
               resamples: int = ROOM_RESAMPLES, workers: int = 1) -> tuple[list[dict], dict]:
    """Every gate (its name and outlines) in every cell; the rows (:data:`COLUMNS`) and the
    resampled figures (for paired comparisons)."""
    rows, draws = [], {}
    cells = [(m, n, a) for m in operators for n in robots for a in allocations if m <= n]
    for name, outlines in named:
        boot = resampled(outlines, cells, shift_s, times, resamples, workers=workers)
        for m, n, a in cells:
            row = {"gate": name, "allocation": a, **simulate_room(outlines, n, m, a, shift_s, times).row()}
            for k in ROOM_FIGURES:
                vals = boot[(m, n, a)][k]
                vals = vals[~np.isnan(vals)]
                row[f"{k}_lo"], row[f"{k}_hi"] = percentile_interval(vals) if len(vals) else (None, None)
            rows.append(row)
            draws[(name, m, n, a)] = boot[(m, n, a)]
        log.info("%s: %d cells simulated", name, len(cells))
    return rows, draws


def paired_difference(draws: dict, rows: Sequence[dict], gate: str, cell_a: tuple[int, int, str],
                      cell_b: tuple[int, int, str], figure: str) -> Interval:
    """figure(a) - figure(b) for one gate, with the interval of the difference over the
    same resampled episodes."""
    by = {(r["gate"], r["operators"], r["robots"], r["allocation"]): r for r in rows}
    a, b = by[(gate, *cell_a)][figure], by[(gate, *cell_b)][figure]
    diff = draws[(gate, *cell_a)][figure] - draws[(gate, *cell_b)][figure]
    lo, hi = percentile_interval(diff[~np.isnan(diff)])
    return Interval(a - b, lo, hi)


def most_robots_per_operator(rows: Sequence[dict], gate: str, allocation: str, idle_at_most: float = 0.25) -> dict:
    """With one operator: the largest fleet in the table whose robots wait at most
    ``idle_at_most`` of their time (its point estimate, and whether its interval's upper
    end stays below too), and the next size up."""
    ours = sorted((r for r in rows if r["gate"] == gate and r["allocation"] == allocation and r["operators"] == 1),
                  key=lambda r: r["robots"])
    ok = [r for r in ours if r["robot_idle_fraction"] <= idle_at_most]
    sure = [r for r in ours if r["robot_idle_fraction_hi"] is not None and r["robot_idle_fraction_hi"] <= idle_at_most]
    return {"largest": ok[-1]["robots"] if ok else None, "largest_even_at_the_upper_end": sure[-1]["robots"] if sure
            else None, "rows": ours}


def write_room(rows: Sequence[dict], draws: dict, out_dir, stem: str = "fleet-room") -> None:
    out_dir.mkdir(parents=True, exist_ok=True)
    with atomic_write(out_dir / f"{stem}.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: round(v, 6) if isinstance(v, float) else v for k, v in r.items()})
    write_text_atomic(out_dir / f"{stem}.md", room_markdown(rows, draws))
    plot_room(rows, out_dir / f"{stem}.png")


def room_markdown(rows: Sequence[dict], draws: dict) -> str:
    resamples = len(next(iter(draws.values()))["rohe"]) if draws else 0
    def iv(r: dict, k: str, digits: int, scale: float = 1.0) -> str:
        lo, hi = r[f"{k}_lo"], r[f"{k}_hi"]
        return Interval(r[k] * scale, None if lo is None else lo * scale, None if hi is None else hi * scale).text(
            digits, digits)

    lines = ["| gate | allocation | operators | robots | successes per operator-hour | ROHE (x1000) | operator "
             "utilisation (%) | robot idle (%) | handovers per hour | switches per hour | p95 wait (s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['gate']} | {r['allocation']} | {r['operators']} | {r['robots']} | "
                     f"{iv(r, 'successes_per_operator_hour', 1)} | {iv(r, 'rohe', 2, 1000)} | "
                     f"{iv(r, 'operator_utilisation', 0, 100)} | {iv(r, 'robot_idle_fraction', 0, 100)} | "
                     f"{iv(r, 'handovers_per_hour', 0)} | {iv(r, 'switches_per_hour', 0)} | "
                     f"{iv(r, 'p95_wait_s', 1)} |")
    allocs = list(dict.fromkeys(r["allocation"] for r in rows))
    if "cur" in allocs and "oldest" in allocs:
        lines += ["", "C.U.R. against oldest-first, paired (the same resampled episodes): ROHE x1000 and successes "
                      "per operator-hour, C.U.R. minus oldest:", "",
                  "| gate | operators | robots | ROHE x1000, C.U.R. − oldest | successes per operator-hour, C.U.R. − "
                  "oldest |", "|---|---|---|---|---|"]
        for r in rows:
            if r["allocation"] != "cur":
                continue
            cell = (r["operators"], r["robots"])
            d1 = paired_difference(draws, rows, r["gate"], (*cell, "cur"), (*cell, "oldest"), "rohe")
            d2 = paired_difference(draws, rows, r["gate"], (*cell, "cur"), (*cell, "oldest"),
                                   "successes_per_operator_hour")
            lines.append(f"| {r['gate']} | {cell[0]} | {cell[1]} | {_scaled(d1, 1000).text(2, 2, sign=True)} | "
                         f"{d2.text(1, 1, sign=True)} |")
    shift = rows[0]["shift_h"] if rows else 0
    lines += ["", f"One shift of {shift:g} h per cell. Intervals: 95 % percentile bootstrap over episodes "
                  f"({resamples} resamples, seed {SEED}; `app/measures/intervals.py`), each resample dealt out and the "
                  f"room simulated again (`app/experiments/fleet_room.py`); with so few resamples an interval's "
                  f"ends are themselves uncertain by a sizeable part of its width."]
    return "\n".join(lines) + "\n"


def _scaled(iv: Interval, k: float) -> Interval:
    return Interval(iv.value * k, None if iv.lo is None else iv.lo * k, None if iv.hi is None else iv.hi * k)


def plot_room(rows: Sequence[dict], path) -> None:
    """ROHE and robot idle time against robots per operator, one line per gate, allocation
    and operator count."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
    styles = {"oldest": "-", "uncertain": ":", "cur": "--"}
    for gate in dict.fromkeys(r["gate"] for r in rows):
        for alloc in dict.fromkeys(r["allocation"] for r in rows):
            for m in sorted({r["operators"] for r in rows}):
                ours = sorted((r for r in rows if r["gate"] == gate and r["allocation"] == alloc
                               and r["operators"] == m), key=lambda r: r["robots"])
                if not ours:
                    continue
                x = [r["robots"] / m for r in ours]
                label = f"{gate[:28]}, {alloc}, {m} op"
                ax1.plot(x, [1000 * r["rohe"] for r in ours], styles.get(alloc, "-"), marker="o", ms=3, label=label)
                ax2.plot(x, [100 * r["robot_idle_fraction"] for r in ours], styles.get(alloc, "-"), marker="o", ms=3)
    for ax, title in ((ax1, "ROHE (x1000)"), (ax2, "robot time idle, waiting for an operator (%)")):
        ax.set_xscale("log")
        ax.set_xlabel("robots per operator")
        ax.set_title(title)
        ax.grid(alpha=0.3)
    ax1.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    save_atomic(path, lambda f: fig.savefig(f, format="png", dpi=110))
    plt.close(fig)
