"""The procedural generator and the committed splits."""

from __future__ import annotations

import math

import gymnasium as gym
import pytest

from app.scenarios.bundled import split_episodes, split_path
from app.scenarios.generator import generate_split
from app.scenarios.loader import load_scenarios
from app.scenarios.navgrid import NavGrid
from app.scenarios.validate import validate_path
from app.sim.config import SimConfig

NAV = SimConfig().navigability()


@pytest.mark.parametrize("style", ["train", "val", "transfer"])
def test_generated_files_validate_and_follow_habitat_filters(tmp_path, style):
    files = generate_split(style, tmp_path, scenes=1, episodes_per_scene=8, seed=5, **NAV)
    problems, n_files, n_eps = validate_path(tmp_path, **NAV)
    assert problems == [] and n_files == 1 and n_eps == 8
    sc = load_scenarios(tmp_path)[0]
    assert sc.scene.walls and sc.split == style
    grid = NavGrid(sc.scene, **NAV)
    for ep in sc.episodes:
        geo = grid.geodesic_distance(ep.start, ep.goal)
        assert geo >= 1.0 and math.isfinite(geo)
    assert files[0].read_text().startswith("# generated")


def test_generator_is_deterministic(tmp_path):
    a = generate_split("val", tmp_path / "a", 1, 4, seed=9, **NAV)[0].read_text()
    b = generate_split("val", tmp_path / "b", 1, 4, seed=9, **NAV)[0].read_text()
    c = generate_split("val", tmp_path / "c", 1, 4, seed=10, **NAV)[0].read_text()
    assert a == b and a != c


def test_split_sizes():
    train = load_scenarios(split_path("train"))
    val = load_scenarios(split_path("val"))
    transfer = load_scenarios(split_path("transfer"))
    assert len(train) >= 30
    assert len(val) >= 10 and sum(len(s.episodes) for s in val) >= 200
    fixed = [s for s in transfer if s.name == "stata-fixed"]
    assert len(fixed) == 1 and len(fixed[0].episodes) == 14
    assert sum(len(s.episodes) for s in transfer) - 14 >= 100
    assert {s.split for s in train} == {"train"} and {s.split for s in val} == {"val"}
    # unseen layouts: no scene is shared between the splits
    keys = lambda scs: {e.scene_key for s in scs for e in s.episodes}  # noqa: E731
    assert not (keys(train) & keys(val)) and not (keys(train) & keys(transfer))


# transfer's large office floors make its case the slow one
@pytest.mark.parametrize("split", ["train", "val", pytest.param("transfer", marks=pytest.mark.slow)])
def test_most_episodes_are_not_straight_lines(split):
    eps = split_episodes(split)[::5]
    ratios = []
    for ep in eps:
        grid = NavGrid(ep.scene, **NAV)
        ratios.append(grid.geodesic_distance(ep.start, ep.goal) / math.dist(ep.start, ep.goal))
    assert sum(r >= 1.1 for r in ratios) / len(ratios) >= 0.9


def test_val_is_harder_than_train():
    """HM3D-like val: more clutter per square metre and longer paths than MP3D-like train."""
    def stats(split):
        scs = load_scenarios(split_path(split))
        area = sum(s.scene.size[0] * s.scene.size[1] for s in scs)
        clutter = sum(len(s.scene.obstacles) for s in scs) / area
        eps = [e for s in scs for e in s.episodes]
        return clutter, sum(math.dist(e.start, e.goal) for e in eps) / len(eps)
    (c_train, d_train), (c_val, d_val) = stats("train"), stats("val")
    assert c_val > 1.3 * c_train and d_val > d_train


def test_gymnasium_make_on_a_split():
    env = gym.make("askhelp/PointNav-v0", split="val")
    obs, info = env.reset(seed=0)
    assert obs["rgb"].shape == (64, 64, 3) and info["episode_id"].startswith("val-")
    env.close()


@pytest.mark.slow
def test_deploy_split_is_val_like_and_disjoint_from_every_other_split():
    """Where the robot is deployed and helped (``askhelp improve``): at least 24 scenes and
    600 episodes in val's style, sharing no layout, scene seed or episode with val (which
    is never trained on), train or transfer."""
    deploy = load_scenarios(split_path("deploy"))
    assert len(deploy) >= 24 and sum(len(s.episodes) for s in deploy) >= 600
    assert {s.split for s in deploy} == {"deploy"}
    keys = lambda split: {e.scene_key for s in load_scenarios(split_path(split)) for e in s.episodes}  # noqa: E731
    walls = lambda split: {repr(s.scene.walls) for s in load_scenarios(split_path(split))}  # noqa: E731
    for other in ("val", "train", "transfer"):
        assert not (keys("deploy") & keys(other)), other
        assert not (walls("deploy") & walls(other)), other
    ids = lambda split: {e.episode_id for e in split_episodes(split)}  # noqa: E731
    assert not (ids("deploy") & ids("val"))
    # val's style: as cluttered per square metre as val, more than train
    def clutter(split):
        scs = load_scenarios(split_path(split))
        return sum(len(s.scene.obstacles) for s in scs) / sum(s.scene.size[0] * s.scene.size[1] for s in scs)
    assert clutter("deploy") > 1.3 * clutter("train") and abs(clutter("deploy") / clutter("val") - 1) < 0.25
    headers = {(split_path("deploy") / f"{s.name}.yaml").read_text().splitlines()[0] for s in deploy}
    assert all("--style val --seed 404" in h for h in headers)


@pytest.mark.slow
def test_test_split_is_sealed_val_like_and_disjoint_from_every_other_split(tmp_path):
    """For final reports only (app.tools.sealed): as many scenes and episodes as val, in val's
    style with a seed no other split used (505), sharing no layout, scene or episode with
    any other split; ``askhelp scenarios bundle`` writes it back byte for byte."""
    test = load_scenarios(split_path("test"))
    val = load_scenarios(split_path("val"))
    assert len(test) == len(val) == 12
    assert sum(len(s.episodes) for s in test) == sum(len(s.episodes) for s in val) == 240
    assert {s.split for s in test} == {"test"} and {e.split for e in split_episodes("test")} == {"test"}
    keys = lambda split: {e.scene_key for s in load_scenarios(split_path(split)) for e in s.episodes}  # noqa: E731
    walls = lambda split: {repr(s.scene.walls) for s in load_scenarios(split_path(split))}  # noqa: E731
    ids = lambda split: {e.episode_id for e in split_episodes(split)}  # noqa: E731
    routes = lambda split: {(tuple(e.start), tuple(e.goal)) for e in split_episodes(split)}  # noqa: E731
    for other in ("val", "train", "transfer", "deploy"):
        assert not (keys("test") & keys(other)), other
        assert not (walls("test") & walls(other)), other
        assert not (ids("test") & ids(other)), other
        assert not (routes("test") & routes(other)), other

    def clutter(split):
        scs = load_scenarios(split_path(split))
        return sum(len(s.scene.obstacles) for s in scs) / sum(s.scene.size[0] * s.scene.size[1] for s in scs)
    assert clutter("test") > 1.3 * clutter("train") and abs(clutter("test") / clutter("val") - 1) < 0.25
    headers = {(split_path("test") / f"{s.name}.yaml").read_text().splitlines()[0] for s in test}
    assert all("--style val --seed 505" in h for h in headers)
    # The committed files are the generator's (one scene regenerated: each scene has its own stream).
    again = generate_split("val", tmp_path, 1, 20, seed=505, split_label="test", name_prefix="test", **NAV)[0]
    assert again.read_bytes() == (split_path("test") / "test-000.yaml").read_bytes()
