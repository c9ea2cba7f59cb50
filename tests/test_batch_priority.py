"""A batch command that moved into a session of its own (app.batch_priority) still stops
as a terminal's job does: Ctrl-Z and Ctrl-C reach it and every worker process it started, and if
the command's own process is killed outright nothing of the session runs on."""

from __future__ import annotations

import signal
import subprocess
import sys
import time

import pytest

from app.batch_priority import autogroups_on

pytestmark = pytest.mark.skipif(not autogroups_on(), reason="the kernel does not group sessions "
                                                            "(kernel.sched_autogroup_enabled is 0)")


def _start(tmp_path) -> tuple[subprocess.Popen, int]:
    """A long two-worker run at --nice 5; (the command's process, its session's leader)."""
    proc = subprocess.Popen([sys.executable, "-m", "app.cli", "--log-level", "debug", "--nice", "5", "run",
                             "--split", "train", "--episodes", "400", "--workers", "2", "--out", str(tmp_path / "r")],
                            cwd=tmp_path, stderr=subprocess.PIPE, text=True)
    for line in proc.stderr:
        if "runs at nice" in line:
            break
    leader = int(subprocess.run(["pgrep", "-P", str(proc.pid)], capture_output=True, text=True).stdout.split()[0])
    deadline = time.monotonic() + 60
    while len(_session(leader)) < 3 and time.monotonic() < deadline:  # the leader and its two workers
        time.sleep(0.2)
    assert len(_session(leader)) >= 3, _session(leader)
    with open(f"/proc/{leader}/autogroup") as f:
        assert f.read().split()[-1] == "5"
    return proc, leader


def _session(leader: int) -> list[str]:
    return subprocess.run(["pgrep", "-s", str(leader)], capture_output=True, text=True).stdout.split()


def _ends(leader: int, within_s: float = 30.0) -> list[str]:
    deadline = time.monotonic() + within_s
    while (left := _session(leader)) and time.monotonic() < deadline:
        time.sleep(0.2)
    return left


def _states(leader: int) -> set[str]:
    """The session's processes' states (R, S, T for stopped, ...)."""
    states = set()
    for pid in _session(leader):
        try:
            with open(f"/proc/{pid}/stat") as f:
                states.add(f.read().rpartition(")")[2].split()[0])
        except OSError:
            pass
    return states


def _until(cond, what: str, within_s: float = 20.0) -> None:
    deadline = time.monotonic() + within_s
    while not cond():
        assert time.monotonic() < deadline, what
        time.sleep(0.1)


@pytest.mark.slow
def test_ctrl_z_and_ctrl_c_reach_the_whole_session_and_the_exit_status_comes_back(tmp_path):
    proc, leader = _start(tmp_path)
    assert leader != proc.pid
    proc.send_signal(signal.SIGTSTP)  # Ctrl-Z: the job and every worker stop
    _until(lambda: _states(leader) == {"T"}, "the session stopped")
    proc.send_signal(signal.SIGCONT)  # fg
    _until(lambda: "T" not in _states(leader), "the session going again")
    proc.send_signal(signal.SIGINT)  # what a terminal sends its foreground job
    assert proc.wait(60) == 130
    assert _ends(leader) == []


@pytest.mark.slow
def test_killing_the_command_outright_stops_its_session_too(tmp_path):
    proc, leader = _start(tmp_path)
    proc.kill()
    proc.wait(10)
    assert _ends(leader) == []
