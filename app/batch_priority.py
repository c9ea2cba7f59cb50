"""askhelp's batch commands give way to interactive work on the same machine.

Training, sweeps and table builds keep every core busy for hours; a live console on the
same machine (a lab's one workstation, the robot server beside a learner) must still show
its operator the next frame at once. So these commands lower their own CPU priority when
they start (``nice``; every thread and process they start inherits it): alone on a
machine they run exactly as fast, and beside a console the scheduler hands the console
the core whenever it wants one. ``askhelp --nice 0 ...`` (or ``ASKHELP_NICE=0``) keeps
the normal priority.
"""

from __future__ import annotations

import os

NICE_ENV = "ASKHELP_NICE"
BATCH_NICE = 10
"""How much a batch command lowers its priority by default (of Linux's 0 to 19)."""
BATCH_COMMANDS = frozenset({"run", "improve", "train", "table1", "table2", "table3", "fleet-sim", "calibrate",
                            "evaluate"})
"""The commands that are batch work (the console, replays, exports and checks are not)."""


def give_way(command: str | None, nice: int) -> int | None:
    """Lower this process's priority by ``nice`` if ``command`` is batch work; the nice
    value it runs at then, or None where nothing changed."""
    if command not in BATCH_COMMANDS or nice <= 0 or not hasattr(os, "nice"):
        return None
    return os.nice(nice)
