"""Carrying an ``askhelp improve`` run from one machine to the next through its results.

A run's work folder (``runs/improve*``: the interventions, the fine-tune's data cache,
the PPO's iterations) is large and is not committed, but a three-round run can outlast
one sitting on a small machine. What a later round needs from an earlier one is small:
its nav policy and gate, the figures its stages recorded, and its deployment's
interventions. The first two are committed in the results folder
(``OUT/rounds/round-K/`` and ``OUT/improve.json``); the third is collected again,
because a deployment is a pure function of the pair deployed and its seeds, and the
copy is checked against the figures recorded the first time, so a run continued this
way learns from exactly the data it would have learned from had it never stopped.
"""

from __future__ import annotations

import json
import logging
import shutil
import time
from pathlib import Path
from typing import TYPE_CHECKING

from app.atomic import save_atomic
from policies.resources import shown_path

if TYPE_CHECKING:
    from app.experiments.improve import Improve

log = logging.getLogger(__name__)

BUNDLE = "rounds"
"""The folder below ``--out`` that holds each finished round's weights and cards."""

REPLAYED = ("episodes", "interventions", "human_steps", "handovers", "stored_steps")
"""What a re-collected deployment must reproduce of the recorded one."""


class RestoreError(ValueError):
    """The results cannot restore this run (other settings, weights missing, or a
    deployment that did not replay)."""


def bundle_round(folder: Path, r: int, out: Path) -> None:
    """Copy round ``r``'s fine-tuned nav policy and re-fitted gate, with their cards, from
    its work ``folder`` into ``out/rounds/round-r/`` (only what changed since the last
    copy), so that the results alone can continue the run elsewhere."""
    dest = out / BUNDLE / f"round-{r}"
    for name in ("nav.pt", "nav.json", "gate.pt", "gate.json"):
        src, target = folder / name, dest / name
        if not src.exists():
            continue
        if target.exists() and target.stat().st_size == src.stat().st_size \
                and target.stat().st_mtime >= src.stat().st_mtime:
            continue
        dest.mkdir(parents=True, exist_ok=True)
        save_atomic(target, lambda f, p=src: f.write(p.read_bytes()))


def restore(loop: "Improve", source: Path) -> dict:
    """Start ``loop``'s empty work folder from the results in ``source`` (an ``--out``
    folder of a run with the same settings): every finished round whose weights are
    bundled is taken as recorded, and its deployment collected again and checked.
    Returns what was restored: the rounds and the seconds the re-collection took."""
    if loop.state.get("restored"):  # the same command, rerun to resume after a kill
        return loop.state["restored"][-1]
    if loop.state.get("rounds"):
        raise RestoreError(f"{loop.work} already holds a run: restore only starts an empty work folder")
    doc_path = source / "improve.json"
    try:
        doc = json.loads(doc_path.read_text())
    except FileNotFoundError:
        raise RestoreError(f"--restore-from {source}: no improve.json there") from None
    except json.JSONDecodeError as exc:
        raise RestoreError(f"--restore-from {source}: improve.json is not JSON ({exc})") from None
    wanted = loop.state["settings"]
    stored = {**{k: v for k, v in _defaults().items() if k in wanted}, **doc.get("settings", {})}
    differ = sorted(k for k in wanted if stored.get(k) != wanted[k])
    if differ:
        raise RestoreError(f"--restore-from {source}: that run had other settings ({', '.join(differ)}); "
                           f"give the same ones to continue it")
    rounds = doc.get("rounds", {})
    kept: dict[str, dict] = {}
    if "train_autonomous" in rounds.get("0", {}):
        # round 0's pair is the shipped one, named afresh by this install
        kept["0"] = {k: v for k, v in rounds["0"].items() if k not in ("nav", "gate")}
    r = 1
    while str(r) in rounds and "train_autonomous" in rounds[str(r)] and "0" in kept:
        rd = rounds[str(r)]
        bundle = source / BUNDLE / f"round-{r}"
        own_nav = Path(rd["nav"]).parent.name == f"round-{r}"
        if not (bundle / "gate.pt").exists() or (own_nav and not (bundle / "nav.pt").exists()):
            break
        kept[str(r)] = json.loads(json.dumps(rounds[str(r)]))
        r += 1
    if not kept:
        raise RestoreError(f"--restore-from {source}: it holds no finished round")
    from app.experiments.improve import _gate_spec, _resolve

    nav, gate, _ = _resolve(loop.cfg)
    kept["0"].update(nav=nav, gate=gate)
    here = _namer(loop.work, nav, gate)
    for key, rd in kept.items():
        if key == "0":
            continue
        rd["nav"], rd["gate"] = here(rd["nav"]), here(rd["gate"])
        folder = loop.work / f"round-{key}"
        folder.mkdir(parents=True, exist_ok=True)
        for name in ("nav.pt", "nav.json", "gate.pt", "gate.json"):
            if (source / BUNDLE / f"round-{key}" / name).exists():
                shutil.copyfile(source / BUNDLE / f"round-{key}" / name, folder / name)
        for cand in ("candidate", "incumbent"):
            pick = rd.get("nav_select", {}).get(cand)
            if pick:
                pick["nav"] = here(pick["nav"])
                loop.state.setdefault("nav_selection", {})[pick["nav"]] = {"success": pick["success"],
                                                                           "spl": pick["spl"]}
        if "nav_select" in rd:
            rd["nav_select"]["kept"] = here(rd["nav_select"]["kept"])
    t0 = time.time()
    for key in sorted((k for k in kept if k != "0"), key=int):
        k = int(key)
        prev, rd = kept[str(k - 1)], kept[key]
        again = loop._deploy(k, prev["nav"], _gate_spec(prev), prev["takeover"], loop.work / f"round-{k}")
        recorded = rd.get("deploy", {})
        off = {f: (recorded.get(f), again.get(f)) for f in REPLAYED if recorded.get(f) != again.get(f)}
        if off:
            raise RestoreError(f"round {k}'s deployment did not replay as recorded (recorded, again): {off}; "
                               f"the weights or the code differ from the run's")
    loop.state["rounds"] = kept
    record = {"from": shown_path(source), "rounds": sorted(int(k) for k in kept), "replay_s": round(time.time() - t0, 1)}
    loop.state["restored"] = loop.state.get("restored", []) + [record]
    loop._save()
    log.info("restored rounds %s from %s; their deployments replayed in %.0f s", record["rounds"], source,
             record["replay_s"])
    return record


def _namer(work: Path, *shipped: str):
    """A path as the results wrote it -> the file here: round 0's shipped checkpoints are
    named by the results relative to where that run was started, or bare (an installed
    package), and live wherever this install keeps them; the rounds' own files are below
    the work folder, which the settings fix."""
    by_name = {Path(p).name: p for p in shipped}
    by_shown = {shown_path(Path(p)): p for p in shipped}

    def here(path: str) -> str:
        if Path(path).resolve().is_relative_to(work.resolve()):
            return path
        if path in by_shown:
            return by_shown[path]
        if not Path(path).exists() and Path(path).name in by_name:
            return by_name[Path(path).name]
        return path

    return here


def _defaults() -> dict:
    from dataclasses import asdict

    from app.experiments.improve import ImproveConfig

    return json.loads(json.dumps(asdict(ImproveConfig())))
