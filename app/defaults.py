"""What ``default`` means wherever a gate is named: the shipped policies and how long
their help lasts. The console, ``askhelp run --gate default``, the fleet simulation and
``askhelp improve`` all read it here, so none of them needs the console to know it.
"""

from __future__ import annotations

CONSOLE_TAKEOVER = "sustained:min=4"
"""How help lasts in the console with that gate: a takeover holds at least 4 steps, then
the gate (or the operator's hand-back key) ends it."""
STUCK_TAKEOVER = "sustained:min=4,after=8"
"""Without a trained gate: the stuck heuristic asks, and headless the helper hands back after 8 steps."""


def default_policies() -> tuple[str, str, str]:
    """(agent, gate, takeover) the console uses unless told otherwise, and that
    ``askhelp run --gate default`` means: the shipped nav policy with the handover-aware
    gate and the console's takeover settings, so headless runs measure what an operator
    gets. Before those checkpoints exist: the nav policy with the stuck heuristic, or
    the expert with ``random:0.3``, so the console works before any training."""
    from policies.resources import CHECKPOINTS, HANDOVER_GATE, NAV_CHECKPOINT

    if not NAV_CHECKPOINT.exists():
        return "expert", "random:0.3", "per-step"
    if (CHECKPOINTS / HANDOVER_GATE).exists():
        return "nav", f"learned:{HANDOVER_GATE}", CONSOLE_TAKEOVER
    return "nav", "stuck:10", STUCK_TAKEOVER
