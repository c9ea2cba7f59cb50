"""Callbacks told about every change, each isolated from the others' failures.

A robot tells its listeners (the operator desk) after every new frame or state change,
and the desk tells its own (the viser page). A broken listener must not stop a robot,
and since it is called on every frame, its first failure is logged with the traceback
and its repeats only at DEBUG, so one broken page cannot fill the log.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable

log = logging.getLogger(__name__)

Listener = Callable[[], None]


class Listeners:
    """A list of listeners, safe to add to and remove from while another thread calls them."""

    def __init__(self, owner: str) -> None:
        self._owner = owner
        """Who calls them, for the log (``session 1a2b3c``)."""
        self._fns: list[Listener] = []
        self._broken: set[int] = set()
        self._lock = threading.Lock()

    def add(self, fn: Listener) -> None:
        with self._lock:
            self._fns.append(fn)

    def remove(self, fn: Listener) -> None:
        with self._lock:
            if fn in self._fns:
                self._fns.remove(fn)

    def notify(self) -> None:
        """Call each listener, from the calling thread, without any lock held."""
        with self._lock:
            fns = list(self._fns)
        for fn in fns:
            try:
                fn()
            except Exception:
                if id(fn) in self._broken:
                    log.debug("%s: listener %r failed again", self._owner, fn, exc_info=True)
                else:
                    self._broken.add(id(fn))
                    log.exception("%s: listener %r failed (further failures are logged at DEBUG)", self._owner, fn)
