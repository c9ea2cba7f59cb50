"""Counterfactual labels: from a state of the robot's own episode, both futures, played.

A person can never say whether the robot would have made it alone from where it asked;
a simulator can. Along the nav policy's own (autonomous) episodes, a sampled step's state
is snapshotted (the env's task counters and pose, the nav policy's recurrent state and
previous action, the robot's sensed recent progress) and two futures are played from it
to the episode's end:

- **alone**: the robot drives on. The nav policy is deterministic (arg-max), so this future
  *is* the rest of the recorded episode, and its outcome is the episode's: no second
  rollout is needed (``tests/policies/gate/test_counterfactual.py`` checks it against a replay).
- **helped**: the expert drives ``help_steps`` steps from the snapshot, then the robot
  drives alone to the end.

Each sampled state gets the gate's inputs there (the nav features, the goal, the recent
progress, the nav recurrent state) and two outcomes: success alone and success if helped
now, so the *risk* of failing alone and the *value* of help now (success helped - success
alone) are labels, not rewards PPO must discover. The helped future's hand-back state is a
free second sample: from it the robot drives alone, so its alone-outcome is the helped
future's (its helped outcome is unknown and masked), which shows the model states just
after help, where it decides to hand back.

Collection cuts the episodes into chunks over the executor (local processes or Ray), each
chunk's episodes played in lockstep so the nav policy forwards one batch per step; each
episode's labels land in their own shard file, so a killed collection resumes where it
stopped and gives the same dataset.
"""

from __future__ import annotations

import io
import json
import math
import time
from collections.abc import Generator, Iterator, Sequence
from copy import deepcopy
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from app import executors
from app.executors.executor import DEFAULT_BATCH
from app.measures import metrics
from app.roles.helpers import ExpertHelper
from app.roles.protocols import StepContext
from app.roles.recent_progress import RecentProgress
from app.scenarios.loader import Episode
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv
from app.tools.atomic import save_atomic, write_text_atomic

NO_LABEL = -1
"""A helped outcome that was not played (a hand-back sample): masked out of the loss."""


@dataclass(frozen=True)
class LabelConfig:
    """How states are sampled and how long the help lasts in the helped future."""

    help_steps: int = 8
    """Expert steps in the helped future: the takeover length Table II chose on train."""
    stride: int = 30
    """One sampled state every ``stride`` steps of the autonomous episode (from a seeded offset)."""
    sample_stop: bool = True
    """Also sample the step where the robot proposes its final STOP: the moment most
    helped failures are decided (a stop a few centimetres short)."""
    nav: str = "nav-deploy.pt"
    """The nav policy whose states and features are labelled (the gate reads its features)."""


@dataclass
class Moment:
    """A snapshot of an episode in progress, enough to play any future from it."""

    env: object
    memory: tuple
    recent: RecentProgress
    observation: dict
    step: int


def _context(env: PointNavEnv, episode: Episode, recent: RecentProgress, step: int, takeover_steps: int = 0):
    return StepContext(episode, env.config, step, env.sim.position, env.sim.heading, recent=recent,
                       takeover_steps=takeover_steps)


def _inputs(obs: dict, proposal, recent: RecentProgress) -> dict[str, np.ndarray]:
    return {"visual": np.asarray(proposal.features, dtype=np.float32),
            "pointgoal": np.asarray(obs["pointgoal_with_gps_compass"], dtype=np.float32),
            "recent": recent.features(),
            "nav_hidden": np.asarray(proposal.extras["hidden"], dtype=np.float32)}


def play(env: PointNavEnv, episode: Episode, agent, helper: ExpertHelper | None, moment: Moment,
         help_steps: int = 0, handback: dict | None = None) -> Generator[tuple, None, tuple[bool, int, int]]:
    """Play from ``moment`` to the episode's end: the helper for ``help_steps`` steps, then
    the agent. Returns (success, helper actions taken, steps played). ``handback``, when
    given, receives the gate's inputs at the step the robot takes over again. A generator
    that yields ``(agent, observation)`` before each proposal, so a driver can forward many
    episodes' agents as one batch first (:func:`label_many`)."""
    env.restore(moment.env)
    agent.restore_memory(moment.memory)
    recent = deepcopy(moment.recent)
    obs, step, helped = moment.observation, moment.step, 0
    done = env.state.done
    while not done:
        ctx = _context(env, episode, recent, step, takeover_steps=helped if helped < help_steps else 0)
        yield agent, obs
        proposal = agent.propose(obs, ctx)
        by_helper = helped < help_steps
        if by_helper:
            assert helper is not None
            action, helped = helper.act(obs, ctx), helped + 1
        else:
            if handback is not None and helped and not handback:
                handback.update(_inputs(obs, proposal, recent))
            action = proposal.action
        obs, _, terminated, truncated, _ = env.step(int(action))
        agent.observe(Action(action), by_helper=by_helper)
        recent.update(obs["pointgoal_with_gps_compass"], Action(action))
        step += 1
        done = terminated or truncated
    return bool(env.state.success), helped, step - moment.step


def sample_steps(length: int, stride: int, seed: int) -> list[int]:
    """The steps of an episode of ``length`` steps whose states are labelled: every
    ``stride`` from an offset drawn from the episode's seed."""
    offset = int(np.random.default_rng([seed, 0xCF]).integers(stride))
    return list(range(offset, length, stride))


def label_episode(episode: Episode, seed: int, cfg: LabelConfig, sim: SimConfig = SimConfig()) -> dict[str, np.ndarray]:
    """Every label of one episode (see the module docstring), as arrays of one row per sample."""
    return next(label_many([(episode, seed)], cfg, sim, batch=1))


def label_many(planned: Sequence[tuple[Episode, int]], cfg: LabelConfig, sim: SimConfig = SimConfig(),
               batch: int = DEFAULT_BATCH) -> Iterator[dict[str, np.ndarray]]:
    """Every planned episode's labels, in order, ``batch`` episodes played in lockstep: at
    each step the nav policy forwards once for all of them (its pass is batch-invariant,
    ``policies.inference``, so every label is the one the episode gets alone)."""
    from policies.nav.agent import NavAgent, build_nav_agent

    queue = list(enumerate(planned))[::-1]
    live: list[tuple[int, Generator]] = []
    done: dict[int, dict[str, np.ndarray]] = {}
    waiting: dict[int, tuple] = {}
    next_out = 0

    def begin() -> None:
        while queue and len(live) < max(1, batch):
            i, (episode, seed) = queue.pop()
            gen = _labels(episode, seed, cfg, sim, build_nav_agent(cfg.nav, sim))
            live.append((i, gen))
            advance(i, gen)

    def advance(i: int, gen: Generator) -> None:
        try:
            waiting[i] = next(gen)
        except StopIteration as stop:
            done[i] = stop.value
            waiting.pop(i, None)

    begin()
    while live:
        asks = [waiting[i] for i, _ in live if i in waiting]
        if asks:
            NavAgent.propose_many([a for a, _ in asks], [o for _, o in asks])
        for i, gen in list(live):
            if i in waiting:
                advance(i, gen)
        live[:] = [(i, g) for i, g in live if i not in done]
        begin()
        while next_out in done:
            yield done.pop(next_out)
            next_out += 1


def _labels(episode: Episode, seed: int, cfg: LabelConfig, sim: SimConfig,
            agent) -> Generator[tuple, None, dict[str, np.ndarray]]:
    """One episode's labels, yielding ``(agent, observation)`` before each proposal."""
    helper = ExpertHelper(sim)
    env = PointNavEnv([episode], sim)
    try:
        obs, _ = env.reset(seed=seed, options={"episode": episode})
        agent.reset(episode, seed)
        helper.reset(episode, seed)
        recent = RecentProgress()
        recent.start(obs["pointgoal_with_gps_compass"])
        proposals: list[tuple[Moment, dict[str, np.ndarray], Action]] = []
        step = 0
        done = False
        while not done:  # the autonomous episode, each state kept cheaply (pose, counters, memory)
            ctx = _context(env, episode, recent, step)
            memory = agent.memory()
            snap = env.snapshot()
            before = deepcopy(recent)
            yield agent, obs
            proposal = agent.propose(obs, ctx)
            proposals.append((Moment(snap, memory, before, obs, step), _inputs(obs, proposal, recent),
                              proposal.action))
            obs, _, terminated, truncated, _ = env.step(int(proposal.action))
            agent.observe(proposal.action, by_helper=False)
            recent.update(obs["pointgoal_with_gps_compass"], proposal.action)
            step += 1
            done = terminated or truncated
        alone = bool(env.state.success)
        length = step
        chosen = set(sample_steps(length, cfg.stride, seed))
        if cfg.sample_stop and proposals and proposals[-1][2] == Action.STOP:
            chosen.add(length - 1)
        rows: list[dict] = []
        for moment, inputs, _ in (proposals[t] for t in sorted(chosen)):
            handback: dict = {}
            helped_ok, helped_n, played = yield from play(env, episode, agent, helper, moment, cfg.help_steps,
                                                          handback)
            rows.append({**inputs, "alone": int(alone), "helped": int(helped_ok), "help_actions": helped_n,
                         "step": moment.step, "remaining_alone": length - moment.step, "remaining_helped": played,
                         "handback": 0})
            if handback:  # the robot's state when handed back: alone from there = the helped outcome
                rows.append({**handback, "alone": int(helped_ok), "helped": NO_LABEL, "help_actions": 0,
                             "step": moment.step + helped_n, "remaining_alone": played - helped_n,
                             "remaining_helped": 0, "handback": 1})
    finally:
        env.close()
    out = {k: np.stack([np.asarray(r[k]) for r in rows]) if rows else np.zeros((0,))
           for k in (rows[0] if rows else {})}
    out["episode_length"] = np.array([length])
    out["autonomous_success"] = np.array([int(alone)])
    out["steps_played"] = np.array([length + sum(int(r["remaining_helped"]) for r in rows)])
    return out


def _label_chunk(shared: tuple[LabelConfig, SimConfig, int],
                 planned: Sequence[tuple[Episode, int]]) -> Iterator[dict[str, np.ndarray]]:
    cfg, sim, batch = shared
    return label_many(planned, cfg, sim, batch)


def shard_name(index: int, episode: Episode, seed: int) -> str:
    return f"{index:05d}-{episode.episode_id.replace('/', '_')}-{seed}.npz"


def collect(planned: Sequence[tuple[Episode, int]], cfg: LabelConfig, work: Path, workers: int = 2,
            sim: SimConfig = SimConfig(), progress=None, batch: int = DEFAULT_BATCH) -> dict:
    """Label every planned (episode, seed) into ``work/shards/``, skipping shards already
    there (a resumed collection), and return the collection's record (its cost among it)."""
    shards = work / "shards"
    shards.mkdir(parents=True, exist_ok=True)
    # Shards are named by plan position, episode and seed, so a longer plan with the same
    # beginning (more episodes asked for) reuses every shard already made; other label
    # settings would not, and are refused.
    settings = {"labels": asdict(cfg), "sim": asdict(sim)}
    spec_file = work / "labels-spec.json"
    if spec_file.exists() and json.loads(spec_file.read_text()) != json.loads(json.dumps(settings)):
        raise ValueError(f"{work}: holds labels collected with other settings; use another --work-dir")
    write_text_atomic(spec_file, json.dumps(settings))
    todo = [(i, ep, s) for i, (ep, s) in enumerate(planned) if not (shards / shard_name(i, ep, s)).exists()]
    t0 = time.monotonic()
    executor = executors.current(workers)
    results = executor.map_batches(_label_chunk, (cfg, sim, batch), [(ep, s) for _, ep, s in todo])
    for (i, ep, s), arrays in zip(todo, results):
        save_atomic(shards / shard_name(i, ep, s), lambda f, a=arrays: np.savez_compressed(f, **a))
        if progress is not None:
            progress(1)
    elapsed = time.monotonic() - t0
    cost_file = work / "labels-cost.json"
    cost = json.loads(cost_file.read_text()) if cost_file.exists() else {"seconds": 0.0, "sessions": 0}
    cost = {"seconds": cost["seconds"] + elapsed, "sessions": cost["sessions"] + (1 if todo else 0)}
    write_text_atomic(cost_file, json.dumps(cost))
    return {"episodes": len(planned), "collected_now": len(todo), "collection_seconds": round(cost["seconds"], 1),
            "collection_sessions": cost["sessions"], "workers": workers}


def load_labels(work: Path, planned: Sequence[tuple[Episode, int]]) -> dict[str, np.ndarray]:
    """The collected labels of ``planned``, in plan order, concatenated (with each row's
    episode index, so a split by scene can hold whole episodes out)."""
    parts: dict[str, list[np.ndarray]] = {}
    per_episode = {"episode_length": [], "autonomous_success": [], "steps_played": []}
    for i, (ep, s) in enumerate(planned):
        with np.load(io.BytesIO((work / "shards" / shard_name(i, ep, s)).read_bytes())) as z:
            for k in per_episode:
                per_episode[k].append(z[k])
            if "alone" not in z.files:
                continue
            n = len(z["alone"])
            for k in z.files:
                if k not in per_episode:
                    parts.setdefault(k, []).append(z[k])
            parts.setdefault("episode_index", []).append(np.full(n, i))
    out = {k: np.concatenate(v) for k, v in parts.items()}
    out.update({k: np.concatenate(v) for k, v in per_episode.items()})
    return out


def operator_cost(help_actions: np.ndarray | int, model: metrics.OperatorModel = metrics.OPERATOR) -> np.ndarray:
    """Operator seconds of the helped future's help: one handover and its actions."""
    n = np.asarray(help_actions, dtype=np.float64)
    return np.where(n > 0, model.t_switch_s + n * model.t_action_s, 0.0)


def summary(labels: dict[str, np.ndarray]) -> dict:
    """What a card says of a label set: how many, how often help changes the outcome."""
    main = labels["handback"] == 0
    alone, helped = labels["alone"][main], labels["helped"][main]
    return {"states": int(main.sum()), "handback_states": int((~main).sum()),
            "episodes": int(len(labels["episode_length"])),
            "autonomous_success": float(np.mean(labels["autonomous_success"])),
            "steps_simulated": int(labels["steps_played"].sum()),
            "alone_success": float(alone.mean()) if len(alone) else math.nan,
            "helped_success": float(helped.mean()) if len(helped) else math.nan,
            "help_saves": float(np.mean((helped == 1) & (alone == 0))) if len(alone) else math.nan,
            "help_spoils": float(np.mean((helped == 0) & (alone == 1))) if len(alone) else math.nan}


LABEL_SCENES = 12
"""Deploy's first LABEL_SCENES scenes give labels; the rest are held out for the
threshold's calibration (:mod:`policies.gate.calibration`), so the episodes the threshold
is set on were never seen by the model it thresholds (what conformal calibration needs)."""


def deploy_halves() -> tuple[list[Episode], list[Episode]]:
    """Deploy's episodes split by scene: (label scenes, calibration scenes)."""
    from app.scenarios.bundled import split_episodes

    episodes = split_episodes("deploy")
    scenes = sorted({ep.scenario for ep in episodes})
    labelled = set(scenes[:LABEL_SCENES])
    return [ep for ep in episodes if ep.scenario in labelled], [ep for ep in episodes if ep.scenario not in labelled]


def label_plan(train_episodes: int = 60, deploy_episodes: int = 150, seed: int = 0) -> list[tuple[Episode, int]]:
    """The (episode, seed) pairs labelled: train's episodes and deploy's label scenes,
    never val, transfer or test (those are reported, not learned from)."""
    from app.scenarios.bundled import split_episodes
    from app.scenarios.sampling import select_episodes
    from app.tools.sealed import refuse_sealed_episodes

    plan = select_episodes(split_episodes("train"), train_episodes, seed) + \
        select_episodes(deploy_halves()[0], deploy_episodes, seed)
    refuse_sealed_episodes([ep for ep, _ in plan], "training (counterfactual labels)")
    return plan
