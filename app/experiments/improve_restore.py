"""Carrying an ``askhelp improve`` run from one machine to the next through its results.

A run's work folder (``runs/improve*``: the interventions, the fine-tune's data cache,
the PPO's iterations) is large and is not committed, but a three-round run can outlast
one sitting on a small machine. What a later round needs from an earlier one is small:
its nav policy and gate, the figures its stages recorded, and its deployment's
interventions. The first two are committed in the results folder
(``OUT/rounds/round-K/``, with their SHA-1 in ``OUT/improve.json``); the third is
collected again, because a deployment is a pure function of the pair deployed and its
seeds, and the copy is checked against the figures recorded the first time, so a run
continued this way learns from exactly the data it would have learned from had it
never stopped.
"""

from __future__ import annotations

import json
import logging
import shutil
import time
from dataclasses import asdict
from pathlib import Path

from app.executors.files import fingerprint
from app.experiments.improve import (
    BUNDLE,
    ROUND_FILES,
    Improve,
    ImproveConfig,
    gate_spec,
    portable,
    recorded_episodes,
)
from policies.resources import CHECKPOINTS, shown_path

log = logging.getLogger(__name__)

REPLAYED = ("episodes", "interventions", "human_steps", "handovers", "stored_steps")
"""What a re-collected deployment must reproduce of the recorded one."""


class RestoreError(ValueError):
    """The results cannot restore this run (other settings, files missing or changed,
    or a deployment that did not replay)."""


def restore(loop: Improve, source: Path) -> dict:
    """Start ``loop``'s empty work folder from the results in ``source`` (an ``--out``
    folder of a run with the same settings): every finished round up to ``loop``'s last
    whose files are bundled is taken as recorded, and its deployment collected again and
    checked. Returns what was restored: the source, the rounds, the seconds it took."""
    done = loop.state.get("restored")
    if done:  # the same command, rerun to resume after a kill
        if done[-1]["from"] != shown_path(source):
            log.warning("%s was restored from %s; --restore-from %s is ignored", loop.work, done[-1]["from"], source)
        return done[-1]
    if loop.state.get("rounds") or any(loop.work.glob("round-*")):
        raise RestoreError(f"{loop.work} already holds a run: --restore-from only starts an empty work folder")
    try:
        doc = json.loads((source / "improve.json").read_text())
    except FileNotFoundError:
        raise RestoreError(f"--restore-from {source}: no improve.json there") from None
    except json.JSONDecodeError as exc:
        raise RestoreError(f"--restore-from {source}: improve.json is not JSON ({exc})") from None
    wanted = portable(loop.state["settings"])  # as the results wrote them
    defaults = portable(json.loads(json.dumps(asdict(ImproveConfig()))))
    stored = {**{k: v for k, v in defaults.items() if k in wanted}, **doc.get("settings", {})}
    differ = sorted(k for k in wanted if stored.get(k) != wanted[k])
    if differ:
        raise RestoreError(f"--restore-from {source}: that run had other settings ({', '.join(differ)}); "
                           f"give the same ones to continue it")
    rounds = doc.get("rounds", {})
    if "train_autonomous" not in rounds.get("0", {}):
        raise RestoreError(f"--restore-from {source}: it holds no finished round")
    kept = {"0": json.loads(json.dumps(rounds["0"]))}
    round0 = {kept["0"][k]: _shipped(kept["0"][k], source) for k in ("nav", "gate")}  # recorded -> here
    kept["0"]["nav"], kept["0"]["gate"] = round0[kept["0"]["nav"]], round0[kept["0"]["gate"]]
    work = Path(doc["settings"]["work_dir"])
    for r in range(1, loop.cfg.rounds + 1):
        rd = rounds.get(str(r), {})
        if "train_autonomous" not in rd:
            break
        missing = _check_bundle(source / BUNDLE / f"round-{r}", rd)
        if missing:
            log.warning("round %d of %s is finished but %s: it and the rounds after it are run again", r, source,
                        missing)
            break
        kept[str(r)] = json.loads(json.dumps(rd))
    here = _namer(work, loop.work, round0, source)
    for key, rd in kept.items():
        if key == "0":
            continue
        for name in ROUND_FILES:
            if (source / BUNDLE / f"round-{key}" / name).exists():
                (loop.work / f"round-{key}").mkdir(parents=True, exist_ok=True)
                shutil.copyfile(source / BUNDLE / f"round-{key}" / name, loop.work / f"round-{key}" / name)
        rd["nav"], rd["gate"] = here(rd["nav"]), here(rd["gate"])
        pick = rd.get("nav_select")
        if pick:
            pick["kept"] = here(pick["kept"])
            for cand in ("candidate", "incumbent"):
                pick[cand]["nav"] = here(pick[cand]["nav"])
                loop.state.setdefault("nav_selection", {})[pick[cand]["nav"]] = {
                    "success": pick[cand]["success"], "spl": pick[cand]["spl"]}
    t0 = time.time()
    for k in range(1, len(kept)):
        prev, rd = kept[str(k - 1)], kept[str(k)]
        again = loop.deploy(k, prev["nav"], gate_spec(prev), prev["takeover"], loop.work / f"round-{k}")
        recorded = rd.get("deploy", {})
        off = {f: (recorded.get(f), again.get(f)) for f in REPLAYED if recorded.get(f) != again.get(f)}
        if off:
            raise RestoreError(f"round {k}'s deployment did not replay as recorded (recorded, again): {off}; "
                               f"the weights or the code differ from the run's")
    loop.state["rounds"] = kept
    record = {"from": shown_path(source), "rounds": sorted(int(k) for k in kept), "replay_s": round(time.time() - t0, 1)}
    loop.state["restored"] = [record]
    loop.save()
    log.info("restored rounds %s from %s; their deployments replayed in %.0f s", record["rounds"], source,
             record["replay_s"])
    record["evaluations_replayed"] = _replay_evaluations(loop, source)
    return record


REPLAYED_EVALUATIONS = ("val-autonomous", "val-gate")
"""The evaluation runs a restore makes again when the results do not keep their episodes
(results written before they did): what the table's intervals over val and its paired
differences to round 0 are bootstrapped from."""


def _replay_evaluations(loop: Improve, source: Path) -> list[str]:
    """Run again, into the work folder, each restored round's val evaluation whose
    per-episode file the results do not keep, and check it against the recorded figures
    (an evaluation, like a deployment, is a pure function of the pair and the seeds). The
    recorded figures and stage times stay; returns what was run, as ``round-K/NAME``.
    A kill halfway leaves the restore done and those intervals as the results had them."""
    done = []
    for key, rd in loop.state["rounds"].items():
        for name in REPLAYED_EVALUATIONS:
            stage = name.replace("-", "_")
            kept = [source / BUNDLE / f"round-{key}" / "eval" / name, loop.work / f"round-{key}" / "eval" / name]
            if recorded_episodes(kept, rd.get(stage, {})) is not None:
                continue
            recorded, wall = rd.pop(stage), dict(rd.get("wall_s", {}))
            try:
                loop.evaluate(int(key))
            finally:
                again = rd.get(stage)
                rd[stage], rd["wall_s"] = recorded, wall
                loop.save()
            if again != recorded:
                raise RestoreError(f"round {key}'s {name} did not replay as recorded (recorded {recorded}, again "
                                   f"{again}); the weights or the code differ from the run's")
            done.append(f"round-{key}/{name}")
    if done:
        log.info("ran again the evaluations the results kept no episodes of: %s", ", ".join(done))
    return done


def _check_bundle(bundle: Path, rd: dict) -> str:
    """What is wrong with a finished round's bundled files ('' when nothing): its gate and
    cards must be there, its nav policy too when the round kept its own, and each must be
    the file the round recorded (its SHA-1, where the round recorded one)."""
    own_nav = Path(rd["nav"]).parent.name == bundle.name
    need = ["gate.pt", "gate.json"] + (["nav.pt", "nav.json"] if own_nav else [])
    absent = [n for n in need if not (bundle / n).exists()]
    if absent:
        return f"{', '.join(absent)} {'is' if len(absent) == 1 else 'are'} not in {bundle}"
    changed = [n for n, sha in rd.get("files", {}).items()
               if (bundle / n).exists() and fingerprint(bundle / n) != sha]
    if changed:
        return f"{', '.join(changed)} in {bundle} {'is' if len(changed) == 1 else 'are'} not the round's own"
    return ""


def _shipped(recorded: str, source: Path) -> str:
    """Round 0's checkpoint here: as recorded when that file exists, else the shipped one
    of that name (results name shipped checkpoints relative to where the run started, or
    bare), refused when neither exists; restoring must not swap in another pair."""
    if Path(recorded).exists():
        return str(Path(recorded).resolve())
    here = CHECKPOINTS / Path(recorded).name
    if here.exists():
        return str(here)
    raise RestoreError(f"--restore-from {source}: round 0 ran {recorded}, which is not here")


def _namer(recorded_work: Path, work: Path, round0: dict[str, str], source: Path):
    """A path as the results wrote it -> the file here: a round's own files are below the
    work folder (the settings fix it), the rest is round 0's pair (``round0``: as
    recorded -> here) or another shipped checkpoint."""
    def here(path: str) -> str:
        try:
            return str(work / Path(path).relative_to(recorded_work))
        except ValueError:
            return round0[path] if path in round0 else _shipped(path, source)

    return here
