"""``adaptive:TARGET``: a gate whose ask threshold keeps a success target online.

Why: the console's default and the deploy-calibrated thresholds fall below their success
in a new building (Table III on transfer: the default 0.860, ``calibrated:0.90`` 0.750).
This gate wraps a gate that reads a score against a threshold and moves that threshold
after every finished episode by the online rule of :mod:`app.roles.online_threshold`, whose
long-run bound holds for any sequence of episodes (its docstring states the bound, its
assumption and what it does not promise).

``adaptive:TARGET[:over=SCORE][:step=ETA][:start=TAU]``:

- ``over`` names the score: ``default`` (the shipped pair's gate, the default), ``handover``
  (the handover-aware gate, greedy) or ``counterfactual`` (the value of help per
  operator-second);
- ``start``: the first episode's threshold; by default the score's deploy calibration
  (the shipped pair's operating point, the counterfactual model's conformal threshold for
  TARGET), or, for the handover-aware gate, which has none, P(ask) > P(proceed) (0.5);
- ``step``: set from the bound alone (its slack at most 0.05 after 1,000 episodes,
  :func:`app.roles.online_threshold.default_step`), so no split's outcomes choose it.

The rule follows the order in which one robot plays its episodes: a *stream*. Headless,
the runner plays such a gate stream by stream (``app.episode.lockstep``): each stream starts
from ``start`` (:meth:`AdaptiveGate.begin_stream`) and is told each outcome in order
(:meth:`AdaptiveGate.episode_ended`); every record carries the threshold it was played at.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from app.roles.gates import StopCheck, build_gate, prepare_gates
from app.roles.online_threshold import OnlineThreshold, default_step
from app.roles.protocols import HelpGate, Observation, Proposal, StepContext
from app.scenarios.loader import Episode
from app.sim.config import SimConfig
from policies.gate.counterfactual_gate import CounterfactualGate, calibrated_threshold
from policies.gate.gates import LearnedGate

SCORES = ("default", "handover", "counterfactual")


@dataclass(frozen=True)
class _Knob:
    """Where a gate keeps its threshold, and the range from always asking to never."""

    attr: str
    lo: float
    hi: float


def _scored(gate: HelpGate) -> tuple[HelpGate, _Knob]:
    """The gate whose threshold moves (inside a stop check), and its knob."""
    inner = gate.inner if isinstance(gate, StopCheck) else gate
    if isinstance(inner, LearnedGate):
        if inner.sample:
            raise ValueError("an adaptive gate moves a threshold: its learned gate must be greedy")
        return inner, _Knob("ask_above", 0.0, 1.0)
    if isinstance(inner, CounterfactualGate):
        top = 1.0 / inner.cost_s  # the score is a gain in success probability per operator-second
        return inner, _Knob("ask_above", -top, top)
    raise ValueError(f"{gate.name}: not a gate with an ask threshold an adaptive gate can move")


class AdaptiveGate:
    """A thresholded gate with its threshold set per episode by an :class:`OnlineThreshold`."""

    def __init__(self, inner: HelpGate, target: float, start: float | None = None, step: float | None = None,
                 name: str | None = None) -> None:
        self.inner = inner
        self._scored, self._knob = _scored(inner)
        begin = float(getattr(self._scored, self._knob.attr)) if start is None else float(start)
        self.start, self.target = begin, float(target)
        self.step = default_step(begin, self._knob.lo, self._knob.hi) if step is None else float(step)
        self.control = self._fresh()
        self.name = name or f"adaptive:{target:g}"
        self.threshold_in_force: float | None = None

    def step_for_horizon(self, episodes: int) -> float:
        """The step the bound gives for a stream of ``episodes`` (its slack 0.05 after them)."""
        return default_step(self.start, self._knob.lo, self._knob.hi, episodes=episodes)

    def _fresh(self) -> OnlineThreshold:
        return OnlineThreshold(self.target, self.start, self.step, self._knob.lo, self._knob.hi)

    def __getattr__(self, name: str):  # the wrapped gate's readings (last_p_ask, path) read through
        if name == "inner":
            raise AttributeError(name)
        return getattr(self.inner, name)

    def begin_stream(self) -> None:
        """A new stream of episodes (another robot, another order): back to ``start``."""
        self.control = self._fresh()

    def reset(self, episode: Episode, seed: int) -> None:
        self.threshold_in_force = self.control.tau
        setattr(self._scored, self._knob.attr, self.control.tau)
        self.inner.reset(episode, seed)

    def episode_ended(self, success: bool) -> None:
        """The finished episode's outcome: the threshold moves for the next one."""
        self.control.update(success)

    def retarget(self, target: float) -> None:
        """Keep another success target from the next episode on (a coordinator's change):
        the threshold goes on from where it is. With targets that change, the bound holds
        with the targets' mean failure rate in place of ``alpha`` (each step's update uses
        the target in force), so the long run keeps the average of what was asked."""
        if target != self.target:
            probe = OnlineThreshold(target, self.control.tau, self.step, self._knob.lo, self._knob.hi)
            self.target = self.control.target = probe.target

    def resume_after(self, threshold: float, success: bool) -> None:
        """Continue a stream that was cut off (a console that crashed and resumed): the
        last recorded episode's threshold and outcome give exactly the threshold the
        stream would have gone on with, so a resume never starts the threshold afresh."""
        self.control.tau = min(max(float(threshold), self._knob.lo), self._knob.hi)
        self.control.update(success)

    @staticmethod
    def prepare_many(gates: Sequence[AdaptiveGate], observations: Sequence[Observation],
                     proposals: Sequence[Proposal], contexts: Sequence[StepContext]) -> None:
        prepare_gates([g.inner for g in gates], observations, proposals, contexts)

    def ask(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        asked = bool(self.inner.ask(observation, proposal, ctx))
        return asked or self.control.asks_always  # at the range's foot every step is helped (the bound's premise)

    def release(self, observation: Observation, proposal: Proposal, ctx: StepContext) -> bool:
        release = getattr(self.inner, "release", None)
        released = bool(release(observation, proposal, ctx)) if release is not None else False
        return released and not self.control.asks_always


def _inner_spec(score: str, target: float) -> str:
    if score == "default":
        from policies.defaults import default_policies

        return default_policies()[1]
    if score == "handover":
        from policies.resources import HANDOVER_GATE

        return f"learned:{HANDOVER_GATE}:greedy"
    from policies.gate.counterfactual_gate import COUNTERFACTUAL_GATE
    from policies.resources import CHECKPOINTS

    try:
        ask = calibrated_threshold(CHECKPOINTS / COUNTERFACTUAL_GATE, target)
    except ValueError:  # a target deploy cannot certify: start from the 0.90 calibration
        ask = calibrated_threshold(CHECKPOINTS / COUNTERFACTUAL_GATE, 0.90)
    return f"counterfactual:ask={ask:g}"


def build_adaptive_gate(arg: str | None, config: SimConfig) -> AdaptiveGate:
    """``adaptive:TARGET[:over=SCORE][:step=ETA][:start=TAU]`` (module docstring)."""
    parts = [p for p in (arg or "").split(":") if p]
    example = "adaptive:0.9 or adaptive:0.9:over=handover"
    if not parts:
        raise ValueError(f"the adaptive gate needs a success target, e.g. {example}")
    try:
        target = float(parts[0])
    except ValueError:
        raise ValueError(f"adaptive gate: the target must be a number, got {parts[0]!r} ({example})") from None
    knobs: dict[str, str] = {}
    for p in parts[1:]:
        key, eq, value = p.partition("=")
        if not eq or key not in ("over", "step", "start"):
            raise ValueError(f"adaptive gate: unknown option {p!r} (over=, step=, start=)")
        knobs[key] = value
    score = knobs.get("over", "default")
    if score not in SCORES:
        raise ValueError(f"adaptive gate: over= must be one of {', '.join(SCORES)}, got {score!r}")
    try:
        step = float(knobs["step"]) if "step" in knobs else None
        start = float(knobs["start"]) if "start" in knobs else None
    except ValueError:
        raise ValueError("adaptive gate: step= and start= need numbers") from None
    if score == "handover" and start is None:
        start = 0.5
    inner = build_gate(_inner_spec(score, target), config)
    name = "adaptive:" + ":".join(parts)
    return AdaptiveGate(inner, target, start=start, step=step, name=name)
