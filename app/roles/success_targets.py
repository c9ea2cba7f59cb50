"""What a success target means for a gate spec: which gates keep one, and the spec that keeps it.

A gate that calibrates its ask threshold online (``adaptive:TARGET``, policies.gate.adaptive)
keeps a success target; the console's ``--target``, a protocol condition's ``target:`` and
the coordinator's control all name a target, and this is where a spec gains it. It knows
the specs' grammar only, so the study protocols and the console may read it without the
policies.
"""

from __future__ import annotations


def keeps_target(gate: str) -> bool:
    """Whether a gate spec calibrates its threshold online (so a target means something to it)."""
    return gate.partition(":")[0] == "adaptive"


def with_target(gate: str | None, target: float) -> str:
    """The gate spec that keeps success ``target`` by calibrating its ask threshold online
    (``adaptive:TARGET``, policies.gate.adaptive): the default gate (None or ``default``)
    becomes ``adaptive:TARGET`` over the shipped pair's gate, and an adaptive gate keeps its
    options with the new target. Any other gate reads no threshold the console moves."""
    if not 0.0 < target < 1.0:
        raise ValueError(f"a success target must be between 0 and 1, got {target:g}")
    if gate in (None, "", "default"):
        return f"adaptive:{target:g}"
    name, _, arg = gate.partition(":")
    if name == "adaptive":
        options = arg.split(":")[1:] if arg else []
        return ":".join([f"adaptive:{target:g}", *options])
    raise ValueError(f"a success target needs the default gate or an adaptive one (adaptive:TARGET[:over=...]); "
                     f"{gate} keeps a fixed threshold")
