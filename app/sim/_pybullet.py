"""pybullet, without its "pybullet build time" banner.

The banner is printed by the C extension when a client connects, into the CLI's
output and progress lines, so file descriptors 1 and 2 point at /dev/null around
the import and the connection (and C stdio is flushed there, or the buffered
banner would surface at exit).
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator


def _libc_fflush() -> None:
    try:
        import ctypes

        ctypes.CDLL(None).fflush(None)
    except (OSError, AttributeError):
        pass


@contextlib.contextmanager
def _stdout_silenced() -> Iterator[None]:
    try:
        sys.stdout.flush()
        sys.stderr.flush()
        saved = (os.dup(1), os.dup(2))
    except (OSError, ValueError):
        yield
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        yield
    finally:
        _libc_fflush()
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        os.close(saved[0])
        os.close(saved[1])
        os.close(devnull)


with _stdout_silenced():
    import pybullet as pb


def connect_direct() -> int:
    """A new headless (DIRECT) physics client."""
    with _stdout_silenced():
        return pb.connect(pb.DIRECT)
