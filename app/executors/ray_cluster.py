"""Ray as askhelp's executor: jobs as Ray tasks, persistent workers as Ray actors.

The only module that imports ``ray`` (an optional extra, ``askhelp[ray]``); it is
imported when ``--ray`` is given, never before. What Ray already does well is left to
Ray:

- a map's chunks are tasks with ``max_retries``: a worker process or node that dies
  mid-chunk has that chunk run again elsewhere, and since a chunk is a pure function of
  its jobs the retry returns the very records the first attempt would have;
- persistent workers are actors with ``max_restarts`` / ``max_task_retries``: a dead
  one is rebuilt from its constructor arguments and the call repeated;
- a hosted object (a console's robot) is an actor that is *not* restarted: it holds
  state no constructor can rebuild (an episode half played), so its end is reported
  (:meth:`RayHosted.wait_gone`) and its owner decides what follows;
- shared data (a run's spec, the gate's weights each PPO iteration, the files the
  policies are built from) goes into the object store once (``ray.put``) and is
  fetched by each node, so no worker reads the driver's disk;
- an interrupted map (Ctrl-C) cancels its outstanding tasks with ``ray.cancel``.

Results come back to the driver, which alone writes files.
"""

from __future__ import annotations

import contextlib
import logging
import math
import os
import socket
import threading
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any

import ray
from ray.exceptions import RayActorError, RayTaskError

from app.executors import files
from app.executors.executor import ExecutorError, HostGone, Node, R, S, T, list_chunk

TASK_RETRIES = 3
"""Attempts after the first for a chunk whose worker died (system failures only: an
exception the work itself raises is the same on every attempt, so it is not retried)."""
ACTOR_RESTARTS = 3
HOSTED_CPUS = 0.05
"""What a hosted object (a console's robot) asks of a node's CPUs: a robot stepping a
few times a second uses a fraction of a core, and one CPU per actor would hold a two-core
node to two robots (this holds twenty per core); asking for some, not none, is what lets
SPREAD deal the robots out over the nodes."""
CHUNKS_PER_CPU = 2
"""A map is cut into at least this many chunks per CPU of the cluster, so no CPU idles
while the last long chunk finishes, and a retried chunk costs little."""


def _here() -> Node:
    return Node(ray.get_runtime_context().get_node_id(), ray.util.get_node_ip_address())


@ray.remote(max_retries=TASK_RETRIES)
def run_chunk(fn: Callable[[Any, Any], Any], shared: Any, chunk: Sequence[Any],
              sent: Mapping[str, bytes]) -> tuple[list[Any], Node]:
    """One chunk of a map, on whichever node Ray chose; the node comes back with it."""
    files.receive(sent)
    return [fn(shared, item) for item in chunk], _here()


@ray.remote(max_retries=TASK_RETRIES)
def run_batch(fn: Callable[[Any, Sequence[Any]], Any], shared: Any, chunk: Sequence[Any],
              sent: Mapping[str, bytes]) -> tuple[list[Any], Node]:
    """One chunk of a batched map (one worker's batch), on whichever node Ray chose."""
    files.receive(sent)
    return list_chunk(fn, shared, chunk), _here()


@ray.remote(num_cpus=1, max_restarts=ACTOR_RESTARTS, max_task_retries=ACTOR_RESTARTS)
class HostedWorker:
    """An actor holding one persistent worker (its environments, its policies)."""

    def __init__(self, factory: Callable[..., Any], args: tuple, sent: Mapping[str, bytes]) -> None:
        files.receive(sent)
        self.worker = factory(*args)

    def call(self, method: str, shared: Any, arg: Any) -> Any:
        return getattr(self.worker, method)(shared, arg)


@ray.remote(num_cpus=HOSTED_CPUS, max_restarts=0, max_concurrency=2)
class HostedObject:
    """An actor holding one long-lived object (a console's robot: its simulator, policies
    and camera), asking for :data:`HOSTED_CPUS` of a CPU. Two threads:
    one for the calls (the owner sends one at a time), one for :meth:`until_closed`,
    which its owner keeps waiting on to learn at once if the actor dies."""

    def __init__(self, factory: Callable[..., Any], args: tuple, sent: Mapping[str, bytes]) -> None:
        files.receive(sent)
        self._closed = threading.Event()
        self.obj = factory(*args)

    def call(self, method: str, args: tuple) -> Any:
        return getattr(self.obj, method)(*args)

    def where(self) -> str:
        here = _here()
        return f"pid {os.getpid()} on node {here.node_id[:12]} ({here.ip})"

    def until_closed(self) -> None:
        self._closed.wait()

    def close(self) -> None:
        try:
            getattr(self.obj, "close", lambda: None)()
        finally:
            self._closed.set()


class RayHosted:
    """The owner's handle on a :class:`HostedObject` (app.executors.executor.Hosted)."""

    CLOSE_S = 5.0

    def __init__(self, factory: Callable[..., Any], args: tuple, name: str, sent: Mapping[str, bytes]) -> None:
        self.name = name
        self._actor = HostedObject.options(scheduling_strategy="SPREAD").remote(factory, args, ray.put(dict(sent)))
        self._until = self._actor.until_closed.remote()
        try:
            self.where = ray.get(self._actor.where.remote())
        except RayActorError as exc:  # its constructor failed
            raise HostGone(_why_gone(exc)) from None
        except RayTaskError as exc:
            raise _cause(exc) from exc

    def call(self, method: str, *args: Any) -> Any:
        try:
            return ray.get(self._actor.call.remote(method, args))
        except RayActorError as exc:
            raise HostGone(_why_gone(exc)) from None
        except RayTaskError as exc:
            raise _cause(exc) from exc

    def wait_gone(self) -> str | None:
        try:
            ray.get(self._until)
            return None
        except RayActorError as exc:
            return _why_gone(exc)
        except Exception as exc:  # the runtime itself went away (ray.shutdown)
            return f"{type(exc).__name__}: {exc}"

    def close(self) -> None:
        try:
            ray.get(self._actor.close.remote(), timeout=self.CLOSE_S)
        except Exception:  # already dead, or stuck: it is killed below either way
            pass
        with contextlib.suppress(Exception):
            ray.kill(self._actor)


def _why_gone(exc: RayActorError) -> str:
    """Ray's account of an actor's death, shortened to what a page can show."""
    text = str(exc).strip().splitlines()
    detail = next((line.strip() for line in text if "SIGKILL" in line or "killed" in line or "exit" in line.lower()),
                  text[0] if text else "")
    return f"the robot's Ray actor died ({detail[:200]})" if detail else "the robot's Ray actor died"


def _cause(exc: RayTaskError) -> BaseException:
    return exc.cause if isinstance(exc.cause, Exception) else exc


def _get(ref: ray.ObjectRef) -> Any:
    """The result, or the work's own exception (a ValueError stays a ValueError, with a
    message a person can read), the remote traceback chained to it."""
    try:
        return ray.get(ref)
    except RayTaskError as exc:
        if isinstance(exc.cause, Exception):
            raise exc.cause from exc
        raise


@contextlib.contextmanager
def _cancelled_on_exit(refs: Sequence[ray.ObjectRef]) -> Iterator[None]:
    """Ctrl-C, an error, or a consumer that stopped reading: cancel what is still queued
    or running rather than leave the cluster busy with a run nobody will collect."""
    try:
        yield
    except BaseException:
        for ref in refs:
            ray.cancel(ref)
        raise


class RayWorkers:
    def __init__(self, factory: Callable[..., Any], count: int, args: tuple, sent: Mapping[str, bytes]) -> None:
        sent_ref = ray.put(dict(sent))
        self._actors = [HostedWorker.options(scheduling_strategy="SPREAD").remote(factory, args, sent_ref)
                        for _ in range(count)]

    def each(self, method: str, shared: Any, args: Sequence[Any]) -> list[Any]:
        shared_ref = ray.put(shared)
        refs = [self._actors[k % len(self._actors)].call.remote(method, shared_ref, a) for k, a in enumerate(args)]
        return [_get(r) for r in refs]

    def close(self) -> None:
        for actor in self._actors:
            ray.kill(actor)
        self._actors = []


class RayExecutor:
    remote = True

    def __init__(self, address: str, chunk_size: int | None = None) -> None:
        self.address = address
        self.chunk_size = chunk_size
        """Jobs per task, overriding the caller's (tests and benchmarks set it)."""

    def cpus(self) -> int:
        return int(ray.cluster_resources().get("CPU", 0))

    def _chunk(self, n: int, requested: int) -> int:
        if self.chunk_size:
            return self.chunk_size
        return max(1, min(requested, math.ceil(n / (CHUNKS_PER_CPU * max(1, self.cpus())))))

    def map(self, fn: Callable[[S, T], R], shared: S, items: Sequence[T], *, chunk_size: int = 1,
            files: Mapping[str, bytes] | None = None,
            placed: Callable[[Node, int], None] | None = None) -> Iterator[R]:
        items = list(items)
        if items:
            yield from self._chunked(run_chunk, fn, shared, items, self._chunk(len(items), chunk_size), files, placed)

    def map_batches(self, fn: Callable[[S, Sequence[T]], Iterator[R]], shared: S, items: Sequence[T], *,
                    files: Mapping[str, bytes] | None = None,
                    placed: Callable[[Node, int], None] | None = None) -> Iterator[R]:
        items = list(items)
        if items:
            size = self.chunk_size or math.ceil(len(items) / (CHUNKS_PER_CPU * max(1, self.cpus())))
            yield from self._chunked(run_batch, fn, shared, items, size, files, placed)

    @staticmethod
    def _chunked(task: Any, fn: Callable, shared: Any, items: list, size: int, files: Mapping[str, bytes] | None,
                 placed: Callable[[Node, int], None] | None) -> Iterator[Any]:
        """``task`` over chunks of ``size`` items, spread over the nodes; results in item order."""
        shared_ref, sent_ref = ray.put(shared), ray.put(dict(files or {}))
        refs = [task.options(scheduling_strategy="SPREAD").remote(fn, shared_ref, items[i:i + size], sent_ref)
                for i in range(0, len(items), size)]
        with _cancelled_on_exit(refs):
            for ref in refs:  # in job order, whichever finished first
                results, node = _get(ref)
                if placed is not None:
                    placed(node, len(results))
                yield from results

    def start_workers(self, factory: Callable[..., Any], count: int, *args: Any,
                      files: Mapping[str, bytes] | None = None) -> RayWorkers:
        cpus = self.cpus()
        if cpus < count:
            raise ExecutorError(f"{count} workers take one CPU each, and the Ray cluster at {self.address} has "
                                f"{cpus}: add nodes or ask for fewer workers")
        return RayWorkers(factory, count, args, files or {})

    def host(self, factory: Callable[..., Any], *args: Any, name: str = "",
             files: Mapping[str, bytes] | None = None) -> RayHosted:
        return RayHosted(factory, args, name, files or {})

    def describe(self) -> dict:
        return {"backend": "ray", "address": self.address, "gcs_address": ray.get_runtime_context().gcs_address}

    def close(self) -> None:
        ray.shutdown()


def _answers(address: str, timeout_s: float = 5.0) -> bool:
    """Whether anything listens at a ``host:port`` head address. Ray itself would wait
    minutes, retrying, before it gave up on an address nobody answers at."""
    host, _, port = address.rpartition(":") if ":" in address else (address, "", "6379")
    try:
        with socket.create_connection((host.strip("[]"), int(port)), timeout=timeout_s):
            return True
    except (OSError, ValueError):
        return False


def connect(address: str, num_cpus: int | None = None, chunk_size: int | None = None) -> RayExecutor:
    """Join the cluster at ``address`` (``auto``: the one this machine belongs to), or
    with ``local`` start one on this machine alone (``num_cpus`` CPUs: all by default)."""
    local = address == "local"
    if address not in ("local", "auto") and "://" not in address and not _answers(address):
        raise ExecutorError(f"no Ray cluster answers at {address} (is 'ray start --head' running there, "
                            "and is this its host:port?)")
    try:
        if local:  # "local": a new cluster even where one runs already (ray.init() would join it)
            ray.init(address="local", num_cpus=num_cpus, include_dashboard=False, logging_level=logging.WARNING,
                     _node_ip_address="127.0.0.1")  # a cluster of this machine alone stays on loopback
        else:
            ray.init(address=address, include_dashboard=False, logging_level=logging.WARNING)
    except (ConnectionError, ValueError, RuntimeError) as exc:
        raise ExecutorError(f"cannot reach a Ray cluster at {address!r}: {exc}".splitlines()[0]) from None
    return RayExecutor(address, chunk_size=chunk_size)
