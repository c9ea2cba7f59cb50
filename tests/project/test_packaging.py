"""askhelp as an installed package: the wheel carries the console's page, the bundled
scenarios and the checkpoints, and an install outside the checkout finds them from any
working directory; the Gymnasium env is one ``gymnasium.make`` away."""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import subprocess
import sys
import textwrap
import zipfile
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest

from app.sim.config import SimConfig
from policies.defaults import default_policies
from tests.console_harness import free_port, stop_process, wait_until_up

REPO = Path(__file__).resolve().parents[2]
SOURCES = ["pyproject.toml", "setup.py", "README.md", "app", "policies", "scenarios", "static"]
"""What a wheel is built from (the Dockerfile copies the same)."""

pytestmark = pytest.mark.slow  # the wheel build and an installed copy in a fresh interpreter each


@pytest.fixture(scope="module")
def source(tmp_path_factory) -> Path:
    """A snapshot of the checkout's build inputs, so the build neither sees nor leaves
    ``build/`` folders and files others are editing cannot change under the test."""
    src = tmp_path_factory.mktemp("src")
    for name in SOURCES:
        if (REPO / name).is_dir():
            shutil.copytree(REPO / name, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            shutil.copy2(REPO / name, src / name)
    return src


@pytest.fixture(scope="module")
def wheel(source, tmp_path_factory) -> Path:
    dist = tmp_path_factory.mktemp("dist")
    res = subprocess.run([sys.executable, "-m", "build", "--wheel", "--outdir", str(dist), str(source)],
                         capture_output=True, text=True, check=False, timeout=300)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    (whl,) = dist.glob("askhelp-*.whl")
    return whl


@pytest.fixture(scope="module")
def installed(wheel, tmp_path_factory) -> Path:
    """The wheel installed non-editably into a folder of its own."""
    target = tmp_path_factory.mktemp("site")
    res = subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-index",
                          "--target", str(target), str(wheel)], capture_output=True, text=True, check=False, timeout=120)
    assert res.returncode == 0, res.stderr
    return target


@pytest.fixture()
def elsewhere(tmp_path) -> Path:
    """A working directory with no scenarios/, static/ or policies/ in it."""
    d = tmp_path / "elsewhere"
    d.mkdir()
    return d


def _env_for(site: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "ASKHELP_SCENARIOS"}
    env["PYTHONPATH"] = str(site)
    return env


def test_wheel_holds_code_page_scenarios_and_checkpoints(wheel, source):
    names = set(zipfile.ZipFile(wheel).namelist())
    for needed in ["app/data/static/console.js", "app/data/static/console.css", "app/data/static/coordinator.html",
                   "app/data/scenarios/val/val-000.yaml", "app/data/scenarios/studies/pilot.yaml",
                   "app/data/scenarios/transfer/stata-fixed.yaml", "app/data/scenarios/examples/small-flat.yaml",
                   "policies/checkpoints/nav.pt", "policies/checkpoints/gate-lh0.5.pt",
                   "policies/checkpoints/novelty-stats.npz", "app/tools/resources.py", "policies/resources.py"]:
        assert needed in names, needed
    expected = {f"app/data/{p.relative_to(source).as_posix()}"
                for folder in ("scenarios", "static") for p in (source / folder).rglob("*") if p.is_file()}
    expected |= {p.relative_to(source).as_posix() for folder in ("app", "policies")
                 for p in (source / folder).rglob("*.py")}
    expected |= {p.relative_to(source).as_posix() for p in (source / "policies" / "checkpoints").iterdir()
                 if p.suffix in (".pt", ".json", ".npz")}
    assert sorted(expected - names) == [], "files of the checkout missing from the wheel"
    (ep_file,) = [n for n in names if n.endswith(".dist-info/entry_points.txt")]
    entry_points = zipfile.ZipFile(wheel).read(ep_file).decode()
    assert "[gymnasium.envs]\naskhelp = app.sim:register_envs" in entry_points
    assert "askhelp = app.cli:main" in entry_points
    assert zipfile.ZipFile(wheel).read("askhelp-gymnasium.pth").decode() == \
        "import app.gym_plugin; app.gym_plugin.install()\n"


def test_installed_package_finds_its_files_outside_the_checkout(installed, elsewhere):
    probe = textwrap.dedent("""
        import json, app, policies
        from app.tools.resources import scenarios_dir, static_dir
        from app.scenarios.bundled import scenarios_root
        from policies.resources import CHECKPOINTS
        print(json.dumps([app.__file__, policies.__file__, str(static_dir()), str(scenarios_root()),
                          str(CHECKPOINTS)]))
    """)
    res = subprocess.run([sys.executable, "-c", probe], cwd=elsewhere, env=_env_for(installed),
                         capture_output=True, text=True, check=False, timeout=60)
    assert res.returncode == 0, res.stderr
    for path in json.loads(res.stdout):
        assert Path(path).is_relative_to(installed), path
        assert Path(path).exists(), path


def test_installed_package_runs_the_learned_gate_on_val(installed, elsewhere):
    out = elsewhere / "out"
    res = subprocess.run([sys.executable, "-m", "app.cli", "run", "--split", "val", "--agent", "nav",
                          "--gate", "learned", "--episodes", "2", "--seed", "0", "--out", str(out)],
                         cwd=elsewhere, env=_env_for(installed), capture_output=True, text=True, check=False, timeout=300)
    assert res.returncode == 0, res.stdout[-2000:] + res.stderr[-2000:]
    rows = (out / "episodes.csv").read_text().strip().splitlines()
    assert len(rows) == 3 and rows[0].startswith("episode_id,")
    assert all(",val," in row for row in rows[1:])


@contextlib.contextmanager
def _console(site: Path, cwd: Path) -> Iterator[httpx.Client]:
    port, vport = free_port(), free_port()
    cmd = [sys.executable, "-m", "app.cli", "console", "--host", "127.0.0.1", "--port", str(port),
           "--viser-port", str(vport), "--db", str(cwd / "console.db")]
    with open(cwd / "console.log", "w") as log:
        proc = subprocess.Popen(cmd, cwd=cwd, env=_env_for(site), stdout=log, stderr=subprocess.STDOUT)
    http = httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=10)
    try:
        wait_until_up(proc, http, cwd / "console.log")
        yield http
    finally:
        http.close()
        stop_process(proc)


def test_installed_console_serves_its_page_and_the_shipped_policies(installed, elsewhere, source):
    with _console(installed, elsewhere) as http:
        page = http.get("/")
        assert page.status_code == 200 and "/static/console.js" in page.text
        script = http.get("/static/console.js")
        assert script.status_code == 200 and script.content == (source / "static" / "console.js").read_bytes()
        assert http.get("/static/console.css").status_code == 200
        assert http.get("/coordinator").status_code == 200
        state = http.get("/api/state").json()
    assert (state["agent"], state["gate"]) == default_policies()[:2], state


GYM_PROBE = """
import gymnasium as gym
from gymnasium.utils.env_checker import check_env

env = gym.make("askhelp/PointNav-v0", split="val")  # no import of askhelp first
check_env(env.unwrapped)
obs, info = env.reset(seed=0)
assert info["episode_id"].startswith("val-")
import app.sim  # registers again: must be a no-op (the probe runs with -W error)
print(gym.spec("askhelp/PointNav-v0").max_episode_steps)
"""


def test_gym_make_and_check_env_in_a_fresh_interpreter(elsewhere):
    """The bare id in a fresh interpreter of the environment askhelp is installed in
    (Gymnasium 1.x reads no plugin entry points: the installed ``.pth`` does)."""
    res = subprocess.run([sys.executable, "-W", "error", "-c", GYM_PROBE], cwd=elsewhere,
                         capture_output=True, text=True, check=False, timeout=120)
    assert res.returncode == 0, res.stderr[-3000:]
    assert int(res.stdout.strip()) == SimConfig().max_episode_steps
    # askhelp imported first (its import pulls gymnasium in): registered once, nothing logged
    res = subprocess.run([sys.executable, "-W", "error", "-c", "import app.sim\n" + GYM_PROBE], cwd=elsewhere,
                         capture_output=True, text=True, check=False, timeout=120)
    assert res.returncode == 0 and res.stderr == "", res.stderr[-3000:]


def test_the_wheels_pth_alone_registers_the_env(installed, elsewhere):
    """The installed wheel's ``.pth``, processed as its site directory would be, and
    nothing else: ``-S`` skips this environment's own ``.pth`` files, whose hook would
    otherwise do the work, so only the wheel's line can register the id."""
    import gymnasium

    probe = (f"import sys, site; sys.path.append({str(Path(gymnasium.__file__).parents[1])!r}); "
             f"site.addsitedir({str(installed)!r})\n" + GYM_PROBE)
    res = subprocess.run([sys.executable, "-S", "-W", "error", "-c", probe], cwd=elsewhere,
                         env={k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "ASKHELP_SCENARIOS")},
                         capture_output=True, text=True, check=False, timeout=120)
    assert res.returncode == 0, res.stderr[-3000:]
    assert int(res.stdout.strip().splitlines()[-1]) == SimConfig().max_episode_steps
