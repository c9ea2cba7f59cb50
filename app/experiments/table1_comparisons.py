"""Table I's comparisons at the learned gates' own interaction rates, and the runs behind them.

At λ_h = 0.5 the learned gate is set against random help at its rate and against the
entropy and novelty gates read off their threshold sweeps at that rate (the matched
comparison); every learned gate of the λ_h sweep asking at most COMPARE_RATE is set
against random help at its own rate (the sweep comparison). On 200 episodes one run's
success moves between draws of the gates' own coin flips by about as much as the margins
compared, so each side is drawn MATCHED_DRAWS times over the same episodes and seeds and
compared on its means: with an SE from the spread between draws, and a 95 % bootstrap
interval paired over the same episodes (each gate's draws pooled per episode).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from app.experiments.cached_runs import PoolRuns
from app.measures import metrics
from app.measures.intervals import Episodes, Interval, bootstrap_readings, paired_difference, run_interval

RANDOM_RATES = (0.1, 0.25, 0.45, 0.7)
TARGET_RATES = (0.1, 0.3, 0.6)
"""Interaction rates the entropy and novelty thresholds aim at (set on train episodes)."""
MATCHED_DRAWS = 3
"""Independent draws of the gates' own coin flips in the matched comparison: on 200
episodes one random-gate run's success moves by about 0.05 between draws, as much as
the margin the comparison is about, so both the learned and the random gate are run
MATCHED_DRAWS times over the same episodes and seeds and compared on their means."""
COMPARE_RATE = 0.30
"""The sweep comparison covers every learned gate whose mean interaction rate over its
MATCHED_DRAWS draws is at most this."""
SCREEN_RATE = 0.35
"""A learned gate whose Table I run asks above this is not drawn again: its rate moves by
about 0.005 between draws, so its mean cannot come down to COMPARE_RATE."""
SWEPT = ("entropy", "novelty")
"""The baselines swept over thresholds set on train (random help is swept over its P)."""

Curves = dict[str, list[tuple[float, float, str]]]
"""Each family's sweep: (interaction rate, success, gate) per point."""


@dataclass
class Row:
    name: str
    gate: str
    summary: dict
    folder: Path | None = None
    """The run's folder (its ``episodes.csv``), for the intervals over its episodes."""

    def episodes(self) -> Episodes:
        return Episodes.read(self.folder)


def table_row(runs: PoolRuns, name: str, gate: str) -> Row:
    """One of Table I's runs (the paper's per-step help), read from its cache or played."""
    run = runs.run(name, gate)
    return Row(name, gate, run.summary, run.folder)


# -- figures over a gate's draws -----------------------------------------------------------

def _interpolate(points: list[tuple[float, float]], rate: float) -> float:
    pts = sorted(points)
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    if not (xs[0] <= rate <= xs[-1]):
        return math.nan
    return float(np.interp(rate, xs, ys))


def _iv(r: dict, key: str) -> Interval:
    return Interval(r[key], r.get(f"{key}_lo"), r.get(f"{key}_hi"))


def _mean(rows: list[Row], key: str) -> float:
    return metrics.mean(r.summary[key] for r in rows)


def _each(rows: list[Row], key: str) -> str:
    return ", ".join(f"{r.summary[key]:.3f}" for r in rows)


def signed(x: float) -> str:
    """A difference with its sign, and none where it is zero to the digits shown."""
    return f"{x:+.3f}" if round(x, 3) != 0 else "0.000"


def _each_drawn(draws: list[dict]) -> str:
    return ", ".join(f"{d['success']:.3f}" for d in draws)


def _draw_list(rows: list[Row]) -> list[dict]:
    return [{"gate": r.gate, "interaction_rate": r.summary["interaction_rate"], "success": r.summary["success"]}
            for r in rows]


def _sd(values: list[float]) -> float:
    return float(np.std(values, ddof=1)) if len(values) > 1 else math.nan


def comparison_row(lam: float, learned_draws: list[Row], random_draws: list[Row]) -> dict:
    """One row of the sweep comparison: the means over the draws, learned − random, and the
    standard error of that difference from the spread between draws (unpaired: the learned
    and the random draws are independent streams of coin flips)."""
    n = len(learned_draws)
    ls = [r.summary["success"] for r in learned_draws]
    rs = [r.summary["success"] for r in random_draws]
    return {"lambda_h": lam,
            "learned": {"gate": learned_draws[0].gate, "interaction_rate": _mean(learned_draws, "interaction_rate"),
                        "success": metrics.mean(ls), "draws": _draw_list(learned_draws)},
            "random": {"gate": random_draws[0].gate, "interaction_rate": _mean(random_draws, "interaction_rate"),
                       "success": metrics.mean(rs), "draws": _draw_list(random_draws)},
            "learned_minus_random": round(metrics.mean(ls) - metrics.mean(rs), 12) + 0.0,  # no -0.0 from rounding
            "se": math.sqrt(_sd(ls) ** 2 / n + _sd(rs) ** 2 / len(rs)), **_paired(learned_draws, random_draws)}


def _paired_text(r: dict) -> str:
    if r.get("learned_minus_random_lo") is None:
        return "—"
    return Interval(None, r["learned_minus_random_lo"], r["learned_minus_random_hi"]).text(sign=True).removeprefix("— ")


def _paired(learned_draws: list[Row], random_draws: list[Row]) -> dict:
    """The 95 % interval of learned − random success over episodes, paired over the same
    episodes, each gate's draws pooled per episode (runs without their files: none)."""
    if any(r.folder is None for r in learned_draws + random_draws):
        return {}
    iv = paired_difference([r.episodes() for r in learned_draws], [r.episodes() for r in random_draws], "success")
    return {"learned_minus_random_lo": iv.lo, "learned_minus_random_hi": iv.hi}


# -- the matched comparison, at the learned λ_h = 0.5 gate's rate ---------------------------

def matched_draws(runs: PoolRuns, mid_row: Row) -> tuple[list[Row], list[Row]]:
    """The learned λ_h = 0.5 gate's draws (``mid_row`` its first), then random help's at
    their mean rate, printed to three digits as the random gate's spec."""
    learned_draws = [mid_row] + [table_row(runs, f"learned-lh0.5-draw{k}", f"{mid_row.gate}:draw={k}")
                                 for k in range(1, MATCHED_DRAWS)]
    p = f"{_mean(learned_draws, 'interaction_rate'):.3f}"
    random_draws = [table_row(runs, "random-matched" if k == 0 else f"random-matched-draw{k}",
                              f"random:{p}" if k == 0 else f"random:{p}:draw={k}") for k in range(MATCHED_DRAWS)]
    return learned_draws, random_draws


def swept_curves(runs: PoolRuns, random_draws: list[Row],
                 thresholds: dict[str, list[float]]) -> tuple[Curves, dict[str, list[Row]]]:
    """Every family's sweep for the plot (random help from the matched draws' mean, then
    over RANDOM_RATES; entropy and novelty over their thresholds), and the swept runs."""
    curves: Curves = {"random": [], "entropy": [], "novelty": []}
    curves["random"].append((_mean(random_draws, "interaction_rate"), _mean(random_draws, "success"),
                             f"{random_draws[0].gate} (mean of {MATCHED_DRAWS} draws)"))
    for q in RANDOM_RATES:
        r = table_row(runs, f"random-{q:g}", f"random:{q:g}")
        curves["random"].append((r.summary["interaction_rate"], r.summary["success"], r.gate))
    swept: dict[str, list[Row]] = {kind: [] for kind in SWEPT}
    for kind in SWEPT:
        for t in thresholds.get(kind, []):
            r = table_row(runs, f"{kind}-{t:g}", f"{kind}:{t:g}")
            curves[kind].append((r.summary["interaction_rate"], r.summary["success"], r.gate))
            swept[kind].append(r)
    return curves, swept


def matched_comparison(learned_draws: list[Row], random_draws: list[Row], curves: Curves,
                       swept: dict[str, list[Row]]) -> dict:
    """The matched comparison's figures with their intervals (:func:`_matched_intervals`)."""
    rate = _mean(learned_draws, "interaction_rate")
    comparison = {
        "draws": MATCHED_DRAWS,
        "learned_lh0.5": {"interaction_rate": rate, "success": _mean(learned_draws, "success"),
                          "draws": _draw_list(learned_draws)},
        "random_matched": {"gate": random_draws[0].gate, "interaction_rate": _mean(random_draws, "interaction_rate"),
                           "success": _mean(random_draws, "success"),
                           "draws": _draw_list(random_draws)},
        "entropy_interpolated_success": _interpolate([(a, b) for a, b, _ in curves["entropy"]], rate),
        "novelty_interpolated_success": _interpolate([(a, b) for a, b, _ in curves["novelty"]], rate),
    }
    comparison["learned_minus_random"] = comparison["learned_lh0.5"]["success"] - comparison["random_matched"]["success"]
    for key, value in _matched_intervals(learned_draws, random_draws, swept).items():
        if isinstance(value, dict):
            comparison[key].update(value)
        else:
            comparison[key] = value
    return comparison


def _sweep_line(kind: str, rate: float, value: float, pts: list[tuple[float, float, str]]) -> str:
    if not math.isnan(value):
        return f"| {kind} (interpolated on its sweep) | {rate:.3f} | {value:.3f} |"
    lo = min(pts) if pts else None
    where = f"its sweep spans {lo[0]:.3f}–{max(pts)[0]:.3f}; at {lo[0]:.3f}: {lo[1]:.3f}" if lo else "not swept"
    return f"| {kind} (does not reach this rate on val) | — | — ({where}) |"


def matched_md(comparison: dict, learned_draws: list[Row], random_draws: list[Row], curves: Curves) -> str:
    n = MATCHED_DRAWS
    lrn, rnd = comparison["learned_lh0.5"], comparison["random_matched"]
    rate = lrn["interaction_rate"]
    cmd = [f"| gate at the learned λ_h=0.5 rate | interaction rate | success (mean of {n} draws) | each draw | "
           f"learned − this gate (paired over episodes) |",
           "|---|---|---|---|---|",
           (f"| learned λ_h=0.5 | {rate:.3f} | {_iv(lrn, 'success').text()} | "
            f"{_each(learned_draws, 'success')} | — |"),
           (f"| {rnd['gate']} | {rnd['interaction_rate']:.3f} | "
            f"{_iv(rnd, 'success').text()} | {_each(random_draws, 'success')} | "
            f"{_iv(comparison, 'learned_minus_random').text(sign=True)} |")]
    for kind in SWEPT:
        value = comparison[f"{kind}_interpolated_success"]
        line = _sweep_line(kind, rate, value, curves[kind])
        if not math.isnan(value):  # its interpolated success, re-read on every resample, with its interval
            line = line.rsplit(" | ", 1)[0] + f" | {_iv(comparison, f'{kind}_interpolated_success').text()} |"
        diff = comparison[f"learned_minus_{kind}"]
        cmd.append(line + " — | " + ("— |" if diff is None else f"{_iv(comparison, f'learned_minus_{kind}').text(sign=True)} |"))
    cmd += ["", f"Intervals: 95 % bootstrap over episodes, each gate's {n} draws pooled per episode (its mean over "
                f"the draws); the differences paired over the same episodes; entropy and novelty re-read off their "
                f"sweeps at the learned gate's rate on every resample."]
    return "\n".join(cmd)


def _matched_intervals(learned_draws: list[Row], random_draws: list[Row], swept: dict[str, list[Row]]) -> dict:
    """The matched comparison's intervals: each gate's success (its draws pooled per
    episode), learned − random paired over the same episodes, and each swept family's
    success interpolated at the learned gate's rate (both re-read on every resample, all
    runs resampled on the same episodes) with learned − it."""
    lrn, rnd = [r.episodes() for r in learned_draws], [r.episodes() for r in random_draws]
    ls, rs = run_interval(lrn, "success"), run_interval(rnd, "success")
    diff = paired_difference(lrn, rnd, "success")
    out = {"learned_minus_random_lo": diff.lo, "learned_minus_random_hi": diff.hi}
    for key, iv in (("learned_lh0.5", ls), ("random_matched", rs)):
        out[key] = {"success_lo": iv.lo, "success_hi": iv.hi}
    for kind, rows in swept.items():
        runs = {"learned": lrn, **{f"{kind}{k}": r.episodes() for k, r in enumerate(rows)}}

        def at_rate(f, rows=rows, kind=kind):
            v = _interpolate([(f[f"{kind}{k}"]["interaction_rate"], f[f"{kind}{k}"]["success"])
                              for k in range(len(rows))], f["learned"]["interaction_rate"])
            return None if math.isnan(v) else v

        if not rows:
            out.update({f"{kind}_interpolated_success_lo": None, f"{kind}_interpolated_success_hi": None,
                        f"learned_minus_{kind}": None})
            continue
        read = bootstrap_readings({"at": at_rate, "minus": lambda f, at=at_rate: None if at(f) is None else
                                   f["learned"]["success"] - at(f)}, runs, ("success", "interaction_rate"))
        at, minus = read["at"], read["minus"]
        out.update({f"{kind}_interpolated_success_lo": at.lo, f"{kind}_interpolated_success_hi": at.hi,
                    f"{kind}_interpolated_success_unreached": at.unreached,
                    f"learned_minus_{kind}": minus.value, f"learned_minus_{kind}_lo": minus.lo,
                    f"learned_minus_{kind}_hi": minus.hi, f"learned_minus_{kind}_unreached": minus.unreached})
    return out


# -- the sweep comparison: every learned gate against random help at its own rate -----------

def sweep_comparison(runs: PoolRuns, lambdas: tuple[float, ...], learned: list[Row],
                     mid: tuple[list[Row], list[Row]]) -> dict:
    """Every learned gate against random help at its own rate (the mean of its draws), where
    that rate is at most COMPARE_RATE; λ_h = 0.5 reuses the matched comparison's runs ``mid``."""
    rows, left_out = [], []
    for lam, first in zip(lambdas, learned):
        if lam == 0.5:
            learned_draws, random_draws = mid
        elif first.summary["interaction_rate"] > SCREEN_RATE:
            runs.not_made(2 * MATCHED_DRAWS - 1)
            left_out.append({"lambda_h": lam, "interaction_rate": first.summary["interaction_rate"], "draws": 1})
            continue
        else:
            learned_draws, random_draws = _draws_at_own_rate(runs, lam, first)
        row = comparison_row(lam, learned_draws, random_draws)
        if row["learned"]["interaction_rate"] <= COMPARE_RATE:
            rows.append(row)
        else:
            left_out.append({"lambda_h": lam, "interaction_rate": row["learned"]["interaction_rate"],
                             "draws": len(learned_draws)})
    return {"sweep_comparison": {"draws": MATCHED_DRAWS, "max_rate": COMPARE_RATE, "rows": rows,
                                 "not_compared": left_out,
                                 "se": "sqrt(var_learned/n + var_random/n), sample variances (ddof=1) of success "
                                       "over each gate's n draws"},
            "sweep_comparison_md": _sweep_md(rows, left_out)}


def _draws_at_own_rate(runs: PoolRuns, lam: float, first: Row) -> tuple[list[Row], list[Row]]:
    """A learned gate's draws (``first`` its Table I run), then random help's at their mean rate."""
    learned_draws = [first] + [table_row(runs, f"learned-lh{lam:g}-draw{k}", f"{first.gate}:draw={k}")
                               for k in range(1, MATCHED_DRAWS)]
    p = f"{_mean(learned_draws, 'interaction_rate'):.3f}"
    random_draws = [table_row(runs, f"random-at-lh{lam:g}" + (f"-draw{k}" if k else ""),
                              f"random:{p}" + (f":draw={k}" if k else "")) for k in range(MATCHED_DRAWS)]
    return learned_draws, random_draws


def _sweep_md(rows: list[dict], left_out: list[dict]) -> str:
    n = MATCHED_DRAWS
    md = [f"Every learned gate asking at most {COMPARE_RATE:.2f} of the time (mean of {n} draws) against random "
          f"help at its own rate ({n} draws each); SE: standard error of the difference of the means, "
          f"√(s_L²/{n} + s_R²/{n}) with s the standard deviation of success over each gate's {n} draws.",
          "",
          f"95 % interval: learned − random paired over the same episodes, each gate's {n} draws pooled per "
          f"episode (bootstrap over episodes, 10,000 resamples, seed 0; the SE covers the draws, the interval the "
          f"episodes).",
          "",
          "| λ_h | learned rate | learned success (mean) | each draw | random gate | random rate | "
          "random success (mean) | each draw | learned − random | SE | 95 % interval (paired) |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lrn, rnd = r["learned"], r["random"]
        md.append(f"| {r['lambda_h']:g} | {lrn['interaction_rate']:.3f} | {lrn['success']:.3f} | "
                  f"{_each_drawn(lrn['draws'])} | {rnd['gate']} | "
                  f"{rnd['interaction_rate']:.3f} | {rnd['success']:.3f} | "
                  f"{_each_drawn(rnd['draws'])} | "
                  f"{signed(r['learned_minus_random'])} | {r['se']:.3f} | "
                  f"{_paired_text(r)} |")
    if left_out:
        md.append("")
        md.append(f"Not compared (asking above {COMPARE_RATE:.2f}): " + "; ".join(
            f"λ_h={x['lambda_h']:g} at {x['interaction_rate']:.3f}"
            + (" (one run)" if x["draws"] == 1 else f" (mean of {x['draws']} draws)") for x in left_out) + ".")
    return "\n".join(md)
