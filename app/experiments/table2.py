"""Table II: the gates at matched *operator time*, the cost a person pays for help.

Table I compares gates by the interaction rate, which counts actions only. A person
also pays a context switch for every handover, so here every gate is swept over its
own knob and compared on success against operator time (``app.measures.metrics``: handovers x
T_switch + helper actions x T_action), under the takeover rules it would be used with:

- the paper's learned gates, per step (Table I's runs, reused from its cache);
- the shipped handover-aware learned gate (``policies.resources.HANDOVER_GATE``, trained
  under sustained takeovers with a per-handover cost), sampled as trained (3 draws) and
  greedy over its ask threshold; and its memory ablations (each input alone, neither);
- the stuck heuristic, the novelty gate and the entropy gate with hysteresis, released
  by the helper's LazyDAgger rule or their own lower threshold;
- random opening with a fixed takeover length (3 draws per point), the control, at the
  length that does best on train.

Every run is cached like Table I's (same episodes, same seeds, keyed by its spec), so an
interrupted table resumes, and a finished one is rebuilt from its files. The operator
figures are computed from each run's ``episodes.csv`` (handovers and helper actions), so
they can be recomputed with another operator's T_switch and T_action.

Every figure carries its 95 % interval over episodes (``app.measures.intervals``): a row's from its
episodes (a row of 3 draws pools them per episode); a family's operator time to reach
the target and its success at the scarce budget, read off its frontier by the one
reading rule (:func:`app.measures.intervals.frontier`), from bootstrapping episodes through the
whole reading, every run of every family resampled on the same episodes; and each
family's difference and ratio to random takeovers, paired the same way.
"""

from __future__ import annotations

import csv
import json
import logging
import math
from dataclasses import dataclass
from pathlib import Path

from app.experiments.cached_runs import PoolRuns
from app.measures import metrics
from app.measures.intervals import (
    Episodes,
    Interval,
    bootstrap_readings,
    difference,
    frontier,
    interpolate_at,
    ratio,
    run_interval,
    success_at,
)
from app.scenarios.bundled import split_episodes
from app.tools.atomic import save_atomic, write_text_atomic
from app.tools.progress import progress_bar
from app.tools.sealed import refuse_sealed, refuse_sealed_episodes
from policies.resources import HANDOVER_GATE

log = logging.getLogger(__name__)

SCARCE_SUCCESS = 0.70
"""The scarce budget is the operator time at which random takeovers reach this success."""
ROW_INTERVALS = (("success", "success", 1.0), ("spl", "spl", 1.0), ("interaction_rate", "interaction_rate", 1.0),
                 ("handovers_per_episode", "help_requests", 1.0),
                 ("operator_minutes_per_100", "operator_seconds", 100 / 60))
"""(row figure, per-episode column, scale): the figures a row gives an interval."""

DRAWS = 3
HELPER_RULE = "sustained:min=4,match=3,after=32"
"""Takeovers a heuristic opens: at least 4 steps, handed back once the robot has agreed
with the expert 3 steps running (LazyDAgger's idea), at most 32."""
GATE_RELEASES = "sustained:min=4"
"""Takeovers a gate with its own release decision holds: at least 4 steps, then the gate."""
LENGTHS = (4, 8, 16)
"""Random opening's fixed takeover lengths; the one Table II uses is chosen on train."""
OPENINGS = (0.08, 0.16, 0.28, 0.36, 0.8)
"""Random opening's sweep, as opening probability x takeover length (about the share of
steps a takeover would cover if they never overlapped), so every length is swept over
the same amounts of help: p = c / L."""
SELECT_EPISODES, SELECT_SEED = 100, 1
"""The train-split draw the takeover length is chosen on (never the split reported)."""
SELECT_OPENINGS = (0.02, 0.04, 0.08, 0.16, 0.36)
"""The sweep the length is chosen on: lower than :data:`OPENINGS`, because the nav
policy, trained on train, needs less help there to reach the same success."""
ABLATIONS = (("recent-progress features only", "gate-ho-lh1-recent.pt"),
             ("nav memory only", "gate-ho-lh1-navmem.pt"),
             ("no memory", "gate-ho-lh1-nomem.pt"))
"""The handover-aware gate trained with each memory input alone, and with neither (same
PPO settings, reward and takeovers as the shipped gate; their cards hold the commands)."""
NOVELTY_THRESHOLDS = (0.4193, 0.5556, 0.7842)
"""Table I's novelty thresholds (set on train episodes, ``results/thresholds.json``)."""


@dataclass(frozen=True)
class Point:
    family: str
    name: str
    gate: str
    takeover: str
    knob: float
    draws: int = 1


FAMILIES = ("paper", "handover", "ablations", "stuck", "entropy", "novelty", "random")
"""Short names of the families, for ``askhelp table2 --families``."""


def family_key(family: str) -> str:
    """The short name (:data:`FAMILIES`) of a family's full name in the table."""
    if family.startswith("learned (paper"):
        return "paper"
    if family.startswith("learned, handover-aware:"):
        return "ablations"
    if family.startswith("learned, handover-aware"):
        return "handover"
    return family.split()[0].rstrip(",")


def fixed_length_name(length: int) -> str:
    return f"random, {length}-step takeovers"


def random_points(length: int, family: str | None = None, openings: tuple[float, ...] = OPENINGS) -> list[Point]:
    """Random opening with takeovers of exactly ``length`` steps, over ``openings``."""
    return [Point(family or fixed_length_name(length), f"random-l{length}-{c / length:g}", f"random:{c / length:g}",
                  f"sustained:min={length},after={length}", c / length, DRAWS) for c in openings]


def _learned_points(family: str, checkpoint: str, thresholds: tuple[float, ...]) -> list[Point]:
    stem = Path(checkpoint).stem
    pts = [Point(family, f"{stem}-sampled", f"learned:{checkpoint}", GATE_RELEASES, -1.0, DRAWS)]
    return pts + [Point(family, f"{stem}-greedy-{t:g}", f"learned:{checkpoint}:greedy:ask={t:g}", GATE_RELEASES, t)
                  for t in thresholds]


def sweep(length: int = 8, openings: tuple[float, ...] = OPENINGS) -> list[Point]:
    """Every run of Table II, family by family, knob by knob; ``length`` is random
    opening's takeover length (:func:`select_length` chooses it on train)."""
    pts = [Point("learned (paper, per step)", f"learned-lh{lam:g}", f"learned:policies/checkpoints/gate-lh{lam:g}.pt",
                 "per-step", lam) for lam in (0.0, 0.5, 1.0)]
    pts += _learned_points("learned, handover-aware", HANDOVER_GATE, (0.1, 0.2, 0.3, 0.5, 0.7))
    for what, checkpoint in ABLATIONS:  # at the operating point they were trained for (sampled)
        pts += _learned_points(f"learned, handover-aware: {what}", checkpoint, ())
    pts += [Point("stuck heuristic", f"stuck-{k}", f"stuck:{k}", HELPER_RULE, k) for k in (5, 10, 20, 30, 40)]
    pts += [Point("entropy + hysteresis", f"entropy-h{t:g}", f"entropy:{t:g}:{t - 0.3:g}", GATE_RELEASES, t)
            for t in (0.8, 0.9, 1.0, 1.2)]
    pts += [Point("novelty", f"novelty-h-{t:g}", f"novelty:{t:g}", HELPER_RULE, t) for t in NOVELTY_THRESHOLDS]
    pts += random_points(length, f"random, {length}-step takeovers (length chosen on train)", openings)
    return pts


def select_length(workers: int = 2, out: Path = Path("results"), target: float = 0.90,
                  episodes: int = SELECT_EPISODES, lengths: tuple[int, ...] = LENGTHS,
                  openings: tuple[float, ...] = SELECT_OPENINGS, split: str = "train") -> dict:
    """Random opening's best fixed takeover length, chosen on train (100 episodes, seed
    1): the length whose sweep reaches ``target`` success with the least operator time
    (ties: the shorter). Random opening is the control Table II measures the learned gate
    against, so it gets its best length, and that choice is made where nothing is
    reported. Cached in ``OUT/takeovers/random-length-train/`` with its ``selection.json``.
    A selection: the sealed test split is refused (app.tools.sealed), before any work."""
    refuse_sealed(split, "selection (the random takeovers' length)")
    folder = out / "takeovers" / f"random-length-{split}"
    pool = split_episodes(split)
    refuse_sealed_episodes(pool, "selection (the random takeovers' length)")  # by label: a copy elsewhere too
    pts = [p for length in lengths for p in random_points(length, openings=openings)]
    figures: dict[int, list[dict]] = {}
    with progress_bar(total=len(pts), desc=f"takeover length ({split})", unit="run") as bar:
        runs = PoolRuns(folder / "runs", pool, split, episodes, SELECT_SEED, workers, bar)
        for p in pts:  # one draw each: a choice, not a reported figure
            runs.run(p.name, p.gate, p.takeover)
            figures.setdefault(int(p.takeover.rsplit("=", 1)[1]), []).append(
                {"p": p.knob, **operator_figures(folder / "runs" / p.name)})
    to_target = {length: interpolate_at([(f["operator_minutes_per_100"], f["success"]) for f in figs], target)
                 for length, figs in figures.items()}
    reached = {k: v for k, v in to_target.items() if v is not None}
    if reached:
        chosen = min(reached, key=lambda k: (reached[k], k))
    else:  # a draw too small to reach the target (a smoke test): the most successful length
        log.warning("no takeover length reaches success %.2f on train; choosing the most successful", target)
        chosen = max(figures, key=lambda k: (max(f["success"] for f in figures[k]), -k))
    result = {"split": split, "episodes": episodes, "seed": SELECT_SEED, "target_success": target,
              "rule": "least operator time to the target success (frontier interpolation); ties: shorter; "
                      "if no length reaches it, the highest success",
              "operator_minutes_to_target": {str(k): v for k, v in to_target.items()},
              "runs": {str(k): v for k, v in figures.items()}, "chosen_length": chosen}
    write_text_atomic(folder / "selection.json", json.dumps(result, indent=2) + "\n")
    return result


def operator_figures(folder: Path, model: metrics.OperatorModel = metrics.OPERATOR) -> dict:
    """The table's figures from one run's per-episode CSV."""
    with (folder / "episodes.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    hand = [int(r["help_requests"]) for r in rows]
    human = [int(r["human_steps"]) for r in rows]
    secs = [metrics.operator_seconds(h, a, model) for h, a in zip(hand, human, strict=True)]
    return {"episodes": len(rows), "success": metrics.success_rate(r["success"] == "True" for r in rows),
            "spl": metrics.mean(float(r["spl"]) for r in rows),
            "interaction_rate": metrics.mean(float(r["interaction_rate"]) for r in rows),
            "handovers_per_episode": metrics.mean(hand),
            "mean_takeover_length": metrics.mean_takeover_length(sum(human), sum(hand)),
            "operator_minutes_per_100": 100 * metrics.mean(secs) / 60}


def build_table2(split: str = "val", episodes: int = 200, seed: int = 0, workers: int = 2,
                 out: Path = Path("results"), target: float = 0.90, scarce_random_success: float = SCARCE_SUCCESS,
                 families: tuple[str, ...] = FAMILIES, lengths: tuple[int, ...] = LENGTHS,
                 select_openings: tuple[float, ...] = SELECT_OPENINGS,
                 openings: tuple[float, ...] = OPENINGS, model: metrics.OperatorModel = metrics.OPERATOR) -> dict:
    """``model``: the operator model the table's operator time is read with (from each
    episode's recorded handovers and actions, nothing replayed; the takeover length stays
    the one chosen on train with the shipped model, so no run changes); another than the
    shipped one writes ``table2[-SPLIT]-tswitchS...``.

    Choose random opening's takeover length on train (:func:`select_length`), run (or
    read from the cache) every point of :func:`sweep`, then write
    ``OUT/table2[-SPLIT].{md,csv,json}`` and ``OUT/operator-pareto[-SPLIT].png``. The
    summary interpolates each family on its :func:`frontier`."""
    unknown = sorted(set(families) - set(FAMILIES))
    if unknown:
        raise ValueError(f"unknown Table II families {', '.join(unknown)} (known: {', '.join(FAMILIES)})")
    length = select_length(workers, out, target, lengths=lengths, openings=select_openings)["chosen_length"]
    pool = split_episodes(split)
    runs_out = out if split == "val" else out / split
    suffix = ("" if split == "val" else f"-{split}") + metrics.model_suffix(model)
    points = [p for p in sweep(length, openings) if family_key(p.family) in families]
    rows: list[dict] = []
    episodes_of: dict[str, list[Episodes]] = {}
    with progress_bar(total=sum(p.draws for p in points), desc="table2 runs", unit="run") as bar:
        runs = PoolRuns(runs_out / "runs", pool, split, episodes, seed, workers, bar)
        for p in points:
            figs = []
            for k in range(p.draws):
                gate = p.gate + (f":draw={k}" if k else "")
                name = p.name + (f"-draw{k}" if k else "")
                runs.run(name, gate, p.takeover)
                figs.append(operator_figures(runs_out / "runs" / name, model))
                episodes_of.setdefault(p.name, []).append(Episodes.read(runs_out / "runs" / name, model))
            rows.append({"family": p.family, "name": p.name, "gate": p.gate, "takeover": p.takeover,
                         "knob": p.knob, "draws": p.draws,
                         **with_intervals(metrics.mean_over_draws(figs), episodes_of[p.name])})
    names = list(dict.fromkeys(r["family"] for r in rows))
    curves = {f: [(r["operator_minutes_per_100"], r["success"]) for r in rows if r["family"] == f] for f in names}
    random_family = next((f for f in names if f.startswith("random")), None)
    scarce = None if random_family is None else interpolate_at(curves[random_family], scarce_random_success)
    summary = {f: {"operator_minutes_to_target": interpolate_at(curves[f], target),
                   "success_at_scarce_budget": None if scarce is None else success_at(curves[f], scarce)}
               for f in names}
    read = read_intervals(rows, episodes_of, random_family, target, scarce_random_success)
    for f in names:
        summary[f].update(_summary_intervals(f, summary, random_family, read))
    result = {"split": split, "episodes": episodes, "seed": seed, "target_success": target,
              "random_takeover_length": length,
              "scarce_budget_operator_minutes": scarce, "operator_model": vars(model),
              "scarce_random_success": scarce_random_success, "scarce_budget_interval": _bounds(read.get("scarce")),
              "intervals": INTERVALS_NOTE, "rows": rows, "families": summary}
    write_text_atomic(out / f"table2{suffix}.json", json.dumps(result, indent=2) + "\n")
    write_text_atomic(out / f"table2{suffix}.md", _markdown(result))
    _csv(out / f"table2{suffix}.csv", rows)
    _plot(out / f"operator-pareto{suffix}.png", curves, split)
    return result


INTERVALS_NOTE = ("95 % percentile bootstrap over episodes (app.measures.intervals: 10,000 resamples, seed 0); a row of "
                  "several draws pools them per episode; each family's readings (operator time to the target, "
                  "success at the scarce budget) re-read off its frontier on every resample, all runs resampled on "
                  "the same episodes, so the differences and ratios to random takeovers are paired; *_unreached: "
                  "the share of resamples on which the reading has no value (the target not reached on the sweep, "
                  "counted as more time than the sweep buys: an upper bound of Infinity)")


def with_intervals(figs: dict, draws: list[Episodes]) -> dict:
    """A row's figures with the intervals of :data:`ROW_INTERVALS` beside them."""
    out = {}
    for key, value in figs.items():
        out[key] = value
        for name, column, scale in ROW_INTERVALS:
            if name == key:
                iv = run_interval(draws, column, scale)
                out[f"{key}_lo"], out[f"{key}_hi"] = iv.lo, iv.hi
    return out


class _Sweeps:
    """Every family's readings on one resample's figures, computed once per resample (the
    readings below all ask for them)."""

    def __init__(self, rows: list[dict], random_family: str | None, target: float, scarce_success: float) -> None:
        self.points = {f: [r["name"] for r in rows if r["family"] == f] for f in dict.fromkeys(r["family"] for r in rows)}
        self.random, self.target, self.scarce_success = random_family, target, scarce_success
        self._figs, self._read = None, {}

    def __call__(self, figs) -> dict:
        if figs is not self._figs:  # a new resample (the reference held: no id reused)
            curves = {f: [(100 * figs[n]["operator_seconds"] / 60, figs[n]["success"]) for n in names]
                      for f, names in self.points.items()}
            scarce = None if self.random is None else interpolate_at(curves[self.random], self.scarce_success)
            self._figs = figs
            self._read = {"scarce": scarce,
                          **{("time", f): interpolate_at(c, self.target) for f, c in curves.items()},
                          **{("scarce", f): success_at(c, scarce) for f, c in curves.items()}}
        return self._read


def read_intervals(rows: list[dict], episodes_of: dict[str, list[Episodes]], random_family: str | None,
                   target: float, scarce_success: float) -> dict[str, Interval]:
    """The intervals of the summary's readings, from bootstrapping episodes through them
    (:func:`app.measures.intervals.bootstrap_readings`): each family's operator minutes to
    ``target`` (unreached: more than its sweep buys, so ``inf``), the scarce budget
    (random takeovers' time to ``scarce_success``), each family's success there (no value
    where its sweep does not come down to it: left out, and counted), and each family
    against random takeovers: the difference and ratio of the times, the difference of
    the successes."""
    sweeps = _Sweeps(rows, random_family, target, scarce_success)
    readings, none_as = {"scarce": lambda f: sweeps(f)["scarce"]}, {}
    for fam in sweeps.points:
        readings[f"time:{fam}"] = lambda f, fam=fam: sweeps(f)[("time", fam)]
        none_as[f"time:{fam}"] = math.inf
        readings[f"scarce:{fam}"] = lambda f, fam=fam: sweeps(f)[("scarce", fam)]
        if random_family is not None and fam != random_family:
            readings[f"time-random:{fam}"] = lambda f, fam=fam: difference(sweeps(f)[("time", fam)],
                                                                           sweeps(f)[("time", random_family)])
            readings[f"time/random:{fam}"] = lambda f, fam=fam: ratio(sweeps(f)[("time", fam)],
                                                                      sweeps(f)[("time", random_family)])
            readings[f"scarce-random:{fam}"] = lambda f, fam=fam: _minus(sweeps(f)[("scarce", fam)],
                                                                         sweeps(f)[("scarce", random_family)])
    return bootstrap_readings(readings, episodes_of, ("success", "operator_seconds"), none_as=none_as)


def _minus(a: float | None, b: float | None) -> float | None:
    return None if a is None or b is None else a - b


def _bounds(iv: Interval | None) -> dict | None:
    return None if iv is None else {"lo": iv.lo, "hi": iv.hi, "unreached": iv.unreached}


def _summary_intervals(fam: str, summary: dict, random_family: str | None, read: dict[str, Interval]) -> dict:
    """A family's summary intervals, and its paired comparison with random takeovers
    (the figures on the episodes as they are, beside the intervals of the readings)."""
    t, sc = read[f"time:{fam}"], read[f"scarce:{fam}"]
    out = {"operator_minutes_to_target_lo": t.lo, "operator_minutes_to_target_hi": t.hi,
           "operator_minutes_to_target_unreached": t.unreached,
           "success_at_scarce_budget_lo": sc.lo, "success_at_scarce_budget_hi": sc.hi,
           "success_at_scarce_budget_unreached": sc.unreached}
    if random_family is None or fam == random_family:
        return out
    mine, theirs = summary[fam], summary[random_family]
    compared = {
        "operator_minutes_to_target_difference": (difference(mine["operator_minutes_to_target"],
                                                             theirs["operator_minutes_to_target"]),
                                                  read[f"time-random:{fam}"]),
        "operator_minutes_to_target_ratio": (ratio(mine["operator_minutes_to_target"],
                                                   theirs["operator_minutes_to_target"]), read[f"time/random:{fam}"]),
        "success_at_scarce_budget_difference": (_minus(mine["success_at_scarce_budget"],
                                                       theirs["success_at_scarce_budget"]),
                                                read[f"scarce-random:{fam}"])}
    out["vs_random"] = {k: {"value": v, "lo": iv.lo, "hi": iv.hi, "unreached": iv.unreached}
                        for k, (v, iv) in compared.items()}
    return out


def _fmt(v: float | None, digits: int = 3) -> str:
    return "—" if v is None else f"{v:.{digits}f}"


def _row_iv(r: dict, key: str) -> Interval:
    return Interval(r[key], r.get(f"{key}_lo"), r.get(f"{key}_hi"))


def _iv(d: dict | None, key: str | None = None) -> Interval:
    """An interval from the summary's JSON: ``d[key]`` with ``key_lo``/``key_hi``, or a
    ``{"value", "lo", "hi"}`` record."""
    if d is None:
        return Interval(None, None, None)
    if key is None:
        return Interval(d["value"], d["lo"], d["hi"], d.get("unreached", 0.0))
    return Interval(d[key], d.get(f"{key}_lo"), d.get(f"{key}_hi"), d.get(f"{key}_unreached", 0.0))


def _share(x: float) -> str:
    return "0 %" if x == 0 else f"{100 * x:.1f} %"


def _markdown(res: dict) -> str:
    lines = ["| gate | knob | takeovers | success | SPL | interaction rate | handovers / ep | takeover length | "
             "operator min / 100 ep |", "|---|---|---|---|---|---|---|---|---|"]
    for r in res["rows"]:
        knob = "sampled" if r["knob"] == -1.0 else f"{r['knob']:g}"
        if r["draws"] > 1:
            knob += f" ({r['draws']} draws)"
        lines.append(f"| {r['family']} | {knob} | "
                     f"`{r['takeover']}` | {_row_iv(r, 'success').text()} | {_row_iv(r, 'spl').text()} | "
                     f"{_row_iv(r, 'interaction_rate').text()} | {_row_iv(r, 'handovers_per_episode').text(2)} | "
                     f"{r['mean_takeover_length']:.1f} | {_row_iv(r, 'operator_minutes_per_100').text(1)} |")
    scarce = res["scarce_budget_operator_minutes"]
    target = res["target_success"]
    lines += ["", f"| gate | operator min / 100 ep to success {target:.2f} | resamples short of {target:.2f} | "
              f"− random takeovers (paired) | ÷ random takeovers | success at {_fmt(scarce, 1)} operator min / 100 ep | "
              f"− random takeovers (paired) |", "|---|---|---|---|---|---|---|"]
    for fam, s in res["families"].items():
        vs = s.get("vs_random")
        time = _iv(s, "operator_minutes_to_target")
        reached = time.value is not None  # not reached on the sweep: no figure, and none to compare
        cells = [time.text(1) if reached else "—", _share(time.unreached)]
        if vs is None or not reached:
            cells += ["—", "—"]
        else:
            cells += [_iv(vs["operator_minutes_to_target_difference"]).text(1, sign=True),
                      _iv(vs["operator_minutes_to_target_ratio"]).text(2, 2)]
        if s["success_at_scarce_budget"] is None:
            cells.append("—")
        elif vs is None:  # random takeovers' own success there is the one that sets the budget
            cells.append(f"{s['success_at_scarce_budget']:.3f} (sets the budget)")
        else:
            cells.append(_iv(s, "success_at_scarce_budget").text())
        cells.append("—" if vs is None or vs["success_at_scarce_budget_difference"]["value"] is None else
                     _iv(vs["success_at_scarce_budget_difference"]).text(sign=True))
        lines.append(f"| {fam} | " + " | ".join(cells) + " |")
    b = res.get("scarce_budget_interval")
    if b is not None:
        lines += ["", f"Scarce budget: {Interval(scarce, b['lo'], b['hi']).text(1)} operator min / 100 ep, where "
                      f"random takeovers reach {res.get('scarce_random_success', SCARCE_SUCCESS):.2f} on their frontier (re-read on every resample)."]
    lines += ["", "Intervals: 95 % percentile bootstrap over episodes (10,000 resamples, seed 0; `app/measures/intervals.py`); "
                  "a row of several draws pools them per episode. Each family's readings come from bootstrapping "
                  "episodes through the whole reading: every run resampled on the same episodes, every point "
                  "recomputed, the family's frontier re-read (one reading rule: `app.measures.intervals.frontier`); the "
                  "differences and ratios to random takeovers are paired in the same way. A resample whose sweep "
                  f"falls short of {target:.2f} counts as more time than the sweep buys (an unbounded end, ∞)."]
    return "\n".join(lines) + "\n"


def _csv(path: Path, rows: list[dict]) -> None:
    import io

    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(rows[0]))
    w.writeheader()
    for r in rows:
        w.writerow({k: round(v, 6) if isinstance(v, float) else v for k, v in r.items()})
    write_text_atomic(path, buf.getvalue())


def _plot(path: Path, curves: dict[str, list[tuple[float, float]]], split: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
    for fam, pts in curves.items():  # every point; the line is the frontier the summary reads
        xs, ys = zip(*sorted(pts), strict=True)
        (line,) = ax.plot(*zip(*frontier(pts), strict=True), marker="o", label=fam)
        ax.scatter(xs, ys, s=14, color=line.get_color(), alpha=0.6)
    ax.set_xlabel("operator minutes per 100 episodes (handovers × T_switch + actions × T_action)")
    ax.set_ylabel("success")
    ax.set_title(f"success against operator time ({split}; lines: each family's frontier)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_atomic(path, lambda f: fig.savefig(f, format="png", metadata={"Software": None}))
    plt.close(fig)
