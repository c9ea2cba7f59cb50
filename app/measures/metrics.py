"""Every evaluation metric askhelp reports, each defined once beside its reference.

Training, the headless runner, the table scripts and the console all import from
here, so a figure means the same thing wherever it appears.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np


def success(called_stop: bool, euclidean_distance_to_goal: float, success_distance: float = 0.25) -> bool:
    """PointNav success (Anderson et al. 2018; the paper's Results, item 2): the agent
    executes ``stop`` less than ``success_distance`` metres from the goal."""
    return bool(called_stop and euclidean_distance_to_goal <= success_distance)


def success_rate(successes: Iterable[bool]) -> float:
    """The fraction of episodes that succeeded (the paper's "Success" column, over
    :func:`success` per episode); nan when there are none."""
    return mean(float(bool(s)) for s in successes)


def spl(succeeded: bool, geodesic_distance: float, path_length: float) -> float:
    """Success weighted by Path Length (Anderson et al. 2018, "On Evaluation of Embodied
    Navigation Agents"): S * l / max(p, l), where l is the geodesic (shortest-path)
    distance from start to goal and p the length of the path actually taken."""
    if not succeeded:
        return 0.0
    if geodesic_distance <= 0:
        return 1.0
    return float(geodesic_distance / max(path_length, geodesic_distance))


def interaction_rate(human_actions: int, total_actions: int) -> float:
    """The paper's human contribution: human actions h over all actions h + a, per episode."""
    if total_actions <= 0:
        return 0.0
    return human_actions / total_actions


def action_entropy(probs: Iterable[float] | np.ndarray) -> float:
    """Shannon entropy H(p) = -sum p ln p, in nats, of the navigation policy's action
    distribution: the explicit-uncertainty criterion of the entropy gate (a baseline from
    the paper's related work), at most ln 4 = 1.386 over the four actions. Probabilities
    are clipped to [1e-12, 1] so that an impossible action adds (almost) nothing."""
    p = np.clip(np.asarray(probs, dtype=np.float64), 1e-12, 1.0)
    return float(-(p * np.log(p)).sum())


def efficiency(success_rate: float, baseline_success_rate: float, mean_interaction_rate: float) -> float:
    """The paper's efficiency xi: the gain in success over the autonomous baseline divided
    by the rate of human contribution. Undefined (nan) when nobody ever helped."""
    if mean_interaction_rate <= 0:
        return math.nan
    return (success_rate - baseline_success_rate) / mean_interaction_rate


def mean(values: Iterable[float]) -> float:
    """The arithmetic mean, summed in order, so that every caller gets the same last digit
    (numpy sums long arrays pairwise); nan for no values."""
    vals = list(values)
    return float(sum(vals) / len(vals)) if vals else math.nan


def mean_over_draws(draws: Sequence[Mapping[str, float]]) -> dict[str, float]:
    """Each figure's :func:`mean` over a point's draws (its runs on the same episodes and
    seeds, apart from the gate's own coin flips): what a table row of several draws reports."""
    return {k: mean(d[k] for d in draws) for k in draws[0]}


# -- what help costs a person ---------------------------------------------------------------

@dataclass(frozen=True)
class OperatorModel:
    """Seconds a person spends on help: a context switch for every handover (notice the
    request, orient in the frame, get hands to the keys) and a press for every action.

    The defaults come from the Keystroke-Level Model (Card, Moran and Newell, "The
    Keystroke-Level Model for User Performance Time with Interactive Systems", CACM
    1980): a switch is M + H + R, mental preparation 1.35 s, homing onto the keys
    0.4 s, and reading a new egocentric frame before the first press (taken as another
    M, 1.35 s); an action is K + a glance at the moved view, an average typist's
    keystroke 0.28 s plus the 0.25 s the console's held keys repeat at. ``askhelp
    operator-model --db FILE`` fits both from a real operator's recording, so results
    can be recomputed with that person's figures."""

    t_switch_s: float = 3.1
    t_action_s: float = 0.53


OPERATOR = OperatorModel()


def operator_model(t_switch_s: float | None = None, t_action_s: float | None = None) -> OperatorModel:
    """The operator model with either figure replaced (a table re-read at another
    handover cost: ``--t-switch`` / ``--t-action``); both None: :data:`OPERATOR`."""
    for name, v in (("T_switch", t_switch_s), ("T_action", t_action_s)):
        if v is not None and not (math.isfinite(v) and v >= 0):
            raise ValueError(f"{name} must be a number of seconds >= 0, got {v}")
    return OperatorModel(OPERATOR.t_switch_s if t_switch_s is None else float(t_switch_s),
                         OPERATOR.t_action_s if t_action_s is None else float(t_action_s))


def model_suffix(model: OperatorModel) -> str:
    """What a table file's name gains when it is read with another operator model, so the
    shipped model's table is never overwritten: ``-tswitch10`` / ``-taction0.4``."""
    return (("" if model.t_switch_s == OPERATOR.t_switch_s else f"-tswitch{model.t_switch_s:g}")
            + ("" if model.t_action_s == OPERATOR.t_action_s else f"-taction{model.t_action_s:g}"))


def mean_takeover_length(human_actions: int, handovers: int) -> float:
    """Helper actions per handover: how long each summons of the helper lasts (0 when
    the helper was never summoned)."""
    return human_actions / handovers if handovers > 0 else 0.0


def operator_seconds(handovers: int, human_actions: int, model: OperatorModel = OPERATOR) -> float:
    """Operator time = handovers x T_switch + human actions x T_action. The paper's
    interaction rate counts actions only; this also charges every context switch, which
    is what makes many short summonses expensive for a person."""
    return handovers * model.t_switch_s + human_actions * model.t_action_s


def cheapest_reaching(points: Mapping, target: float, success: str = "success",
                      cost: str = "operator_seconds") -> object:
    """The operating point rule a calibration on deploy uses: of ``points`` (key -> figures),
    the key whose ``success`` reaches ``target`` at the least ``cost``; if none reaches it,
    the most successful (on a tie, the cheaper). Why one rule: improve's operating point and
    Table IV's starts are both chosen this way, and two copies would drift apart."""
    good = [k for k, v in points.items() if round(v[success], 9) >= round(target, 9)]
    if good:
        return min(good, key=lambda k: points[k][cost])
    return max(points, key=lambda k: (points[k][success], -points[k][cost]))
