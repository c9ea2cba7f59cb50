"""Many episodes in one process, stepped in lockstep: the headless path of every run.

Why: on a small machine the nav policy's forward pass at batch 1 cost about as much as
the renderer, and most of it was the per-call overhead of a small network. A worker
here holds several *slots* (an environment, an agent, a gate and a helper each) and
steps every live slot once per round: the agents forward one batch for all of them,
then the gates one batch, then each slot decides, is helped and moves on its own. A
slot whose episode ends takes the next one of its queue at once, so the batch stays
full until the work runs out.

Nothing about an episode depends on the slots beside it:

- each slot keeps its own environment, seeds, recurrent state, takeover state and
  helper, and every record is made by :class:`app.episode.loop.EpisodeRun` as before;
- the networks' forward passes are batch-invariant (``policies.inference``): a row's
  result is bit for bit the one it gets alone, so the batch changes speed, never a
  decision. Agents and gates offer batching by a static ``propose_many`` /
  ``prepare_many`` (duck-typed, :func:`prepare_agents`, :func:`app.roles.gates.prepare_gates`):
  this module imports none of them, and one that offers none is simply asked alone.

So the same plan gives the same records with any number of slots, any worker count and
on any cluster, and records come back in plan order.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from app.episode.interventions import START_ACTION, StepLog
from app.episode.loop import EpisodeRun
from app.episode.records import EpisodeRecord
from app.roles.gates import prepare_gates
from app.roles.protocols import Agent, Helper, HelpGate, Observation
from app.roles.takeover import TakeoverConfig
from app.scenarios.loader import Episode
from app.sim.config import Action
from app.sim.env import PointNavEnv


@dataclass
class Slot:
    """One lane of a lockstep worker: its own world and policies, one episode at a time."""

    env: PointNavEnv
    agent: Agent
    gate: HelpGate
    helper: Helper
    run: EpisodeRun | None = None
    index: int = -1
    """The playing episode's position in the plan."""
    log: StepLog | None = None
    prev: int = START_ACTION


def prepare_agents(agents: Sequence[Agent], observations: Sequence[Observation]) -> None:
    """Let agents that can forward together do so (a static ``propose_many(agents,
    observations)`` on their class); each then reads its own row when it next proposes."""
    groups: dict[type, list[int]] = {}
    for k, a in enumerate(agents):
        if getattr(type(a), "propose_many", None) is not None:
            groups.setdefault(type(a), []).append(k)
    for kind, members in groups.items():
        kind.propose_many([agents[k] for k in members], [observations[k] for k in members])  # type: ignore[attr-defined]


def play(slots: Sequence[Slot], plan: Sequence[tuple[Episode, int]], *, takeover: TakeoverConfig | None = None,
         keep_trajectory: bool = False, record_help: bool = False,
         streams: Sequence[Sequence[int]] | None = None) -> Iterator[EpisodeRecord]:
    """Play ``plan`` (episode, seed) on ``slots``, yielding the records in plan order.

    ``streams``: positions in the plan, each list played in its order by one slot, from
    its start (a gate that learns from outcomes, an adaptive threshold, is told the
    stream began: ``begin_stream``); without them any free slot takes the next episode.
    ``keep_trajectory``: each record keeps its per-step trajectory. ``record_help``: each
    carries its helped steps with their frames (``record.helped``; see app.episode.interventions)."""
    if not slots:
        raise ValueError("lockstep play needs at least one slot")
    queue = deque(deque(s) for s in streams) if streams is not None else deque(deque([i]) for i in range(len(plan)))
    current: dict[int, deque[int]] = {}
    finished: dict[int, EpisodeRecord] = {}
    next_out = 0

    def start(k: int, slot: Slot) -> None:
        slot.run = None
        mine = current.get(k)
        if not mine:
            if not queue:
                return
            mine = current[k] = queue.popleft()
            begin = getattr(slot.gate, "begin_stream", None)
            if streams is not None and begin is not None:
                begin()
        slot.index = mine.popleft()
        episode, seed = plan[slot.index]
        slot.helper.reset(episode, seed)
        slot.run = EpisodeRun(slot.env, episode, seed, slot.agent, slot.gate, helper_name=slot.helper.name,
                              takeover=takeover)
        slot.log = StepLog() if record_help else None
        slot.prev = START_ACTION

    for k, slot in enumerate(slots):
        start(k, slot)
    while True:
        live = [(k, s) for k, s in enumerate(slots) if s.run is not None]
        if not live:
            break
        runs = [s.run for _, s in live]
        prepare_agents([s.agent for _, s in live], [r.observation for r in runs])  # type: ignore[union-attr]
        proposals = [r.propose() for r in runs]  # type: ignore[union-attr]
        prepare_gates([s.gate for _, s in live], [r.observation for r in runs],  # type: ignore[union-attr]
                      proposals, [r.context() for r in runs])  # type: ignore[union-attr]
        for k, slot in live:
            run = slot.run
            assert run is not None
            slot.helper.observe(run.observation, run.context())
            decision = run.decide()
            action = slot.helper.act(run.observation, run.context()) if decision.help_requested else None
            if slot.log is not None:
                slot.log.add(run.observation, slot.prev, int(decision.proposal.action), decision.help_requested,
                             None if action is None else int(action))
            step = run.execute(action)
            if slot.log is not None:
                slot.prev = int(Action[step.action.upper()])
            if run.done:
                finished[slot.index] = _record(run, slot.log, keep_trajectory)
                start(k, slot)
        while next_out in finished:
            yield finished.pop(next_out)
            next_out += 1


def run_episode(env: PointNavEnv, episode: Episode, seed: int, agent: Agent, gate: HelpGate,
                helper: Helper, keep_trajectory: bool = False,
                takeover: TakeoverConfig | None = None, record_help: bool = False) -> EpisodeRecord:
    """Play one episode to the end with an inline helper: :func:`play` with one slot.

    Given the same episode, seed and policies the result is the same: every source of
    randomness is seeded from ``seed`` at reset."""
    slot = Slot(env, agent, gate, helper)
    return next(play([slot], [(episode, seed)], takeover=takeover, keep_trajectory=keep_trajectory,
                     record_help=record_help))


def _record(run: EpisodeRun, log: StepLog | None, keep_trajectory: bool) -> EpisodeRecord:
    rec = run.record
    if log is not None:
        rec.helped = log.episode(source="run", origin="", episode_id=run.episode.episode_id, seed=run.seed,
                                 success=rec.success)
    if not keep_trajectory:
        rec.trajectory = []
    return rec
