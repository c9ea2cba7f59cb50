"""The step loop and the headless runner: seeds, workers, columns, what a gate's request does."""

from __future__ import annotations

import csv

import pytest

from app.episode.lockstep import run_episode
from app.episode.loop import EpisodeRun
from app.episode.records import CSV_COLUMNS
from app.roles.agents import build_agent
from app.roles.gates import build_gate
from app.roles.helpers import ExpertHelper
from app.runner import RunSpec, run_many
from app.scenarios.bundled import pooled_episodes, split_path
from app.scenarios.sampling import select_episodes
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv


def test_same_seed_same_episodes_and_results(tmp_path, example_scenario):
    eps = list(example_scenario.episodes)
    a, _ = run_many(eps, 5, 7, RunSpec("random", "random:0.5"), tmp_path / "a")
    b, _ = run_many(eps, 5, 7, RunSpec("random", "random:0.5"), tmp_path / "b")
    assert (tmp_path / "a/episodes.csv").read_text() == (tmp_path / "b/episodes.csv").read_text()
    c, _ = run_many(eps, 5, 8, RunSpec("random", "random:0.5"), None)
    assert [r.row() for r in a] != [r.row() for r in c]


def test_parallel_workers_give_identical_rows(example_scenario):
    eps = list(example_scenario.episodes)
    serial, _ = run_many(eps, 4, 1, RunSpec("random", "random:0.3"), None, workers=1)
    parallel, _ = run_many(eps, 4, 1, RunSpec("random", "random:0.3"), None, workers=2)
    assert [r.row() for r in serial] == [r.row() for r in parallel]


def test_csv_and_summary_columns(tmp_path, example_scenario):
    run_many(list(example_scenario.episodes), 3, 0, RunSpec("expert", "never"), tmp_path)
    with (tmp_path / "episodes.csv").open() as f:
        rows = list(csv.DictReader(f))
    required = ["episode_id", "scenario", "split", "success", "spl", "steps", "agent_steps", "human_steps",
                "interaction_rate", "help_requests", "geodesic_distance", "path_length", "final_distance",
                "collisions", "gate", "seed"]
    assert set(required) <= set(rows[0]) and list(rows[0]) == CSV_COLUMNS
    assert len(rows) == 3
    import json

    s = json.loads((tmp_path / "summary.json").read_text())
    assert {"n_episodes", "success", "spl", "interaction_rate"} <= set(s)


@pytest.mark.slow
def test_random_gate_rate_and_random_agent_fails():
    pool = pooled_episodes(split_path("val"))
    _, s = run_many(pool, 40, 0, RunSpec("random", "random:0.3"), None)
    assert abs(s["interaction_rate_pooled"] - 0.3) < 0.06  # 40 short episodes; the full check uses 100
    _, s = run_many(pool, 40, 0, RunSpec("random", "never"), None)
    assert s["success"] < 0.1 and s["interaction_rate"] == 0.0


def test_gate_draws_are_independent_streams_over_the_same_episodes(example_scenario):
    """``:draw=K`` changes only the gate's coin flips: draw 0 is the stream plain specs use."""
    eps = list(example_scenario.episodes)
    plain, _ = run_many(eps, 4, 3, RunSpec("random", "random:0.5"), None)
    draw0, _ = run_many(eps, 4, 3, RunSpec("random", "random:0.5:draw=0"), None)
    draw1, _ = run_many(eps, 4, 3, RunSpec("random", "random:0.5:draw=1"), None)
    assert [r.row() for r in plain] == [r.row() for r in draw0]
    assert [(r.episode_id, r.seed) for r in draw1] == [(r.episode_id, r.seed) for r in plain]
    assert [r.human_steps for r in draw1] != [r.human_steps for r in plain]
    for bad, says in (("random:0.5:draw=x", "whole number"), ("random:0.5:draw=-1", ">= 0"),
                      ("random:draw=1", "needs a probability")):
        with pytest.raises(ValueError, match=says):
            build_gate(bad, SimConfig())


def test_selection_cycles_and_is_seeded(example_scenario):
    eps = list(example_scenario.episodes)
    plan = select_episodes(eps, 7, 0)
    assert len(plan) == 7 and len({s for _, s in plan}) == 7
    assert [e.episode_id for e, _ in plan] == [e.episode_id for e, _ in select_episodes(eps, 7, 0)]


def test_human_action_only_when_help_requested(example_scenario):
    cfg = SimConfig()
    env = PointNavEnv(example_scenario.episodes, cfg)
    ep = example_scenario.episodes[0]
    run = EpisodeRun(env, ep, 0, build_agent("random", cfg), build_gate("never", cfg))
    with pytest.raises(ValueError):
        run.execute(Action.MOVE_FORWARD)  # the agent acts; a helper's input is refused
    run2 = EpisodeRun(env, ep, 0, build_agent("random", cfg), build_gate("always", cfg))
    with pytest.raises(ValueError):
        run2.execute(None)
    rec = run2.execute(Action.TURN_LEFT)
    assert rec.actor == "human" and rec.help_requested
    env.close()


def test_help_requests_count_contiguous_segments(example_scenario):
    cfg = SimConfig()
    env = PointNavEnv(example_scenario.episodes, cfg)
    rec = run_episode(env, example_scenario.episodes[0], 5, build_agent("expert", cfg), build_gate("random:0.5", cfg),
                      ExpertHelper(cfg), keep_trajectory=True)
    asked = [s.help_requested for s in rec.trajectory]
    segments = sum(1 for i, a in enumerate(asked) if a and (i == 0 or not asked[i - 1]))
    assert rec.help_requests == segments and rec.human_steps == sum(asked)
    assert rec.interaction_rate == pytest.approx(rec.human_steps / rec.steps)
    env.close()
