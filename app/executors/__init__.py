"""Where askhelp's fan-out runs: processes on this machine (the default) or a Ray cluster.

Everything that spreads work asks this one seam for its executor: the runner's
episodes (and so ``run``, ``evaluate``, the tables and the fleet simulation), novelty
fitting, and the rollout workers of the gate's PPO and of the nav policy's imitation
learning. The command line picks the executor once per command (``--ray``) with
:func:`using`; the library asks :func:`current` where it fans out, so a table's many
runs, and their episodes, all go to the same cluster without every function between
the command and the runner carrying it.

Ray is an optional extra and is imported only by :func:`connect_ray`.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator

from app.executors.executor import Executor, ExecutorError, Hosted, HostGone, Node, Placements, WorkerGroup
from app.executors.local import LocalExecutor
from app.tools.loopback import is_loopback

__all__ = ["Executor", "ExecutorError", "HostGone", "Hosted", "LocalExecutor", "Node", "Placements", "WorkerGroup",
           "connect_ray", "current", "using"]

RAY_EXTRA = "pip install 'askhelp[ray]'"

_INSTALLED: list[Executor] = []


def current(workers: int = 1) -> Executor:
    """The executor a command installed (a Ray cluster), else ``workers`` local processes."""
    return _INSTALLED[-1] if _INSTALLED else LocalExecutor(workers)


@contextlib.contextmanager
def using(executor: Executor) -> Iterator[Executor]:
    """Run everything inside the block on ``executor`` (it is not closed on the way out)."""
    _INSTALLED.append(executor)
    try:
        yield executor
    finally:
        _INSTALLED.remove(executor)


def _loopback(address: str) -> bool:
    """Whether a cluster address (``[scheme://]host:port``) names this machine's loopback."""
    return is_loopback(address.split("://")[-1].rsplit(":", 1)[0].strip("[]"))


def ray_environment(address: str) -> None:
    """Environment defaults for a cluster on this machine, set before Ray is imported (it
    reads them then) and never over a value the user gave: Ray's node address becomes
    127.0.0.1 instead of the network interface's, so nothing is advertised or dialled
    beyond loopback; and Ray's usage statistics are not sent anywhere."""
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    if address == "local" or _loopback(address):
        os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")


def connect_ray(address: str, num_cpus: int | None = None, chunk_size: int | None = None) -> Executor:
    """A Ray executor: ``auto`` joins the cluster this machine belongs to, ``local``
    starts one here for this process, anything else is a cluster's address
    (``host:port``). Raises :class:`ExecutorError` naming the extra when Ray is not
    installed, and when there is no cluster to join."""
    ray_environment(address)
    try:
        from app.executors import ray_cluster
    except ImportError as exc:
        if exc.name != "ray" and not (exc.name or "").startswith("ray."):
            raise
        raise ExecutorError(f"--ray needs Ray, an optional extra: {RAY_EXTRA}") from None
    return ray_cluster.connect(address, num_cpus=num_cpus, chunk_size=chunk_size)
