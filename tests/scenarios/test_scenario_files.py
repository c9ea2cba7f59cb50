"""Scenario files: the documented form loads; damaged files fail with file, field and reason."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from app.scenarios.loader import ScenarioError, load_scenario
from app.scenarios.validate import validate_path
from app.sim.config import SimConfig

NAV = SimConfig().navigability()

GOOD = textwrap.dedent(
    """\
    format: askhelp-scenario/1
    name: tiny
    split: test
    scene:
      size: [6.0, 4.0]
      walls:
        - [[0, 0], [6, 0]]
        - [[6, 0], [6, 4]]
        - [[6, 4], [0, 4]]
        - [[0, 4], [0, 0]]
        - [[3, 0], [3, 2.8]]
      obstacles:
        - {shape: box, center: [1.5, 3.0], size: [0.8, 0.5, 0.7], yaw_deg: 10}
        - {shape: cylinder, center: [4.5, 1.0], radius: 0.3, height: 1.0}
    episodes:
      - {start: [1.0, 1.0], start_heading_deg: 90, goal: [5.0, 1.0]}
    """
)


def write(tmp_path: Path, text: str, name: str = "s.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "app.cli", *args], capture_output=True, text=True, timeout=300)


def test_documented_example_loads(example_scenario):
    sc = example_scenario
    assert sc.name == "small-flat" and sc.split == "val"
    assert sc.scene.size == (10.0, 8.0)
    assert sc.scene.obstacles[0].yaw_deg == 15
    assert sc.scene.obstacles[1].radius == 0.3
    assert len(sc.episodes) >= 1 and sc.episodes[0].start_heading_deg == 90


def test_good_file_validates(tmp_path):
    problems, n_files, n_eps = validate_path(write(tmp_path, GOOD), **NAV)
    assert problems == [] and (n_files, n_eps) == (1, 1)


DAMAGE = [
    # (description, transform of GOOD, text expected in the message)
    ("bad yaml", lambda s: s.replace("size: [6.0, 4.0]", "size: [6.0, 4.0"), "not valid YAML"),
    ("missing name", lambda s: s.replace("name: tiny\n", ""), "name: Field required"),
    ("mistyped size", lambda s: s.replace("size: [6.0, 4.0]", "size: big"), "scene.size"),
    ("unknown key", lambda s: s.replace("split: test", "split: test\nsplt: x"), "splt"),
    ("wrong format", lambda s: s.replace("askhelp-scenario/1", "askhelp-scenario/9"), "format"),
    ("bad shape", lambda s: s.replace("shape: cylinder", "shape: cone"), "scene.obstacles[1]"),
    ("bad colour", lambda s: s.replace("yaw_deg: 10}", "yaw_deg: 10, color: red}"), "colour"),
    ("start off floor", lambda s: s.replace("start: [1.0, 1.0]", "start: [9.0, 1.0]"), "episodes[0].start"),
    ("no episodes", lambda s: s.split("episodes:")[0] + "episodes: []\n", "episodes"),
    ("not a mapping", lambda s: "- just\n- a list\n", "expected a mapping"),
]


@pytest.mark.parametrize("desc,damage,needle", DAMAGE, ids=[d[0] for d in DAMAGE])
def test_damaged_file_names_file_field_reason(tmp_path, desc, damage, needle):
    path = write(tmp_path, damage(GOOD))
    with pytest.raises(ScenarioError) as err:
        load_scenario(path)
    msg = str(err.value)
    assert str(path) in msg and needle in msg, msg


def test_start_inside_obstacle_is_reported(tmp_path):
    path = write(tmp_path, GOOD.replace("start: [1.0, 1.0]", "start: [1.5, 3.0]"))
    problems, _, _ = validate_path(path, **NAV)
    assert len(problems) == 1
    assert "episodes[0]" in problems[0] and "start" in problems[0] and "inside obstacles[0]" in problems[0]


def test_unreachable_goal_is_reported(tmp_path):
    sealed = GOOD.replace("- [[3, 0], [3, 2.8]]", "- [[3, 0], [3, 4]]")
    problems, _, _ = validate_path(write(tmp_path, sealed), **NAV)
    assert len(problems) == 1 and "unreachable" in problems[0] and "episodes[0]" in problems[0]


def test_validate_cli_fails_cleanly(tmp_path):
    write(tmp_path, GOOD, "a.yaml")
    write(tmp_path, GOOD.replace("name: tiny", "name: tiny2").replace("size: [6.0, 4.0]", "size: [6.0"), "b.yaml")
    write(tmp_path, GOOD.replace("name: tiny", "name: tiny3").replace("goal: [5.0, 1.0]", "goal: [4.5, 1.0]"), "c.yaml")
    res = cli("scenarios", "validate", str(tmp_path))
    assert res.returncode == 1
    assert "Traceback" not in res.stderr
    assert "b.yaml" in res.stderr and "not valid YAML" in res.stderr
    assert "c.yaml" in res.stderr and "goal" in res.stderr and "inside obstacles[1]" in res.stderr


def test_validate_cli_ok_on_bundled_example(repo_root):
    res = cli("scenarios", "validate", str(repo_root / "scenarios" / "examples"))
    assert res.returncode == 0, res.stderr
    assert res.stdout.startswith("ok:")


def test_run_cli_on_handwritten_scenario(tmp_path, repo_root):
    out = tmp_path / "run"
    res = cli("run", "--scenario", str(repo_root / "scenarios/examples/small-flat.yaml"), "--agent", "expert",
              "--gate", "never", "--episodes", "3", "--seed", "0", "--out", str(out))
    assert res.returncode == 0, res.stderr
    assert (out / "episodes.csv").exists() and (out / "summary.json").exists()
    import json

    summary = json.loads((out / "summary.json").read_text())
    assert summary["n_episodes"] == 3 and summary["success"] == 1.0


def test_run_cli_rejects_damaged_scenario_without_traceback(tmp_path):
    path = write(tmp_path, GOOD.replace("start: [1.0, 1.0]", "start: [1.5, 3.0]"))
    res = cli("run", "--scenario", str(path), "--agent", "random", "--gate", "never", "--episodes", "1")
    assert res.returncode != 0
    assert "Traceback" not in res.stderr and "not navigable" in res.stderr


def test_run_cli_rejects_bad_gate(tmp_path, repo_root):
    res = cli("run", "--scenario", str(repo_root / "scenarios/examples/small-flat.yaml"), "--gate", "random:lots",
              "--episodes", "1")
    assert res.returncode != 0 and "Traceback" not in res.stderr and "random gate probability" in res.stderr
