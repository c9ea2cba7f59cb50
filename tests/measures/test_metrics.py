"""The paper's measures: SPL, interaction rate, efficiency, success."""

from __future__ import annotations

import math

import pytest

from app.measures import metrics


def test_metrics_definitions():
    assert metrics.spl(True, 5.0, 10.0) == 0.5
    assert metrics.spl(True, 5.0, 4.0) == 1.0
    assert metrics.spl(False, 5.0, 5.0) == 0.0
    assert metrics.interaction_rate(3, 10) == 0.3
    assert metrics.efficiency(0.906, 0.523, 0.300) == pytest.approx(1.277, abs=1e-3)  # the paper's Table I
    assert math.isnan(metrics.efficiency(0.9, 0.5, 0.0))
    assert metrics.success(True, 0.2) and not metrics.success(True, 0.3) and not metrics.success(False, 0.0)
