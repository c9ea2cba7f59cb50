"""The files the policies are built from, read from this machine's disk or from bytes a
driver sent.

A worker on another machine does not see the driver's files: a checkpoint named
``runs/gate.pt`` on the driver is not there, or is another file, on a cluster node. So
everything that builds a policy from a file (checkpoints, the novelty statistics) reads
it through :func:`read_bytes` and :func:`exists`. On the driver, :func:`recording`
collects every file a build read; a worker that was sent those bytes
(:func:`receive`) then finds them under the same names, before anything on its own
disk. Without a recording or received files this is plain file reading, so a local run
reads exactly what it read before.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
from collections.abc import Iterator, Mapping
from pathlib import Path

_RECEIVED: dict[str, bytes] = {}
"""Files this process was sent, by the name the driver read them under."""
_RECORDINGS: list[dict[str, bytes]] = []


def _key(path: str | os.PathLike[str]) -> str:
    return os.fspath(Path(path))


def exists(path: str | os.PathLike[str]) -> bool:
    return _key(path) in _RECEIVED or Path(path).exists()


def read_bytes(path: str | os.PathLike[str]) -> bytes:
    """The file's bytes: as sent to this process if they were, else from the disk."""
    key = _key(path)
    data = _RECEIVED[key] if key in _RECEIVED else Path(path).read_bytes()
    for recording in _RECORDINGS:
        recording[key] = data
    return data


def fingerprint(path: str | os.PathLike[str]) -> str | None:
    """SHA-1 of the file's bytes (read through :func:`read_bytes`, so a recording sees
    it), or None when there is no such readable file: a cache keyed by it notices a file that
    was replaced, and a cache hit still tells a recording the file is needed."""
    try:
        return hashlib.sha1(read_bytes(path)).hexdigest() if exists(path) else None
    except OSError:  # a folder, or unreadable: the loader that follows says so
        return None


@contextlib.contextmanager
def recording() -> Iterator[dict[str, bytes]]:
    """Collect the files read inside the block: what a worker must be sent to build the
    same policies."""
    read: dict[str, bytes] = {}
    _RECORDINGS.append(read)
    try:
        yield read
    finally:
        _RECORDINGS.remove(read)


def receive(sent: Mapping[str, bytes]) -> None:
    """Make the driver's files readable in this (worker) process under their names."""
    _RECEIVED.update(sent)
