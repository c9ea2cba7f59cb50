"""Reading and writing askhelp's self-describing checkpoints (shared by nav and gate)."""

from __future__ import annotations

import io
import json
import logging
from pathlib import Path

import torch

from app.executors import files
from app.tools.atomic import save_atomic, write_text_atomic

log = logging.getLogger(__name__)


class CheckpointError(ValueError):
    """A checkpoint path that cannot be used; the message says why."""


def read_tagged(path: Path, fmt: str, hint: str) -> dict:
    """The checkpoint dict at ``path`` if it carries the format tag ``fmt``. Read through
    :mod:`app.executors.files`, so a cluster worker finds the driver's file by its name."""
    if not files.exists(path):
        raise CheckpointError(f"{path}: no such checkpoint ({hint})")
    try:
        ck = torch.load(io.BytesIO(files.read_bytes(path)), map_location="cpu", weights_only=True)
    except Exception as exc:  # a truncated or foreign file
        raise CheckpointError(f"{path}: not a readable checkpoint ({exc.__class__.__name__}: {exc})") from None
    if not isinstance(ck, dict) or ck.get("format") != fmt:
        raise CheckpointError(f"{path}: not an {fmt} checkpoint")
    return ck


def write_tagged(path: Path, fmt: str, net: dict, state_dict: dict, record: dict, card_extra: dict) -> None:
    """Weights, architecture and training record, plus the JSON card beside them
    (existing card fields, such as evaluation results, are kept).

    Both files are replaced atomically: a run killed while saving leaves the previous
    checkpoint and card, each whole, rather than a truncated file under the shipped name."""
    ck = {"format": fmt, "net": net, "state_dict": state_dict, "record": record}
    save_atomic(path, lambda f: torch.save(ck, f))
    card = path.with_suffix(".json")
    data = json.loads(card.read_text()) if card.exists() else {}
    data.update({"checkpoint": path.name, "format": fmt, "network": net, **card_extra, "training": record})
    write_text_atomic(card, json.dumps(data, indent=2) + "\n")
    log.info("wrote %s and %s", path, card.name)


_REPO = Path(__file__).resolve().parents[1]


def jsonable(x):
    """Tuples to lists, recursively, so a config dataclass survives a JSON round trip;
    paths inside the repository are written relative to it, so a card reads the same
    on every machine."""
    if isinstance(x, str) and x.startswith(str(_REPO) + "/"):
        return x[len(str(_REPO)) + 1:]
    if isinstance(x, dict):
        return {k: jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    return x
