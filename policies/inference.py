"""Forward passes whose every row is the same whatever batch it is computed in.

Why: headless evaluation steps many episodes in lockstep and runs the policies once per
step for all of them (:mod:`app.episode.lockstep`), while the console runs one robot at batch 1.
CPU kernels (oneDNN's convolutions, MKL's small-M matrix products) pick their algorithm
by the batch size, and a different algorithm sums in a different order: measured on this
project's networks, a row computed alone differs from the same row in a batch by up to
1e-6, while any batch of :data:`MIN_ROWS` rows or more gives every row bit for bit the
same result, whatever the other rows hold, where the row sits or how many there are
(``tests/policies/test_batch_invariance.py`` checks this on the machine it runs on).

So a forward pass over fewer rows pads the batch to :data:`MIN_ROWS` with zeros and
keeps only its own rows: an episode's actions, and so its record, do not depend on how
many episodes shared its batch, which worker ran it, or whether it ran in the console.
The padding costs a batch-1 caller about a millisecond a step.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch

MIN_ROWS = 4
"""The smallest batch whose rows are computed as in any larger one (measured; see above)."""


def pad_rows(t: torch.Tensor, dim: int = 0, rows: int = MIN_ROWS) -> torch.Tensor:
    """``t`` with zero rows appended along ``dim`` up to ``rows`` (unchanged if it has as many)."""
    short = rows - t.shape[dim]
    if short <= 0:
        return t
    shape = list(t.shape)
    shape[dim] = short
    return torch.cat([t, t.new_zeros(shape)], dim=dim)


def by_network(owners: Sequence[object], attr: str) -> list[list[int]]:
    """The positions of ``owners`` grouped by the network object each holds in ``attr``:
    the owners (agents or gates of many slots) that can forward as one batch."""
    groups: dict[int, list[int]] = {}
    for k, owner in enumerate(owners):
        groups.setdefault(id(getattr(owner, attr)), []).append(k)
    return list(groups.values())
