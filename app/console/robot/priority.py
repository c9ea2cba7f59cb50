"""A robot the operator is not on yields the CPU to the one they are on.

A fleet's robots that drive themselves step, render their tiles and run their policies
all the time; the robot an operator drives needs the CPU only in bursts, the moment a
key arrives, and then it waits behind whichever of the others the scheduler is running.
On two cores with eight robots that took the driven robot's key-to-frame p95 from about
1x to 2.5x that of a console of one (docs/performance.md). So a robot's worker runs
under Linux's ``SCHED_IDLE`` while the operator is not on it (it shows only its tile):
it still gets every cycle nobody else wants (the tiles keep their frame rate on an
otherwise idle machine), but it never delays a task of normal priority, the driven
robot's worker, the console and the browser among them. It goes back to normal the
moment it shows the large view.

Going back needs the right to lower a thread's nice value (``CAP_SYS_NICE``, or an
``RLIMIT_NICE`` of 20); without it a worker that went idle could never come back, so
then nothing changes and the console says so once in its log.
"""

from __future__ import annotations

import logging
import os
import resource

log = logging.getLogger("app.console.robot")

_CAP_SYS_NICE = 23


def may_come_back() -> bool:
    """Whether this process may move a thread from SCHED_IDLE back to normal priority."""
    if not hasattr(os, "SCHED_IDLE"):
        return False
    try:
        with open("/proc/self/status") as f:
            caps = next((int(line.split()[1], 16) for line in f if line.startswith("CapEff:")), 0)
    except OSError:
        caps = 0
    if caps >> _CAP_SYS_NICE & 1:
        return True
    soft, _ = resource.getrlimit(resource.RLIMIT_NICE)
    return soft == resource.RLIM_INFINITY or soft >= 20  # nice 0 is allowed at an RLIMIT_NICE of 20 - 0


class Background:
    """The calling thread's scheduling class: idle while its robot is in the background."""

    def __init__(self) -> None:
        self.enabled = may_come_back()
        self._idle = False

    def set(self, background: bool) -> None:
        if not self.enabled or background == self._idle:
            return
        try:
            os.sched_setscheduler(0, os.SCHED_IDLE if background else os.SCHED_OTHER, os.sched_param(0))
            self._idle = background
        except OSError as exc:  # leave it as it is from now on
            self.enabled = False
            log.warning("a robot's process cannot change its scheduling class (%s): it stays %s", exc,
                        "idle" if self._idle else "at normal priority")


def explain() -> str:
    """The console's one log line on it."""
    if may_come_back():
        return "robots the operator is not on run at idle CPU priority (SCHED_IDLE)"
    return ("robots the operator is not on run at normal CPU priority: lowering and restoring it needs "
            "CAP_SYS_NICE (docker run --cap-add SYS_NICE) or an RLIMIT_NICE of 20 (ulimit -e 20)")
