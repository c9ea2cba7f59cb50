"""askhelp on a Ray cluster: the same numbers as the local pool, on two nodes, through
a worker's death and a Ctrl-C; and one clear line where Ray is not installed.

The cluster is started once for the module (``ray.cluster_utils.Cluster``: a head and
one more node, one CPU each, no dashboard) with Ray's node address on 127.0.0.1, so
nothing is advertised or dialled beyond loopback. The command-line runs join it as
separate drivers from a working directory of their own, with checkpoints named by
paths relative to it: the workers, which run in the cluster's working directory, can
only have them from the object store.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from dataclasses import replace
from pathlib import Path

import pytest

from app import executors
from app.executors import files
from app.runner import EXECUTION_FILE, RunSpec, iter_records, run_many
from app.scenarios.bundled import split_episodes
from app.scenarios.sampling import select_episodes
from app.sim.config import SimConfig
from policies.resources import CHECKPOINTS

os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"  # before anything imports ray: its node address is 127.0.0.1
executors.ray_environment("local")  # and no usage statistics
LOOPBACK = {"node_ip_address": "127.0.0.1"}

CHUNK_TASKS = (b"ray::run_chunk", b"ray::run_batch")
"""The titles Ray gives a worker process while it runs a map's or a batched map's chunk."""


@pytest.fixture(scope="module")
def cluster():
    cluster_utils = pytest.importorskip("ray.cluster_utils")
    c = cluster_utils.Cluster(initialize_head=True,
                              head_node_args={"num_cpus": 1, "include_dashboard": False, **LOOPBACK})
    c.add_node(num_cpus=1, **LOOPBACK)
    c.wait_for_nodes()
    executor = executors.connect_ray(c.address)
    yield c, executor
    executor.close()
    c.shutdown()


def _cli(args: list[str], cwd: Path, **kw) -> subprocess.Popen | subprocess.CompletedProcess:
    cmd = [sys.executable, "-m", "app.cli", *args]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(Path(__file__).resolve().parents[2]),
                                                        os.environ.get("PYTHONPATH", "")])}
    if kw.pop("background", False):
        # Ctrl-C as from a terminal: a shell that started the suite in the background hands
        # its children SIGINT ignored, and the command must not inherit that.
        return subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    return subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=240, check=False, **kw)


def _chunk_workers() -> list[int]:
    """Ray worker processes of this test's cluster (descendants of this process) that are
    running a chunk now."""
    parent: dict[int, int] = {}
    titled: list[int] = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            stat = Path(f"/proc/{entry}/stat").read_text()
            cmdline = Path(f"/proc/{entry}/cmdline").read_bytes()
        except OSError:
            continue
        parent[int(entry)] = int(stat.rsplit(")", 1)[1].split()[1])
        if cmdline.startswith(CHUNK_TASKS):
            titled.append(int(entry))

    def ours(pid: int) -> bool:
        while pid > 1:
            pid = parent.get(pid, 0)
            if pid == os.getpid():
                return True
        return False

    return [p for p in titled if ours(p)]


def test_missing_ray_fails_with_one_line_naming_the_extra(tmp_path):
    """Without ray, every module imports and local runs work; ``--ray`` says which extra to install."""
    probe = ("import sys; sys.modules['ray'] = None\n"
             "import app.cli, app.runner, app.executors, app.experiments.table1, app.experiments.table2\n"
             "import policies.gate.ppo, policies.gate.novelty, policies.nav.imitation\n"
             "sys.argv = ['askhelp', 'run', '--split', 'val', '--agent', 'random', '--episodes', '1', "
             "'--ray', 'auto']\n"
             "app.cli.main()\n")
    res = subprocess.run([sys.executable, "-c", probe], cwd=tmp_path, capture_output=True, text=True, timeout=120,
                         check=False, env={**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2])})
    assert res.returncode != 0
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "pip install 'askhelp[ray]'" in lines[0], res.stderr


def test_sent_files_come_before_the_disk(tmp_path):
    on_disk = tmp_path / "ckpt.bin"
    on_disk.write_bytes(b"disk")
    with files.recording() as read:
        assert files.read_bytes(on_disk) == b"disk"
    assert read == {str(on_disk): b"disk"}
    missing = tmp_path / "only-on-the-driver.bin"
    files.receive({str(on_disk): b"sent", str(missing): b"driver's"})
    try:
        assert files.read_bytes(on_disk) == b"sent" and files.exists(missing)
        assert files.read_bytes(missing) == b"driver's"
    finally:
        files._RECEIVED.clear()


@pytest.mark.slow
def test_run_on_two_nodes_writes_the_local_files(cluster, tmp_path):
    """``askhelp run --ray ADDRESS`` gives byte-identical episodes.csv and summary.json,
    ran on both nodes (execution.json), with user checkpoints the workers cannot see."""
    c, _ = cluster
    mine = tmp_path / "mine"
    mine.mkdir()
    shutil.copy(CHECKPOINTS / "nav.pt", mine / "nav.pt")
    shutil.copy(CHECKPOINTS / "gate-lh0.5.pt", mine / "gate.pt")
    assert not (Path.cwd() / "mine").exists()  # the cluster's workers run here
    args = ["run", "--split", "val", "--agent", "nav:mine/nav.pt", "--gate", "learned:mine/gate.pt",
            "--episodes", "6", "--seed", "0", "--max-steps", "40"]
    local = _cli([*args, "--out", "local"], tmp_path)
    assert local.returncode == 0, local.stderr[-3000:]
    remote = _cli([*args, "--ray", c.address, "--out", "cluster"], tmp_path)
    assert remote.returncode == 0, remote.stderr[-3000:]
    for name in ("episodes.csv", "summary.json"):
        assert (tmp_path / "cluster" / name).read_bytes() == (tmp_path / "local" / name).read_bytes(), name
    assert sorted(p.name for p in (tmp_path / "local").iterdir()) == ["episodes.csv", "summary.json"]
    assert sorted(p.name for p in (tmp_path / "cluster").iterdir()) == ["episodes.csv", EXECUTION_FILE,
                                                                        "summary.json"]
    execution = json.loads((tmp_path / "cluster" / EXECUTION_FILE).read_text())
    assert execution["backend"] == "ray" and execution["address"] == c.address
    assert execution["episodes"] == 6 and sum(n["episodes"] for n in execution["nodes"]) == 6
    import ray

    assert {n["node_id"] for n in execution["nodes"]} == {n["NodeID"] for n in ray.nodes() if n["Alive"]}
    assert {n["ip"] for n in execution["nodes"]} == {"127.0.0.1"}


@pytest.mark.slow
def test_adaptive_streams_on_two_nodes_equal_local(cluster, tmp_path):
    """An adaptive gate's streams (each played in order from its start) spread over the
    cluster's two nodes: the same records, thresholds included, as one local process, and
    execution.json counts the episodes each node ran."""
    from app.roles.takeover import TakeoverConfig
    from policies.defaults import CONSOLE_TAKEOVER

    _, executor = cluster
    spec = RunSpec("nav:nav-deploy.pt", "adaptive:0.9:step=0.2", replace(SimConfig(), max_episode_steps=40),
                   TakeoverConfig.parse(CONSOLE_TAKEOVER), streams=3)
    pool = split_episodes("val")
    local, _ = run_many(pool, 6, 2, spec, tmp_path / "local")
    with executors.using(executor):
        remote, _ = run_many(pool, 6, 2, spec, tmp_path / "cluster")
    assert [r.row() for r in remote] == [r.row() for r in local]
    assert (tmp_path / "cluster" / "episodes.csv").read_bytes() == (tmp_path / "local" / "episodes.csv").read_bytes()
    assert [r.threshold for r in local][::2] == [pytest.approx(0.98)] * 3  # each stream from its start
    execution = json.loads((tmp_path / "cluster" / EXECUTION_FILE).read_text())
    assert sum(n["episodes"] for n in execution["nodes"]) == 6


@pytest.mark.slow
def test_a_killed_worker_has_its_chunk_retried(cluster, tmp_path):
    """A worker process killed while it runs a chunk: Ray runs the chunk again, and the
    CSV has every episode once, the same rows as a local run."""
    from app.executors.ray_cluster import RayExecutor

    c, _ = cluster
    spec = RunSpec("nav", "learned", replace(SimConfig(), max_episode_steps=60))
    pool = split_episodes("val")
    outcome: dict = {}

    def run() -> None:
        try:
            with executors.using(RayExecutor(c.address, chunk_size=1)):
                outcome["records"], _ = run_many(pool, 8, 3, spec, tmp_path / "cluster")
        except BaseException as exc:  # noqa: BLE001 (reported by the assertion below)
            outcome["error"] = exc

    thread = threading.Thread(target=run)
    thread.start()
    killed = None
    deadline = time.monotonic() + 120
    while killed is None and thread.is_alive() and time.monotonic() < deadline:
        running = _chunk_workers()
        if running:
            killed = running[0]
            os.kill(killed, signal.SIGKILL)
        time.sleep(0.01)
    thread.join(timeout=180)
    assert "error" not in outcome, outcome.get("error")
    assert killed is not None, "no worker was seen running a chunk"
    local = list(iter_records(select_episodes(pool, 8, 3), spec))
    ids = [ep.episode_id for ep, _ in select_episodes(pool, 8, 3)]
    assert [r.episode_id for r in outcome["records"]] == ids
    assert [r.row() for r in outcome["records"]] == [r.row() for r in local]
    rows = (tmp_path / "cluster" / "episodes.csv").read_text().splitlines()[1:]
    assert [r.split(",")[0] for r in rows] == ids
    execution = json.loads((tmp_path / "cluster" / EXECUTION_FILE).read_text())
    assert sum(n["episodes"] for n in execution["nodes"]) == 8


@pytest.mark.slow
def test_the_control_room_on_two_nodes_equals_local(cluster, tmp_path):
    """``fleet-sim --operators``: its episodes played across the cluster's two nodes give the
    same outlines, and so the same room table, as the local pool (a small grid)."""
    from app.experiments.fleet_room import room_table
    from app.experiments.fleet_sim import FleetTimes, play_outlines

    _, executor = cluster

    def table(where: str) -> list[dict]:
        outlines = play_outlines("val", "nav", "learned", "per-step", 6, 0, 2, tmp_path / where)
        rows, _ = room_table([("learned", outlines)], [1, 2], [2, 3], ["oldest", "cur"], 600.0, FleetTimes(),
                             resamples=5)
        return rows

    local = table("local")
    with executors.using(executor):
        remote = table("cluster")
    assert len(local) == 2 * 2 * 2 and remote == local


@pytest.mark.slow
def test_tiny_gate_ppo_on_ray_equals_local(cluster, tmp_path):
    """Rollout workers as actors (the gate's weights through the object store each
    iteration) train the same gate as local processes, given the same worker count."""
    from policies.gate.ppo import GatePPOConfig, train_gate

    _, executor = cluster

    def train(name: str) -> list[dict]:
        cfg = replace(GatePPOConfig(), lambda_h=0.5, work_dir=str(tmp_path / name / "w"),
                      out=str(tmp_path / name / "gate.pt"), nav_checkpoint=str(CHECKPOINTS / "nav.pt"),
                      total_steps=150, workers=2, num_envs=2, episodes_per_iteration=4, minibatch_size=64,
                      update_epochs=2, lr=1e-3, sim=replace(SimConfig(), max_episode_steps=25))
        record = train_gate(cfg, resume=False)
        return [{k: v for k, v in h.items() if k != "wall_s"} for h in record["history"]]

    local = train("local")
    with executors.using(executor):
        remote = train("cluster")
    assert len(local) >= 2 and remote == local


@pytest.mark.slow
def test_ctrl_c_cancels_the_run(cluster, tmp_path):
    """SIGINT to a command running on the cluster: it stops, writes no results, and
    leaves no chunk running."""
    c, _ = cluster
    deadline = time.monotonic() + 60
    while _chunk_workers() and time.monotonic() < deadline:  # an earlier test's chunk, still winding down
        time.sleep(0.1)
    assert _chunk_workers() == []
    proc = _cli(["run", "--split", "val", "--agent", "nav", "--gate", "learned", "--episodes", "40",
                 "--ray", c.address, "--out", "cluster"], tmp_path, background=True)
    deadline = time.monotonic() + 120
    while not _chunk_workers() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    assert proc.poll() is None, proc.communicate()
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode != 0, err
    assert not (tmp_path / "cluster" / "episodes.csv").exists()
    deadline = time.monotonic() + 30
    while _chunk_workers() and time.monotonic() < deadline:
        time.sleep(0.1)
    assert _chunk_workers() == []


# -- the console's robots as Ray actors (askhelp console --ray) ---------------------------------

def _robot_steps(store, robot) -> list[tuple]:
    return [(s["episode_index"], s["step"], s["x"], s["y"], s["heading"], s["action"])
            for s in store.step_rows(robot.session_id)]


@pytest.mark.slow
def test_console_robots_in_ray_actors_record_what_they_record_here(cluster, tmp_path):
    """Two robots whose worlds are actors (dealt out over the two nodes) record the very
    steps the same robots record with their worlds in the console's process."""
    from app.console.desk.session import plain_plan
    from app.console.recording.store import SessionStore
    from app.console.robot.robot import Robot
    from app.console.robot.session_state import SessionState
    from app.scenarios.bundled import pooled_episodes
    from tests.console_harness import EXAMPLE
    from tests.waiting import until

    _, executor = cluster
    plan = plain_plan(pooled_episodes(EXAMPLE), 4, 0, "expert", "never")

    def play(place: str) -> tuple[list[list[tuple]], list[str]]:
        store = SessionStore(tmp_path / f"{place}.db")
        with executors.using(executor):
            robots = [Robot(plan[k::2], store, scenario=str(EXAMPLE), number=k + 1, fleet="f", place=place)
                      for k in range(2)]
        try:
            for r in robots:
                r.set_step_rate(30)
                r.start()
            until(lambda: all(r.status is SessionState.FINISHED for r in robots), timeout=180,
                  what="both sessions to finish")
            return [_robot_steps(store, r) for r in robots], [getattr(r.sim, "where", "") for r in robots]
        finally:
            for r in robots:
                r.close()

    here, _ = play("here")
    there, where = play("ray")
    assert all(len(steps) > 10 for steps in here) and there == here
    nodes = {w.split(" on node ")[1] for w in where}
    assert all(w.startswith("Ray actor (pid ") for w in where) and len(nodes) == 2, where  # SPREAD: one per node


@pytest.mark.slow
def test_a_killed_robot_actor_stops_only_its_session_and_resume_plays_it_again(cluster, tmp_path):
    import re

    from app.console.desk.session import plain_plan, resume_robot
    from app.console.recording.store import SessionStore
    from app.console.robot.robot import Robot
    from app.scenarios.bundled import pooled_episodes
    from tests.console_harness import EXAMPLE
    from tests.killed_robot import kill_one_and_check

    _, executor = cluster
    store = SessionStore(tmp_path / "kill.db")
    plan = plain_plan(pooled_episodes(EXAMPLE), 4, 0, "expert", "always")
    with executors.using(executor):
        robots = [Robot(plan[k::2], store, scenario=str(EXAMPLE), number=k + 1, fleet="f", place="ray")
                  for k in range(2)]

    def resume(session_id: str) -> Robot:
        with executors.using(executor):
            return resume_robot(store, session_id, place="ray")

    kill_one_and_check(store, robots, lambda r: os.kill(int(re.search(r"pid (\d+)", r.sim.where).group(1)),
                                                        signal.SIGKILL),
                       "Ray actor died", resume, plan[0].episode.episode_id)

@pytest.mark.slow
def test_askhelp_console_ray_plays_its_robots_on_the_cluster(cluster, tmp_path):
    """``askhelp console --ray ADDRESS``, the real server: each robot's world is an actor
    of the cluster (the log names it), the operator drives through the API as ever, and
    nothing the console opened leaves loopback."""
    import re

    from app.tools.logs import log_file_beside
    from tests.console_harness import console

    c, _ = cluster
    with console(tmp_path, gate="always", episodes=4, step_rate=30, extra=["--robots", "2", "--ray", c.address],
                 start_timeout=240) as con:
        log = log_file_beside(con.db).read_text()
        assert sorted(re.findall(r"robot (\d) plays in Ray actor \(pid \d+ on node", log)) == ["1", "2"], log
        assert con.post("/api/session/start").status_code == 200
        st = con.wait_for(lambda s: s["driven"] is not None and s["help_requested"], timeout=60, what="a request")
        assert con.post("/api/action", json={"action": "move_forward"}).status_code == 200
        driven = st["driven"]
        con.wait_for(lambda s: next(t for t in s["robots"] if t["robot"] == driven)["steps"] == 1, what="its step")
        # the step's frame comes back from the actor (it is shown just after the step is recorded)
        con.wait_for(lambda s: s["frame_seq"] > st["frame_seq"], what="the step's frame")
        ss = subprocess.run(["ss", "-tnH"], capture_output=True, text=True, check=False).stdout
        peers = {line.split()[4].rsplit(":", 1)[0] for line in ss.splitlines() if len(line.split()) >= 5}
        assert peers <= {"127.0.0.1", "[::1]", "[::ffff:127.0.0.1]"}, peers
