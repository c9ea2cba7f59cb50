"""``askhelp calibrate``: the counterfactual gate run over a grid of thresholds on deploy's
held-out scenes, the figures ``calibrated:TARGET`` and ``budget:MIN`` are set from.

The episodes are deploy's calibration scenes (the half whose states the model never
learned from, :func:`policies.gate.counterfactual_labels.deploy_halves`), each run at
every threshold of the grid with the same episodes and seeds, so each episode's success
is known as a function of the threshold: what conformal risk control needs
(:mod:`policies.gate.conformal`). The file is written beside the checkpoint with its SHA-1,
and the gates read it from there.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from app.experiments.cached_runs import cached_run
from app.sim.config import SimConfig
from app.tools.atomic import write_text_atomic
from app.tools.sealed import refuse_sealed_episodes
from policies.gate.counterfactual_gate import calibration_path
from policies.gate.counterfactual_labels import deploy_halves
from policies.resources import shown_path

log = logging.getLogger(__name__)

THRESHOLDS = (0.0, 0.002, 0.005, 0.01, 0.0125, 0.015, 0.0175, 0.02, 0.04)
"""Predicted success gained per operator-second of help (ask above it): 0 asks wherever
help is predicted to help at all; 0.04 only where it nearly doubles the odds within one
takeover (7.3 operator-s). The first grid (0, 0.002, 0.005, 0.01, 0.02, 0.04) was fixed
before any run; its deploy calibration showed success falling from 0.99 to 0.89 between
0.01 and 0.02 while operator time fell from 60 to 22 s per episode, so 0.0125, 0.015 and
0.0175 were added there, on deploy's figures (a choice on deploy, never on a reported split)."""
EPISODES, SEED = 100, 0
TAKEOVER = "sustained:min=4"
"""The console's takeovers: at least 4 steps, then the gate hands back (or the operator)."""


def gate_spec(checkpoint: Path, tau: float) -> str:
    return f"counterfactual:{shown_path(checkpoint)}:ask={tau:g}"


def calibrate(checkpoint: Path, nav: str, work: Path, thresholds: tuple[float, ...] = THRESHOLDS,
              episodes: int = EPISODES, seed: int = SEED, takeover: str = TAKEOVER, workers: int = 2,
              command: str | None = None, config: SimConfig = SimConfig()) -> dict:
    """Run the grid (each threshold's run cached in ``work``) and write the calibration
    file beside ``checkpoint``; ``config``: another step limit, for a quick check."""
    labelled, pool = deploy_halves()
    refuse_sealed_episodes(labelled + pool, "calibration")  # deploy's files replaced by test's (ASKHELP_SCENARIOS) too
    runs = [cached_run(work / f"ask-{tau:g}", f"nav:{nav}", gate_spec(checkpoint, tau), takeover, pool,
                       "deploy (calibration scenes)", episodes, seed, workers, config) for tau in thresholds]
    ids = [r["episode_id"] for r in runs[0].rows]
    for run in runs[1:]:
        if [r["episode_id"] for r in run.rows] != ids:
            raise RuntimeError(f"{run.folder}: other episodes than {runs[0].folder}")
    success = [[int(run.rows[i]["success"] == "True") for run in runs] for i in range(len(ids))]
    seconds = [[float(run.rows[i]["operator_seconds"]) for run in runs] for i in range(len(ids))]
    cal = {"checkpoint": checkpoint.name, "checkpoint_sha1": hashlib.sha1(checkpoint.read_bytes()).hexdigest(),
           "nav": nav, "split": "deploy", "scenes": sorted({ep.scenario for ep in pool}),
           "episodes": episodes, "seed": seed, "takeover": takeover, "thresholds": list(thresholds),
           "episode_ids": ids, "success": success, "operator_seconds": seconds,
           "per_threshold": [{"ask": tau, "success": run.summary["success"],
                              "operator_seconds_per_episode": run.summary["operator_seconds_per_episode"],
                              "handovers_per_episode": run.summary["handovers_per_episode"]}
                             for tau, run in zip(thresholds, runs)],
           "max_episode_steps": config.max_episode_steps, "command": command}
    out = calibration_path(checkpoint)
    write_text_atomic(out, json.dumps(cal, indent=1) + "\n")
    log.info("wrote %s", out)
    return cal


def against_default(cal: dict, work: Path, target: float = 0.90, workers: int = 2,
                    config: SimConfig = SimConfig()) -> dict:
    """Whether ``calibrated:TARGET`` would beat the console default on deploy: the default
    pair run on the same calibration episodes, both paired episode by episode (success and
    operator time, with intervals). It replaces the default only if it is no less
    successful and costs less operator time there, the shipping rule's two counts read on
    deploy; these are the episodes its threshold was set on, which favours it, so the
    verdict is a necessary condition, not the evidence (that is Table III, on test)."""
    import numpy as np

    from app.measures.intervals import Episodes, paired_difference, run_interval
    from policies.defaults import default_policies
    from policies.gate.conformal import crc_threshold

    tau, _ = crc_threshold(cal["thresholds"], np.asarray(cal["success"]), target)
    if tau is None:
        return {"target": target, "replaces_default": False, "why": "the target is not certifiable on deploy"}
    labelled, pool = deploy_halves()
    agent, gate, takeover = default_policies()
    default = cached_run(work / "default", agent, gate, takeover, pool, "deploy (calibration scenes)",
                         cal["episodes"], cal["seed"], workers, config)
    mine = Episodes.read(work / f"ask-{tau:g}" / "episodes.csv")
    theirs = Episodes.read(default.folder / "episodes.csv")
    d_success = paired_difference(mine, theirs, "success")
    d_time = paired_difference(mine, theirs, "operator_seconds")
    better = d_success.value is not None and d_success.value >= 0 and d_time.value < 0
    return {"target": target, "threshold": tau, "default": {"agent": agent, "gate": gate, "takeover": takeover},
            **run_interval(mine, "success").fields("calibrated_success"),
            **run_interval(theirs, "success").fields("default_success"),
            **run_interval(mine, "operator_seconds").fields("calibrated_operator_seconds"),
            **run_interval(theirs, "operator_seconds").fields("default_operator_seconds"),
            **d_success.fields("success_difference"), **d_time.fields("operator_seconds_difference"),
            "replaces_default": bool(better)}


TARGETS = (0.85, 0.90, 0.95)
"""The success targets ``askhelp calibrate`` reports the certified threshold of."""


def calibrate_model(gate: str, episodes: int, seed: int, work: Path, workers: int = 2, default: bool = True,
                    command: str | None = None,
                    cluster: contextlib.AbstractContextManager[Any] = contextlib.nullcontext()) -> Iterator[str]:
    """``askhelp calibrate``: check the model ``gate`` names (a path, or a shipped file's
    name) and run its grid now, in ``cluster`` (ValueError, OSError: a refusal, or no such
    model); return what to print: each threshold's figures, the threshold each target
    certifies, and, with ``default``, the verdict against the console default, whose runs
    are made (locally) only as those lines are read, after the calibration's are out."""
    from policies.gate.risk_model import load_risk
    from policies.resources import shipped_or_given

    path = shipped_or_given(gate)
    refuse_sealed_episodes([ep for half in deploy_halves() for ep in half], "calibration")  # before any work
    load_risk(path)
    nav = json.loads(path.with_suffix(".json").read_text()).get("nav", "nav.pt")
    with cluster:
        cal = calibrate(path, nav, work, THRESHOLDS, episodes, seed, workers=workers, command=command)
    return calibrated(cal, path, work, workers, default)


def calibrated(cal: dict, checkpoint: Path, work: Path, workers: int, default: bool) -> Iterator[str]:
    """What ``calibrate_model`` says of a finished grid, then the comparison ``default`` asks for."""
    import numpy as np

    from policies.gate.conformal import crc_threshold

    for row in cal["per_threshold"]:
        yield f"ask > {row['ask']:<6g} success {row['success']:.3f}  operator {row['operator_seconds_per_episode']:.1f} s/ep"
    for target in TARGETS:
        tau, _ = crc_threshold(cal["thresholds"], np.asarray(cal["success"]), target)
        yield f"calibrated:{target:g} -> " + ("not certifiable on this grid" if tau is None else f"ask > {tau:g}")
    yield f"wrote {calibration_path(checkpoint)}"
    if default:
        verdict = against_default(cal, work, workers=workers)
        write_text_atomic(calibration_path(checkpoint).with_name(checkpoint.stem + "-vs-default.json"),
                          json.dumps(verdict, indent=1) + "\n")
        yield json.dumps(verdict, indent=1)
