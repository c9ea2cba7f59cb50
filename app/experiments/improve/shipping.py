"""Shipping a run's last pair as the default: the rule that decides it, on deploy only,
and the copy of the weights with cards that say where they came from.

Deploy decides because it is the split the robot works and is selected on; val,
transfer and test are only reported. A pair replaces the one shipping only when it is
better by the same two counts (its nav policy alone succeeds more; its gate, at the
required success, costs less operator time), so a later run cannot put a worse default
in place of a better one."""

from __future__ import annotations

import hashlib
import json
import logging
from pathlib import Path
from typing import TYPE_CHECKING

from app.executors.files import fingerprint
from app.experiments.cached_runs import cached_run
from app.experiments.improve.results import portable
from app.experiments.improve.table import point_label
from app.scenarios.bundled import split_episodes
from app.tools.atomic import save_atomic, write_text_atomic
from app.tools.sealed import refuse_sealed

if TYPE_CHECKING:
    from app.experiments.improve.loop import Improve

log = logging.getLogger(__name__)


def deploy_figures(improve: Improve, r: int) -> dict:
    """What the shipping rule reads of round ``r``'s pair, all on deploy: its nav policy
    alone on the same deploy episodes for every round (:meth:`Improve.alone_on_deploy`,
    run now if the run has not yet), and its gate at the operating point the round chose,
    as the calibration measured it on that round's calibration episodes (seed ``seed +
    1000 + r``: other episodes each round, and the very ones the point was chosen on)."""
    rd, c = improve.state["rounds"][str(r)], improve.cfg
    cal = rd["calibrate"]
    point = next(t for t in cal["tried"] if t["point"] == cal["chosen"])
    alone = improve.alone_on_deploy(rd["nav"])
    return {"round": r, "deploy_autonomous_success": alone["success"],
            "deploy_autonomous_episodes": c.nav_selection_episodes or c.calibration_episodes,
            "deploy_gate_success": point["success"], "deploy_gate_operator_s": point["operator_seconds_per_episode"],
            "deploy_gate_episodes": c.calibration_episodes, "operating_point": point_label(point["point"])}


def better_than_round0(figures: list[dict], min_success: float = 0.90) -> tuple[bool, str]:
    """The shipping rule: the last round's pair replaces the shipped one when its nav
    policy alone succeeds more on deploy than round 0's, and its gate, at deploy success
    >= ``min_success``, costs less operator time per episode than round 0's. ``figures``:
    :func:`deploy_figures` of round 0 first and the last round last. Deploy decides, the
    split the robot works and is selected on; val, transfer and test are only reported.
    (The rule first read the same two counts on val, which made val a split chosen on.)"""
    if len(figures) < 2:
        return False, "no round after round 0"
    return better_on_deploy(figures[-1], figures[0], "round 0's", min_success)


def better_on_deploy(row: dict, than: dict, whose: str, min_success: float = 0.90) -> tuple[bool, str]:
    """Whether a round's pair (``row``, its :func:`deploy_figures`) beats another's
    (``than``) on deploy by the shipping rule's two counts: its nav policy alone succeeds
    more, and its gate, at success >= ``min_success``, costs less operator time per episode."""
    if row["deploy_autonomous_success"] <= than["deploy_autonomous_success"]:
        return False, (f"round {row['round']}'s nav policy alone succeeds {row['deploy_autonomous_success']:.3f} "
                       f"on deploy, {whose} {than['deploy_autonomous_success']:.3f}")
    if row["deploy_gate_success"] < min_success:
        return False, (f"round {row['round']}'s gate succeeds {row['deploy_gate_success']:.3f} < {min_success} "
                       f"on deploy")
    if row["deploy_gate_operator_s"] >= than["deploy_gate_operator_s"]:
        return False, (f"round {row['round']}'s gate costs {row['deploy_gate_operator_s']:.1f} operator-s per "
                       f"episode on deploy, {whose} {than['deploy_gate_operator_s']:.1f}")
    other = whose.removesuffix("'s")
    return True, f"round {row['round']} is better on deploy than {other}"


def held_on_deploy(improve: Improve, dest: Path, nav_name: str, gate_name: str, r: int) -> dict:
    """A pair shipping already whose card holds no deploy figures (it shipped when the rule
    read val), measured as :func:`deploy_figures` measures round ``r``'s: its nav policy
    alone on the same deploy episodes, and its gate at its operating point, with the
    takeovers ``default`` runs it with, on round ``r``'s calibration episodes. Kept in the
    state by the pair's SHA-1s, so a second ``--ship`` does not run them again."""
    from policies.defaults import CONSOLE_TAKEOVER

    c = improve.cfg
    nav, gate = dest / nav_name, dest / gate_name
    point = json.loads(gate.with_suffix(".json").read_text()).get("shipped", {}).get("operating_point", "")
    key = f"{fingerprint(nav)}+{fingerprint(gate)}{point}@{r}"
    seen = improve.state.setdefault("held_on_deploy", {})
    if key not in seen:
        folder = improve.work / "ship-held"
        pool = split_episodes(c.split)
        alone = cached_run(folder / "alone", f"nav:{nav}", "never", "per-step", pool, c.split,
                           c.nav_selection_episodes or c.calibration_episodes, c.seed + 2000, c.workers,
                           improve.sim).summary
        helped = cached_run(folder / "gate", f"nav:{nav}", f"learned:{gate}{point}", CONSOLE_TAKEOVER, pool, c.split,
                            c.calibration_episodes, c.seed + 1000 + r, c.workers, improve.sim).summary
        seen[key] = {"round": r, "deploy_autonomous_success": alone["success"],
                     "deploy_gate_success": helped["success"],
                     "deploy_gate_operator_s": helped["operator_seconds_per_episode"]}
        improve.save()
    return seen[key]


def ship(improve: Improve, dest: Path, nav_name: str, gate_name: str) -> dict:
    """Copy the last round's nav policy and gate into ``dest`` as ``nav_name`` and
    ``gate_name``, with cards that say where they came from, the gate's operating point
    (which :func:`policies.defaults.default_policies` runs it at) and the nav weights' SHA-1
    the gate was fitted to, so the pair cannot be split unnoticed. The decision reads
    deploy only (:func:`better_than_round0`); the sealed test split is refused."""
    refuse_sealed(improve.cfg.split, "shipping (askhelp improve --ship)")
    rows = improve.rows()
    if len(rows) < 2:
        raise ValueError("not shipped: no round after round 0")
    figures = [deploy_figures(improve, rows[0]["round"]), deploy_figures(improve, rows[-1]["round"])]
    ok, why = better_than_round0(figures)
    if not ok:
        raise ValueError(f"not shipped: {why}")
    r = rows[-1]["round"]
    rd = improve.state["rounds"][str(r)]
    nav_bytes = Path(rd["nav"]).read_bytes()
    shipped_card = (dest / gate_name).with_suffix(".json")
    if shipped_card.exists():
        # Another run's improved pair ships already: this one replaces it only if it is
        # better on deploy by the same counts, so a later run cannot put a worse default in
        # place of a better one (both runs passed the rule against their own round 0).
        held = json.loads(shipped_card.read_text()).get("shipped", {})
        same = held.get("nav_sha1") == hashlib.sha1(nav_bytes).hexdigest() and \
            (dest / gate_name).read_bytes() == Path(rd["gate"]).read_bytes()
        if same:
            log.info("round %d's pair ships already as %s and %s", r, nav_name, gate_name)
            return {"round": r, "nav": nav_name, "gate": gate_name, "operating_point": held.get("operating_point", "")}
        if held:
            theirs = held.get("deploy") or held_on_deploy(improve, dest, nav_name, gate_name, r)
            ok, why_not = better_on_deploy(figures[-1], theirs, "the shipped pair's")
            if not ok:
                raise ValueError(f"not shipped: {why_not} ({held.get('command') or 'its run'})")
    dest.mkdir(parents=True, exist_ok=True)
    provenance = {"round": r, "command": improve.command, "why": why, "deploy": figures[-1],
                  "round0_deploy": figures[0], "val": rows[-1], "round0_val": rows[0]}
    for src, data, name, extra in (
            (Path(rd["nav"]), nav_bytes, nav_name, {}),
            (Path(rd["gate"]), Path(rd["gate"]).read_bytes(), gate_name,
             {"operating_point": rd.get("operating_point", ""), "nav": nav_name,
              "nav_sha1": hashlib.sha1(nav_bytes).hexdigest()})):
        save_atomic(dest / name, lambda f, b=data: f.write(b))
        card = json.loads(src.with_suffix(".json").read_text())
        card["checkpoint"] = name
        card["shipped"] = portable({"from": str(src), **extra, **provenance})
        write_text_atomic((dest / name).with_suffix(".json"), json.dumps(card, indent=2) + "\n")
    log.info("shipped round %d as %s and %s in %s", r, nav_name, gate_name, dest)
    return {"round": r, "nav": nav_name, "gate": gate_name, "operating_point": rd.get("operating_point", "")}
