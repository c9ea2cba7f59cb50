"""Help gates: at each step, does the helper act instead of the agent?

``never`` is the fully autonomous baseline, ``always`` hands every step to the helper,
``random:P`` asks with probability P (``random:P:draw=K``: an independent draw). The
learned interaction policy and the uncertainty baselines register themselves from
:mod:`policies.gate`.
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
    """Asks with a fixed probability per step: the control for "asking at the right moments".

    ``draw`` picks an independent stream of coin flips over the same episodes and seeds:
    one random run's success moves by several points between draws, so a comparison
    against it is made over several draws (draw 0 is the stream every earlier run used)."""

    def __init__(self, p: float, draw: int = 0) -> None:
        if not 0.0 <= p <= 1.0:
            raise ValueError(f"random gate probability must be in [0, 1], got {p}")
        self.p = p
        self.draw = draw
        self.name = f"random:{p:g}" + (f":draw={draw}" if draw else "")
        self._rng = np.random.default_rng(0)

    def reset(self, episode: Episode, seed: int) -> None:
        # Offset the seed so the gate's draws are independent of a random agent's.
        self._rng = np.random.default_rng(draw_seed(seed, 0x9A7E, self.draw))

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        return bool(self._rng.random() < self.p)


def draw_seed(seed: int, salt: int, draw: int) -> list[int]:
    """The per-episode seed of a stochastic gate; draw 0 keeps the two-part seed of old runs."""
    return [seed, salt] if draw == 0 else [seed, salt, draw]


def split_draw(arg: str | None) -> tuple[str | None, int]:
    """Strip a trailing ``:draw=K`` from a gate argument."""
    if arg is None:
        return None, 0
    head, _, tail = arg.rpartition(":") if ":" in arg else ("", "", arg)
    if not tail.startswith("draw="):
        return arg, 0
    try:
        draw = int(tail[len("draw="):])
    except ValueError:
        raise ValueError(f"draw must be a whole number, got {tail!r}") from None
    if draw < 0:
        raise ValueError(f"draw must be >= 0, got {draw}")
    return (head or None), draw


GateFactory = Callable[[str | None, SimConfig], HelpGate]


def _random_gate(arg: str | None, config: SimConfig) -> HelpGate:
    """``random:P`` or ``random:P:draw=K``."""
    arg, draw = split_draw(arg)
    if arg is None:
        raise ValueError("the random gate needs a probability, e.g. random:0.3")
    try:
        p = float(arg)
    except ValueError:
        raise ValueError(f"random gate probability must be a number, got {arg!r}") from None
    return RandomGate(p, draw)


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
