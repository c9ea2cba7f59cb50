"""Table II: the gates at matched *operator time*, the cost a person pays for help.

Table I compares gates by the interaction rate, which counts actions only. A person
also pays a context switch for every handover, so here every gate is swept over its
own knob and compared on success against operator time (``app.metrics``: handovers x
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
"""

from __future__ import annotations

import csv
import json
import logging
from dataclasses import dataclass
from itertools import pairwise
from pathlib import Path

from app import metrics
from app.atomic import save_atomic, write_text_atomic
from app.experiments.table1 import run_cached
from app.progress import progress_bar
from app.scenarios.bundled import split_episodes
from policies.resources import HANDOVER_GATE

log = logging.getLogger(__name__)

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
                  openings: tuple[float, ...] = SELECT_OPENINGS) -> dict:
    """Random opening's best fixed takeover length, chosen on train (100 episodes, seed
    1): the length whose sweep reaches ``target`` success with the least operator time
    (ties: the shorter). Random opening is the control Table II measures the learned gate
    against, so it gets its best length, and that choice is made where nothing is
    reported. Cached in ``OUT/takeovers/random-length-train/`` with its ``selection.json``."""
    folder = out / "takeovers" / "random-length-train"
    pool = split_episodes("train")
    pts = [p for length in lengths for p in random_points(length, openings=openings)]
    figures: dict[int, list[dict]] = {}
    with progress_bar(total=len(pts), desc="takeover length (train)", unit="run") as bar:
        for p in pts:  # one draw each: a choice, not a reported figure
            run_cached(p.name, p.gate, pool, episodes, SELECT_SEED, workers, folder, bar, takeover=p.takeover)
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
    result = {"split": "train", "episodes": episodes, "seed": SELECT_SEED, "target_success": target,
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


def _mean_of(figs: list[dict]) -> dict:
    return {k: metrics.mean(f[k] for f in figs) for k in figs[0]}


def frontier(points: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """The gate's operating curve: its points sorted by operator time, without the ones
    another point beats on both axes (less or equal time, higher success). Whoever uses
    the gate picks the knob value that does best for the time they have, so a dominated
    point is never what a budget buys, and interpolating through it would let a gate's
    worse settings pull its curve down."""
    out: list[tuple[float, float]] = []
    for x, y in sorted(points, key=lambda p: (p[0], -p[1])):
        if not out or y > out[-1][1]:
            out.append((x, y))
    return out


def interpolate_at(points: list[tuple[float, float]], target: float) -> float | None:
    """Operator time at which the gate's :func:`frontier` first reaches ``target``
    success (linear between its points); None if it never does. Reached at its cheapest
    point already, that point's time (an upper bound: the sweep goes no lower)."""
    pts = frontier(points)
    if pts and pts[0][1] >= target:
        return pts[0][0]
    for (x0, y0), (x1, y1) in pairwise(pts):
        if y0 < target <= y1:
            return x0 + (target - y0) * (x1 - x0) / (y1 - y0)
    return None


def success_at(points: list[tuple[float, float]], x: float) -> float | None:
    """The frontier's success at operator time ``x`` (None outside the swept range)."""
    pts = frontier(points)
    for (x0, y0), (x1, y1) in pairwise(pts):
        if x0 <= x <= x1:
            return y0 + (x - x0) * (y1 - y0) / (x1 - x0) if x1 > x0 else max(y0, y1)
    if pts and x >= pts[-1][0]:
        return pts[-1][1]  # more time than the sweep's most expensive point buys no less
    return None


def build_table2(split: str = "val", episodes: int = 200, seed: int = 0, workers: int = 2,
                 out: Path = Path("results"), target: float = 0.90, scarce_random_success: float = 0.70,
                 families: tuple[str, ...] = FAMILIES, lengths: tuple[int, ...] = LENGTHS,
                 select_openings: tuple[float, ...] = SELECT_OPENINGS,
                 openings: tuple[float, ...] = OPENINGS) -> dict:
    """Choose random opening's takeover length on train (:func:`select_length`), run (or
    read from the cache) every point of :func:`sweep`, then write
    ``OUT/table2[-SPLIT].{md,csv,json}`` and ``OUT/operator-pareto[-SPLIT].png``. The
    summary interpolates each family on its :func:`frontier`."""
    unknown = sorted(set(families) - set(FAMILIES))
    if unknown:
        raise ValueError(f"unknown Table II families {', '.join(unknown)} (known: {', '.join(FAMILIES)})")
    length = select_length(workers, out, target, lengths=lengths, openings=select_openings)["chosen_length"]
    pool = split_episodes(split)
    suffix = "" if split == "val" else f"-{split}"
    runs_out = out if split == "val" else out / split
    points = [p for p in sweep(length, openings) if family_key(p.family) in families]
    rows: list[dict] = []
    with progress_bar(total=sum(p.draws for p in points), desc="table2 runs", unit="run") as bar:
        for p in points:
            figs = []
            for k in range(p.draws):
                gate = p.gate + (f":draw={k}" if k else "")
                name = p.name + (f"-draw{k}" if k else "")
                run_cached(name, gate, pool, episodes, seed, workers, runs_out, bar, takeover=p.takeover)
                figs.append(operator_figures(runs_out / "runs" / name))
            rows.append({"family": p.family, "name": p.name, "gate": p.gate, "takeover": p.takeover,
                         "knob": p.knob, "draws": p.draws, **_mean_of(figs)})
    names = list(dict.fromkeys(r["family"] for r in rows))
    curves = {f: [(r["operator_minutes_per_100"], r["success"]) for r in rows if r["family"] == f] for f in names}
    random_family = next((f for f in names if f.startswith("random")), None)
    scarce = None if random_family is None else interpolate_at(curves[random_family], scarce_random_success)
    summary = {f: {"operator_minutes_to_target": interpolate_at(curves[f], target),
                   "success_at_scarce_budget": None if scarce is None else success_at(curves[f], scarce)}
               for f in names}
    result = {"split": split, "episodes": episodes, "seed": seed, "target_success": target,
              "random_takeover_length": length,
              "scarce_budget_operator_minutes": scarce, "operator_model": vars(metrics.OPERATOR),
              "rows": rows, "families": summary}
    write_text_atomic(out / f"table2{suffix}.json", json.dumps(result, indent=2) + "\n")
    write_text_atomic(out / f"table2{suffix}.md", _markdown(result))
    _csv(out / f"table2{suffix}.csv", rows)
    _plot(out / f"operator-pareto{suffix}.png", curves, split)
    return result


def _fmt(v: float | None, digits: int = 3) -> str:
    return "—" if v is None else f"{v:.{digits}f}"


def _markdown(res: dict) -> str:
    lines = ["| gate | knob | takeovers | success | SPL | interaction rate | handovers / ep | takeover length | "
             "operator min / 100 ep |", "|---|---|---|---|---|---|---|---|---|"]
    for r in res["rows"]:
        knob = "sampled" if r["knob"] == -1.0 else f"{r['knob']:g}"
        if r["draws"] > 1:
            knob += f" ({r['draws']} draws)"
        lines.append(f"| {r['family']} | {knob} | "
                     f"`{r['takeover']}` | {r['success']:.3f} | {r['spl']:.3f} | {r['interaction_rate']:.3f} | "
                     f"{r['handovers_per_episode']:.2f} | {r['mean_takeover_length']:.1f} | "
                     f"{r['operator_minutes_per_100']:.1f} |")
    lines += ["", f"| gate | operator min / 100 ep to success {res['target_success']:.2f} | success at "
              f"{_fmt(res['scarce_budget_operator_minutes'], 1)} operator min / 100 ep |", "|---|---|---|"]
    for fam, s in res["families"].items():
        lines.append(f"| {fam} | {_fmt(s['operator_minutes_to_target'], 1)} | {_fmt(s['success_at_scarce_budget'])} |")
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
