"""Interventions as data: the on-disk format, recording them headless, exporting a
console recording's, and learning from them (a tiny fine-tune)."""

from __future__ import annotations

import csv
import io
import json
import subprocess
import sys

import numpy as np
import pytest

from app.episode.interventions import (
    FORMAT,
    NO_HELP,
    InterventionError,
    InterventionSet,
    InterventionWriter,
    StepLog,
    describe,
)
from app.roles.takeover import TakeoverConfig
from app.runner import RunSpec, run_many
from app.scenarios.bundled import pooled_episodes
from app.sim.config import Action, SimConfig
from tests.console_harness import EXAMPLE, REPO, ScriptedOperator, in_process_console


def _log(n: int, helped: set[int], seed: int = 0) -> StepLog:
    rng = np.random.default_rng(seed)
    log = StepLog()
    for t in range(n):
        obs = {"rgb": rng.integers(0, 255, (8, 8, 3), dtype=np.uint8),
               "pointgoal_with_gps_compass": rng.normal(size=2).astype(np.float32)}
        log.add(obs, 4 if t == 0 else t % 4, t % 4, t in helped, (t + 1) % 4 if t in helped else None)
    return log


def test_shards_round_trip_and_keep_only_what_teaches(tmp_path):
    eps = [_log(10, {2, 3, 6}, seed=1).episode(source="run", origin="r", episode_id="a", seed=5),
           _log(7, {0}, seed=2).episode(source="session", origin="s1", episode_id="b", seed=6, success=True)]
    assert _log(5, set()).episode(source="run", origin="r", episode_id="c", seed=1) is None  # nothing helped
    assert len(eps[0]) == 7 and len(eps[1]) == 1  # cut after the last helped step
    with InterventionWriter(tmp_path / "iv", shard_episodes=1, gate="g") as w:
        for e in eps:
            w.add(e)
    m = json.loads((tmp_path / "iv" / "manifest.json").read_text())
    assert m["format"] == FORMAT and len(m["shards"]) == 2 and m["gate"] == "g"
    assert m["totals"] == {"episodes": 2, "stored_steps": 8, "interventions": 4}
    back = list(InterventionSet.open([tmp_path / "iv"]).episodes())
    for a, b in zip(eps, back):
        for key in ("rgb", "pointgoal", "prev_action", "proposed", "helper_action", "asked"):
            np.testing.assert_array_equal(getattr(a, key), getattr(b, key))
        assert (a.source, a.origin, a.episode_id, a.seed, a.success) == (b.source, b.origin, b.episode_id, b.seed,
                                                                          b.success)
    assert list(back[0].helped) == [False, False, True, True, False, False, True]
    assert back[0].total_steps == 10  # the episode's length, beyond what is stored
    # Reopened, a folder keeps its shards and adds more (a resumed collection).
    with InterventionWriter(tmp_path / "iv") as w:
        w.add(eps[0])
    assert describe(tmp_path / "iv")["interventions"] == 7 and describe(tmp_path / "iv")["shards"] == 3


def test_bad_folders_are_refused_with_a_reason(tmp_path):
    with pytest.raises(InterventionError, match="not an interventions folder"):
        InterventionSet.open([tmp_path])
    (tmp_path / "manifest.json").write_text('{"format": "something-else/9"}')
    with pytest.raises(InterventionError, match="expected 'askhelp-interventions/1'"):
        InterventionSet.open([tmp_path])
    (tmp_path / "manifest.json").write_text("{not json")
    with pytest.raises(InterventionError, match="unreadable"):
        InterventionSet.open([tmp_path])
    with InterventionWriter(tmp_path / "iv") as w:
        w.add(_log(4, {1}).episode(source="run", origin="r", episode_id="a", seed=1))
    shard = tmp_path / "iv" / "shard-00000.npz"
    shard.write_bytes(shard.read_bytes()[:100])  # truncated
    with pytest.raises(InterventionError, match="damaged shard"):
        list(InterventionSet.open([tmp_path / "iv"]).episodes())


@pytest.mark.parametrize("takeover", ["per-step", "sustained:min=4"])
def test_run_records_every_helped_step_and_changes_no_result(tmp_path, takeover):
    pool = pooled_episodes(EXAMPLE)
    spec = RunSpec("nav", "random:0.3", SimConfig(), TakeoverConfig.parse(takeover))
    plain, _ = run_many(pool, 4, 3, spec, tmp_path / "plain")
    recs, _ = run_many(pool, 4, 3, spec, tmp_path / "rec", interventions=tmp_path / "iv")
    assert (tmp_path / "plain" / "episodes.csv").read_text() == (tmp_path / "rec" / "episodes.csv").read_text()
    assert (tmp_path / "plain" / "summary.json").read_text() == (tmp_path / "rec" / "summary.json").read_text()
    eps = list(InterventionSet.open([tmp_path / "iv"]).episodes())
    helped_runs = [r for r in recs if r.human_steps]
    assert len(eps) == len(helped_runs) and sum(int(e.helped.sum()) for e in eps) == sum(r.human_steps for r in recs)
    for e, r in zip(eps, helped_runs):
        assert e.episode_id == r.episode_id and e.seed == r.seed and e.total_steps == r.steps and e.source == "run"
        assert e.prev_action[0] == 4 and e.helped[-1]
        taken = np.where(e.helped, e.helper_action, e.proposed)
        np.testing.assert_array_equal(e.prev_action[1:], taken[:-1])  # what the policy saw next is what ran
        assert (e.helper_action[~e.helped] == NO_HELP).all() and e.rgb.shape[1:] == (64, 64, 3)
        if takeover == "per-step":
            np.testing.assert_array_equal(e.asked, e.helped)


@pytest.mark.slow
@pytest.mark.timeout(300)
def test_a_console_session_s_help_exports_and_teaches_the_nav_policy(tmp_path):
    """The path from human help: a scripted operator drives a console session when asked,
    the recording's interventions are exported (frames and the agent's proposals
    re-created by replay) and a tiny fine-tune learns from them."""
    db = tmp_path / "session.db"
    with in_process_console(tmp_path, gate="random:0.4", agent="nav", episodes=2, step_rate=30, db=db) as c:
        op = ScriptedOperator(c, EXAMPLE)
        assert c.post("/api/session/start").status_code == 200
        op.drive(lambda s: s["status"] == "finished", timeout=240)
        rows = list(csv.DictReader(io.StringIO(c.http.get("/api/export.csv?steps=true").text)))
    human = [r for r in rows if r["actor"] == "human"]
    assert human, "the operator never drove"
    out = tmp_path / "iv"
    res = subprocess.run([sys.executable, "-m", "app.cli", "interventions", "export", "--db", str(db), "--out",
                          str(out)], capture_output=True, text=True, timeout=240, cwd=REPO)
    assert res.returncode == 0, res.stderr
    assert f"{len(human)} interventions" in res.stdout and "not exported" not in res.stderr
    eps = list(InterventionSet.open([out]).episodes())
    assert {e.source for e in eps} == {"session"}
    for e in eps:
        recorded = [r for r in rows if r["episode_index"] == str(e.episode_index)][: len(e)]
        actions = [int(Action.parse(r["action"])) for r in recorded]
        # The operator's actions are the labels; where the robot drove, the replayed
        # agent proposes exactly what it did live.
        taken = np.where(e.helped, e.helper_action, e.proposed)
        assert list(taken) == actions
        assert list(e.helped) == [r["actor"] == "human" for r in recorded]

    from policies.nav.checkpoint import DEFAULT_CHECKPOINT, load_checkpoint
    from policies.nav.finetune import finetune, tiny_finetune_config

    ck = tmp_path / "nav-ft.pt"
    record = finetune(DEFAULT_CHECKPOINT, [out], ck, tiny_finetune_config(), tmp_path / "cache")
    assert record["interventions"]["helped_steps"] == len(human)
    base, tuned = load_checkpoint(DEFAULT_CHECKPOINT), load_checkpoint(ck)
    assert any(not np.array_equal(a.detach().numpy(), b.detach().numpy())
               for a, b in zip(base.parameters(), tuned.parameters()))
    card = json.loads(ck.with_suffix(".json").read_text())
    assert card["training"]["interventions"]["episodes"] == len(eps)


def test_export_refuses_a_missing_recording(tmp_path):
    res = subprocess.run([sys.executable, "-m", "app.cli", "interventions", "export", "--db",
                          str(tmp_path / "none.db"), "--out", str(tmp_path / "iv")],
                         capture_output=True, text=True, timeout=60, cwd=REPO)
    assert res.returncode == 2 and "no recording at" in res.stderr
    res = subprocess.run([sys.executable, "-m", "app.cli", "interventions", "show", str(tmp_path)],
                         capture_output=True, text=True, timeout=60, cwd=REPO)
    assert res.returncode == 2 and "not an interventions folder" in res.stderr
