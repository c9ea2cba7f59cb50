"""``askhelp table2`` end to end on one episode per run: every family swept, the operator
figures recomputed from each run's CSV, the interpolation at the target success and at
the scarce budget, and a rebuild that reruns nothing."""

from __future__ import annotations

import csv
import json

import pytest

from app import metrics
from app.experiments.table2 import (
    DRAWS,
    FAMILIES,
    build_table2,
    family_key,
    frontier,
    interpolate_at,
    operator_figures,
    success_at,
    sweep,
)


def test_interpolation_on_a_sweep():
    pts = [(10.0, 0.6), (20.0, 0.8), (40.0, 0.95)]
    assert interpolate_at(pts, 0.9) == pytest.approx(20 + 0.1 / 0.15 * 20)
    assert interpolate_at(pts, 0.5) == 10.0  # reached at the cheapest point already
    assert interpolate_at(pts, 0.99) is None  # never reached on the sweep
    assert success_at(pts, 15.0) == pytest.approx(0.7) and success_at(pts, 5.0) is None
    assert success_at(pts, 50.0) == 0.95  # more time than the sweep's dearest point


def test_dominated_points_are_off_the_curve():
    """A knob value that costs more time for less success is never what a budget buys:
    through it, the curve would reach 0.90 only at 55.6, not at 53.1."""
    pts = [(50.5, 0.885), (54.8, 0.800), (55.7, 0.915), (59.5, 0.755)]
    assert frontier(pts) == [(50.5, 0.885), (55.7, 0.915)]
    assert interpolate_at(pts, 0.90) == pytest.approx(50.5 + 0.015 / 0.030 * 5.2)
    assert success_at(pts, 54.8) == pytest.approx(0.885 + 4.3 / 5.2 * 0.030)


SMOKE = dict(families=("stuck", "novelty", "random"), lengths=(4, 8), select_openings=(0.36,), openings=(0.36,))
"""A few families at one opening each: every code path of the table, in a few minutes."""


@pytest.fixture(scope="module")
def tiny_table2(tmp_path_factory):
    out = tmp_path_factory.mktemp("table2")
    return out, build_table2("val", episodes=1, seed=0, workers=1, out=out, **SMOKE)


def test_the_sweep_holds_every_family():
    families = {family_key(p.family) for p in sweep()}
    assert families == set(FAMILIES) and len({p.family for p in sweep()}) == 9
    assert all(p.draws == DRAWS for p in sweep() if p.gate.startswith("random") or p.knob == -1.0)
    assert len({p.name for p in sweep()}) == len(sweep())  # every run has its own cache folder
    with pytest.raises(ValueError, match="unknown Table II families"):
        build_table2("val", episodes=1, families=("stuck", "nope"))


def test_the_chosen_families_are_swept_and_written(tiny_table2):
    out, result = tiny_table2
    chosen = [p for p in sweep(result["random_takeover_length"], SMOKE["openings"])
              if family_key(p.family) in SMOKE["families"]]
    assert set(result["families"]) == {p.family for p in chosen}
    with (out / "table2.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(chosen)
    assert (out / "operator-pareto.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "operator min / 100 ep" in (out / "table2.md").read_text()
    stochastic = [p for p in chosen if p.draws > 1]
    assert stochastic and all(p.draws == DRAWS for p in stochastic)
    for p in stochastic:  # each draw is its own cached run
        assert all((out / "runs" / (p.name + (f"-draw{k}" if k else "")) / "episodes.csv").exists()
                   for k in range(DRAWS))


def test_takeover_length_is_chosen_on_train(tiny_table2):
    out, result = tiny_table2
    selection = json.loads((out / "takeovers" / "random-length-train" / "selection.json").read_text())
    assert selection["split"] == "train" and set(selection["runs"]) == {str(n) for n in SMOKE["lengths"]}
    assert result["random_takeover_length"] == selection["chosen_length"] in SMOKE["lengths"]
    chosen = [p for p in sweep(selection["chosen_length"]) if p.family.startswith("random")]
    assert {p.takeover for p in chosen} == {f"sustained:min={selection['chosen_length']},after={selection['chosen_length']}"}


def test_operator_figures_come_from_the_csv(tiny_table2):
    out, _ = tiny_table2
    folder = out / "runs" / "stuck-10"
    figs = operator_figures(folder)
    with (folder / "episodes.csv").open() as f:
        row = next(csv.DictReader(f))
    secs = metrics.operator_seconds(int(row["help_requests"]), int(row["human_steps"]))
    assert figs["operator_minutes_per_100"] == pytest.approx(100 * secs / 60)
    assert float(row["operator_seconds"]) == pytest.approx(secs)
    spec = json.loads((folder / "spec.json").read_text())
    assert spec["takeover"].startswith("sustained") and spec["gate"] == "stuck:10"


def test_rebuild_reuses_every_cached_run(tiny_table2):
    out, result = tiny_table2
    stamps = {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")}
    before = (out / "table2.csv").read_bytes()
    again = build_table2("val", episodes=1, seed=0, workers=1, out=out, **SMOKE)
    assert {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")} == stamps
    assert (out / "table2.csv").read_bytes() == before
    assert json.dumps(again["families"]) == json.dumps(result["families"])
