"""The navigation policy stepping many environments as one batch.

Training the interaction policy needs hundreds of thousands of steps, and a batch-1
forward pass per environment would dominate them. :class:`BatchedNav` runs one
forward pass for every environment slot, and hands each slot's result to a
per-slot :class:`SlotAgent`, which plugs into :class:`app.episode.loop.EpisodeRun`
like any other agent: the step loop, its counting and its records stay the ones
used everywhere else.
"""

from __future__ import annotations

import numpy as np
import torch

from app.roles.protocols import Observation, Proposal, StepContext
from app.scenarios.loader import Episode
from app.sim.config import Action
from app.tools.seeds import NAV_AGENT_SALT, draw_seed
from policies.nav.network import NavPolicy
from policies.nav.rollouts import START_ACTION


class BatchedNav:
    def __init__(self, policy: NavPolicy, slots: int, greedy: bool = True) -> None:
        self.policy = policy
        self.greedy = greedy
        self.hidden = policy.initial_hidden(slots)
        self.prev = [START_ACTION] * slots
        self.rng = [np.random.default_rng(0) for _ in range(slots)]
        self.pending: list[Proposal | None] = [None] * slots

    def begin(self, slot: int, seed: int) -> None:
        self.hidden[:, slot] = 0.0
        self.prev[slot] = START_ACTION
        self.rng[slot] = np.random.default_rng(draw_seed(seed, NAV_AGENT_SALT))  # the same stream NavAgent uses
        self.pending[slot] = None

    def forward(self, slots: list[int], observations: list[Observation]) -> None:
        rgb = torch.from_numpy(np.stack([o["rgb"] for o in observations]))
        pg = torch.from_numpy(np.stack([o["pointgoal_with_gps_compass"] for o in observations]).astype(np.float32))
        with torch.inference_mode():
            out = self.policy.step(rgb, pg, torch.tensor([self.prev[s] for s in slots]), self.hidden[:, slots])
        self.hidden[:, slots] = out.hidden
        probs = out.probs.numpy().astype(np.float64)
        visual = out.visual.numpy()
        hidden = out.hidden.permute(1, 0, 2).reshape(len(slots), -1).numpy()  # (B, layers * dim)
        for k, s in enumerate(slots):
            p = probs[k] / probs[k].sum()
            a = int(np.argmax(p)) if self.greedy else int(self.rng[s].choice(len(p), p=p))
            self.pending[s] = Proposal(Action(a), action_probs=p, features=visual[k],
                                       extras={"hidden": hidden[k]})

    def agent(self, slot: int) -> "SlotAgent":
        return SlotAgent(self, slot)


class SlotAgent:
    """One slot of a :class:`BatchedNav`, seen through the Agent protocol."""

    name = "nav"

    def __init__(self, batch: BatchedNav, slot: int) -> None:
        self.batch, self.slot = batch, slot

    def reset(self, episode: Episode, seed: int) -> None:
        self.batch.begin(self.slot, seed)

    def propose(self, observation: Observation, ctx: StepContext) -> Proposal:
        proposal = self.batch.pending[self.slot]
        if proposal is None:
            raise RuntimeError("BatchedNav.forward() must run before the slot's proposal is read")
        self.batch.pending[self.slot] = None
        return proposal

    def observe(self, action: Action, by_helper: bool) -> None:
        self.batch.prev[self.slot] = int(action)
