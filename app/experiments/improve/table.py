"""``improve.csv``'s table: its columns, one row per finished round, and each figure's
95 % interval over episodes with its paired difference to round 0.

The rows are a pure function of the rounds' records and the per-episode files that are
here, so the same table comes out of a live run, a rewrite of its results and a run
continued on another machine. A per-episode file is read only when it is the very run
its stage recorded, so a reused or remade folder cannot lend its episodes to a round."""

from __future__ import annotations

from pathlib import Path

from app.measures.intervals import Episodes, mean_interval, paired_difference, run_interval
from app.roles.gates import STOP_CHECK
from policies.resources import shown_path

CSV_FIELDS = [
    "round", "nav", "gate", "deploy_episodes", "interventions_new", "interventions_used", "help_human_steps",
    "help_handovers", "help_operator_minutes", "val_autonomous_success", "val_autonomous_spl",
    "train_autonomous_success", "val_gate_success", "val_gate_spl", "val_gate_interaction_rate",
    "val_gate_handovers", "val_gate_operator_s", "operating_point", "round_wall_s",
] + [f"{k}_{end}" for k in ("val_autonomous_success", "val_autonomous_spl", "train_autonomous_success",
                            "val_gate_success", "val_gate_spl", "val_gate_interaction_rate", "val_gate_handovers",
                            "val_gate_operator_s") for end in ("lo", "hi")] + [
    f"{k}_vs_round0{end}" for k in ("val_autonomous_success", "val_gate_success", "val_gate_operator_s")
    for end in ("", "_lo", "_hi")]
"""``improve.csv``'s columns: the figures, then their 95 % intervals over episodes
(:func:`_intervals`), then each round's paired difference to round 0 on val."""
INTERVAL_FIELDS = CSV_FIELDS[CSV_FIELDS.index("round_wall_s") + 1:]

INTERVAL_SOURCES = {  # row figure -> (stage, its run's folder below the round's eval/, per-episode column)
    "val_autonomous_success": ("val_autonomous", "val-autonomous", "success"),
    "val_autonomous_spl": ("val_autonomous", "val-autonomous", "spl"),
    "train_autonomous_success": ("train_autonomous", "train-autonomous", "success"),
    "val_gate_success": ("val_gate", "val-gate", "success"),
    "val_gate_spl": ("val_gate", "val-gate", "spl"),
    "val_gate_interaction_rate": ("val_gate", "val-gate", "interaction_rate"),
    "val_gate_handovers": ("val_gate", "val-gate", "help_requests"),
    "val_gate_operator_s": ("val_gate", "val-gate", "operator_seconds"),
}

EVAL_KEPT = ("val-autonomous", "val-gate", "train-autonomous")
"""The evaluation runs whose per-episode files the results keep (``OUT/rounds/round-K/eval/``):
a few tens of kB a round, and what every interval and paired difference of the table is
bootstrapped from, on any machine the results reach."""


def table_rows(rounds: dict, n_rounds: int, work: Path, bundle: Path | None = None) -> list[dict]:
    """The table: one row per finished round (``rounds``: the state's, or an improve.json's),
    with the 95 % intervals of its figures (:func:`_intervals`, from the round's per-episode
    files below ``work``, or their copies in the results' ``bundle``, :func:`bundle_episodes`)
    and its paired differences to round 0. An interval the episodes here cannot give keeps
    the one the results writer recorded (``intervals``), so a run continued elsewhere
    (``--restore-from``, without the episodes) shows the same table; one they can give is
    computed again (the bootstrap is seeded, so a recorded one comes out the same), which
    fills in the paired differences a round recorded while round 0's episodes were away."""
    rows, used = [], 0
    for r in range(n_rounds + 1):
        rd = rounds.get(str(r))
        if not rd or "train_autonomous" not in rd:
            break
        dep = rd.get("deploy", {})
        used += dep.get("interventions", 0)
        va, vg, ta = rd["val_autonomous"], rd["val_gate"], rd["train_autonomous"]
        rows.append({
            "round": r, "nav": shown_path(Path(rd["nav"])), "gate": shown_path(Path(rd["gate"])),
            "deploy_episodes": dep.get("episodes", 0), "interventions_new": dep.get("interventions", 0),
            "interventions_used": used if r else 0, "help_human_steps": dep.get("human_steps", 0),
            "help_handovers": dep.get("handovers", 0),
            "help_operator_minutes": round(dep.get("operator_seconds", 0.0) / 60, 2),
            "val_autonomous_success": va["success"], "val_autonomous_spl": va["spl"],
            "train_autonomous_success": ta["success"], "val_gate_success": vg["success"], "val_gate_spl": vg["spl"],
            "val_gate_interaction_rate": vg["interaction_rate"], "val_gate_handovers": vg["handovers_per_episode"],
            "val_gate_operator_s": vg["operator_seconds_per_episode"],
            "operating_point": point_label(rd.get("operating_point", "")),
            "round_wall_s": round(sum(rd.get("wall_s", {}).values()), 1),
        })
        here = _eval_dirs(work, bundle, r)
        episodes = _intervals(rd, here, counts=False)
        if r:
            episodes.update(_vs_round0(here, _eval_dirs(work, bundle, 0), rd, rounds["0"], rows[-1], rows[0]))
        recorded = rd.get("intervals") or {}  # as first computed from the episodes (kept across a restore)
        rows[-1].update({**_intervals(rd, [], counts=True), **{k: v for k, v in recorded.items() if v is not None},
                         **{k: v for k, v in episodes.items() if v is not None}})
    return rows


def point_label(point: str) -> str:
    """An operating point as the table shows it: ``sampled`` for the gate's own draws."""
    bare = point.removesuffix(STOP_CHECK)
    return (bare or "sampled") + point[len(bare):]


def _eval_dirs(work: Path, bundle: Path | None, r: int) -> list[Path]:
    """Where round ``r``'s evaluation runs may be, in the order they are read: the work
    folder's, then the copies kept with the results."""
    return [work / f"round-{r}" / "eval"] + ([bundle / f"round-{r}" / "eval"] if bundle is not None else [])


def _intervals(rd: dict, eval_dirs: list[Path], counts: bool = True) -> dict:
    """Each figure's 95 % interval over episodes (``app.measures.intervals``: 10,000 resamples, seed 0),
    from the run's ``episodes.csv`` in the first of ``eval_dirs`` that holds it. Without
    it (results from before the episodes were kept with them), a success rate still has
    its interval, from its count: the bootstrap of a 0/1 figure depends only on how many of
    the n episodes succeeded, so k ones and n − k zeros resample as the episodes would
    (unless ``counts`` is false); the other figures' intervals need the episodes and are
    left empty."""
    out = {}
    for key, (stage, folder, column) in INTERVAL_SOURCES.items():
        figs, iv = rd.get(stage, {}), None
        eps = recorded_episodes([d / folder for d in eval_dirs], figs)
        if eps is not None:
            iv = run_interval(eps, column)
        elif counts and column == "success" and figs.get("n_episodes"):
            n = int(figs["n_episodes"])
            k = round(figs["success"] * n)
            iv = mean_interval([1.0] * k + [0.0] * (n - k))
        out[f"{key}_lo"], out[f"{key}_hi"] = (iv.lo, iv.hi) if iv else (None, None)
    return out


def _vs_round0(eval_dirs: list[Path], round0_dirs: list[Path], rd: dict, rd0: dict, row: dict, first: dict) -> dict:
    """A round's val figures minus round 0's, paired over the same val episodes (both are
    measured on the same episodes and seeds), with the 95 % interval of the difference;
    empty where either round's per-episode files are not kept."""
    out = {}
    for key in ("val_autonomous_success", "val_gate_success", "val_gate_operator_s"):
        stage, folder, column = INTERVAL_SOURCES[key]
        mine = recorded_episodes([d / folder for d in eval_dirs], rd[stage])
        theirs = recorded_episodes([d / folder for d in round0_dirs], rd0[stage])
        if mine is not None and theirs is not None:
            iv = paired_difference(mine, theirs, column)
            out.update({f"{key}_vs_round0": row[key] - first[key], f"{key}_vs_round0_lo": iv.lo,
                        f"{key}_vs_round0_hi": iv.hi})
    return out


def recorded_episodes(folders: list[Path], figs: dict) -> Episodes | None:
    """The per-episode file of a stage's run, from the first of ``folders`` where it is the
    run the stage recorded (as many episodes, the same success rate): a work folder reused
    by another run, or a run killed and made again, is not read for this one's intervals."""
    for folder in folders:
        if not (folder / "episodes.csv").exists() or not figs:
            continue
        eps = Episodes.read(folder)
        same = len(eps) == figs.get("n_episodes") and abs(float(eps["success"].mean()) - figs.get("success", -1)) < 1e-9
        if same:
            return eps
    return None
