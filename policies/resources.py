"""Where the shipped checkpoints live: ``checkpoints/`` inside this package, in a
checkout and in an installed wheel alike, so they are found from any working directory."""

from __future__ import annotations

from pathlib import Path

CHECKPOINTS = Path(__file__).resolve().parent / "checkpoints"
NAV_CHECKPOINT = CHECKPOINTS / "nav.pt"
"""The navigation policy the paper's experiments freeze (Table I, Table II): trained by
imitation on train only (here, not beside its loader, so that settings naming it need
not import torch)."""
HANDOVER_GATE = "gate-ho-lh1.pt"
"""The handover-aware gate fitted to ``nav.pt``, chosen on train among the handover-aware
candidates (README, "Takeovers"); a file name in CHECKPOINTS, as gate specs name it."""
IMPROVED_NAV = "nav-deploy.pt"
"""The nav policy ``askhelp improve --ship`` made (fine-tuned on the help it got on the
deploy split; its card says which round); the console's default driver once shipped."""
IMPROVED_GATE = "gate-deploy.pt"
"""The gate re-fitted to IMPROVED_NAV's features in the same round: it reads that
policy's features, so the two ship and run as a pair. Its card's ``shipped`` block
holds the operating point it runs at."""


def parse_nav_arg(arg: str | None) -> tuple[str, bool]:
    """(checkpoint as given, or "" for the shipped ``nav.pt``; greedy?) of a
    ``nav[:CKPT][:sample]`` agent's argument: one parse for building the agent and for
    telling which weights a spec drives with."""
    parts = [p for p in (arg or "").split(":") if p]
    paths = [p for p in parts if p not in ("sample", "greedy")]
    return (paths[0] if paths else ""), "sample" not in parts


def shipped_or_given(given: str) -> Path:
    """A path as given, or a bare file name of a shipped checkpoint (``gate-ho.pt``), so a
    spec reads the same on every machine and in an installed package. Existence is asked
    of :mod:`app.executors.files`, so a cluster worker sent the driver's files finds them."""
    from app.executors import files

    path = Path(given)
    if not files.exists(path) and path.name == given and files.exists(CHECKPOINTS / given):
        return CHECKPOINTS / given
    return path


def shown_path(path: str | Path) -> str:
    """How a checkpoint is named in a card or a results file: relative to the working
    directory when below it, else by its bare name when it is a shipped one (an installed
    package's folder is this machine's, not the reader's), else as given."""
    p = Path(path)
    try:
        return str(p.resolve().relative_to(Path.cwd().resolve()))
    except (ValueError, OSError):
        pass
    try:
        return str(p.resolve().relative_to(CHECKPOINTS))
    except (ValueError, OSError):
        return str(path)
