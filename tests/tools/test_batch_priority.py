"""A batch command that moved into a session of its own (app.tools.batch_priority) still stops
as a terminal's job does: Ctrl-Z and Ctrl-C reach it and every worker process it started, and if
the command's own process is killed outright nothing of the session runs on."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator

import pytest

from app.tools.batch_priority import autogroups_on

pytestmark = pytest.mark.skipif(not autogroups_on(), reason="the kernel does not group sessions "
                                                            "(kernel.sched_autogroup_enabled is 0)")


def _until(cond, what: str, within_s: float = 20.0) -> None:
    deadline = time.monotonic() + within_s
    while not cond():
        assert time.monotonic() < deadline, what
        time.sleep(0.1)


def _ignore_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)


@pytest.fixture
def started() -> Iterator[list]:
    """The runs a test started, as (process, session leader or None): whatever of them is
    still alive at its end is killed, so a failed check leaves no run busy on the machine."""
    runs: list = []
    yield runs
    for proc, leader in runs:
        for pid in _session(leader) if leader else []:
            try:
                os.kill(int(pid), signal.SIGKILL)
            except ProcessLookupError:
                pass
        proc.kill()
        proc.wait()


def _start(tmp_path, started: list, sigint_ignored: bool = False) -> tuple[subprocess.Popen, int]:
    """A long two-worker run at --nice 5; (the command's process, its session's leader).
    Long enough (minutes even on a fast machine; 400 episodes took 25 s) that it cannot end
    on its own before the signals do, and, with ``sigint_ignored``, started as a shell
    starts a background job (SIGINT ignored, which every process it starts inherits)."""
    proc = subprocess.Popen([sys.executable, "-m", "app.cli", "--log-level", "debug", "--nice", "5", "run",
                             "--split", "train", "--episodes", "5000", "--workers", "2", "--out", str(tmp_path / "r")],
                            cwd=tmp_path, stderr=subprocess.PIPE, text=True,
                            preexec_fn=_ignore_sigint if sigint_ignored else None)
    started.append((proc, None))
    for line in proc.stderr:
        if "runs at nice" in line:
            break
    threading.Thread(target=proc.stderr.read, daemon=True).start()  # never let a full pipe block the run
    leader = int(subprocess.run(["pgrep", "-P", str(proc.pid)], capture_output=True, text=True).stdout.split()[0])
    started[-1] = (proc, leader)
    # both workers at work, past their start-up: a pool interrupted while it is still
    # starting its processes can take long to stop, whoever sends the signal
    _until(lambda: len(_busy(leader)) >= 2, "the run's two workers at work", within_s=180)
    with open(f"/proc/{leader}/autogroup") as f:
        assert f.read().split()[-1] == "5"
    return proc, leader


def _busy(leader: int, cpu_s: float = 3.0) -> list[str]:
    """The session's processes other than its leader that have used ``cpu_s`` or more."""
    tick = os.sysconf("SC_CLK_TCK")
    busy = []
    for pid in _session(leader):
        try:
            with open(f"/proc/{pid}/stat") as f:
                fields = f.read().rpartition(")")[2].split()
        except OSError:
            continue
        if int(pid) != leader and (int(fields[11]) + int(fields[12])) / tick >= cpu_s:
            busy.append(pid)
    return busy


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


@pytest.mark.slow
@pytest.mark.parametrize("sigint_ignored", [False, True], ids=["foreground", "started-ignoring-sigint"])
def test_ctrl_z_and_ctrl_c_reach_the_whole_session_and_the_exit_status_comes_back(tmp_path, started,
                                                                                   sigint_ignored):
    """Ctrl-C stops the run within seconds (its queued episodes dropped, not played out),
    also when it was started ignoring SIGINT: the command passes it on, so it acts on it."""
    proc, leader = _start(tmp_path, started, sigint_ignored)
    assert leader != proc.pid
    proc.send_signal(signal.SIGTSTP)  # Ctrl-Z: the job and every worker stop
    _until(lambda: _states(leader) == {"T"}, "the session stopped")
    proc.send_signal(signal.SIGCONT)  # fg
    _until(lambda: "T" not in _states(leader), "the session going again")
    proc.send_signal(signal.SIGINT)  # what a terminal sends its foreground job
    assert proc.wait(120) == 130
    assert _ends(leader) == []


@pytest.mark.slow
def test_killing_the_command_outright_stops_its_session_too(tmp_path, started):
    proc, leader = _start(tmp_path, started)
    proc.kill()
    proc.wait(10)
    assert _ends(leader) == []


CALLER = """
import os, sys
from app.cli import app
before = open("/proc/self/autogroup").read()
app(["--nice", "3", "run", "--split", "train", "--episodes", "1", "--out", sys.argv[1]], standalone_mode=False)
print(os.getpid(), os.nice(0), before == open("/proc/self/autogroup").read())
"""


def test_a_script_that_calls_the_app_is_not_forked_nor_its_session_lowered(tmp_path):
    """Only the askhelp command moves into a session of its own: a notebook or a script
    calling the app in its own process keeps its process and its session's group."""
    proc = subprocess.Popen([sys.executable, "-c", CALLER, str(tmp_path / "r")], cwd=tmp_path,
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    out, _ = proc.communicate(timeout=300)
    pid, nice, same_group = out.strip().splitlines()[-1].split()  # after the run's own summary
    assert (int(pid), same_group) == (proc.pid, "True")
    assert int(nice) >= 3  # its own priority is lowered, as before
