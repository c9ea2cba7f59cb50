"""``askhelp table1`` end to end on two episodes: the files it writes, the matched
comparison over several draws, and the cache that lets the committed table rebuild
without rerunning anything."""

from __future__ import annotations

import csv
import json
import shutil

import pytest

from app.experiments.table1 import LAMBDAS, MATCHED_DRAWS, build_table1


@pytest.fixture(scope="module")
def tiny_table(tmp_path_factory, repo_root):
    out = tmp_path_factory.mktemp("table1")
    # The train-split thresholds are keyed by the nav and novelty checkpoints; reusing the
    # committed file skips their 40-episode calibration, which a changed key would redo.
    shutil.copy(repo_root / "results" / "thresholds.json", out / "thresholds.json")
    result = build_table1("val", episodes=2, seed=0, workers=1, out=out, sweeps=True)
    return out, result


def test_table_rows_and_files(tiny_table):
    out, result = tiny_table
    with (out / "table1.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert [r["lambda_h"] for r in rows] == ["autonomous"] + [f"{lam}" for lam in LAMBDAS]
    assert set(rows[0]) == {"lambda_h", "spl", "success", "interaction_rate", "xi"}
    assert float(rows[0]["interaction_rate"]) == 0.0 and rows[0]["xi"] == ""
    assert (out / "pareto.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    md = (out / "table1.md").read_text()
    assert "| λ_h |" in md and f"mean of {MATCHED_DRAWS} draws" in md
    for r in json.loads((out / "table1.json").read_text())["table"][1:]:
        assert 0.0 <= r["success"] <= 1.0 and 0.0 <= r["interaction_rate"] <= 1.0


def test_matched_comparison_averages_independent_draws(tiny_table):
    out, result = tiny_table
    cmp_ = result["comparison"]
    learned, rnd = cmp_["learned_lh0.5"], cmp_["random_matched"]
    assert len(learned["draws"]) == len(rnd["draws"]) == MATCHED_DRAWS
    assert learned["draws"][0]["gate"] == "learned:policies/checkpoints/gate-lh0.5.pt"
    assert [d["gate"].rsplit(":", 1)[-1] for d in learned["draws"][1:]] == [
        f"draw={k}" for k in range(1, MATCHED_DRAWS)]
    rate = sum(d["interaction_rate"] for d in learned["draws"]) / MATCHED_DRAWS
    assert learned["interaction_rate"] == pytest.approx(rate)
    assert rnd["gate"] == f"random:{rate:.3f}"
    assert rnd["success"] == pytest.approx(sum(d["success"] for d in rnd["draws"]) / MATCHED_DRAWS)
    assert cmp_["learned_minus_random"] == pytest.approx(learned["success"] - rnd["success"])
    with (out / "pareto.csv").open() as f:
        fams = [r["family"] for r in csv.DictReader(f)]
    assert fams.count("learned_draw") == fams.count("random_matched_draw") == MATCHED_DRAWS
    assert fams.count("learned") == len(LAMBDAS) and fams.count("autonomous") == 1


def test_rebuild_reuses_every_cached_run(tiny_table):
    out, result = tiny_table
    stamps = {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")}
    assert len(stamps) >= 1 + len(LAMBDAS) + 2 * MATCHED_DRAWS - 1
    before = (out / "table1.csv").read_bytes(), (out / "pareto.csv").read_bytes()
    again = build_table1("val", episodes=2, seed=0, workers=1, out=out, sweeps=True)
    assert {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")} == stamps
    assert ((out / "table1.csv").read_bytes(), (out / "pareto.csv").read_bytes()) == before
    assert json.dumps(again["comparison"]) == json.dumps(result["comparison"])  # NaN-safe
