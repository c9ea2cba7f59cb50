"""The trained navigation policy as an askhelp agent: ``--agent nav[:CHECKPOINT]``.

It keeps the GRU state and the previous executed action across an episode (the
action the helper took, when it did, so the memory stays true to what happened),
and exposes its visual embedding and action distribution to the gate.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from app.executors import files
from app.policy_api import Observation, Proposal, StepContext
from app.scenarios.loader import Episode
from app.seeds import NAV_AGENT_SALT, draw_seed
from app.sim.config import Action, SimConfig
from policies.nav.checkpoint import DEFAULT_CHECKPOINT, load_checkpoint
from policies.nav.network import NavPolicy
from policies.nav.rollouts import START_ACTION
from policies.resources import parse_nav_arg, shipped_or_given

_CACHE: dict[str, NavPolicy] = {}


class NavAgent:
    """Takes the arg-max action by default; ``greedy=False`` samples from the policy's
    distribution with a per-episode seeded generator instead. Arg-max is the default
    because sampling lets a small ``stop`` probability fire somewhere along a long
    episode: on train episodes the BC policy succeeded 0.57 greedy against 0.27 sampled."""

    def __init__(self, policy: NavPolicy, name: str = "nav", greedy: bool = True) -> None:
        self.policy = policy
        self.name = name
        self.greedy = greedy
        self._hidden = policy.initial_hidden(1)
        self._prev = START_ACTION
        self._rng = np.random.default_rng(0)

    def reset(self, episode: Episode, seed: int) -> None:
        self._hidden = self.policy.initial_hidden(1)
        self._prev = START_ACTION
        self._rng = np.random.default_rng(draw_seed(seed, NAV_AGENT_SALT))

    def propose(self, observation: Observation, ctx: StepContext) -> Proposal:
        rgb = torch.from_numpy(np.ascontiguousarray(observation["rgb"]))[None]
        pg = torch.from_numpy(np.asarray(observation["pointgoal_with_gps_compass"], dtype=np.float32))[None]
        with torch.inference_mode():
            out = self.policy.step(rgb, pg, torch.tensor([self._prev]), self._hidden)
        self._hidden = out.hidden
        probs = out.probs[0].numpy().astype(np.float64)
        probs /= probs.sum()
        action = int(np.argmax(probs)) if self.greedy else int(self._rng.choice(len(probs), p=probs))
        return Proposal(Action(action), action_probs=probs, features=out.visual[0].numpy(),
                        extras={"value": float(out.value[0]), "hidden": out.hidden[:, 0].reshape(-1).numpy()})

    def observe(self, action: Action, by_helper: bool) -> None:
        self._prev = int(action)

    def memory(self) -> tuple[torch.Tensor, int]:
        """The recurrent state and the previous action: with the env's snapshot, all a
        counterfactual future needs to start where this episode stands."""
        return self._hidden.clone(), self._prev

    def restore_memory(self, memory: tuple[torch.Tensor, int]) -> None:
        hidden, prev = memory
        self._hidden, self._prev = hidden.clone(), int(prev)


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

