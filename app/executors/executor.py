"""What an executor promises, whichever engine runs the work.

Two shapes of fan-out cover askhelp: a *map* of a pure function over many small jobs
(episodes, rollout chunks of the imitation learner) and a group of *persistent
workers* that keep expensive state between calls (the gate PPO's rollout workers hold
their environments and the frozen nav policy across iterations). Both return results
in the order the jobs were given, never in the order they finished, so nothing
downstream can depend on which node was quicker.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol, TypeVar

S = TypeVar("S")
T = TypeVar("T")
R = TypeVar("R")


DEFAULT_BATCH = 16
"""Episodes a headless worker steps in lockstep unless told otherwise (app.episode.lockstep).
Measured on a 2-core machine (docs/performance.md): the nav policy's cost per step falls
about threefold from batch 1 to 16 and little after, while each slot holds a simulator
(about 30 MB) and a larger batch lengthens the tail of a chunk."""

CHUNKS_PER_WORKER = 2
"""A batched map is cut into this many chunks per worker: enough that a worker left with
a short chunk picks up another, few enough that each chunk fills a batch."""


def batch_chunk_size(n: int, workers: int) -> int:
    """Items per chunk of a batched map of ``n`` items over ``workers``."""
    return max(1, math.ceil(n / (CHUNKS_PER_WORKER * max(1, workers))))


def list_chunk(fn: Callable[[S, Sequence[T]], Iterator[R]], shared: S, chunk: Sequence[T]) -> list[R]:
    """``fn``'s results for one chunk, as a list (what travels back from a worker)."""
    return list(fn(shared, chunk))


class ExecutorError(RuntimeError):
    """An executor that cannot be started or used as asked; the message says why."""


@dataclass(frozen=True, order=True)
class Node:
    """A machine (a Ray node) that ran part of the work."""

    node_id: str
    ip: str


class Placements:
    """How many jobs each node's results carried: the run's record of where it ran."""

    def __init__(self) -> None:
        self.jobs: Counter[Node] = Counter()

    def add(self, node: Node, jobs: int) -> None:
        self.jobs[node] += jobs

    def rows(self, unit: str = "jobs") -> list[dict]:
        """One row per node (sorted by node id), its count under ``unit``."""
        return [{"node_id": n.node_id, "ip": n.ip, unit: k} for n, k in sorted(self.jobs.items())]


class WorkerGroup(Protocol):
    """``count`` persistent workers, each built once by ``factory(*args)``."""

    def each(self, method: str, shared: Any, args: Sequence[Any]) -> list[Any]:
        """``worker.method(shared, args[k])`` on worker ``k`` (modulo the count), results
        in the order of ``args``; ``shared`` (the gate's weights) is sent once."""
        ...

    def close(self) -> None: ...


class HostGone(RuntimeError):
    """A hosted object's process (a Ray actor) ended under it; the message says how."""


class Hosted(Protocol):
    """One long-lived object in a process of the executor's (a Ray actor): a robot's world
    that keeps its simulator, its policies and its recurrent state between calls, where a
    :class:`WorkerGroup`'s workers answer one batch of calls each."""

    where: str
    """Where it runs, for the log (its process id and node)."""

    def call(self, method: str, *args: Any) -> Any:
        """``obj.method(*args)`` there, waiting for the answer; the object's own exception
        comes back as it was raised, and HostGone if its process has ended."""
        ...

    def wait_gone(self) -> str | None:
        """Block until the object is closed (None) or its process ends under it (why)."""
        ...

    def close(self) -> None:
        """Call the object's ``close()`` there, then end its process."""
        ...


class Executor(Protocol):
    remote: bool
    """Whether the work may run where this machine's files are not: then whatever the
    work builds its policies from must be sent along (``files``)."""

    def map(self, fn: Callable[[S, T], R], shared: S, items: Sequence[T], *, chunk_size: int = 1,
            files: Mapping[str, bytes] | None = None,
            placed: Callable[[Node, int], None] | None = None) -> Iterator[R]:
        """``fn(shared, item)`` for every item, yielded in item order. Items travel in
        chunks of about ``chunk_size``; ``placed`` hears which node ran each chunk."""
        ...

    def map_batches(self, fn: Callable[[S, Sequence[T]], Iterator[R]], shared: S, items: Sequence[T], *,
                    files: Mapping[str, bytes] | None = None,
                    placed: Callable[[Node, int], None] | None = None) -> Iterator[R]:
        """``fn(shared, chunk)`` over chunks of the items the executor cuts, ``fn``
        yielding one result per item of its chunk in order; all yielded in item order.
        For work that is cheaper many at a time (episodes in lockstep): each chunk is one
        worker's batch, so chunks are as large as keeps every worker busy to the end.
        ``fn`` must give each item the result it would give it in any other chunk."""
        ...

    def start_workers(self, factory: Callable[..., Any], count: int, *args: Any,
                      files: Mapping[str, bytes] | None = None) -> WorkerGroup: ...

    def host(self, factory: Callable[..., Any], *args: Any, name: str = "",
             files: Mapping[str, bytes] | None = None) -> Hosted:
        """``factory(*args)`` built and kept in a process of the executor's, one call at
        a time (an executor that cannot, the local one, raises ExecutorError: the
        console's local robots have their own processes, app.console.robot.process_world)."""
        ...

    def describe(self) -> dict | None:
        """What a run records of the engine it ran on (None: this machine, nothing to say)."""
        ...

    def close(self) -> None: ...
