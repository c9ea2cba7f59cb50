"""Help gates: at each step, does the helper act instead of the agent?

``never`` is the fully autonomous baseline, ``always`` hands every step to the helper,
``random:P`` asks with probability P (``random:P:draw=K``: an independent draw). The
learned interaction policy and the uncertainty baselines are ``askhelp.gates`` entry
points declared by :mod:`policies` (``learned``, ``entropy``, ``novelty``); this module
never imports them. Any gate's spec may end in ``+stop-check`` (:class:`StopCheck`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from app.roles.protocols import HelpGate, Observation, Proposal, StepContext
from app.scenarios.loader import Episode
from app.sim.config import Action, SimConfig
from app.tools.registry import Registry
from app.tools.seeds import RANDOM_GATE_SALT, draw_seed

STOP_CHECK = "+stop-check"
"""The suffix of a gate spec that adds :class:`StopCheck` to the gate."""


class DecidedGate:
    """A gate whose decision is made outside it, and which can record what it is shown.

    ``never`` and ``always`` are this gate with a fixed decision. Batched rollouts
    decide for every slot in one forward pass and set each slot's ``decision`` before
    its step; calibration and fitting runs drive autonomous episodes and need every
    proposal the agent makes, which ``record`` is called with at each step."""

    def __init__(self, name: str = "never", decision: bool = False,
                 record: Callable[[Proposal], None] | None = None) -> None:
        self.name = name
        self.decision = decision
        self.record = record

    def reset(self, episode: Episode, seed: int) -> None:
        pass

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        if self.record is not None:
            self.record(proposal)
        return self.decision

    def release(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        """Under sustained takeovers the same decision read the other way: keep the
        helper driving, or hand back."""
        return not self.decision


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
        self._rng = np.random.default_rng(draw_seed(seed, RANDOM_GATE_SALT, self.draw))

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        return bool(self._rng.random() < self.p)


class StuckGate:
    """Asks once the robot has been stuck: its GPS distance to the goal fell by less than
    ``fell_m`` over the last ``window`` steps (sensed, not privileged). The plain
    baseline a learned gate must beat; it never releases, so with sustained takeovers
    the helper's rule hands back."""

    def __init__(self, window: int = 10, fell_m: float = 0.25) -> None:
        if window < 1:
            raise ValueError(f"the stuck gate's window must be >= 1 step, got {window}")
        self.window, self.fell_m = window, fell_m
        self.name = f"stuck:{window}" + (f":{fell_m:g}" if fell_m != 0.25 else "")

    def reset(self, episode: Episode, seed: int) -> None:
        pass

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        if ctx.recent is None:
            raise ValueError("the stuck gate reads the step loop's recent progress")
        fell = ctx.recent.distance_fell(self.window)
        return fell is not None and fell < self.fell_m


def stops_short(observation: Observation, proposal: Proposal, config: SimConfig) -> bool:
    """The agent proposes STOP where its own goal sensor reads farther from the goal than
    the success radius: an episode it is about to fail, and knows it."""
    return proposal.action == Action.STOP and \
        float(observation["pointgoal_with_gps_compass"][0]) > config.success_distance_m


class StopCheck:
    """A gate that also asks whenever the agent would stop short of the goal
    (:func:`stops_short`), and keeps a takeover open through such a step.

    With help, most failures left are such a STOP, a few centimetres outside the radius
    (66 of the 87 failures of round 3's gate of ``askhelp improve`` over its calibration
    runs on deploy, mostly 0.25-0.35 m out), which the GPS+compass reading shows and no
    learned gate caught: a PPO gate sure to proceed near the goal never tries asking
    there, so it cannot learn that it should. The check has no knob: the radius is the
    task's. The wrapped gate is asked first at every step, so its own draws stay the
    ones it makes unchecked; only a short STOP's step is changed."""

    def __init__(self, inner: HelpGate) -> None:
        self.inner = inner
        self.name = inner.name + STOP_CHECK

    def __getattr__(self, name: str):  # the wrapped gate's knobs (path, certainty) read through
        if name == "inner":  # not yet set (a copy being made): no recursion
            raise AttributeError(name)
        return getattr(self.inner, name)

    def reset(self, episode: Episode, seed: int) -> None:
        self.inner.reset(episode, seed)

    @staticmethod
    def prepare_many(gates: Sequence[StopCheck], observations: Sequence[Observation],
                     proposals: Sequence[Proposal], contexts: Sequence[StepContext]) -> None:
        """The wrapped gates prepare their batch (:func:`prepare_gates`)."""
        prepare_gates([g.inner for g in gates], observations, proposals, contexts)

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        asked = bool(self.inner.ask(observation, proposal, ctx))
        return asked or stops_short(observation, proposal, ctx.config)

    def release(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        release = getattr(self.inner, "release", None)
        released = bool(release(observation, proposal, ctx)) if release is not None else False
        return released and not stops_short(observation, proposal, ctx.config)


def prepare_gates(gates: Sequence[HelpGate], observations: Sequence[Observation],
                  proposals: Sequence[Proposal], contexts: Sequence[StepContext]) -> None:
    """Let gates that read a network forward it once for many episodes' current steps.

    A gate class may declare a static ``prepare_many(gates, observations, proposals,
    contexts)``; the gates of each class are handed to it together, and each then reads
    its own row when it next decides. A gate without one decides alone, as always: this
    is only ever a speed-up, and a gate's decision must be the same either way."""
    groups: dict[type, list[int]] = {}
    for k, g in enumerate(gates):
        if getattr(type(g), "prepare_many", None) is not None:
            groups.setdefault(type(g), []).append(k)
    for kind, members in groups.items():
        kind.prepare_many([gates[k] for k in members], [observations[k] for k in members],  # type: ignore[attr-defined]
                          [proposals[k] for k in members], [contexts[k] for k in members])


def _stuck_gate(arg: str | None, config: SimConfig) -> HelpGate:
    """``stuck:K`` or ``stuck:K:METRES`` (default 10 steps, 0.25 m)."""
    parts = (arg or "10").split(":")
    try:
        window = int(parts[0])
        fell = float(parts[1]) if len(parts) > 1 else 0.25
    except ValueError:
        raise ValueError(f"stuck gate: expected stuck:STEPS[:METRES], got stuck:{arg}") from None
    return StuckGate(window, fell)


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


GATES: Registry[SimConfig, HelpGate] = Registry("gate", "askhelp.gates")
GATES.register("never", lambda arg, cfg: DecidedGate("never", False))
GATES.register("always", lambda arg, cfg: DecidedGate("always", True))
GATES.register("random", _random_gate)
GATES.register("stuck", _stuck_gate)


def gate_names() -> list[str]:
    return GATES.names()


def build_gate(spec: str, config: SimConfig) -> HelpGate:
    """Build a gate from ``NAME`` or ``NAME:ARG`` (e.g. ``random:0.3``), with
    ``+stop-check`` at the end to add :class:`StopCheck`."""
    if spec.endswith(STOP_CHECK):
        return StopCheck(GATES.build(spec[:-len(STOP_CHECK)], config))
    return GATES.build(spec, config)
