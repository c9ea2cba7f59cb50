"""The rounds of ``askhelp improve``, in the order they run: deploy with help, fine-tune
the nav policy on every intervention so far, re-fit the gate, calibrate its operating point
on deploy, and measure the pair on val and train.

Every stage is one entry of ``WORK/state.json``, written when the stage completes, so a
killed run continues at the stage it was in: a half-written deployment is collected
again, the gate's PPO resumes from its last iteration. The state also holds the settings
the run started with, and a run given other settings refuses to resume it, since the
stages recorded there are not the ones it would run."""

from __future__ import annotations

import json
import logging
import shutil
import time
from dataclasses import asdict, replace
from pathlib import Path

from app.episode.interventions import describe
from app.experiments.cached_runs import cached_run
from app.experiments.improve.config import FINETUNE_FROM, ImproveConfig
from app.experiments.improve.refit import gate_spec, refit_config, resolve_round0
from app.experiments.improve.results import (
    BUNDLE,
    bundle_episodes,
    bundle_round,
    plot_rounds,
    portable,
    round_fingerprints,
    write_table,
)
from app.experiments.improve.table import INTERVAL_FIELDS, table_rows
from app.measures.metrics import cheapest_reaching
from app.roles.gates import STOP_CHECK
from app.roles.takeover import TakeoverConfig
from app.runner import RunSpec, run_many
from app.scenarios.bundled import split_episodes
from app.scenarios.sampling import select_episodes
from app.sim.config import SimConfig
from app.tools.atomic import write_text_atomic
from app.tools.progress import episode_progress, progress_bar
from app.tools.sealed import refuse_sealed, refuse_sealed_episodes

log = logging.getLogger(__name__)


class Improve:
    """One run of the loop over its work folder (``cfg.work_dir``), resumed from the state
    there if it holds one with the same settings; ``command`` is recorded on every card
    and result it writes, so each file says how to make it again."""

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
        """Write the state whole, atomically: a kill leaves the last complete one."""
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
        """Round 0's measurement, then every round to ``cfg.rounds``, each stage once;
        returns the table's rows."""
        refuse_sealed_episodes(split_episodes(self.cfg.split), "learning from deployment (askhelp improve)")
        nav, gate, takeover = resolve_round0(self.cfg)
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
        """Round ``r``'s deployment of the last round's pair with the scripted helper, on
        the next ``episodes_per_round`` of the split's episodes in one seeded order (each
        used once until the split is spent), its helped steps stored in
        ``folder/interventions``; returns what it cost and collected. Played afresh, not
        through :func:`~app.experiments.cached_runs.cached_run` as the round's other runs are:
        its product is the help collected while it plays, which a kept run does not hold."""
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
            s = cached_run(self.work / "nav-select" / name, f"nav:{nav}", "never", "per-step",
                           split_episodes(c.split), c.split, n, c.seed + 2000, c.workers, self.sim).summary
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
        tried = []
        for k, point in enumerate(self.operating_points()):
            gate = f"learned:{rd['gate']}{point}"
            s = cached_run(folder / f"point-{k}", f"nav:{rd['nav']}", gate, rd["takeover"], split_episodes(c.split),
                           c.split, c.calibration_episodes, c.seed + 1000 + r, c.workers, self.sim).summary
            tried.append({"point": point, "success": s["success"], "interaction_rate": s["interaction_rate"],
                          "operator_seconds_per_episode": s["operator_seconds_per_episode"]})
        figures = dict(enumerate(tried))
        best = tried[cheapest_reaching(figures, c.target_success, cost="operator_seconds_per_episode")]
        rd["operating_point"] = best["point"]
        return {"tried": tried, "chosen": best["point"],
                "reached_target": any(round(t["success"], 9) >= round(c.target_success, 9) for t in tried)}

    def evaluate(self, r: int) -> None:
        """Round ``r``'s measurements: its nav policy alone on val, its gate's operating point
        (calibrated on deploy), the pair on val at that point, the nav policy alone on train."""
        rd = self._round(r)
        folder = self.work / f"round-{r}" / "eval"
        nav = f"nav:{rd['nav']}"
        takeover = rd["takeover"]

        def run(name: str, split: str, gate: str, episodes: int, seed: int, take: str) -> dict:
            s = cached_run(folder / name, nav, gate, take, split_episodes(split), split, episodes, seed,
                           self.cfg.workers, self.sim).summary
            return {k: s[k] for k in ("success", "spl", "interaction_rate", "handovers_per_episode",
                                      "operator_seconds_per_episode", "n_episodes")}

        c = self.cfg
        self._stage(r, "val_autonomous", lambda: run("val-autonomous", c.eval_split, "never", c.eval_episodes,
                                                     c.eval_seed, "per-step"))
        self._stage(r, "calibrate", lambda: self._calibrate(r))
        self._stage(r, "val_gate", lambda: run("val-gate", c.eval_split, gate_spec(rd), c.eval_episodes,
                                               c.eval_seed, takeover))
        self._stage(r, "train_autonomous", lambda: run("train-autonomous", "train", "never", c.train_eval_episodes,
                                                       c.eval_seed, "per-step"))

    # -- results -----------------------------------------------------------------------
    def rows(self) -> list[dict]:
        """The table of the rounds finished so far (:func:`table_rows`)."""
        return table_rows(self.state["rounds"], self.cfg.rounds, self.work, Path(self.cfg.out) / BUNDLE)

    def _write_results(self, rows: list[dict]) -> None:
        out = Path(self.cfg.out)
        write_table(out, rows)
        for row in rows:  # each figure's interval, kept with the round it was computed for
            self.state["rounds"][str(row["round"])]["intervals"] = {k: row[k] for k in INTERVAL_FIELDS if k in row}
        bundle_episodes(self.state["rounds"], self.work, out / BUNDLE)
        for row in rows[1:]:  # before the record that names them, so a kill leaves no dangling round
            rd = self.state["rounds"][str(row["round"])]
            rd["files"] = round_fingerprints(self.work / f"round-{row['round']}")
            bundle_round(self.work / f"round-{row['round']}", rd["files"], out / BUNDLE / f"round-{row['round']}")
        self.save()
        doc = {"command": self.command, "settings": self.state["settings"], "rows": rows,
               "rounds": self.state["rounds"]}
        write_text_atomic(out / "improve.json", json.dumps(portable(doc), indent=2) + "\n")
        if rows:
            plot_rounds(out / "improve.png", rows)
