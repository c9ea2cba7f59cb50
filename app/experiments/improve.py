"""``askhelp improve``: deploy, get help, learn from it, ask less.

Each round deploys the current nav policy and gate on fresh episodes of the deploy
split with the scripted expert as the helper, and records every helped step
(app.episode.interventions). The nav policy is then fine-tuned on the train data plus every
intervention so far (HG-DAgger: the states where help was given, labelled with the
helper's action; policies.nav.finetune), the gate is re-fitted to the new nav policy by
PPO on the deploy split (where it works; starting from the previous gate's weights,
with the settings on its card), and both are measured: on val (200 episodes, seed 0, as Table I) the autonomous
nav policy and the gate with its takeovers, on train the autonomous nav policy. Round 0
measures what ships. Val is only measured, never trained or selected on.

Every stage records its result in ``WORK/state.json`` once complete, so a killed run
continues at the stage it was in (a half-written deployment is collected again; the
gate's PPO resumes from its last iteration). Each finished round's weights also go to
``OUT/rounds/round-K/``, from which another machine can continue the run
(app.experiments.improve_restore).
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import logging
import shutil
import time
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path

from app.episode.interventions import describe
from app.executors.files import fingerprint
from app.measures.intervals import Episodes, mean_interval, paired_difference, run_interval
from app.roles.gates import STOP_CHECK, build_gate
from app.roles.takeover import TakeoverConfig
from app.runner import RunSpec, run_many
from app.scenarios.bundled import split_episodes
from app.scenarios.sampling import select_episodes
from app.sim.config import SimConfig
from app.tools.atomic import atomic_write, save_atomic, write_text_atomic
from app.tools.progress import episode_progress, progress_bar
from app.tools.sealed import refuse_sealed, refuse_sealed_episodes
from policies.resources import parse_nav_arg, shipped_or_given, shown_path

log = logging.getLogger(__name__)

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


@dataclass
class ImproveConfig:
    """Every setting of ``askhelp improve``."""

    rounds: int = 3
    split: str = "deploy"
    gate: str = "default"
    """The gate deployed in round 1 (``default``: the console's, with its takeovers)."""
    takeover: str | None = None
    """How help lasts once asked; None: the default gate's (per-step for any other gate)."""
    nav: str = ""
    """The nav checkpoint of round 0 (empty: the shipped one)."""
    episodes_per_round: int = 200
    """Deploy episodes per round, each used once until the split is spent (600: 3 rounds)."""
    seed: int = 0
    eval_split: str = "val"
    eval_episodes: int = 200
    eval_seed: int = 0
    train_eval_episodes: int = 100
    refit_steps: int = 100_000
    """PPO steps re-fitting the gate each round (the shipped gates had 250k from scratch)."""
    refit_lambda_h: float | None = None
    """λ_h of the re-fit's reward (Eq. 4); None: the one on the gate's card. A re-fit at
    the card's λ_h = 1 learns to spend the better nav policy on asking (its sampled
    decisions asked 0.29 to 0.58 of the steps on deploy, round 0's 0.22), because a
    confident ask costs almost nothing at λ_h of order 1 (README, the λ_h sweep)."""
    stop_check: bool = False
    """Every round's gate, round 0's included, is run with :class:`app.roles.gates.StopCheck`
    (it also asks when the nav policy would stop short of the goal), and re-fitted with
    it on, so that PPO learns the rest of the asking."""
    stop_check_thresholds: tuple[float, ...] = (0.95, 0.97)
    """With the stop check, the greedy thresholds tried beyond ``operating_points`` (the
    check catches the failures that held the cheap points back, so the cheapest point
    still reaching the target can lie beyond 0.9). The default is the grid the first
    stop-check run used, so that its command still reproduces it."""
    finetune_from: str = "previous"
    """The weights each round's fine-tune starts from: ``previous`` (the last round's nav
    policy) or ``round0`` (what shipped, as DAgger retrains on the aggregate: every round
    then learns from the train data and every intervention so far in one go, instead of
    adding epochs on top of the last round's)."""
    nav_selection_episodes: int = 0
    """When > 0, a round's fine-tuned nav policy replaces the last round's only if, alone,
    it succeeds at least as often on this many deploy episodes (seed ``seed + 2000``, the
    same episodes every round); otherwise the round keeps the last round's nav policy and
    re-fits the gate to it. One round of cloning can move the policy down as well as up
    (the λ_h = 2 run's round 3 fell from 0.59 to 0.35 alone on val, and from 0.84 to 0.73
    on train, with its fine-tune's losses like round 2's), and a gate re-fitted to a worse
    policy asks more. 0: every round keeps its fine-tune, as the earlier runs did."""
    target_success: float = 0.92
    """The success a gate's operating point must reach on deploy's calibration episodes
    (a margin above the 0.90 it is judged at on val)."""
    operating_points: tuple[str, ...] = ("", ":greedy:ask=0.3", ":greedy:ask=0.5", ":greedy:ask=0.6",
                                         ":greedy:ask=0.7", ":greedy:ask=0.8", ":greedy:ask=0.9")
    """How the gate may be run, as learned-gate spec suffixes ("": its sampled decisions;
    greedy, asking above P(ask) = P, handing back below it)."""
    calibration_episodes: int = 100
    workers: int = 2
    max_steps: int = SimConfig.max_episode_steps
    work_dir: str = "runs/improve"
    out: str = "results"
    finetune: dict = field(default_factory=dict)
    """Overrides of policies.nav.finetune.FinetuneConfig (tests shrink it)."""
    gate_overrides: dict = field(default_factory=dict)
    """Overrides of the gate's PPO settings for the re-fit (tests shrink it)."""


FINETUNE_FROM = ("previous", "round0")
"""Where each round's fine-tune may start (``ImproveConfig.finetune_from``)."""


def _resolve(cfg: ImproveConfig) -> tuple[str, str, str]:
    """(nav checkpoint, gate checkpoint, takeover) of round 0."""
    from policies.nav.checkpoint import DEFAULT_CHECKPOINT

    gate, takeover, nav = cfg.gate, cfg.takeover, cfg.nav
    if gate == "default":  # the shipped pair: the gate and the nav policy it reads
        from policies.defaults import with_default_gate

        agent, gate, takeover = with_default_gate(f"nav:{nav}" if nav else None, takeover)
        nav = parse_nav_arg(agent.partition(":")[2])[0] or nav
    built = build_gate(gate, SimConfig())
    path = getattr(built, "path", None)
    if path is None or not gate.startswith("learned"):
        raise ValueError(f"--gate {cfg.gate}: improve re-fits the gate by PPO, so it must be a learned gate")
    return str(shipped_or_given(nav)) if nav else str(DEFAULT_CHECKPOINT), str(path), takeover or "per-step"


class Improve:
    def __init__(self, cfg: ImproveConfig, command: str | None = None) -> None:
        self.cfg, self.command = cfg, command
        refuse_sealed(cfg.split, "learning from deployment (askhelp improve)")  # before anything is written
        self.work = Path(cfg.work_dir)
        self.work.mkdir(parents=True, exist_ok=True)
        self.state_path = self.work / "state.json"
        self.sim = replace(SimConfig(), max_episode_steps=cfg.max_steps)
        if cfg.finetune_from not in FINETUNE_FROM:
            raise ValueError(f"finetune_from must be one of {', '.join(FINETUNE_FROM)}, got {cfg.finetune_from!r}")
        self.state = json.loads(self.state_path.read_text()) if self.state_path.exists() else {}
        settings = json.loads(json.dumps(asdict(cfg)))  # as state.json holds them (tuples as lists)
        settings.pop("rounds")
        settings.pop("out")
        stored = self.state.get("settings")
        if stored is not None:  # a run from before a setting existed ran at its default
            defaults = json.loads(json.dumps(asdict(ImproveConfig())))
            stored = {**{k: defaults[k] for k in settings if k not in stored}, **stored}
        if self.state and stored != settings:
            raise ValueError(f"{self.work} holds a run with other settings: give another --work-dir, or the same "
                             f"settings to resume it")
        self.state.setdefault("settings", settings)
        self.state.setdefault("rounds", {})

    # -- bookkeeping -------------------------------------------------------------------
    def save(self) -> None:
        write_text_atomic(self.state_path, json.dumps(self.state, indent=2) + "\n")

    def _round(self, r: int) -> dict:
        return self.state["rounds"].setdefault(str(r), {})

    def _stage(self, r: int, name: str, fn):
        rd = self._round(r)
        if name not in rd:
            t0 = time.time()
            rd[name] = fn()
            rd.setdefault("wall_s", {})[name] = round(time.time() - t0, 1)
            self.save()
        return rd[name]

    # -- the loop ----------------------------------------------------------------------
    def run(self) -> list[dict]:
        refuse_sealed_episodes(split_episodes(self.cfg.split), "learning from deployment (askhelp improve)")
        nav, gate, takeover = _resolve(self.cfg)
        r0 = self._round(0)
        r0.setdefault("nav", nav)
        r0.setdefault("gate", gate)
        r0.setdefault("takeover", takeover)
        self.evaluate(0)
        self._write_results(self.rows())
        for r in range(1, self.cfg.rounds + 1):
            self._improve(r)
            self.evaluate(r)
            self._write_results(self.rows())  # a run stopped later still leaves its table so far
        return self.rows()

    def _improve(self, r: int) -> None:
        prev, rd = self._round(r - 1), self._round(r)
        folder = self.work / f"round-{r}"
        rd.setdefault("takeover", prev["takeover"])
        self._stage(r, "deploy", lambda: self.deploy(r, prev["nav"], gate_spec(prev), prev["takeover"], folder))
        used = [str(self.work / f"round-{k}" / "interventions") for k in range(1, r + 1)]
        tuned = str(folder / "nav.pt")
        base = prev["nav"] if self.cfg.finetune_from == "previous" else self._round(0)["nav"]
        self._stage(r, "finetune", lambda: self._finetune(base, used, tuned, r))
        if self.cfg.nav_selection_episodes:
            rd["nav"] = self._stage(r, "nav_select", lambda: self._select_nav(prev["nav"], tuned))["kept"]
        else:
            rd["nav"] = tuned
        rd["gate"] = str(folder / "gate.pt")
        self._stage(r, "refit", lambda: self._refit(prev["gate"], rd["nav"], rd["gate"], folder / "gate-ppo"))
        self.save()

    def deploy(self, r: int, nav: str, gate: str, takeover: str, folder: Path) -> dict:
        pool = split_episodes(self.cfg.split)
        order = [ep for ep, _ in select_episodes(pool, len(pool), self.cfg.seed)]
        n = self.cfg.episodes_per_round
        start = ((r - 1) * n) % len(order)
        chosen = (order[start:] + order[:start])[:n] if n <= len(order) else order
        target = folder / "interventions"
        if target.exists():  # a deployment killed halfway: collect it again, whole
            shutil.rmtree(target)
        spec = RunSpec(f"nav:{nav}", gate, self.sim, TakeoverConfig.parse(takeover))
        with progress_bar(total=len(chosen), desc=f"round {r}: deploy") as bar:
            records, summary = run_many(chosen, len(chosen), self.cfg.seed + r, spec, folder / "deploy",
                                        workers=self.cfg.workers, progress=episode_progress(bar),
                                        interventions=target)
        totals = describe(target)
        return {"episodes": summary["n_episodes"], "success": summary["success"],
                "interaction_rate": summary["interaction_rate"],
                "human_steps": sum(rec.human_steps for rec in records),
                "handovers": sum(rec.help_requests for rec in records),
                "operator_seconds": round(sum(rec.operator_seconds for rec in records), 1),
                "interventions": totals["interventions"], "helped_episodes": totals["episodes"],
                "stored_steps": totals["stored_steps"]}

    def _finetune(self, base: str, folders: list[str], out: str, r: int) -> dict:
        from policies.nav.finetune import FinetuneConfig, finetune

        ft = FinetuneConfig(**{**self.cfg.finetune, "sim": self.sim, "workers": self.cfg.workers})
        rec = finetune(base, folders, out, ft, self.work / "cache", command=self.command, extra={"round": r})
        return {"interventions": rec["interventions"], "wall_time_s": rec["wall_time_s"],
                "last_epoch": rec["history"][-1]}

    def _select_nav(self, incumbent: str, candidate: str) -> dict:
        """Which of the last round's nav policy and the new fine-tune this round keeps
        (``nav_selection_episodes``): each is run alone on the same deploy episodes, once
        (the figures are kept in the state by checkpoint), and the fine-tune is kept
        unless it succeeds less. Deploy, not val: val is only measured."""
        seen = {nav: self.alone_on_deploy(nav) for nav in (incumbent, candidate)}
        kept = candidate if seen[candidate]["success"] >= seen[incumbent]["success"] else incumbent
        if kept == incumbent:
            log.info("the fine-tune succeeds %.3f alone on deploy, the last round's nav policy %.3f: keeping that",
                     seen[candidate]["success"], seen[incumbent]["success"])
        return {"kept": kept, "candidate": {"nav": candidate, **seen[candidate]},
                "incumbent": {"nav": incumbent, **seen[incumbent]}}

    def alone_on_deploy(self, nav: str) -> dict:
        """``nav`` alone on the same deploy episodes whatever the round (seed ``seed +
        2000``; ``nav_selection_episodes`` of them, or ``calibration_episodes`` when the run
        selects no nav policy): run once per checkpoint and kept in the state, for the nav
        selection and the shipping rule."""
        c = self.cfg
        n = c.nav_selection_episodes or c.calibration_episodes
        seen = self.state.setdefault("nav_selection", {})
        if nav not in seen:
            name = f"{Path(nav).parent.name}-{Path(nav).stem}"
            with progress_bar(total=n, desc=f"alone on deploy: {name}") as bar:
                _, s = run_many(split_episodes(c.split), n, c.seed + 2000,
                                RunSpec(f"nav:{nav}", "never", self.sim, TakeoverConfig()),
                                self.work / "nav-select" / name, workers=c.workers, progress=episode_progress(bar))
            seen[nav] = {"success": s["success"], "spl": s["spl"]}
            self.save()
        return seen[nav]

    def _refit(self, gate: str, nav: str, out: str, work: Path) -> dict:
        from policies.gate.ppo import train_gate

        rec = train_gate(refit_config(self.cfg, gate, nav, out, work), resume=True, command=self.command)
        last = rec["history"][-1] if rec["history"] else {}
        return {"steps": rec["steps"], "wall_time_s": rec["wall_time_s"],
                "train_success": last.get("success"), "train_interaction_rate": last.get("interaction_rate")}

    def operating_points(self) -> list[str]:
        """The ways a round's gate may be run, as ``learned:`` spec suffixes. With the stop
        check, the greedy thresholds go on past 0.9 (``stop_check_thresholds``): round 3's
        gate of the first run, checked, at ask > 0.9 succeeded 0.94 on deploy's
        calibration episodes, against 0.82 unchecked, so the cheapest point still
        reaching the target lies beyond the old grid's end."""
        if not self.cfg.stop_check:
            return list(self.cfg.operating_points)
        extra = [f":greedy:ask={t:g}" for t in self.cfg.stop_check_thresholds]
        points = list(self.cfg.operating_points) + [p for p in extra if p not in self.cfg.operating_points]
        return [p + STOP_CHECK for p in points]

    def _calibrate(self, r: int) -> dict:
        """The gate's operating point, chosen on deploy (never on val): of the ways it may
        be run, the one that reaches ``target_success`` on calibration episodes for the least
        operator time (or, if none does, the most successful). A re-fitted gate's sampled
        decisions sit where its PPO reward put them, which need not be where help is scarce."""
        rd, c = self._round(r), self.cfg
        folder = self.work / f"round-{r}" / "calibrate"
        take = TakeoverConfig.parse(rd["takeover"])
        tried = []
        for k, point in enumerate(self.operating_points()):
            gate = f"learned:{rd['gate']}{point}"
            with progress_bar(total=c.calibration_episodes, desc=f"round {r}: calibrate {point or 'sampled'}") as bar:
                _, s = run_many(split_episodes(c.split), c.calibration_episodes, c.seed + 1000 + r,
                                RunSpec(f"nav:{rd['nav']}", gate, self.sim, take), folder / f"point-{k}",
                                workers=c.workers, progress=episode_progress(bar))
            tried.append({"point": point, "success": s["success"], "interaction_rate": s["interaction_rate"],
                          "operator_seconds_per_episode": s["operator_seconds_per_episode"]})
        good = [t for t in tried if t["success"] >= c.target_success]
        best = min(good, key=lambda t: t["operator_seconds_per_episode"]) if good else \
            max(tried, key=lambda t: (t["success"], -t["operator_seconds_per_episode"]))
        rd["operating_point"] = best["point"]
        return {"tried": tried, "chosen": best["point"], "reached_target": bool(good)}

    def evaluate(self, r: int) -> None:
        rd = self._round(r)
        folder = self.work / f"round-{r}" / "eval"
        nav = f"nav:{rd['nav']}"
        takeover = TakeoverConfig.parse(rd["takeover"])

        def run(name: str, split: str, gate: str, episodes: int, seed: int, take: TakeoverConfig) -> dict:
            with progress_bar(total=episodes, desc=f"round {r}: {name}") as bar:
                _, s = run_many(split_episodes(split), episodes, seed, RunSpec(nav, gate, self.sim, take),
                                folder / name, workers=self.cfg.workers, progress=episode_progress(bar))
            return {k: s[k] for k in ("success", "spl", "interaction_rate", "handovers_per_episode",
                                      "operator_seconds_per_episode", "n_episodes")}

        c = self.cfg
        self._stage(r, "val_autonomous", lambda: run("val-autonomous", c.eval_split, "never", c.eval_episodes,
                                                     c.eval_seed, TakeoverConfig()))
        self._stage(r, "calibrate", lambda: self._calibrate(r))
        self._stage(r, "val_gate", lambda: run("val-gate", c.eval_split, gate_spec(rd), c.eval_episodes,
                                               c.eval_seed, takeover))
        self._stage(r, "train_autonomous", lambda: run("train-autonomous", "train", "never", c.train_eval_episodes,
                                                       c.eval_seed, TakeoverConfig()))

    # -- results -----------------------------------------------------------------------
    def rows(self) -> list[dict]:
        return table_rows(self.state["rounds"], self.cfg.rounds, self.work, Path(self.cfg.out) / BUNDLE)

    def _write_results(self, rows: list[dict]) -> None:
        out = Path(self.cfg.out)
        _write_table(out, rows)
        for row in rows:  # each figure's interval, kept with the round it was computed for
            self.state["rounds"][str(row["round"])]["intervals"] = {k: row[k] for k in INTERVAL_FIELDS if k in row}
        bundle_episodes(self.state["rounds"], self.work, out / BUNDLE)
        for row in rows[1:]:  # before the record that names them, so a kill leaves no dangling round
            rd = self.state["rounds"][str(row["round"])]
            rd["files"] = _fingerprints(self.work / f"round-{row['round']}")
            bundle_round(self.work / f"round-{row['round']}", rd["files"], out / BUNDLE / f"round-{row['round']}")
        self.save()
        doc = {"command": self.command, "settings": self.state["settings"], "rows": rows,
               "rounds": self.state["rounds"]}
        write_text_atomic(out / "improve.json", json.dumps(portable(doc), indent=2) + "\n")
        if rows:
            _plot(out / "improve.png", rows)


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
            "operating_point": _point_label(rd.get("operating_point", "")),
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


EVAL_KEPT = ("val-autonomous", "val-gate", "train-autonomous")
"""The evaluation runs whose per-episode files the results keep (``OUT/rounds/round-K/eval/``):
a few tens of kB a round, and what every interval and paired difference of the table is
bootstrapped from, on any machine the results reach."""


def _eval_dirs(work: Path, bundle: Path | None, r: int) -> list[Path]:
    """Where round ``r``'s evaluation runs may be, in the order they are read: the work
    folder's, then the copies kept with the results."""
    return [work / f"round-{r}" / "eval"] + ([bundle / f"round-{r}" / "eval"] if bundle is not None else [])


def bundle_episodes(rounds: dict, work: Path, bundle: Path) -> None:
    """Copy each finished round's evaluation episodes (:data:`EVAL_KEPT`) from the work
    folder into the results' ``bundle``, each only when it is the run its round recorded,
    so that the table's intervals can be computed again where the work folder is not."""
    for key, rd in rounds.items():
        for name in EVAL_KEPT:
            stage = name.replace("-", "_")
            source = work / f"round-{key}" / "eval" / name
            if recorded_episodes([source], rd.get(stage, {})) is None:
                continue
            dest = bundle / f"round-{key}" / "eval" / name / "episodes.csv"
            text = _portable_csv(source / "episodes.csv")
            if dest.exists() and dest.read_text() == text:
                continue
            dest.parent.mkdir(parents=True, exist_ok=True)
            write_text_atomic(dest, text)


def _portable_csv(path: Path) -> str:
    """A per-episode file as the results keep it: the checkpoints its ``agent`` and
    ``gate`` specs name (``nav:/…/nav.pt``, ``learned:/…/gate.pt:greedy:ask=0.9``) written
    as :func:`portable` writes paths, not as this machine's folders."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(rows[0])
    for row in rows[1:]:
        writer.writerow([":".join(portable(part) for part in cell.split(":")) if ":/" in cell else cell
                         for cell in row])
    return out.getvalue()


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


def rewrite_results(out: Path) -> list[dict]:
    """Rewrite ``out/improve.{csv,json,png}`` from ``out/improve.json``'s recorded rounds,
    running nothing: the table as :meth:`Improve.rows` builds it now (with the intervals
    the recorded figures allow, and those of the per-episode files where the run's work
    folder or the results' copies of them are here; the work folder's are copied into the
    results first). The recorded command, settings and rounds stay as they are."""
    doc = json.loads((out / "improve.json").read_text())
    rounds = doc["rounds"]
    work = Path(doc["settings"]["work_dir"])
    bundle_episodes(rounds, work, out / BUNDLE)
    rows = table_rows(rounds, max(int(k) for k in rounds), work, out / BUNDLE)
    _write_table(out, rows)
    write_text_atomic(out / "improve.json", json.dumps(portable({**doc, "rows": rows}), indent=2) + "\n")
    if rows:
        _plot(out / "improve.png", rows)
    return rows


def _write_table(out: Path, rows: list[dict]) -> None:
    out.mkdir(parents=True, exist_ok=True)
    with atomic_write(out / "improve.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS)
        w.writeheader()
        for row in rows:
            w.writerow({k: (round(v, 4) if isinstance(v, float) else v) for k, v in row.items()})


BUNDLE = "rounds"
"""The folder below ``--out`` that holds each finished round's weights and cards, from
which ``--restore-from`` continues the run elsewhere (app.experiments.improve_restore)."""

ROUND_FILES = ("nav.pt", "nav.json", "gate.pt", "gate.json")
"""What a round writes that a later round reads: its fine-tune and its re-fitted gate."""


def _fingerprints(folder: Path) -> dict[str, str]:
    """SHA-1 of each of a finished round's files, recorded in its state, so that a copy
    of them (the bundle, a restore) can be told from a stale or foreign one."""
    return {name: fingerprint(folder / name) for name in ROUND_FILES if (folder / name).exists()}


def bundle_round(folder: Path, files: dict[str, str], dest: Path) -> None:
    """Copy a finished round's files (``files``: name -> SHA-1) from its work ``folder``
    into ``dest``, each only when the copy there is not already that file."""
    for name, sha in files.items():
        target = dest / name
        if fingerprint(target) == sha:
            continue
        dest.mkdir(parents=True, exist_ok=True)
        tmp = target.with_name(f".{name}.tmp")
        shutil.copyfile(folder / name, tmp)
        tmp.replace(target)


def deploy_figures(improve: "Improve", r: int) -> dict:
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
            "deploy_gate_episodes": c.calibration_episodes, "operating_point": _point_label(point["point"])}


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


def held_on_deploy(improve: "Improve", dest: Path, nav_name: str, gate_name: str, r: int) -> dict:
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
        spec = RunSpec(f"nav:{nav}", "never", improve.sim, TakeoverConfig())
        _, alone = run_many(split_episodes(c.split), c.nav_selection_episodes or c.calibration_episodes,
                            c.seed + 2000, spec, folder / "alone", workers=c.workers)
        spec = RunSpec(f"nav:{nav}", f"learned:{gate}{point}", improve.sim, TakeoverConfig.parse(CONSOLE_TAKEOVER))
        _, helped = run_many(split_episodes(c.split), c.calibration_episodes, c.seed + 1000 + r, spec,
                             folder / "gate", workers=c.workers)
        seen[key] = {"round": r, "deploy_autonomous_success": alone["success"],
                     "deploy_gate_success": helped["success"],
                     "deploy_gate_operator_s": helped["operator_seconds_per_episode"]}
        improve.save()
    return seen[key]


def ship(improve: "Improve", dest: Path, nav_name: str, gate_name: str) -> dict:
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


def _point_label(point: str) -> str:
    """An operating point as the table shows it: ``sampled`` for the gate's own draws."""
    bare = point.removesuffix(STOP_CHECK)
    return (bare or "sampled") + point[len(bare):]


def gate_spec(rd: dict) -> str:
    """A round's gate as it is run: its checkpoint at its calibrated operating point."""
    return f"learned:{rd['gate']}{rd.get('operating_point', '')}"


def refit_config(cfg: ImproveConfig, gate: str, nav: str, out: str, work: Path):
    """The PPO settings a round re-fits ``gate`` to ``nav`` with: those on the gate's card,
    from its weights, on ``cfg.split``, for ``cfg.refit_steps``, with the stop check if
    the loop runs one, ``gate_overrides`` and ``refit_lambda_h`` on top."""
    ppo = _gate_settings(gate)
    # Re-fitted where the robot works: what the gate must learn is where the new nav
    # policy still fails, and that is on deploy's buildings, not train's, where it was
    # good already (re-fitted on train, round 1's gate asked more on val, not less).
    priced = {} if cfg.refit_lambda_h is None else {"lambda_h": cfg.refit_lambda_h}
    return replace(ppo, split=cfg.split, nav_checkpoint=nav, init_from=gate, out=out, work_dir=str(work),
                   total_steps=cfg.refit_steps, workers=cfg.workers, stop_check=cfg.stop_check or ppo.stop_check,
                   **{**cfg.gate_overrides, **priced})


def _gate_settings(gate: str):
    """The PPO settings the gate was trained with (its card), to re-fit it the same way."""
    from app.sim.config import SimConfig
    from policies.gate.network import GateNetConfig
    from policies.gate.ppo_config import GatePPOConfig

    card = Path(gate).with_suffix(".json")
    given = json.loads(card.read_text()).get("training", {}).get("config", {}) if card.exists() else {}
    names = {f.name for f in fields(GatePPOConfig)}
    kw = {k: v for k, v in given.items() if k in names and k not in ("net", "sim")}
    if "net" in given:
        kw["net"] = GateNetConfig(**given["net"])
    if "sim" in given:
        kw["sim"] = SimConfig(**{k: tuple(v) if isinstance(v, list) else v for k, v in given["sim"].items()})
    return GatePPOConfig(**kw)


def portable(x):
    """Paths below the working directory written relative to it (the committed files
    name ``runs/improve/...``, not this machine's folders)."""
    if isinstance(x, dict):
        return {k: portable(v) for k, v in x.items()}
    if isinstance(x, list):
        return [portable(v) for v in x]
    if isinstance(x, str) and x.startswith("/"):
        return shown_path(Path(x))
    return x


def _plot(path: Path, rows: list[dict]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rounds = [r["round"] for r in rows]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4), dpi=110)
    a.plot(rounds, [r["val_autonomous_success"] for r in rows], "o-", color="tab:red", label="val, autonomous")
    a.plot(rounds, [r["train_autonomous_success"] for r in rows], "s--", color="tab:gray", label="train, autonomous")
    a.plot(rounds, [r["val_gate_success"] for r in rows], "^-", color="tab:blue", label="val, with the gate's help")
    a.set_xlabel("round")
    a.set_ylabel("success")
    a.set_ylim(0, 1.02)
    a.set_xticks(rounds)
    a.grid(alpha=0.3)
    a.legend(fontsize=8, loc="lower right")
    a.set_title("The nav policy learns from the help it got")
    b.plot(rounds, [r["val_gate_interaction_rate"] for r in rows], "o-", color="tab:blue", label="interaction rate")
    b.set_xlabel("round")
    b.set_ylabel("interaction rate (val)")
    b.set_xticks(rounds)
    b.grid(alpha=0.3)
    b2 = b.twinx()
    b2.plot(rounds, [r["val_gate_operator_s"] for r in rows], "s--", color="tab:purple", label="operator s / episode")
    b2.set_ylabel("operator seconds per episode (val)")
    b.set_ylim(0, max(0.05, max(r["val_gate_interaction_rate"] for r in rows) * 1.25))
    b2.set_ylim(0, max(1.0, max(r["val_gate_operator_s"] for r in rows) * 1.25))
    lines = b.get_lines() + b2.get_lines()
    b.legend(lines, [ln.get_label() for ln in lines], fontsize=8, loc="upper right")
    b.set_title("The re-fitted gate at its deploy-chosen point")
    fig.tight_layout()
    save_atomic(path, lambda f: fig.savefig(f, format="png"))
    plt.close(fig)


def tiny_improve_config(cfg: ImproveConfig) -> ImproveConfig:
    """Budgets for a smoke run and the tests: a few short episodes per stage."""
    return replace(cfg, episodes_per_round=min(cfg.episodes_per_round, 4), eval_episodes=3, train_eval_episodes=2,
                   nav_selection_episodes=min(cfg.nav_selection_episodes, 2),
                   calibration_episodes=2, operating_points=("", ":greedy:ask=0.5"),
                   refit_steps=400, workers=1, max_steps=60,
                   finetune={"train_episodes": 2, "epochs": 1, "max_rollout_steps": 40, "num_envs": 2,
                             "frames_per_batch": 256, "lr": 1e-3, "threads": 1},
                   gate_overrides={"num_envs": 4, "episodes_per_iteration": 4, "minibatch_size": 128,
                                   "update_epochs": 2})
