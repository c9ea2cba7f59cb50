"""Progress bars for the long commands (run, evaluate, table1, training), set up one way.

Bars go to stderr and switch themselves off when stderr is not a terminal
(``disable=None``), so the CSV, JSON and tables a command prints on stdout, and the
logs of a run under a test or a pipe, stay free of bar updates.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable
from typing import Any

from tqdm import tqdm


def progress_bar(iterable: Iterable | None = None, *, total: int | None = None, desc: str = "", unit: str = "ep",
                 **overrides: Any) -> tqdm:
    options: dict[str, Any] = {"file": sys.stderr, "dynamic_ncols": True, "disable": None, "mininterval": 0.5}
    options.update(overrides)
    return tqdm(iterable, total=total, desc=desc, unit=unit, **options)


def episode_progress(bar: tqdm) -> Callable[[Any], None]:
    """A ``run_many`` progress callback: one tick per finished episode, with the success
    rate so far (what one watches a long evaluation for)."""
    tally = {"done": 0, "success": 0}

    def progress(record: Any) -> None:
        tally["done"] += 1
        tally["success"] += bool(record.success)
        bar.update(1)
        bar.set_postfix(success=f"{tally['success'] / tally['done']:.3f}", refresh=False)

    return progress
