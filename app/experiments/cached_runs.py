"""A headless run kept on disk and keyed by everything it depends on: the one cache of
played episodes every table, the fleet simulation and the calibrations read.

A run's key (:func:`run_key`) names the agent, gate, takeover rules, episode pool, count
and seed (and the simulator's settings where they are not the defaults), and the SHA-1 of every file the policies are built from
(``app.runner.policy_files``: checkpoints, statistics). A shipped checkpoint keeps its
name when ``improve --ship`` replaces its weights, and the novelty gate's statistics are
read beside its threshold, so a key that digested fewer files would hand back episodes
that other weights played. A retrained file changes the key, and the run is played again.

A run of a table (:func:`cached_run`) lives in its own folder, with the key in
``spec.json``, written last, so a folder without it is an interrupted run. The fleet
simulation keeps its outlines in one file under the same key (``app.experiments.fleet_sim``).
"""

from __future__ import annotations

import csv
import hashlib
import json
import logging
from dataclasses import asdict, dataclass
from pathlib import Path

from tqdm import tqdm

from app.roles.takeover import TakeoverConfig
from app.runner import RunSpec, policy_files, run_many
from app.scenarios.loader import Episode
from app.sim.config import SimConfig
from app.tools.atomic import write_text_atomic
from app.tools.progress import episode_progress, progress_bar

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class CachedRun:
    folder: Path
    summary: dict
    rows: list[dict]
    """``episodes.csv``'s rows, in plan order (the same episodes in every run of a pool and seed)."""

    def column(self, name: str) -> list[float]:
        return [float(r[name] == "True") if r[name] in ("True", "False") else float(r[name]) for r in self.rows]


def run_key(agent: str, gate: str, takeover: str, pool_name: str, episodes: int, seed: int,
            config: SimConfig = SimConfig(), helper: str = "expert", orders: int | None = None) -> dict:
    """What decides a run's episodes: the specs, the pool's name, count and seed, and the
    SHA-1 of every file the agent and gate read, by file name (the same in any folder)."""
    spec = RunSpec(agent, gate, config, TakeoverConfig.parse(takeover), helper=helper)
    digests = {Path(name).name: hashlib.sha1(data).hexdigest() for name, data in sorted(policy_files(spec).items())}
    key = {"agent": agent, "gate": gate, "takeover": takeover, "pool": pool_name, "episodes": episodes,
           "seed": seed, "files_sha1": digests}
    if config != SimConfig():  # another simulator (improve's tiny runs): its episodes are other episodes
        key["sim"] = asdict(config)
    if orders is not None:
        key["orders"] = orders
    return key if helper == "expert" else {**key, "helper": helper}


def cached_run(folder: Path, agent: str, gate: str, takeover: str, pool: list[Episode], pool_name: str,
               episodes: int, seed: int, workers: int = 2, config: SimConfig = SimConfig(),
               helper: str = "expert", cached_only: bool = False, orders: int | None = None) -> CachedRun | None:
    """The run in ``folder`` if its key matches, else the run, made and kept there
    (``cached_only``: else None, and nothing is run). ``orders``: a gate that learns
    online, its episodes played in that many orders (``app.runner.ordered_plan``)."""
    key = run_key(agent, gate, takeover, pool_name, episodes, seed, config, helper, orders)
    spec_file = folder / "spec.json"
    if not (spec_file.exists() and json.loads(spec_file.read_text()) == key and (folder / "summary.json").exists()):
        if cached_only:
            return None
        with progress_bar(total=episodes * (orders or 1), desc=folder.name, leave=False) as bar:
            run_many(pool, episodes, seed, RunSpec(agent, gate, config, TakeoverConfig.parse(takeover), helper=helper),
                     folder, workers=workers, progress=episode_progress(bar), orders=orders)
        write_text_atomic(spec_file, json.dumps(key, indent=1))  # last: it marks the run complete
    summary = json.loads((folder / "summary.json").read_text())
    with open(folder / "episodes.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    operator = summary.get("operator_seconds_per_episode")  # absent from some summaries (Table I's runs on val)
    log.info("%s: success %.3f%s", folder.name, summary["success"],
             "" if operator is None else f", operator {operator:.1f} s/episode")
    return CachedRun(folder, summary, rows)


@dataclass(frozen=True)
class PoolRuns:
    """A table's runs on one pool: the same episodes and seeds for every gate (so the
    runs pair episode by episode), each run in ``folder/<name>/``, and one bar over all
    of them that ticks whether a run is read or played."""

    folder: Path
    pool: list[Episode]
    pool_name: str
    episodes: int
    seed: int
    workers: int = 2
    bar: tqdm | None = None
    agent: str = "nav"

    def run(self, name: str, gate: str, takeover: str = "per-step") -> CachedRun:
        if self.bar is not None:
            self.bar.set_postfix_str(name, refresh=False)
        run = cached_run(self.folder / name, self.agent, gate, takeover, self.pool, self.pool_name, self.episodes,
                         self.seed, self.workers)
        if self.bar is not None:
            self.bar.update(1)
        return run

    def not_made(self, n: int) -> None:
        """The bar, told that ``n`` of the runs it counts will not be made."""
        if self.bar is not None:
            self.bar.total -= n
            self.bar.refresh()


def helper_suffix(helper: str) -> str:
    """What a table's files and runs folder gain for a helper other than the expert:
    ``explorer:settle=5`` -> ``-explorer-settle5``."""
    if helper == "expert":
        return ""
    return "-" + "".join(c if c.isalnum() or c == "." else "-" for c in helper.replace("=", "")).strip("-")
