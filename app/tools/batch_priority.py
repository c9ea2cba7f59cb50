"""askhelp's batch commands give way to interactive work on the same machine.

Training, sweeps and table builds keep every core busy for hours; a live console on the
same machine (a lab's one workstation, the robot server beside a learner) must still show
its operator the next frame at once. So these commands lower their own CPU priority when
they start (``nice``; every thread and process they start inherits it): alone on a
machine they run exactly as fast, and beside a console the scheduler hands the console
the core whenever it wants one. ``askhelp --nice 0 ...`` (or ``ASKHELP_NICE=0``) keeps
the normal priority.

A nice value alone is not enough on most Linux desktops and servers: with
``kernel.sched_autogroup_enabled`` (the default on Debian, Ubuntu and Fedora) the
scheduler first shares the CPU equally between *sessions* (a terminal, an ssh login, a
service) and applies nice values only inside each. A training run at nice 19 in one
terminal then still takes half of a two-core machine from a console started in another.
So where autogroups are on, a batch command runs in a session of its own (a forked child
calls ``setsid``; the parent stays in the terminal, passes on Ctrl-C, Ctrl-Z and the other stop
signals, and exits with the child's status) and lowers that session's group by the same
amount. The terminal's own session is left as it was: lowering it would also lower
whatever is started from that terminal later, a console included, and an unprivileged
process can never raise it back.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import signal
import sys
from pathlib import Path

NICE_ENV = "ASKHELP_NICE"
BATCH_NICE = 10
"""How much a batch command lowers its priority by default (of Linux's 0 to 19)."""
BATCH_COMMANDS = frozenset({"run", "improve", "train", "table1", "table2", "table3", "fleet-sim", "calibrate",
                            "evaluate"})
"""The commands that are batch work (the console, replays, exports and checks are not)."""

AUTOGROUP_SWITCH = Path("/proc/sys/kernel/sched_autogroup_enabled")
OWN_AUTOGROUP = Path("/proc/self/autogroup")
_FORWARDED = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT)
_PR_SET_PDEATHSIG = 1


def autogroups_on() -> bool:
    """Whether the kernel shares the CPU between sessions before it reads nice values."""
    try:
        return AUTOGROUP_SWITCH.read_text().strip() == "1" and OWN_AUTOGROUP.exists()
    except OSError:
        return False


def autogroup_nice() -> int | None:
    """This process's session group's nice value (``/autogroup-42 nice 10``), if any."""
    try:
        return int(OWN_AUTOGROUP.read_text().split()[-1])
    except (OSError, ValueError, IndexError):
        return None


def give_way(command: str | None, nice: int, program: bool = True) -> tuple[int, int | None] | None:
    """Lower this process's priority by ``nice`` if ``command`` is batch work: its nice
    value then and its session group's (None where there are no autogroups), or None
    where nothing changed. Where autogroups are on and this process shares its session,
    it first moves into a session of its own (see the module's docstring); the process
    that called this returns only in that child. Only ``program``, the ``askhelp``
    command itself, may do that: a notebook or a script that calls the command-line
    app in its own process must not be forked and ended under its feet."""
    if command not in BATCH_COMMANDS or nice <= 0 or not hasattr(os, "nice"):
        return None
    group = None
    if program and autogroups_on():
        if os.getsid(0) != os.getpid():
            _continue_in_own_session()
        group = _lower_group(nice)
    return os.nice(nice), group


def _lower_group(nice: int) -> int | None:
    """Lower this session's group by ``nice`` (never raise it); the value it reads back."""
    now = autogroup_nice()
    if now is None:
        return None
    try:
        OWN_AUTOGROUP.write_text(str(min(19, now + nice)))
    except OSError:
        return now
    return autogroup_nice()


def _continue_in_own_session() -> None:
    """Fork: the child starts a new session and returns; the parent waits for it,
    passing on the signals a terminal or a supervisor sends, and exits as it did."""
    for stream in (sys.stdout, sys.stderr):
        stream.flush()
    parent = os.getpid()
    pid = os.fork()
    if pid == 0:
        os.setsid()
        # The parent passes Ctrl-C on even when it was started with SIGINT ignored (a
        # shell's background job), so what it passes on must stop the command here too.
        signal.signal(signal.SIGINT, signal.default_int_handler)
        _die_with(parent)
        return
    for sig in _FORWARDED:
        signal.signal(sig, lambda received, _frame: _signal_group(pid, received))
    signal.signal(signal.SIGTSTP, lambda _sig, _frame: _suspend(pid))  # Ctrl-Z: the job stops, as one
    signal.signal(signal.SIGCONT, lambda _sig, _frame: _signal_group(pid, signal.SIGCONT))  # fg / bg
    while True:
        waited, status = os.waitpid(pid, 0)
        if waited == pid and not os.WIFSTOPPED(status):
            break
    code = os.waitstatus_to_exitcode(status)
    os._exit(code if code >= 0 else 128 - code)  # killed by signal N: the shell's 128 + N


def _signal_group(pid: int, sig: int) -> None:
    try:
        os.killpg(pid, sig)  # the child leads its session's one process group
    except ProcessLookupError:
        pass


def _suspend(pid: int) -> None:
    """Ctrl-Z: stop the child's session, then this process as the shell expects."""
    _signal_group(pid, signal.SIGSTOP)
    os.kill(os.getpid(), signal.SIGSTOP)


def _die_with(parent: int) -> None:
    """Stop this child's whole session if its parent is killed outright (SIGKILL leaves
    the parent no chance to pass anything on), so no batch job, nor any of its worker
    processes, runs on unattended: the kernel sends SIGHUP, as a closed terminal would,
    and its handler sends SIGTERM to the session's process group, as the parent would."""
    signal.signal(signal.SIGHUP, lambda _sig, _frame: os.killpg(0, signal.SIGTERM))
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, int(signal.SIGHUP), 0, 0, 0)
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:  # it died before the request was made
        os.killpg(0, signal.SIGTERM)
