"""The architecture contracts in ``.importlinter`` hold, and would catch a breach.

The contracts (layers from the command line down to the metrics, a world that knows
nothing of torch or the web, policies that know nothing of the console, no cycles, ray
(an optional extra) imported by the Ray backend alone, and the console's rooms: a robot that knows nothing of the web or of the operator desk, a
desk that knows nothing of the web, replays that need no live robot)
are checked by import-linter on the real source tree; a scratch copy with a deliberate
cycle or a forbidden import shows that each kind of breach makes ``lint-imports`` fail.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
LINT = Path(sys.executable).with_name("lint-imports")


def lint(root: Path) -> subprocess.CompletedProcess:
    """``lint-imports`` on the packages under ``root`` (first on the path, so a scratch
    copy is analysed instead of the installed checkout)."""
    env = {**os.environ, "PYTHONPATH": str(root)}
    return subprocess.run([str(LINT), "--no-cache"], cwd=root, env=env, capture_output=True, text=True,
                          timeout=300)


def test_contracts_hold_on_the_source_tree():
    result = lint(REPO)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "BROKEN" not in result.stdout
    assert result.stdout.count("KEPT") == 12, result.stdout  # every contract of .importlinter


@pytest.fixture()
def scratch(tmp_path: Path) -> Path:
    for name in ("app", "policies"):
        shutil.copytree(REPO / name, tmp_path / name, ignore=shutil.ignore_patterns("__pycache__", "checkpoints"))
    shutil.copy(REPO / ".importlinter", tmp_path / ".importlinter")
    return tmp_path


def _append(path: Path, line: str) -> None:
    path.write_text(path.read_text() + f"\n{line}\n")


@pytest.mark.parametrize(("module", "line", "broken"), [
    # a low layer reaching up closes a cycle through the layers
    ("app/measures/metrics.py", "import app.runner  # noqa", "From the command line down to the metrics"),
    # the simulator must not need torch or the web stack
    ("app/sim/config.py", "import torch  # noqa", "know nothing of torch or the web"),
    ("app/scenarios/schema.py", "import fastapi  # noqa", "know nothing of torch or the web"),
    # the policies must not reach into the console
    ("policies/gate/network.py", "import app.console.recording.store  # noqa", "The policies know nothing of the console"),
    # ray is an optional extra: only the Ray backend may import it
    ("app/runner.py", "import ray  # noqa", "Only the Ray backend imports ray"),
    ("policies/gate/rollouts.py", "import ray  # noqa", "Only the Ray backend imports ray"),
    # two siblings importing each other
    ("app/console/drawing/frame.py", "import app.console.drawing.camera  # noqa", "No import cycles between sibling modules"),
    # the console's rooms: the flow runs one way, from the browser edge down to the drawing
    ("app/console/drawing/camera.py", "import app.console.desk.desk  # noqa", "The console's rooms"),
    ("app/console/recording/store.py", "import app.console.robot.help_request  # noqa", "The console's rooms"),
    ("app/console/robot/robot.py", "import app.console.web.context  # noqa", "The console's rooms"),
    # a robot, the desk and the recording serve no page
    ("app/console/robot/robot.py", "import fastapi  # noqa", "know nothing of the web"),
    ("app/console/desk/desk.py", "import starlette  # noqa", "know nothing of the web"),
    ("app/console/recording/store.py", "import viser  # noqa", "Only the browser edge and the drawing's camera speak viser"),
    # the robot's own map reads no scene and no true map
    ("app/sensing/occupancy.py", "import app.scenarios.navgrid  # noqa", "The robot's own map knows nothing"),
    # a replay re-renders frames with the drawing alone
    ("app/console/recording/replay.py", "import app.console.drawing.camera  # noqa", "Replays draw their frames without the live robot"),
])
def test_a_breach_in_a_scratch_copy_fails(scratch: Path, module: str, line: str, broken: str):
    _append(scratch / module, line)
    result = lint(scratch)
    assert result.returncode != 0, result.stdout
    assert f"{broken}" in result.stdout and "BROKEN" in result.stdout, result.stdout


def test_no_class_of_the_console_is_longer_than_300_lines():
    """The console's classes stay small enough to move (a robot into a worker process, a
    desk beside others): each holds one role, and none passes 300 lines."""
    import ast

    long = []
    for path in sorted((REPO / "app" / "console").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ClassDef) and node.end_lineno - node.lineno + 1 > 300:
                long.append(f"{path.name}: {node.name} ({node.end_lineno - node.lineno + 1} lines)")
    assert not long, long


def test_no_module_imports_another_modules_private_name():
    """A name with a leading underscore is its module's own: another module that needs it
    needs it public (one of each shared piece, named for what it is)."""
    import ast

    private = []
    for root in ("app", "policies"):
        for path in sorted((REPO / root).rglob("*.py")):
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
                if isinstance(node, ast.ImportFrom) and node.module and node.module != "__future__":
                    private += [f"{path.relative_to(REPO)}: {node.module}.{a.name}" for a in node.names
                                if a.name.startswith("_") and not a.name.startswith("__")]
    assert not private, private
