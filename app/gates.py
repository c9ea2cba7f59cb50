"""Help gates: at each step, does the helper act instead of the agent?

``never`` is the fully autonomous baseline, ``always`` hands every step to the helper,
``random:P`` asks with probability P. The learned interaction policy and the
uncertainty baselines register themselves from :mod:`policies.gate`.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from app.policy_api import HelpGate, Observation, Proposal, StepContext
from app.scenarios.loader import Episode
from app.sim.config import SimConfig


class NeverGate:
    name = "never"

    def reset(self, episode: Episode, seed: int) -> None:
        pass

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        return False


class AlwaysGate:
    name = "always"

    def reset(self, episode: Episode, seed: int) -> None:
        pass

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        return True


class RandomGate:
    """Asks with a fixed probability per step: the control for "asking at the right moments"."""

    def __init__(self, p: float) -> None:
        if not 0.0 <= p <= 1.0:
            raise ValueError(f"random gate probability must be in [0, 1], got {p}")
        self.p = p
        self.name = f"random:{p:g}"
        self._rng = np.random.default_rng(0)

    def reset(self, episode: Episode, seed: int) -> None:
        # Offset the seed so the gate's draws are independent of a random agent's.
        self._rng = np.random.default_rng([seed, 0x9A7E])

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        return bool(self._rng.random() < self.p)


GateFactory = Callable[[str | None, SimConfig], HelpGate]


def _random_gate(arg: str | None, config: SimConfig) -> HelpGate:
    if arg is None:
        raise ValueError("the random gate needs a probability, e.g. random:0.3")
    try:
        p = float(arg)
    except ValueError:
        raise ValueError(f"random gate probability must be a number, got {arg!r}") from None
    return RandomGate(p)


_GATES: dict[str, GateFactory] = {
    "never": lambda arg, cfg: NeverGate(),
    "always": lambda arg, cfg: AlwaysGate(),
    "random": _random_gate,
}


def register_gate(name: str, factory: GateFactory) -> None:
    _GATES[name] = factory


def _load_plugins() -> None:
    try:
        import policies.gate.gates  # noqa: F401
    except ImportError:
        pass


def gate_names() -> list[str]:
    _load_plugins()
    return sorted(_GATES)


def build_gate(spec: str, config: SimConfig) -> HelpGate:
    """Build a gate from ``NAME`` or ``NAME:ARG`` (e.g. ``random:0.3``)."""
    name, _, arg = spec.partition(":")
    if name not in _GATES:
        _load_plugins()
    if name not in _GATES:
        raise ValueError(f"unknown gate {spec!r}; choose from {', '.join(gate_names())}")
    return _GATES[name](arg or None, config)
