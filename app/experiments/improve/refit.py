"""The gate each round runs and re-fits: round 0's pair as the settings name it, a
round's gate as it is run, and the PPO settings its re-fit takes from the gate's card.

A round's gate is always a learned one, since the loop re-fits it by PPO; the re-fit
keeps the settings the gate was trained with, so that only what the round changes
(the nav policy, the split, the budget) differs from the gate's first training."""

from __future__ import annotations

import json
from dataclasses import fields, replace
from pathlib import Path
from typing import TYPE_CHECKING

from app.experiments.improve.config import ImproveConfig
from app.roles.gates import build_gate
from app.sim.config import SimConfig
from policies.resources import parse_nav_arg, shipped_or_given

if TYPE_CHECKING:
    from policies.gate.ppo_config import GatePPOConfig


def resolve_round0(cfg: ImproveConfig) -> tuple[str, str, str]:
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


def gate_spec(rd: dict) -> str:
    """A round's gate as it is run: its checkpoint at its calibrated operating point."""
    return f"learned:{rd['gate']}{rd.get('operating_point', '')}"


def refit_config(cfg: ImproveConfig, gate: str, nav: str, out: str, work: Path) -> GatePPOConfig:
    """The PPO settings a round re-fits ``gate`` to ``nav`` with: those on the gate's card,
    from its weights, on ``cfg.split``, for ``cfg.refit_steps``, with the stop check if
    the loop runs one, ``gate_overrides`` and ``refit_lambda_h`` on top."""
    ppo = card_ppo_settings(gate)
    # Re-fitted where the robot works: what the gate must learn is where the new nav
    # policy still fails, and that is on deploy's buildings, not train's, where it was
    # good already (re-fitted on train, round 1's gate asked more on val, not less).
    priced = {} if cfg.refit_lambda_h is None else {"lambda_h": cfg.refit_lambda_h}
    return replace(ppo, split=cfg.split, nav_checkpoint=nav, init_from=gate, out=out, work_dir=str(work),
                   total_steps=cfg.refit_steps, workers=cfg.workers, stop_check=cfg.stop_check or ppo.stop_check,
                   **{**cfg.gate_overrides, **priced})


def card_ppo_settings(gate: str) -> GatePPOConfig:
    """The PPO settings the gate was trained with (its card), to re-fit it the same way."""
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
