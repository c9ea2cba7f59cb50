"""The trained navigation policy as an askhelp agent: ``--agent nav[:CHECKPOINT]``.

It keeps the GRU state and the previous executed action across an episode (the
action the helper took, when it did, so the memory stays true to what happened),
and exposes its visual embedding and action distribution to the gate.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch

from app.executors import files
from app.roles.protocols import Observation, Proposal, StepContext
from app.scenarios.loader import Episode
from app.sim.config import Action, SimConfig
from app.tools.seeds import NAV_AGENT_SALT, draw_seed
from policies.inference import by_network
from policies.nav.checkpoint import DEFAULT_CHECKPOINT, load_checkpoint
from policies.nav.network import NavPolicy, PolicyOutput
from policies.nav.rollouts import START_ACTION
from policies.resources import parse_nav_arg, shipped_or_given

_CACHE: dict[str, NavPolicy] = {}


class NavAgent:
    """Takes the arg-max action by default; ``greedy=False`` samples from the policy's
    distribution with a per-episode seeded generator instead. Arg-max is the default
    because sampling lets a small ``stop`` probability fire somewhere along a long
    episode: on train episodes the BC policy succeeded 0.57 greedy against 0.27 sampled.

    Many agents sharing one policy forward together with :meth:`propose_many` (the
    lockstep player does, one batch per step); the forward pass is batch-invariant
    (:mod:`policies.inference`), so each agent's proposal is the one it makes alone."""

    def __init__(self, policy: NavPolicy, name: str = "nav", greedy: bool = True) -> None:
        self.policy = policy
        self.name = name
        self.greedy = greedy
        self._hidden = policy.initial_hidden(1)
        self._prev = START_ACTION
        self._rng = np.random.default_rng(0)
        self._ready: tuple[Observation, _Row] | None = None

    def reset(self, episode: Episode, seed: int) -> None:
        self._hidden = self.policy.initial_hidden(1)
        self._prev = START_ACTION
        self._rng = np.random.default_rng(draw_seed(seed, NAV_AGENT_SALT))
        self._ready = None

    @staticmethod
    def propose_many(agents: Sequence[NavAgent], observations: Sequence[Observation]) -> None:
        """One forward pass for every agent's current observation; each agent's next
        :meth:`propose` of that observation reads its row. Agents are grouped by policy."""
        for members in by_network(agents, "policy"):
            group = [agents[k] for k in members]
            obs = [observations[k] for k in members]
            rgb = torch.from_numpy(np.stack([o["rgb"] for o in obs]))
            pg = torch.from_numpy(np.stack([np.asarray(o["pointgoal_with_gps_compass"], dtype=np.float32)
                                            for o in obs]))
            prev = torch.tensor([a._prev for a in group])
            hidden = torch.cat([a._hidden for a in group], dim=1)
            with torch.inference_mode():
                out = group[0].policy.step(rgb, pg, prev, hidden)
            rows = _rows(out)
            for a, o, row in zip(group, obs, rows):
                a._ready = (o, row)

    def propose(self, observation: Observation, ctx: StepContext) -> Proposal:
        ready, self._ready = self._ready, None
        if ready is not None and ready[0] is observation:
            row = ready[1]
        else:
            rgb = torch.from_numpy(np.ascontiguousarray(observation["rgb"]))[None]
            pg = torch.from_numpy(np.asarray(observation["pointgoal_with_gps_compass"], dtype=np.float32))[None]
            with torch.inference_mode():
                out = self.policy.step(rgb, pg, torch.tensor([self._prev]), self._hidden)
            row = _rows(out)[0]
        probs, visual, value, hidden = row
        self._hidden = hidden
        action = int(np.argmax(probs)) if self.greedy else int(self._rng.choice(len(probs), p=probs))
        return Proposal(Action(action), action_probs=probs, features=visual,
                        extras={"value": value, "hidden": hidden[:, 0].reshape(-1).numpy()})

    def observe(self, action: Action, by_helper: bool) -> None:
        self._prev = int(action)

    def memory(self) -> tuple[torch.Tensor, int]:
        """The recurrent state and the previous action: with the env's snapshot, all a
        counterfactual future needs to start where this episode stands."""
        return self._hidden.clone(), self._prev

    def restore_memory(self, memory: tuple[torch.Tensor, int]) -> None:
        hidden, prev = memory
        self._hidden, self._prev = hidden.clone(), int(prev)


_Row = tuple[np.ndarray, np.ndarray, float, torch.Tensor]
"""One agent's share of a forward pass: action probabilities, visual embedding, value, GRU state (1, 1, H)."""


def _rows(out: PolicyOutput) -> list[_Row]:
    probs = out.probs.numpy().astype(np.float64)
    visual, value = out.visual.numpy(), out.value.numpy()
    rows = []
    for k in range(len(probs)):
        p = probs[k].copy()
        p /= p.sum()
        rows.append((p, visual[k], float(value[k]), out.hidden[:, k:k + 1].clone()))
    return rows


def build_nav_agent(arg: str | None, config: SimConfig) -> NavAgent:
    """``nav``, ``nav:PATH``, ``nav:sample`` or ``nav:PATH:sample`` (sampled actions);
    PATH may be a shipped checkpoint's bare name (``nav:nav-deploy.pt``)."""
    given, greedy = parse_nav_arg(arg)
    path = str(shipped_or_given(given)) if given else ""
    # Keyed by the file's content, not its name: a checkpoint retrained in place is
    # loaded anew, and the file is read on every build, so a recording of what the
    # policies need (to send to cluster workers) sees it even when the cache holds it.
    key = files.fingerprint(Path(path) if path else DEFAULT_CHECKPOINT) or path
    if key not in _CACHE:
        torch.set_num_threads(1)  # batch-1 inference is fastest on one thread, and workers share the cores
        _CACHE[key] = load_checkpoint(path or None)
    return NavAgent(_CACHE[key], name="nav" + (f":{given}" if given else "") + ("" if greedy else ":sample"),
                    greedy=greedy)

