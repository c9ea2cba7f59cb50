"""Table IV: does a gate that calibrates itself online keep the success it is set for?

On ``transfer`` and on the sealed ``test`` split, the same 200 episodes (seed 0) as Table
III, each adaptive gate (``adaptive:TARGET:over=SCORE``, :mod:`policies.gate.adaptive`)
plays them in 5 orders (``app.runner.ordered_plan``): each order is one stream, as one
robot would meet the episodes, its threshold starting at the score's deploy calibration
and moving after every episode. For targets 0.85 / 0.90 / 0.95 and each score:

- **success** over all episodes (pooled over the orders) and over the last 100 of each
  order, with 95 % intervals from bootstrapping episodes (an episode's orders resampled
  together) and the range of the five orders' own figures;
- **operator minutes per 100 episodes**, with its interval;
- paired over the same episodes with **random 8-step takeovers driving the same nav
  policy** and with **the best fixed threshold in hindsight** (the score's own grid of
  fixed thresholds, Table III's runs where it has them), both read *at the adaptive
  gate's success* off their frontiers by :func:`app.measures.intervals.time_to_reach` (so a gate
  that overshoots its target is compared with what that success costs, not with the
  target's), the ratio and difference of the times with intervals;
- beside it, ``calibrated:TARGET`` (split conformal on deploy, the counterfactual score).

Nothing here is chosen on the split it reports: the targets, scores, starts and step
sizes are fixed in code (starts: deploy calibrations; steps: from the bound alone), the
reading rules above are fixed before the runs, and every run on ``test`` is entered in
the ledger by the runner.
"""

from __future__ import annotations

import csv
import io
import json
import logging
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from app.experiments.cached_runs import cached_run
from app.experiments.table3 import RANDOM_DEPLOY, TABLE3_FAMILIES, points
from app.measures import metrics
from app.measures.intervals import (
    Episodes,
    Interval,
    bootstrap_readings,
    difference,
    percentile_interval,
    ratio,
    resample_counts,
    run_interval,
    time_to_reach,
)
from app.scenarios.bundled import split_episodes
from app.tools.atomic import write_text_atomic
from app.tools.progress import progress_bar
from policies.defaults import CONSOLE_TAKEOVER, default_policies
from policies.gate.counterfactual_gate import COUNTERFACTUAL_GATE, calibrated_threshold
from policies.resources import CHECKPOINTS, HANDOVER_GATE, IMPROVED_NAV

log = logging.getLogger(__name__)

TARGETS = (0.85, 0.90, 0.95)
ORDERS = 5
LAST = 100
"""The tail the late success is read over: the last 100 episodes of each order."""
SCORES = ("handover", "counterfactual", "default")
DEFAULT_GRID = (0.5, 0.8, 0.9, 0.95, 0.99)
"""Fixed thresholds of the console default's gate beside Table III's one run at its
shipped 0.98: the grid its best fixed threshold in hindsight is read off (fixed here,
before any run, spanning the range its adaptive threshold may move over)."""
NAV_RANDOM = "random, 8-step takeovers (length chosen on train)"


@dataclass(frozen=True)
class Fixed:
    """One run of a score's gate at a fixed threshold: where it lives and how it is made."""

    name: str
    agent: str
    gate: str
    takeover: str
    folder: str
    """``table3-runs`` (Table III's run, reused by its key) or ``table4-runs``."""
    draws: int = 1


@dataclass(frozen=True)
class Score:
    key: str
    label: str
    agent: str
    takeover: str
    fixed: tuple[Fixed, ...]
    """The score's grid of fixed thresholds: its best fixed threshold in hindsight."""
    control: tuple[Fixed, ...]
    """Random takeovers driving the same nav policy."""


def scores(names: tuple[str, ...] = SCORES) -> list[Score]:
    """The adaptive scores and, for each, its fixed grid and its random control."""
    pts = points(TABLE3_FAMILIES)

    def fixed(family: str) -> tuple[Fixed, ...]:
        return tuple(Fixed(p.name, p.agent, p.gate, p.takeover, "table3-runs", p.draws) for p in pts
                     if p.family == family and not math.isnan(p.knob) and p.knob >= 0)

    deploy_random, nav_random = fixed(RANDOM_DEPLOY), fixed(NAV_RANDOM)
    agent, gate, takeover = default_policies()
    shipped = next(p for p in pts if p.name == "default")
    out = {
        "handover": Score("handover", f"handover-aware ({HANDOVER_GATE}, nav.pt)", "nav", CONSOLE_TAKEOVER,
                          fixed("learned, handover-aware"), nav_random),
        "counterfactual": Score("counterfactual", f"counterfactual ({COUNTERFACTUAL_GATE}, {IMPROVED_NAV})",
                                f"nav:{IMPROVED_NAV}", CONSOLE_TAKEOVER,
                                fixed(f"counterfactual ({IMPROVED_NAV})"), deploy_random),
        "default": Score("default", f"console default ({gate}, {agent.partition(':')[2]})", agent, takeover,
                         tuple(Fixed(f"default-ask-{t:g}", agent, _at_threshold(gate, t), takeover, "table4-runs")
                               for t in DEFAULT_GRID)
                         + (Fixed("default", shipped.agent, shipped.gate, shipped.takeover, "table3-runs"),),
                         deploy_random),
    }
    unknown = sorted(set(names) - set(out))
    if unknown:
        raise ValueError(f"unknown Table IV scores {', '.join(unknown)} (known: {', '.join(SCORES)})")
    return [out[n] for n in names]


def _at_threshold(gate: str, tau: float) -> str:
    """The default gate's spec with its ask threshold set to ``tau``."""
    head, sep, rest = gate.partition(":ask=")
    if not sep:
        raise ValueError(f"{gate}: the default gate names no ask threshold")
    tail = rest[len(rest.split("+")[0].split(":")[0]):]
    return f"{head}:ask={tau:g}{tail}"


def adaptive_gate(score: str, target: float, horizon: int | None = None, start: float | None = None) -> str:
    """The gate spec of a score at a target; ``horizon``: with the step the bound gives for
    streams of that many episodes (None: the gate's own default step); ``start``: the
    first episode's threshold (None: the gate's own)."""
    spec = f"adaptive:{target:g}:over={score}"
    if horizon is None:
        return spec + (f":start={start:g}" if start is not None else "")
    from app.roles.gates import build_gate
    from app.sim.config import SimConfig

    step = build_gate(spec, SimConfig()).step_for_horizon(horizon)
    return f"{spec}:step={step:.6g}" + (f":start={start:g}" if start is not None else "")


HORIZONS = (1000, 200, 100)
"""The stream lengths whose bound-given steps the deploy selection compares (longest first)."""


def choose_horizon(runs: Path, target: float = 0.90, horizons: tuple[int, ...] = HORIZONS) -> dict:
    """The rule written before the deploy runs (docs/adaptive.md): the longest horizon
    whose pooled success on deploy reaches ``target`` - 0.02, else the shortest. ``runs``
    holds ``horizon-H/summary.json`` for each; a missing one is named, and nothing chosen."""
    seen, missing = {}, []
    for h in horizons:
        path = runs / f"horizon-{h}" / "summary.json"
        if not path.exists():
            missing.append(h)
            continue
        seen[h] = json.loads(path.read_text())["success"]
    if missing:
        return {"chosen": None, "missing": missing, "success": seen}
    ok = [h for h in horizons if round(seen[h], 9) >= round(target - 0.02, 9)]
    return {"chosen": max(ok) if ok else min(horizons), "success": seen, "target": target,
            "rule": "the longest horizon whose pooled success on deploy reaches target - 0.02, else the shortest"}


START_RUNS = "adaptive-start-deploy"
"""Where the deploy runs that choose each target's start live (``OUT/adaptive-start-deploy/``)."""


def deploy_starts(out: Path, targets: tuple[float, ...], episodes: int = 200, seed: int = 0, workers: int = 2,
                  cached_only: bool = False) -> dict:
    """The rule written before the deploy runs (docs/adaptive.md, "A start per target"):
    the handover-aware gate at each threshold of its fixed grid played on deploy; a
    target's start is the threshold whose deploy success reaches the target for the least
    operator time, else the most successful (on a tie, the cheaper). ``cached_only``: a
    missing deploy run is named and nothing is chosen."""
    [sc] = scores(("handover",))
    pool = split_episodes("deploy")
    seen: dict[float, dict] = {}
    missing = []
    for f in sc.fixed:
        run = cached_run(out / START_RUNS / f.name, f.agent, f.gate, f.takeover, pool, "deploy", episodes, seed,
                         workers, cached_only=cached_only)
        if run is None:
            missing.append(f.name)
            continue
        tau = float(f.gate.rpartition(":ask=")[2])
        seen[tau] = {"success": run.summary["success"], "operator_seconds": run.summary["operator_seconds_per_episode"]}
    if missing:
        return {"starts": None, "missing": missing, "deploy": seen}
    return {"starts": choose_starts(seen, targets), "deploy": seen, "episodes": episodes, "seed": seed,
            "rule": "the grid's threshold reaching the target on deploy for the least operator time, else the most "
                    "successful (a tie: the cheaper)"}


def choose_starts(seen: dict[float, dict], targets: tuple[float, ...]) -> dict[float, float]:
    """:func:`deploy_starts`' rule on the deploy figures ``seen`` (threshold -> success and
    operator seconds per episode): per target, the cheapest threshold reaching it, else the
    most successful (on a tie, the cheaper)."""
    return {target: metrics.cheapest_reaching(seen, target) for target in targets}


def build_table4(split: str = "transfer", episodes: int = 200, seed: int = 0, orders: int = ORDERS,
                 workers: int = 2, out: Path = Path("results"), score_names: tuple[str, ...] = SCORES,
                 targets: tuple[float, ...] = TARGETS, cached_only: bool = False,
                 model: metrics.OperatorModel = metrics.OPERATOR, horizon: int | None = None,
                 start: str = "default") -> dict:
    """Run (or read from ``OUT/table4-runs/SPLIT/`` and Table III's ``OUT/table3-runs/SPLIT/``)
    every run, read the table, write ``table4-SPLIT.{md,csv,json,png}``. ``cached_only``:
    run nothing; what is missing is named in the table. ``start``: ``default`` (each gate's
    own start) or ``deploy`` (the handover score only: each target's start chosen on
    deploy by :func:`deploy_starts`; writes ``table4-SPLIT[-hH]-startdeploy``)."""
    if start not in ("default", "deploy"):
        raise ValueError(f"--start: default or deploy, not {start!r}")
    if start == "deploy" and tuple(score_names) != ("handover",):
        raise ValueError("--start deploy chooses starts for the handover score only (--scores handover); the "
                         "other scores start at their own deploy calibrations")
    starts = deploy_starts(out, targets, episodes, seed, workers, cached_only) if start == "deploy" else None
    if starts is not None and starts["starts"] is None:
        raise ValueError(f"the deploy runs choosing the starts are missing ({', '.join(starts['missing'])}): run "
                         "without --cached-only first")
    suffix = "-startdeploy" if starts is not None else ""
    pool = split_episodes(split)
    chosen = scores(score_names)
    missing: list[str] = []
    thresholds: dict[str, list[list[float]]] = {}

    def get(folder: Path, agent: str, gate: str, takeover: str, n_orders: int | None = None) -> Episodes | list | None:
        run = cached_run(folder, agent, gate, takeover, pool, split, episodes, seed, workers,
                         cached_only=cached_only, orders=n_orders)
        if run is None:
            missing.append(f"{folder.parent.name}/{folder.name}")
            return None
        if n_orders is None:
            return Episodes.from_rows(run.rows, model)
        by_stream = [[r for r in run.rows if int(r["stream"]) == k] for k in range(n_orders)]
        thresholds[folder.name] = [[float(r["threshold"]) for r in rows] for rows in by_stream]
        return [Episodes.from_rows(rows, model) for rows in by_stream]

    def fixed_runs(grid: tuple[Fixed, ...]) -> dict[str, list[Episodes]]:
        runs: dict[str, list[Episodes]] = {}
        for f in grid:
            for k in range(f.draws):
                name = f.name + (f"-draw{k}" if k else "")
                got = get(out / f.folder / split / name, f.agent, f.gate + (f":draw={k}" if k else ""), f.takeover)
                if got is not None:
                    runs.setdefault(f.name, []).append(got)
        return runs

    rows: list[dict] = []
    curves: dict[tuple[str, float], list[float]] = {}
    total = len(chosen) * len(targets)
    with progress_bar(total=total, desc=f"table4 ({split})", unit="gate") as bar:
        for sc in chosen:
            grid, control = fixed_runs(sc.fixed), fixed_runs(sc.control)
            for target in targets:
                gate = adaptive_gate(sc.key, target, horizon, starts["starts"][target] if starts else None)
                name = f"{sc.key}-{target:g}" + (f"-h{horizon}" if horizon is not None else "") + suffix
                played = get(out / "table4-runs" / split / name, sc.agent, gate, sc.takeover, orders)
                bar.update(1)
                if played is None:
                    continue
                taus = thresholds[name]
                rows.append({"score": sc.key, "label": sc.label + (f", step for {horizon} episodes" if horizon else ""),
                             "target": target, "gate": gate, "run": name, "horizon": horizon,
                             **_readings(played, grid, control, target),
                             "threshold_start": taus[0][0],
                             "threshold_last_mean": float(np.mean([t[-1] for t in taus])),
                             "threshold_last_lo": min(t[-1] for t in taus),
                             "threshold_last_hi": max(t[-1] for t in taus)})
                curves[(sc.key, target)] = _running_success(played)
    calibrated = _calibrated(out / "table3-runs" / split, targets, model) if "counterfactual" in score_names else []
    result = {"split": split, "episodes": episodes, "seed": seed, "orders": orders, "last": LAST, "horizon": horizon,
              "targets": list(targets), "operator_model": vars(model), "rows": rows, "calibrated": calibrated,
              "missing_runs": missing, "starts": starts,
              "intervals": "95 % percentile bootstrap over episodes (app.measures.intervals: 10,000 resamples, seed 0), an "
                           f"episode's {orders} orders resampled together and every run of the comparison on the same "
                           "resampled episodes (paired); 'orders' gives the lowest and highest of the orders' "
                           "own figures; a time the comparison's frontier does not reach counts as more than its "
                           "sweep buys (Infinity)"}
    stem = f"table4-{split}" + (f"-h{horizon}" if horizon is not None else "") + suffix + metrics.model_suffix(model)
    write_text_atomic(out / f"{stem}.json", json.dumps(result, indent=2) + "\n")
    write_text_atomic(out / f"{stem}.md", markdown(result))
    write_text_atomic(out / f"{stem}.csv", _csv(rows))
    if curves and not metrics.model_suffix(model):
        _plot(curves, out / f"{stem}.png", split)
    return result


def _readings(played: list[Episodes], grid: dict[str, list[Episodes]], control: dict[str, list[Episodes]],
              target: float, last: int = LAST) -> dict:
    """One adaptive gate's figures, with its comparisons (the module's reading rules)."""
    pooled = Episodes.pooled(played)
    keys = pooled.keys
    success = run_interval(played, "success")
    minutes = run_interval(played, "operator_seconds", 100 / 60)
    per_order = [float(e["success"].mean()) for e in played]
    late, late_lo, late_hi = _late_success(played, keys, last)
    late_orders = [float(e["success"][-last:].mean()) for e in played]

    def frontier_time(figs, names: list[str], at: float) -> float | None:
        return time_to_reach([(100 * figs[n]["operator_seconds"] / 60, figs[n]["success"]) for n in names], at)

    runs = {"adaptive": played, **{f"grid:{n}": r for n, r in grid.items()},
            **{f"ctrl:{n}": r for n, r in control.items()}}
    grid_names, ctrl_names = [f"grid:{n}" for n in grid], [f"ctrl:{n}" for n in control]

    def own(figs) -> float:
        return 100 * figs["adaptive"]["operator_seconds"] / 60

    readings = {}
    for side, names in (("random", ctrl_names), ("fixed", grid_names)):
        if not names:
            continue
        readings[f"{side}_time"] = lambda f, ns=names: frontier_time(f, ns, f["adaptive"]["success"])
        readings[f"{side}_ratio"] = lambda f, ns=names: ratio(own(f), frontier_time(f, ns, f["adaptive"]["success"]))
        readings[f"{side}_diff"] = lambda f, ns=names: difference(own(f), frontier_time(f, ns,
                                                                                        f["adaptive"]["success"]))
    none_as = {"random_time": math.inf, "fixed_time": math.inf, "random_ratio": 0.0, "fixed_ratio": 0.0,
               "random_diff": -math.inf, "fixed_diff": -math.inf}
    ivs = bootstrap_readings(readings, runs, ("success", "operator_seconds"), none_as=none_as) if readings else {}
    row = {**success.fields("success"), "success_orders_lo": min(per_order), "success_orders_hi": max(per_order),
           "success_last": late, "success_last_lo": late_lo, "success_last_hi": late_hi,
           "success_last_orders_lo": min(late_orders), "success_last_orders_hi": max(late_orders),
           **minutes.fields("operator_minutes_per_100"),
           "meets_all": bool(round(success.value, 9) >= round(target - 0.02, 9)),
           "meets_last": bool(round(late, 9) >= round(target - 0.03, 9))}
    for name, iv in ivs.items():
        row.update(iv.fields(name, True))
    row["fixed_runs"] = sorted(grid)
    row["random_runs"] = sorted(control)
    return row


def _late_success(played: list[Episodes], keys: tuple, last: int = LAST) -> tuple[float, float | None, float | None]:
    """Success over the last ``last`` episodes of each order, pooled, with its interval
    from resampling episodes (each episode's orders together, as elsewhere)."""
    where = {k: i for i, k in enumerate(keys)}
    hits = np.zeros(len(keys))
    counts = np.zeros(len(keys))
    for e in played:
        tail = e.keys[-last:]
        for k, s in zip(tail, e["success"][-last:], strict=True):
            hits[where[k]] += s
            counts[where[k]] += 1
    point = float(hits.sum() / counts.sum())
    weights = resample_counts(len(keys))  # (resamples, episodes): how often each episode is drawn
    stats = (weights @ hits) / np.maximum(weights @ counts, 1e-12)
    lo, hi = percentile_interval(stats)
    return point, lo, hi


def _running_success(played: list[Episodes]) -> list[float]:
    """Success over the first k episodes, averaged over the orders (the plot's curve)."""
    cum = np.mean([np.cumsum(e["success"]) / np.arange(1, len(e) + 1) for e in played], axis=0)
    return [float(x) for x in cum]


def _calibrated(runs_dir: Path, targets: tuple[float, ...], model: metrics.OperatorModel) -> list[dict]:
    """``calibrated:TARGET`` on this split: Table III's counterfactual run at the threshold
    split conformal chose on deploy."""
    out = []
    for target in targets:
        try:
            tau = calibrated_threshold(CHECKPOINTS / COUNTERFACTUAL_GATE, target)
        except ValueError as exc:
            out.append({"target": target, "threshold": None, "note": str(exc)})
            continue
        folder = runs_dir / f"cf-ask-{tau:g}"
        if not (folder / "episodes.csv").exists():
            out.append({"target": target, "threshold": tau, "note": f"its run ({folder.name}) is not made yet"})
            continue
        eps = Episodes.read(folder, model)
        out.append({"target": target, "threshold": tau, "run": folder.name,
                    **run_interval(eps, "success").fields("success"),
                    **run_interval(eps, "operator_seconds", 100 / 60).fields("operator_minutes_per_100")})
    return out


def _iv(row: dict, key: str, digits: int = 3, sign: bool = False) -> str:
    return Interval(row.get(key), row.get(f"{key}_lo"), row.get(f"{key}_hi")).text(digits, digits, sign)


def _versus(row: dict, side: str) -> str:
    if f"{side}_ratio" not in row:
        return "—"
    if row.get(f"{side}_time") is None:
        return "never reaches this success"
    return _iv(row, f"{side}_ratio", 2)


def markdown(res: dict) -> str:
    split = res["split"]
    lines = [f"# Table IV ({split}): adaptive gates against their targets", "",
             f"{res['episodes']} episodes (seed {res['seed']}), each adaptive gate playing them in {res['orders']} "
             f"orders, one stream each; success over all episodes and over the last {res['last']} of each order; "
             "operator minutes per 100 episodes (T_switch "
             f"{res['operator_model']['t_switch_s']:g} s, T_action {res['operator_model']['t_action_s']:g} s). "
             "Random takeovers (same nav policy) and the score's best fixed threshold in hindsight are read at the "
             "adaptive gate's success; ratio < 1: the adaptive gate is cheaper.", "",
             "| target | score | success (all) | orders | last 100 | operator min / 100 | vs random (ratio) "
             "| vs best fixed (ratio) |",
             "|---|---|---|---|---|---|---|---|"]
    for r in res["rows"]:
        mark_all = "" if r["meets_all"] else " ✗"
        mark_last = "" if r["meets_last"] else " ✗"
        lines.append(
            f"| {r['target']:g} | {r['label']} | {_iv(r, 'success')}{mark_all} | "
            f"{r['success_orders_lo']:.3f}–{r['success_orders_hi']:.3f} | {_iv(r, 'success_last')}{mark_last} | "
            f"{_iv(r, 'operator_minutes_per_100', 1)} | {_versus(r, 'random')} | {_versus(r, 'fixed')} |")
    lines += ["", "✗: below target − 0.02 (all episodes) or target − 0.03 (last 100).", ""]
    starts = res.get("starts")
    if starts:
        deploy = {float(t): v for t, v in starts["deploy"].items()}
        lines += [f"Each target's start chosen on deploy ({starts['episodes']} episodes, seed {starts['seed']}; "
                  f"{starts['rule']}): " + "; ".join(
                      f"{float(t):g}: ask > {tau:g} (deploy success {deploy[float(tau)]['success']:.3f})"
                      for t, tau in starts["starts"].items()) + ".", ""]
    if res["calibrated"]:
        lines += ["Split conformal beside it (`calibrated:TARGET`: the counterfactual gate at the threshold "
                  "conformal risk control chose on deploy, Table III's run):", "",
                  "| target | threshold | success | operator min / 100 |", "|---|---|---|---|"]
        for c in res["calibrated"]:
            if c.get("threshold") is None or "success" not in c:
                lines.append(f"| {c['target']:g} | {c.get('threshold')} | {c.get('note', '')} | |")
            else:
                lines.append(f"| {c['target']:g} | {c['threshold']:g} | {_iv(c, 'success')} | "
                             f"{_iv(c, 'operator_minutes_per_100', 1)} |")
        lines.append("")
    if res["missing_runs"]:
        lines += [f"Missing runs (not read): {', '.join(res['missing_runs'])}", ""]
    lines += [f"Intervals: {res['intervals']}.", ""]
    return "\n".join(lines)


CSV_FIELDS = ("target", "score", "gate", "success", "success_lo", "success_hi", "success_orders_lo",
              "success_orders_hi", "success_last", "success_last_lo", "success_last_hi",
              "operator_minutes_per_100", "operator_minutes_per_100_lo", "operator_minutes_per_100_hi",
              "random_time", "random_ratio", "random_ratio_lo", "random_ratio_hi", "random_diff", "random_diff_lo",
              "random_diff_hi", "fixed_time", "fixed_ratio", "fixed_ratio_lo", "fixed_ratio_hi", "fixed_diff",
              "fixed_diff_lo", "fixed_diff_hi", "meets_all", "meets_last", "threshold_start", "threshold_last_mean",
              "threshold_last_lo", "threshold_last_hi")


def _csv(rows: list[dict]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=CSV_FIELDS, extrasaction="ignore", lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (round(v, 6) if isinstance(v, float) else v) for k, v in r.items()})
    return buf.getvalue()


def _plot(curves: dict[tuple[str, float], list[float]], path: Path, split: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    targets = sorted({t for _, t in curves})
    fig, axes = plt.subplots(1, len(targets), figsize=(4.2 * len(targets), 3.4), sharey=True, squeeze=False)
    for ax, target in zip(axes[0], targets, strict=True):
        for (score, t), ys in curves.items():
            if t == target:
                ax.plot(range(1, len(ys) + 1), ys, label=score)
        ax.axhline(target, color="grey", linestyle="--", linewidth=1)
        ax.set_title(f"target {target:g}")
        ax.set_xlabel("episodes played")
        ax.set_ylim(0.5, 1.0)
    axes[0][0].set_ylabel("running success (mean over orders)")
    axes[0][-1].legend(loc="lower right")
    fig.suptitle(f"Table IV ({split}): adaptive gates' running success")
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    path.write_bytes(buf.getvalue())
