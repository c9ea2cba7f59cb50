"""What ``default`` means wherever a gate is named: the shipped policies and how long
their help lasts. The console, ``askhelp run --gate default``, the fleet simulation and
``askhelp improve`` all read it here, so none of them needs the console to know it.

A learned gate reads its nav policy's features, so the default is a *pair*: naming the
default gate also picks the nav policy it was fitted to (:func:`with_default_gate`).
"""

from __future__ import annotations

import json
from pathlib import Path

CONSOLE_TAKEOVER = "sustained:min=4"
"""How help lasts in the console with that gate: a takeover holds at least 4 steps, then
the gate (or the operator's hand-back key) ends it."""
STUCK_TAKEOVER = "sustained:min=4,after=8"
"""Without a trained gate: the stuck heuristic asks, and headless the helper hands back after 8 steps."""


def default_policies(checkpoints: Path | None = None) -> tuple[str, str, str]:
    """(agent, gate, takeover) the console uses unless told otherwise, and that
    ``askhelp run --gate default`` means: the best shipped nav policy with the gate fitted
    to it and the console's takeover settings, so headless runs measure what an operator
    gets. That is the pair ``askhelp improve`` made when it ships, else the paper's frozen
    nav policy with the handover-aware gate. Before those checkpoints exist: the nav
    policy with the stuck heuristic, or the expert with ``random:0.3``, so the console
    works before any training. ``checkpoints``: another folder to look in than the
    package's (then the specs name its files by path)."""
    from policies.resources import CHECKPOINTS, HANDOVER_GATE, IMPROVED_GATE, IMPROVED_NAV, NAV_CHECKPOINT

    root = checkpoints or CHECKPOINTS
    if (root / IMPROVED_NAV).exists() and (root / IMPROVED_GATE).exists():
        nav, gate = (IMPROVED_NAV, IMPROVED_GATE) if root == CHECKPOINTS else (root / IMPROVED_NAV, root / IMPROVED_GATE)
        return f"nav:{nav}", f"learned:{gate}{_operating_point(root / IMPROVED_GATE)}", CONSOLE_TAKEOVER
    if not NAV_CHECKPOINT.exists():
        return "expert", "random:0.3", "per-step"
    if (CHECKPOINTS / HANDOVER_GATE).exists():
        return "nav", f"learned:{HANDOVER_GATE}", CONSOLE_TAKEOVER
    return "nav", "stuck:10", STUCK_TAKEOVER


def with_default_gate(agent: str | None, takeover: str | None) -> tuple[str, str, str]:
    """(agent, gate, takeover) for ``--gate default``: its gate, the takeover given or the
    default's, and the nav policy the gate was fitted to when the agent is left out or
    named ``nav`` or ``default``. Another nav checkpoint is refused: the gate would read
    features it was never trained on and ask at random."""
    d_agent, d_gate, d_takeover = default_policies()
    if agent in (None, "", "nav", "default"):
        agent = d_agent
    elif d_gate.startswith("learned") and nav_checkpoint(agent) not in (None, nav_checkpoint(d_agent)):
        raise ValueError(f"--gate default ({d_gate}) reads the features of {d_agent}, not {agent}: drop --agent, "
                         f"or name the gate by its checkpoint (learned:FILE)")
    return agent, d_gate, takeover or d_takeover


def nav_for_gate(gate: str) -> str:
    """The nav agent a named gate drives with when no ``--agent`` is given: the nav policy
    a shipped pair's gate was fitted to (its card says which), else the frozen ``nav``,
    which every other shipped learned gate read in training. So naming a gate never pairs
    it with features it was not fitted to."""
    from app.roles.gates import build_gate
    from app.sim.config import SimConfig

    path = getattr(build_gate(gate, SimConfig()), "path", None)  # the spec parsed where gates are built
    nav = _shipped(Path(path)).get("nav") if path is not None else None
    return f"nav:{nav}" if nav else "nav"


def nav_checkpoint(agent: str) -> Path | None:
    """The checkpoint a ``nav[:CKPT][:sample]`` spec drives with, resolved; None for other agents."""
    from policies.resources import NAV_CHECKPOINT, parse_nav_arg, shipped_or_given

    name, _, arg = agent.partition(":")
    if name != "nav":
        return None
    given, _ = parse_nav_arg(arg)
    return (shipped_or_given(given) if given else NAV_CHECKPOINT).resolve()


def _shipped(gate: Path) -> dict:
    """The ``shipped`` block of a gate's card ({} when it has none, or no card)."""
    card = gate.with_suffix(".json")
    try:
        return dict(json.loads(card.read_text()).get("shipped", {})) if card.exists() else {}
    except (OSError, ValueError, AttributeError, TypeError) as exc:
        raise ValueError(f"{card}: not a readable gate card ({exc})") from None


def _operating_point(gate: Path) -> str:
    """The suffix of the ``learned:`` spec the shipped gate runs at (``:greedy:ask=0.7``;
    "" for its sampled decisions), as chosen on deploy and written on its card when it
    was shipped; a card without one runs the gate as trained."""
    return str(_shipped(gate).get("operating_point", ""))

