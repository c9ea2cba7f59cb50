"""What ``askhelp run`` and ``askhelp evaluate`` do, apart from parsing: which episodes are
played (a bundled split or a scenario path), which agent, gate and takeovers a spec names
(``--gate default`` and an adaptive gate bring their own nav policy), every policy built
before any episode so a bad spec fails at once, the runs, and what is said of them.

They sit with the experiments because ``--gate default`` is the shipped pair of
:mod:`policies.defaults`, above the runner. Heavy imports wait for the call, so the
command line starts quickly; :class:`RunOptions` is read when the command line is built.

Both take ``cluster``, the context the runs are played in (the command's Ray cluster, or
none: local processes), entered only once the input has been checked.
"""

from __future__ import annotations

import contextlib
import json
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from app.executors.executor import DEFAULT_BATCH
from app.sim.config import SimConfig
from app.tools.setting_field import setting

EVALUATED = ("n_episodes", "success", "spl", "interaction_rate", "mean_collisions", "mean_steps")
"""The figures ``evaluate`` records per split on a checkpoint card."""


@dataclass(frozen=True)
class RunOptions:
    """Every option of ``askhelp run`` but ``--ray`` (the command's own, shared with the others)."""

    split: str | None = setting(None, "bundled split: train, val, transfer, deploy or test (sealed: for final "
                                      "reports only; every run on it is entered in results/test-ledger.csv)")
    scenario: Path | None = setting(None, "a scenario file or folder (instead of --split)")
    agent: str | None = setting(None, "expert (the default), random, nav[:CKPT]; with --gate default the nav "
                                      "policy that gate was fitted to")
    gate: str = setting("never", "never, always, random:P, stuck:K, the learned/uncertainty gates, or default (the "
                                 "console's gate, its nav policy and takeover settings)")
    takeover: str | None = setting(None, "per-step (the paper's; default) or sustained[:min=N,after=K,match=M]")
    episodes: int = setting(100, "how many episodes (the pool is cycled if smaller)", min=1)
    seed: int = setting(0, "same seed, same episodes and same randomness")
    out: Path | None = setting(None, "folder for episodes.csv and summary.json")
    workers: int = setting(1, "processes to spread episodes over", min=1)
    rgb_size: int = setting(SimConfig.rgb_width, "policy camera resolution (square)", min=16, max=512)
    max_steps: int = setting(SimConfig.max_episode_steps, "step limit per episode", min=1)
    record_interventions: Path | None = setting(None, "folder to write every helped step into, with its frame "
                                                      "(askhelp interventions show DIR)")
    helper: str = setting("expert", "expert, expert:wrong=P (presses a wrong driving key with probability P), or "
                                    "explorer[:settle=S,resettle=S,wrong=P] (plans only on the robot's own map)")
    batch_size: int = setting(DEFAULT_BATCH, "episodes each worker steps in lockstep (the policies forward once per "
                                             "step for all of them); the results are the same for any value", min=1)
    streams: int = setting(1, "with an adaptive gate: the episodes are cut into this many streams of consecutive "
                              "episodes, each played in order as one robot would, its threshold starting afresh",
                           min=1)
    orders: int | None = setting(None, "with an adaptive gate: play the episodes this many times, each in another "
                                       "seeded order and as one stream (Table IV's draws; instead of --streams)",
                                 min=1)


def run_policies(agent: str | None, gate: str, takeover: str | None) -> tuple[str, str, str | None]:
    """(agent, gate, takeover) a run plays: ``--gate default`` is the console's pair and its
    takeovers; an adaptive gate without ``--agent`` drives with the nav policy its score was
    fitted to, helped as that score was measured; otherwise the expert unless told."""
    if gate == "default":
        from policies.defaults import with_default_gate

        agent, gate, takeover = with_default_gate(agent, takeover)
    elif gate.startswith("adaptive") and agent is None:
        from policies.defaults import CONSOLE_TAKEOVER, nav_for_gate

        agent, takeover = nav_for_gate(gate), takeover or CONSOLE_TAKEOVER
    return agent or "expert", gate, takeover


def run(options: RunOptions, cluster: contextlib.AbstractContextManager[Any] = contextlib.nullcontext()) -> list[str]:
    """Play the episodes ``options`` name and return what to print: the summary, and the
    files written (ValueError, ScenarioError, FileNotFoundError: input that makes no run)."""
    from app.roles.agents import build_agent
    from app.roles.gates import build_gate
    from app.roles.helpers import build_helper
    from app.roles.takeover import TakeoverConfig
    from app.runner import RunSpec, run_many
    from app.scenarios.bundled import pooled_episodes, split_path
    from app.tools.progress import episode_progress, progress_bar

    o = options
    if (o.split is None) == (o.scenario is None):
        raise ValueError("give exactly one of --split NAME or --scenario PATH")
    if o.orders is not None and o.streams != 1:
        raise ValueError("give at most one of --orders (every episode in each of K orders) and --streams (the "
                         "episodes cut in K)")
    pool = pooled_episodes(split_path(o.split) if o.split else o.scenario)
    config = replace(SimConfig(), rgb_width=o.rgb_size, rgb_height=o.rgb_size, max_episode_steps=o.max_steps)
    agent, gate, takeover = run_policies(o.agent, o.gate, o.takeover)
    build_agent(agent, config), build_gate(gate, config), build_helper(o.helper, config)  # fail fast, before any work
    spec = RunSpec(agent, gate, config, TakeoverConfig.parse(takeover or "per-step"), helper=o.helper,
                   streams=o.streams)
    with cluster, progress_bar(total=o.episodes * (o.orders or 1), desc=f"{agent} / {gate}") as bar:
        _, summary = run_many(pool, o.episodes, o.seed, spec, o.out, workers=o.workers, progress=episode_progress(bar),
                              interventions=o.record_interventions, batch=o.batch_size, orders=o.orders)
    return ran(summary, o.out, o.record_interventions)


def ran(summary: Mapping[str, Any], out: Path | None, interventions: Path | None) -> list[str]:
    """What ``run`` says of a finished run: its summary (floats to 4 places, the config left
    out: it is in summary.json) and the files it wrote."""
    from app.episode.interventions import describe

    shown = {k: (round(v, 4) if isinstance(v, float) else v) for k, v in summary.items() if k != "config"}
    lines = [json.dumps(shown, indent=2)]
    if out:
        lines.append(f"wrote {out / 'episodes.csv'} and {out / 'summary.json'}")
    if interventions:
        totals = describe(interventions)
        lines.append(f"wrote {totals['interventions']} interventions ({totals['episodes']} helped episodes) to "
                     f"{interventions}")
    return lines


def evaluate(agent: str, gate: str, splits: str, episodes: int, seed: int, workers: int, out: Path,
             card: Path | None = None, cluster: contextlib.AbstractContextManager[Any] = contextlib.nullcontext(),
             note: Callable[[str], object] = lambda line: None) -> Iterator[str]:
    """Run one agent and gate on each of ``splits`` (comma-separated) now, telling ``note``
    each split's success and SPL as it ends (ValueError, ScenarioError: input that makes no
    run); return what to print: the table, and with ``card`` where it was recorded, each
    file written as its line is read (:func:`evaluated`)."""
    from app.roles.agents import build_agent
    from app.roles.gates import build_gate
    from app.runner import RunSpec, run_many
    from app.scenarios.bundled import split_episodes
    from app.tools.progress import episode_progress, progress_bar

    config = SimConfig()
    build_agent(agent, config), build_gate(gate, config)
    rows = {}
    with cluster:
        for name in [s.strip() for s in splits.split(",") if s.strip()]:
            pool = split_episodes(name)
            with progress_bar(total=episodes, desc=f"{name}: {agent} / {gate}") as bar:
                _, summary = run_many(pool, episodes, seed, RunSpec(agent, gate, config), out / name,
                                      workers=workers, progress=episode_progress(bar))
            rows[name] = summary
            note(f"{name}: success {summary['success']:.3f}  spl {summary['spl']:.3f}")
    command = (f"askhelp evaluate --agent {agent} --gate {gate} --splits {','.join(rows)} --episodes {episodes} "
               f"--seed {seed}")
    return evaluated(rows, f"{agent} / {gate}", command, out, card)


def evaluated(rows: Mapping[str, Mapping[str, Any]], pair: str, command: str, out: Path,
              card: Path | None) -> Iterator[str]:
    """The Markdown table of ``rows`` (one per split), written to ``out``/table.md with the
    command that made it, and, with a ``card``, recorded there under ``pair``."""
    from app.tools.atomic import write_text_atomic

    lines = ["| split | episodes | success | SPL | interaction rate | collisions / episode | mean steps |",
             "|---|---|---|---|---|---|---|"]
    for name, s in rows.items():
        lines.append(f"| {name} | {s['n_episodes']} | {s['success']:.3f} | {s['spl']:.3f} | "
                     f"{s['interaction_rate']:.3f} | {s['mean_collisions']:.2f} | {s['mean_steps']:.1f} |")
    table = "\n".join(lines)
    write_text_atomic(out / "table.md", f"{table}\n\n`{command}`\n")
    yield table
    if card is not None:
        data = json.loads(card.read_text()) if card.exists() else {}
        data.setdefault("evaluation", {})[pair] = {
            "command": command,
            "per_split": {k: {m: v[m] for m in EVALUATED} for k, v in rows.items()},
        }
        write_text_atomic(card, json.dumps(data, indent=2) + "\n")
        yield f"recorded in {card}"
