"""Table III: does asking at the right moment save a person's time, on draws nobody tuned on?

On the sealed ``test`` split (and on ``transfer``), 200 episodes, every gate family swept
over its knob with the expert helping, the same episodes and seeds for every run:

- the **counterfactual gate** (:mod:`policies.gate.counterfactual_gate`) over the
  calibration grid of thresholds, with the nav policy it reads (``nav-deploy.pt``);
- **random takeovers** with that same nav policy, at the takeover length Table II chose on
  train, 3 draws: the control a learned *when* must beat;
- the **console default** pair (its one operating point, chosen on deploy);
- Table II's families with the frozen ``nav.pt``: the paper's per-step gate, the PPO
  handover-aware gate, stuck, entropy with hysteresis, novelty, and random takeovers with
  ``nav.pt`` (their control).

Each family's operator minutes per 100 episodes to reach 0.90 is read by the one rule
(:mod:`app.measures.intervals`: linear on the family's frontier), with its interval from
bootstrapping episodes through the whole reading; each family is compared with random
takeovers *driving the same nav policy*, paired over the same episodes (difference and
ratio of the times, with intervals), so a better nav policy is never credited to the
gate. ``calibrated:0.85 / 0.90 / 0.95`` give the success reached at the threshold
conformal risk control chose on deploy (the counterfactual gate is deterministic, so
that run is the sweep's run at that threshold).

Nothing here is chosen on the split it reports: the thresholds, grids and lengths are
fixed in code or chosen on train/deploy; a look at ``test`` is entered in the ledger by
the runner.
"""

from __future__ import annotations

import csv
import json
import logging
import math
from dataclasses import dataclass
from pathlib import Path

from app.experiments.cached_runs import cached_run, helper_suffix
from app.experiments.calibration import TAKEOVER, THRESHOLDS
from app.experiments.table2 import (
    FAMILIES,
    OPENINGS,
    family_key,
    operator_figures,
    random_points,
    sweep,
    with_intervals,
)
from app.measures import metrics
from app.measures.intervals import (
    Episodes,
    Interval,
    bootstrap_readings,
    difference,
    paired_difference,
    ratio,
    run_interval,
    time_to_reach,
)
from app.scenarios.bundled import split_episodes
from app.tools.atomic import write_text_atomic
from app.tools.progress import progress_bar
from policies.defaults import default_policies
from policies.gate.counterfactual_gate import COUNTERFACTUAL_GATE, calibrated_threshold
from policies.resources import CHECKPOINTS, IMPROVED_NAV

log = logging.getLogger(__name__)

TARGET = 0.90
CALIBRATED_TARGETS = (0.85, 0.90, 0.95)
SLIPPING_HELPER = "expert:wrong=0.2"
"""The robustness column's helper: presses a wrong driving key 20 % of the time."""
RANDOM_LENGTH = 8
"""Random takeovers' length: the one Table II chose on train (results/takeovers/random-length-train)."""
TABLE3_FAMILIES = ("counterfactual", "random-deploy", "default") + FAMILIES
"""``askhelp table3 --families``: the counterfactual gate, random takeovers and the console
default with ``nav-deploy.pt``, then Table II's families with ``nav.pt``."""
CF_FAMILY = f"counterfactual ({IMPROVED_NAV})"
RANDOM_DEPLOY = f"random, {RANDOM_LENGTH}-step takeovers ({IMPROVED_NAV})"


@dataclass(frozen=True)
class Point:
    family: str
    name: str
    agent: str
    gate: str
    takeover: str
    knob: float
    draws: int = 1
    control: str = RANDOM_DEPLOY
    """The random-takeover family with the same nav policy, the family's comparison."""


def points(families: tuple[str, ...]) -> list[Point]:
    nav = f"nav:{IMPROVED_NAV}"
    out: list[Point] = []
    if "counterfactual" in families:
        out += [Point(CF_FAMILY, f"cf-ask-{t:g}", nav, f"counterfactual:{COUNTERFACTUAL_GATE}:ask={t:g}", TAKEOVER, t)
                for t in THRESHOLDS]
    if "random-deploy" in families:
        out += [Point(RANDOM_DEPLOY, f"deploy-{p.name}", nav, p.gate, p.takeover, p.knob, p.draws, RANDOM_DEPLOY)
                for p in random_points(RANDOM_LENGTH, RANDOM_DEPLOY, OPENINGS)]
    if "default" in families:
        agent, gate, takeover = default_policies()
        out.append(Point(f"console default ({gate}, {agent.partition(':')[2] or 'nav.pt'})", "default", agent, gate,
                         takeover, math.nan))
    nav_random = f"random, {RANDOM_LENGTH}-step takeovers (length chosen on train)"
    for p in sweep(RANDOM_LENGTH, OPENINGS):
        if family_key(p.family) in families and family_key(p.family) != "ablations":
            out.append(Point(p.family, p.name, "nav", p.gate, p.takeover, p.knob, p.draws, nav_random))
    return out


def build_table3(split: str = "test", episodes: int = 200, seed: int = 0, workers: int = 2,
                 out: Path = Path("results"), families: tuple[str, ...] = TABLE3_FAMILIES,
                 checkpoint: Path = CHECKPOINTS / COUNTERFACTUAL_GATE, robustness: bool = True,
                 cached_only: bool = False, draw_zero_first: bool = False,
                 model: metrics.OperatorModel = metrics.OPERATOR, helper: str = "expert") -> dict:
    """Run (or read from ``OUT/table3-runs/SPLIT/``) every point, read the table, write it.
    ``model``: the operator model the operator time is computed with, from each episode's
    recorded handovers and actions (nothing is replayed); another than the shipped one
    writes ``table3-SPLIT-tswitchS...``.
    ``cached_only``: run nothing; a point with none of its draws run yet is left out and a
    point with some is read on those, and the table names every run it is missing.
    ``draw_zero_first``: make every point's first draw before any second one.
    ``helper``: who helps (app.roles.helpers); another than the expert plays its own runs
    (``OUT/table3-runs/SPLIT-HELPER/``), writes ``table3-SPLIT-HELPER...`` and pairs every
    row with the same row under the expert (read from the expert's runs, never run here),
    so what a helper who does not know the building changes is read episode by episode."""
    unknown = sorted(set(families) - set(TABLE3_FAMILIES))
    if unknown:
        raise ValueError(f"unknown Table III families {', '.join(unknown)} (known: {', '.join(TABLE3_FAMILIES)})")
    pool = split_episodes(split)
    runs_dir = out / "table3-runs" / (split + helper_suffix(helper))
    pts = points(families)
    robustness = robustness and helper == "expert"  # the slipping helper is the expert's
    if draw_zero_first and not cached_only:  # a partial table is then most useful (the ledger's queue3.py)
        for p, k in [(p, 0) for p in pts] + [(p, k) for p in pts for k in range(1, p.draws)]:
            cached_run(runs_dir / (p.name + (f"-draw{k}" if k else "")), p.agent, p.gate + (f":draw={k}" if k else ""),
                       p.takeover, pool, split, episodes, seed, workers, helper=helper)
    rows, episodes_of, missing = [], {}, []
    with progress_bar(total=sum(p.draws for p in pts), desc=f"table3 runs ({split})", unit="run") as bar:
        for p in pts:
            figs = []
            for k in range(p.draws):
                name = p.name + (f"-draw{k}" if k else "")
                gate = p.gate + (f":draw={k}" if k else "")
                run = cached_run(runs_dir / name, p.agent, gate, p.takeover, pool, split, episodes, seed, workers,
                                 cached_only=cached_only, helper=helper)
                bar.update(1)
                if run is None:
                    missing.append(name)
                    continue
                figs.append(operator_figures(run.folder, model))
                episodes_of.setdefault(p.name, []).append(Episodes.read(run.folder / "episodes.csv", model))
            if figs:
                rows.append({"family": p.family, "name": p.name, "agent": p.agent, "gate": p.gate,
                             "takeover": p.takeover, "knob": p.knob, "draws": len(figs),
                             **with_intervals(metrics.mean_over_draws(figs), episodes_of[p.name])})
    pts = [p for p in pts if p.name in episodes_of]
    controls = {p.family: p.control for p in pts}
    summary = _readings(rows, episodes_of, controls)
    robust = _robustness(pts, rows, episodes_of, runs_dir, pool, split, episodes, seed, workers, cached_only,
                         missing, model) if robustness else []
    calibrated = _calibrated(rows, episodes_of, checkpoint) if "counterfactual" in families else []
    result = {"split": split, "episodes": episodes, "seed": seed, "target_success": TARGET,
              "random_takeover_length": RANDOM_LENGTH, "operator_model": vars(model),
              "rows": rows, "families": summary, "calibrated": calibrated,
              "robustness": robust, "slipping_helper": SLIPPING_HELPER, "missing_runs": missing, "helper": helper,
              "vs_expert": _vs_expert(pts, episodes_of, out / "table3-runs" / split, pool, split, episodes, seed,
                                      model) if helper != "expert" else [],
              "intervals": "95 % percentile bootstrap over episodes (app.measures.intervals: 10,000 resamples, seed 0); "
                           "readings re-read off each family's frontier on every resample with the same resampled "
                           "episodes for every run, so differences and ratios are paired; a time not reached on a "
                           "resample counts as more than the sweep buys (Infinity)"}
    stem = f"table3-{split}{helper_suffix(helper)}{metrics.model_suffix(model)}"
    write_text_atomic(out / f"{stem}.json", json.dumps(result, indent=2) + "\n")
    write_text_atomic(out / f"{stem}.md", markdown(result))
    _csv(out / f"{stem}.csv", rows)
    return result


def _readings(rows: list[dict], episodes_of: dict[str, list[Episodes]], controls: dict[str, str]) -> dict:
    names = {f: [r["name"] for r in rows if r["family"] == f] for f in dict.fromkeys(r["family"] for r in rows)}
    cache: dict = {"figs": None}

    def times(figs) -> dict[str, float | None]:
        if cache["figs"] is not figs:
            cache["figs"] = figs
            cache["t"] = {f: time_to_reach([(100 * figs[n]["operator_seconds"] / 60, figs[n]["success"]) for n in ns],
                                           TARGET) for f, ns in names.items()}
        return cache["t"]

    readings, none_as = {}, {}
    for fam in names:
        readings[f"time:{fam}"] = lambda f, fam=fam: times(f)[fam]
        none_as[f"time:{fam}"] = math.inf
        ctrl = controls.get(fam)
        if ctrl in names and ctrl != fam:
            readings[f"diff:{fam}"] = lambda f, fam=fam, c=ctrl: difference(times(f)[fam], times(f)[c])
            readings[f"ratio:{fam}"] = lambda f, fam=fam, c=ctrl: ratio(times(f)[fam], times(f)[c])
    ivs = bootstrap_readings(readings, episodes_of, ("success", "operator_seconds"), none_as=none_as)
    out = {}
    for fam in names:
        entry = {"control": controls.get(fam), **ivs[f"time:{fam}"].fields("operator_minutes_to_target", True)}
        for key in ("diff", "ratio"):
            if f"{key}:{fam}" in ivs:
                entry.update(ivs[f"{key}:{fam}"].fields(f"{key}_to_control", True))
        out[fam] = entry
    return out


def _robustness(pts: list[Point], rows: list[dict], episodes_of: dict[str, list[Episodes]], runs_dir: Path,
                pool, split: str, episodes: int, seed: int, workers: int, cached_only: bool = False,
                missing: list[str] | None = None, model: metrics.OperatorModel = metrics.OPERATOR) -> list[dict]:
    """Each family at its operating point for 0.90 (by the fixed rule: its cheapest run
    whose success is at least 0.90; none, no entry) run again with a helper who presses a
    wrong key 20 % of the time: the success kept, paired with the clean run.
    ``cached_only``: run nothing; a family with any of its slipping runs not yet made has
    no entry, and those runs are added to ``missing``."""
    out = []
    by_name = {p.name: p for p in pts}
    for fam in dict.fromkeys(r["family"] for r in rows):
        reached = [r for r in rows if r["family"] == fam and r["success"] >= TARGET]
        if not reached:
            continue
        row = min(reached, key=lambda r: (r["operator_minutes_per_100"], r["name"]))
        p = by_name[row["name"]]
        slipped, lacking = [], []
        for k in range(p.draws):
            name = p.name + (f"-draw{k}" if k else "") + "-slip"
            gate = p.gate + (f":draw={k}" if k else "")
            run = cached_run(runs_dir / name, p.agent, gate, p.takeover, pool, split, episodes, seed, workers,
                             helper=SLIPPING_HELPER, cached_only=cached_only)
            if run is None:
                lacking.append(name)
                continue
            slipped.append(Episodes.read(run.folder / "episodes.csv", model))
        if lacking:
            if missing is not None:
                missing.extend(lacking)
            continue
        out.append({"family": fam, "run": p.name, "clean_success": row["success"],
                    **run_interval(slipped, "success").fields("slipping_success"),
                    **paired_difference(slipped, episodes_of[p.name], "success").fields("slipping_minus_clean"),
                    **run_interval(slipped, "operator_seconds", 100 / 60).fields("slipping_operator_minutes_per_100")})
    return out


def _vs_expert(pts: list[Point], episodes_of: dict[str, list[Episodes]], expert_dir: Path, pool, split: str,
               episodes: int, seed: int, model: metrics.OperatorModel) -> list[dict]:
    """Each row beside the same row under the expert, paired over the same episodes (the
    same seed plays the same episodes in the same order): success and operator minutes per
    100 episodes, each helper's with its interval and the difference with its own. A row
    whose expert runs are not all made has no entry (they are read, never run, here)."""
    out = []
    for p in pts:
        expert = []
        for k in range(p.draws):
            name = p.name + (f"-draw{k}" if k else "")
            run = cached_run(expert_dir / name, p.agent, p.gate + (f":draw={k}" if k else ""), p.takeover, pool,
                             split, episodes, seed, 1, cached_only=True)
            if run is None:
                break
            expert.append(Episodes.read(run.folder / "episodes.csv", model))
        mine = episodes_of.get(p.name, [])
        if len(expert) < p.draws or len(mine) != len(expert):
            continue
        out.append({"family": p.family, "run": p.name, "draws": len(mine),
                    **run_interval(mine, "success").fields("success"),
                    **run_interval(expert, "success").fields("expert_success"),
                    **paired_difference(mine, expert, "success").fields("success_minus_expert"),
                    **run_interval(mine, "operator_seconds", 100 / 60).fields("operator_minutes_per_100"),
                    **run_interval(expert, "operator_seconds", 100 / 60).fields("expert_operator_minutes_per_100"),
                    **paired_difference(mine, expert, "operator_seconds", 100 / 60).fields(
                        "operator_minutes_minus_expert")})
    return out


def _calibrated(rows: list[dict], episodes_of: dict[str, list[Episodes]], checkpoint: Path) -> list[dict]:
    out = []
    for target in CALIBRATED_TARGETS:
        try:
            tau = calibrated_threshold(checkpoint, target)
        except ValueError as exc:
            out.append({"gate": f"calibrated:{target:g}", "target": target, "threshold": None, "note": str(exc)})
            continue
        name = f"cf-ask-{tau:g}"
        row = next((r for r in rows if r["name"] == name), None)
        if row is None:
            out.append({"gate": f"calibrated:{target:g}", "target": target, "threshold": tau,
                        "note": f"its run ({name}) is not made yet"})
            continue
        iv = run_interval(episodes_of[name], "success")
        secs = run_interval(episodes_of[name], "operator_seconds", 100 / 60)
        out.append({"gate": f"calibrated:{target:g}", "target": target, "threshold": tau, "run": name,
                    **iv.fields("success"), **secs.fields("operator_minutes_per_100"),
                    "meets_target_minus_0.02": bool(round(row["success"], 9) >= round(target - 0.02, 9))})
    return out


def _iv(entry: dict, key: str, digits: int = 1, sign: bool = False) -> str:
    return Interval(entry.get(key), entry.get(f"{key}_lo"), entry.get(f"{key}_hi")).text(digits, digits, sign)


def markdown(res: dict) -> str:
    lines = [f"Table III on `{res['split']}` ({res['episodes']} episodes, seed {res['seed']}); 95 % intervals "
             f"over episodes. Operator minutes per 100 episodes to reach success {res['target_success']:.2f} "
             "(the frontier reading of app.measures.intervals); the control is random takeovers with the same nav policy, "
             "paired over the same episodes.", "",
             "| family | operator min / 100 ep to 0.90 | control | − control | ÷ control |", "|---|---|---|---|---|"]
    if res.get("missing_runs"):
        lines[1:1] = ["", f"**Partial:** {len(res['missing_runs'])} runs are not made yet and the table is read "
                      f"without them: {', '.join(res['missing_runs'])}. A row's `draws` says how many of its draws "
                      "it holds."]
    for fam, e in res["families"].items():
        paired = "diff_to_control" in e
        lines.append(f"| {fam} | {_iv(e, 'operator_minutes_to_target')} | {e['control'] if paired else '—'} "
                     f"| {_iv(e, 'diff_to_control', 1, True) if paired else '—'} "
                     f"| {_iv(e, 'ratio_to_control', 2) if 'ratio_to_control' in e else '—'} |")
    lines += ["", "| run | family | draws | success | SPL | handovers / ep | operator min / 100 ep |",
              "|---|---|---|---|---|---|---|"]
    for r in res["rows"]:
        lines.append(f"| {r['name']} | {r['family']} | {r['draws']} | {_iv(r, 'success', 3)} | {_iv(r, 'spl', 3)} | "
                     f"{_iv(r, 'handovers_per_episode', 2)} | {_iv(r, 'operator_minutes_per_100', 1)} |")
    if res["calibrated"]:
        lines += ["", "| gate | threshold (set on deploy) | success | target − 0.02 met | operator min / 100 ep |",
                  "|---|---|---|---|---|"]
        for c in res["calibrated"]:
            if "note" in c:
                where = "—" if c["threshold"] is None else f"ask > {c['threshold']:g}"
                lines.append(f"| {c['gate']} | {where} | {c['note']} | — | — |")
                continue
            lines.append(f"| {c['gate']} | ask > {c['threshold']:g} | {_iv(c, 'success', 3)} | "
                         f"{'yes' if c['meets_target_minus_0.02'] else 'no'} | {_iv(c, 'operator_minutes_per_100')} |")
    if res.get("robustness"):
        lines += ["", f"Robustness: each family at its cheapest run reaching {res['target_success']:.2f}, helped by "
                  f"`{res['slipping_helper']}` (a wrong driving key 20 % of the time), paired with the clean run.", "",
                  "| family | run | success, clean | success, slipping helper | slipping − clean | operator min / 100 ep |",
                  "|---|---|---|---|---|---|"]
        for r in res["robustness"]:
            lines.append(f"| {r['family']} | {r['run']} | {r['clean_success']:.3f} | {_iv(r, 'slipping_success', 3)} | "
                         f"{_iv(r, 'slipping_minus_clean', 3, True)} | {_iv(r, 'slipping_operator_minutes_per_100')} |")
    if res.get("vs_expert"):
        lines += ["", f"Helped by `{res['helper']}` against the shortest-path expert: each row paired with the same "
                  "row under the expert, over the same episodes.", "",
                  "| run | family | success | success, expert | − expert | operator min / 100 ep | "
                  "operator min, expert | − expert |", "|---|---|---|---|---|---|---|---|"]
        for r in res["vs_expert"]:
            lines.append(f"| {r['run']} | {r['family']} | {_iv(r, 'success', 3)} | {_iv(r, 'expert_success', 3)} | "
                         f"{_iv(r, 'success_minus_expert', 3, True)} | {_iv(r, 'operator_minutes_per_100')} | "
                         f"{_iv(r, 'expert_operator_minutes_per_100')} | "
                         f"{_iv(r, 'operator_minutes_minus_expert', 1, True)} |")
    return "\n".join(lines) + "\n"


def _csv(path: Path, rows: list[dict]) -> None:
    cols = list(dict.fromkeys(k for r in rows for k in r))
    import io

    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=cols)
    w.writeheader()
    w.writerows(rows)
    write_text_atomic(path, buf.getvalue())
