"""The headless runner: many episodes, the same ones for the same seed, CSV out.

Episodes are chosen by shuffling the pooled episodes of the split with the run's
seed; each then gets its own seed derived from (run seed, position in the run).
Each record is a pure function of (episode, seed, agent spec, gate spec, config), so
the plan can be cut into chunks that a pool of processes, or of machines, plays: the
executor (:mod:`app.executors`) does, each chunk played many episodes in lockstep
(:func:`play_chunk`, :mod:`app.episode.lockstep`), and hands the records back in plan order.
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np

from app import executors
from app.episode.interventions import InterventionWriter
from app.episode.lockstep import Slot, play
from app.episode.records import EpisodeRecord, csv_columns
from app.executors.executor import DEFAULT_BATCH
from app.executors.files import recording
from app.measures import metrics
from app.roles.agents import build_agent
from app.roles.gates import build_gate
from app.roles.helpers import build_helper
from app.roles.takeover import RELEASERS, TakeoverConfig
from app.scenarios.loader import Episode
from app.scenarios.sampling import select_episodes
from app.sim.config import SimConfig
from app.sim.env import PointNavEnv
from app.tools.atomic import atomic_write, write_text_atomic
from app.tools.sealed import SEALED_SPLIT, record_test_look


@dataclass(frozen=True)
class RunSpec:
    agent: str
    gate: str
    config: SimConfig = SimConfig()
    takeover: TakeoverConfig = TakeoverConfig()
    """Per-step help (the paper's, the default) or sustained takeovers."""
    keep_trajectory: bool = False
    """Keep each record's per-step trajectory (who acted at every step: the fleet simulation needs it)."""
    record_help: bool = False
    """Return each episode's helped steps with their frames, for ``--record-interventions``."""
    helper: str = "expert"
    """Who helps headless: the shortest-path expert, or one slipping (``expert:wrong=P``)."""
    streams: int = 1
    """For a gate that learns from outcomes (``adaptive:``): the plan is cut into this many
    streams of consecutive episodes, each played in order from the gate's start, as one
    robot would play them; ignored for any other gate."""


EXECUTION_FILE = "execution.json"
"""Where a run on a cluster records its backend, the cluster's address and the episodes
each node ran; a local run writes none."""

# One set of slots (an environment and policies each) per process, reused across chunks.
_WORKER: dict = {}


def _worker_slots(spec: RunSpec, count: int, episode: Episode) -> list[Slot]:
    if _WORKER.get("spec") != spec:
        for slot in _WORKER.get("slots", []):
            slot.env.close()
        _WORKER.clear()
        _WORKER.update(spec=spec, slots=[])
    slots: list[Slot] = _WORKER["slots"]
    cfg = spec.config
    while len(slots) < count:
        slots.append(Slot(PointNavEnv([episode], cfg), build_agent(spec.agent, cfg), build_gate(spec.gate, cfg),
                          build_helper(spec.helper, cfg)))
    return slots[:count]


def play_chunk(job: tuple[RunSpec, int], planned: Sequence[tuple[Episode, int]]) -> Iterator[EpisodeRecord]:
    """Play a chunk of the plan in this process, ``batch`` episodes in lockstep
    (:mod:`app.episode.lockstep`); each record is a pure function of (episode, seed, spec), so
    a chunk may run anywhere, in any company."""
    spec, batch = job
    if not planned:
        return iter(())
    slots = _worker_slots(spec, max(1, min(batch, len(planned))), planned[0][0])
    return play(slots, planned, takeover=spec.takeover, keep_trajectory=spec.keep_trajectory,
                record_help=spec.record_help)


def play_streams(job: tuple[RunSpec, int], streams: Sequence[Sequence[tuple[Episode, int]]]) -> Iterator[EpisodeRecord]:
    """Play whole streams (each a list of planned episodes, played in order by one slot,
    the gate starting afresh at each), at most ``batch`` at a time; records in order."""
    spec, batch = job
    plan = [item for stream in streams for item in stream]
    if not plan:
        return iter(())
    bounds, at = [], 0
    for stream in streams:
        bounds.append(list(range(at, at + len(stream))))
        at += len(stream)
    slots = _worker_slots(spec, max(1, min(batch, len(streams))), plan[0][0])
    return play(slots, plan, takeover=spec.takeover, keep_trajectory=spec.keep_trajectory,
                record_help=spec.record_help, streams=bounds)


def learns_online(spec: RunSpec) -> bool:
    """Whether the run's gate learns from outcomes (it must then play in streams)."""
    return callable(getattr(build_gate(spec.gate, spec.config), "episode_ended", None))


def cut_streams(plan: Sequence[tuple[Episode, int]], streams: int) -> list[list[tuple[Episode, int]]]:
    """``streams`` runs of consecutive plan entries, as equal in length as they can be."""
    if streams < 1:
        raise ValueError(f"streams must be at least 1, got {streams}")
    n, k = len(plan), min(streams, max(1, len(plan)))
    cuts = [round(i * n / k) for i in range(k + 1)]
    return [list(plan[cuts[i]:cuts[i + 1]]) for i in range(k)]


def ordered_plan(plan: Sequence[tuple[Episode, int]], orders: int, seed: int) -> list[tuple[Episode, int]]:
    """The plan played ``orders`` times, each time in another seeded order: the draws of
    a gate that learns online (Table IV), whose outcome depends on the order it meets
    the episodes in. Each episode keeps its own seed in every order, so the orders (and
    a fixed gate's run of the same plan) are paired episode by episode. Cut into
    ``orders`` streams (:func:`cut_streams`), each order is one stream."""
    if orders < 1:
        raise ValueError(f"orders must be at least 1, got {orders}")
    out: list[tuple[Episode, int]] = []
    for k in range(orders):
        perm = np.random.default_rng([seed, ORDER_STREAM, k]).permutation(len(plan))
        out += [plan[i] for i in perm]
    return out


ORDER_STREAM = 4
"""Mixed into each order's seed so the orders are not the plan's own shuffle again."""


def run_one(episode: Episode, seed: int, spec: RunSpec) -> EpisodeRecord:
    """Run one episode in this process; pure in (episode, seed, spec)."""
    return next(play_chunk((spec, 1), [(episode, seed)]))


def policy_files(spec: RunSpec) -> dict[str, bytes]:
    """The files the run's agent and gate are built from (checkpoints, statistics), read
    here: what a worker without this machine's disk must be sent."""
    with recording() as read:
        build_agent(spec.agent, spec.config)
        build_gate(spec.gate, spec.config)
    return read


def iter_records(plan: Sequence[tuple[Episode, int]], spec: RunSpec, workers: int = 1, *,
                 executor: executors.Executor | None = None,
                 placed: Callable[[executors.Node, int], None] | None = None,
                 seed: int | None = None, batch: int = DEFAULT_BATCH) -> Iterator[EpisodeRecord]:
    """Records in plan order, computed in this process, a pool of ``workers``, or on the
    executor a command installed (a Ray cluster), each worker playing ``batch`` episodes
    in lockstep; ``placed`` hears where each chunk ran. The records are the same for any
    ``workers``, ``batch`` and executor (:mod:`app.episode.lockstep`).
    Every evaluation goes through here, so a plan that plays any episode of the sealed
    test split is entered in the test ledger (app.tools.sealed) before it starts; ``seed``, the
    run's, is only written there."""
    _ledger_test_look(plan, spec, seed)
    executor = executor or executors.current(workers)
    files = policy_files(spec) if executor.remote else None
    if batch < 1:
        raise ValueError(f"batch must be at least 1 episode, got {batch}")
    if learns_online(spec):
        streams = cut_streams(plan, spec.streams)
        for k, records in enumerate(executor.map_batches(_stream_records, (spec, batch), streams, files=files,
                                                         placed=_per_episode(placed, streams))):
            for rec in records:
                rec.stream = k
            yield from records
        return
    yield from executor.map_batches(play_chunk, (spec, batch), plan, files=files, placed=placed)


def _stream_records(job: tuple[RunSpec, int], streams: Sequence[Sequence[tuple[Episode, int]]]) \
        -> Iterator[list[EpisodeRecord]]:
    """A batched map's function over streams: one list of records per stream."""
    records = play_streams(job, streams)
    for stream in streams:
        yield [next(records) for _ in stream]


def _per_episode(placed: Callable[[executors.Node, int], None] | None,
                 streams: Sequence[Sequence]) -> Callable[[executors.Node, int], None] | None:
    """A placement callback counting a chunk of streams as its episodes."""
    if placed is None:
        return None
    sizes = iter(len(s) for s in streams)

    def count(node: executors.Node, n_streams: int) -> None:
        placed(node, sum(next(sizes) for _ in range(n_streams)))
    return count


def _ledger_test_look(plan: Sequence[tuple[Episode, int]], spec: RunSpec, seed: int | None) -> None:
    sealed = sum(ep.split == SEALED_SPLIT for ep, _ in plan)
    if not sealed:
        return
    what = (f"run: agent={spec.agent} gate={spec.gate} takeover={spec.takeover.spec()} episodes={len(plan)}"
            + (f" helper={spec.helper}" if spec.helper != "expert" else "")
            + (f" ({sealed} of them {SEALED_SPLIT})" if sealed < len(plan) else "")
            + (f" seed={seed}" if seed is not None else "")
            + (f" max_steps={spec.config.max_episode_steps}"
               if spec.config.max_episode_steps != SimConfig.max_episode_steps else ""))
    record_test_look(what)


def summarize(records: Sequence[EpisodeRecord], **extra) -> dict:
    n = len(records)
    total_steps = sum(r.steps for r in records)
    return {
        "n_episodes": n,
        "success": metrics.success_rate(r.success for r in records),
        "spl": metrics.mean(r.spl for r in records),
        # The paper's interaction rate is a per-episode ratio, averaged over episodes.
        "interaction_rate": metrics.mean(r.interaction_rate for r in records),
        # Pooled: all human actions over all actions, the figure a help budget is set in.
        "interaction_rate_pooled": (metrics.interaction_rate(sum(r.human_steps for r in records), total_steps)
                                    if total_steps else math.nan),
        "mean_steps": metrics.mean(r.steps for r in records),
        "mean_collisions": metrics.mean(r.collisions for r in records),
        "help_requests_per_episode": metrics.mean(r.help_requests for r in records),
        # What a person pays: how often they are summoned, for how long, in modelled seconds.
        "handovers_per_episode": metrics.mean(r.help_requests for r in records),
        "mean_takeover_length": metrics.mean_takeover_length(sum(r.human_steps for r in records),
                                                             sum(r.help_requests for r in records)),
        "operator_seconds_per_episode": metrics.mean(r.operator_seconds for r in records),
        "released_by": {who: sum(getattr(r, f"released_by_{who}") for r in records) for who in RELEASERS},
        **extra,
    }


def write_csv(records: Sequence[EpisodeRecord], path: Path) -> None:
    """Written atomically: a cached run (``table1``) is trusted by its files' presence."""
    with atomic_write(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=csv_columns(records), extrasaction="ignore")
        w.writeheader()
        for r in records:
            row = r.row()
            for k, v in row.items():
                if isinstance(v, float):
                    row[k] = round(v, 6)
            w.writerow(row)


def run_many(episodes: Sequence[Episode], n: int, seed: int, spec: RunSpec, out: Path | None, workers: int = 1,
             progress: Callable[[EpisodeRecord], None] | None = None,
             interventions: Path | None = None, batch: int | None = None,
             orders: int | None = None) -> tuple[list[EpisodeRecord], dict]:
    """``interventions``: a folder the run's helped steps are written to, with their
    frames (app.episode.interventions), as the records arrive; written here, on the driver.
    ``orders`` (a gate that learns online): the ``n`` episodes are played that many
    times, each in another order and as one stream (:func:`ordered_plan`)."""
    plan = select_episodes(episodes, n, seed)
    if orders is not None:
        if not learns_online(spec):
            raise ValueError(f"--orders plays a gate that learns online; {spec.gate} does not")
        plan = ordered_plan(plan, orders, seed)
        spec = replace(spec, streams=orders)
    executor = executors.current(workers)
    placements = executors.Placements()
    records: list[EpisodeRecord] = []
    if interventions is not None:
        spec = replace(spec, record_help=True)
    writer = InterventionWriter(interventions, agent=spec.agent, gate=spec.gate, seed=seed,
                                takeover=spec.takeover.spec()) if interventions is not None else None
    origin = str(out) if out is not None else str(interventions)
    for index, rec in enumerate(iter_records(plan, spec, executor=executor, placed=placements.add, seed=seed,
                                             batch=batch or DEFAULT_BATCH)):
        if writer is not None:
            helped, rec.helped = rec.helped, None
            if helped is not None:
                helped.origin, helped.episode_index = origin, index
                writer.add(helped)
        records.append(rec)
        if progress:
            progress(rec)
    if writer is not None:
        writer.close()
    named = {"helper": spec.helper} if spec.helper != "expert" else {}  # the expert's summaries stay as they were
    summary = summarize(records, agent=spec.agent, gate=spec.gate, seed=seed, takeover=spec.takeover.spec(),
                        config=asdict(spec.config), **named)
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        write_csv(records, out / "episodes.csv")
        write_text_atomic(out / "summary.json", json.dumps(summary, indent=2) + "\n")
        execution = executor.describe()
        if execution is not None:  # beside, not inside, the results: they read the same wherever they ran
            execution.update(episodes=len(records), nodes=placements.rows("episodes"))
            write_text_atomic(out / EXECUTION_FILE, json.dumps(execution, indent=2) + "\n")
    return records, summary
