"""Processes on this machine: the default executor, the pool askhelp has always used.

One worker (the default) runs everything in this process, in order; more start a pool
of spawned processes. Spawn, not fork: a forked child can inherit torch's thread-pool
locks mid-use and hang. The files the work reads are this machine's, so nothing is
sent (``files`` is ignored) and a run records nothing about where it ran.
"""

from __future__ import annotations

import functools
import multiprocessing
import uuid
from collections.abc import Callable, Iterator, Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Any

from app.executors.executor import ExecutorError, Node, R, S, T, batch_chunk_size, list_chunk


def _pool(workers: int) -> ProcessPoolExecutor:
    return ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"))


def _stop_now(pool: ProcessPoolExecutor) -> None:
    """End a batched map now (Ctrl-C, an error, a reader that stops early): its chunks are
    a worker's whole share of the run, so waiting for the running ones to finish could take
    minutes; the queued ones are dropped and the workers ended, as the work is a pure
    function of its items and nothing of it is kept."""
    workers = list((getattr(pool, "_processes", None) or {}).values())  # the pool's own processes
    pool.shutdown(wait=False, cancel_futures=True)
    for proc in workers:
        proc.terminate()
    for proc in workers:
        proc.join(10)


class LocalExecutor:
    remote = False

    def __init__(self, workers: int = 1) -> None:
        self.workers = workers

    def map(self, fn: Callable[[S, T], R], shared: S, items: Sequence[T], *, chunk_size: int = 1,
            files: Mapping[str, bytes] | None = None,
            placed: Callable[[Node, int], None] | None = None) -> Iterator[R]:
        if self.workers <= 1:
            for item in items:
                yield fn(shared, item)
            return
        pool = _pool(self.workers)
        try:
            yield from pool.map(functools.partial(fn, shared), items, chunksize=chunk_size)
        finally:
            # Ctrl-C, an error or a reader that stops early: the work not yet begun is dropped,
            # not played to the end first (``with`` would wait for every queued item).
            pool.shutdown(cancel_futures=True)

    def map_batches(self, fn: Callable[[S, Sequence[T]], Iterator[R]], shared: S, items: Sequence[T], *,
                    files: Mapping[str, bytes] | None = None,
                    placed: Callable[[Node, int], None] | None = None) -> Iterator[R]:
        items = list(items)
        if self.workers <= 1 or len(items) <= 1:
            yield from fn(shared, items)  # one chunk, streamed: records arrive as they finish
            return
        size = batch_chunk_size(len(items), self.workers)
        chunks = [items[i:i + size] for i in range(0, len(items), size)]
        pool = _pool(min(self.workers, len(chunks)))
        finished = False
        try:
            for results in pool.map(functools.partial(list_chunk, fn, shared), chunks):
                yield from results
            finished = True
        finally:
            if finished:
                pool.shutdown(cancel_futures=True)
            else:
                _stop_now(pool)

    def start_workers(self, factory: Callable[..., Any], count: int, *args: Any,
                      files: Mapping[str, bytes] | None = None) -> LocalWorkers:
        return LocalWorkers(factory, count, args)

    def host(self, factory: Callable[..., Any], *args: Any, name: str = "",
             files: Mapping[str, bytes] | None = None) -> Any:
        raise ExecutorError("local processes host no objects: a robot in a local process of its own is "
                            "app.console.robot.process_world's (--robot-processes on)")

    def describe(self) -> dict | None:
        return None

    def close(self) -> None:
        pass


_HOSTED: dict[str, Any] = {}
"""In a pool process: its worker for each group, built on the group's first call there."""


def _call_hosted(group: str, factory: Callable[..., Any], args: tuple, method: str, shared: Any, arg: Any) -> Any:
    worker = _HOSTED.get(group)
    if worker is None:
        worker = _HOSTED[group] = factory(*args)
    return getattr(worker, method)(shared, arg)


class LocalWorkers:
    """One worker in this process, or one per process of a pool that lives as long as
    the group, so each keeps its caches warm from one call to the next."""

    def __init__(self, factory: Callable[..., Any], count: int, args: tuple) -> None:
        self._factory, self._args = factory, args
        self._group = uuid.uuid4().hex
        self._pool = _pool(count) if count > 1 else None
        self._inline: Any = None

    def each(self, method: str, shared: Any, args: Sequence[Any]) -> list[Any]:
        if self._pool is None:
            if self._inline is None:
                self._inline = self._factory(*self._args)
            return [getattr(self._inline, method)(shared, a) for a in args]
        n = len(args)
        return list(self._pool.map(_call_hosted, [self._group] * n, [self._factory] * n, [self._args] * n,
                                   [method] * n, [shared] * n, args))

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(cancel_futures=True)
        elif self._inline is not None and hasattr(self._inline, "close"):
            self._inline.close()
