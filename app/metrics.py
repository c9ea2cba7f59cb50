"""Every evaluation metric askhelp reports, each defined once beside its reference.

Training, the headless runner, the table scripts and the console all import from
here, so a figure means the same thing wherever it appears.
"""

from __future__ import annotations

import math
from collections.abc import Iterable


def success(called_stop: bool, euclidean_distance_to_goal: float, success_distance: float = 0.25) -> bool:
    """PointNav success (Anderson et al. 2018; the paper's Results, item 2): the agent
    executes ``stop`` less than ``success_distance`` metres from the goal."""
    return bool(called_stop and euclidean_distance_to_goal <= success_distance)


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


def efficiency(success_rate: float, baseline_success_rate: float, mean_interaction_rate: float) -> float:
    """The paper's efficiency xi: the gain in success over the autonomous baseline divided
    by the rate of human contribution. Undefined (nan) when nobody ever helped."""
    if mean_interaction_rate <= 0:
        return math.nan
    return (success_rate - baseline_success_rate) / mean_interaction_rate


def mean(values: Iterable[float]) -> float:
    vals = list(values)
    return float(sum(vals) / len(vals)) if vals else math.nan
