"""The policies' forward passes give every row the same result in any batch
(policies.inference): what lets headless runs step many episodes at once and still
record what each would alone. Bitwise, on the machine the suite runs on."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from policies.gate.checkpoint import load_gate
from policies.gate.risk_model import load_risk
from policies.inference import MIN_ROWS, pad_rows
from policies.nav.checkpoint import load_checkpoint
from policies.resources import CHECKPOINTS

WIDTHS = [1, 2, 3, MIN_ROWS, 5, 6, 7, 9, 16, 25, 31]


@pytest.fixture(scope="module", autouse=True)
def one_thread():
    before = torch.get_num_threads()
    torch.set_num_threads(1)  # as every headless worker and robot runs
    yield
    torch.set_num_threads(before)


def test_pad_rows_appends_zero_rows_only_when_short():
    t = torch.ones(2, 3)
    padded = pad_rows(t)
    assert padded.shape == (MIN_ROWS, 3) and torch.equal(padded[:2], t) and not padded[2:].any()
    assert pad_rows(torch.ones(6, 3)).shape == (6, 3)
    assert pad_rows(torch.ones(1, 2, 5), dim=1).shape == (1, MIN_ROWS, 5)


def test_nav_step_rows_are_the_same_in_every_batch():
    policy = load_checkpoint(CHECKPOINTS / "nav-deploy.pt")
    rng = np.random.default_rng(0)
    n = 40
    rgb = torch.from_numpy(rng.integers(0, 256, (n, 64, 64, 3), dtype=np.uint8))
    goal = torch.from_numpy(rng.normal(size=(n, 2)).astype(np.float32))
    prev = torch.from_numpy(rng.integers(0, 5, n))
    hidden = torch.from_numpy(rng.normal(size=(1, n, policy.cfg.hidden_dim)).astype(np.float32))

    def rows(idx: list[int]) -> torch.Tensor:
        with torch.inference_mode():
            out = policy.step(rgb[idx], goal[idx], prev[idx], hidden[:, idx])
        return torch.cat([out.logits, out.probs, out.value[:, None], out.visual, out.hidden[0]], dim=1)

    full = rows(list(range(n)))
    for w in WIDTHS:
        assert torch.equal(rows(list(range(w))), full[:w]), f"batch of {w}"
    shuffled = [int(i) for i in rng.permutation(n)[:7]]  # other company, other positions
    assert torch.equal(rows(shuffled), full[shuffled])


@pytest.mark.parametrize("name", ["gate-deploy.pt", "gate-ho-lh1.pt", "gate-cf.pt"])
def test_gate_probabilities_are_the_same_in_every_batch(name):
    net = load_risk(CHECKPOINTS / name) if name == "gate-cf.pt" else load_gate(CHECKPOINTS / name)
    dim = net.cfg.inputs.input_dim if name == "gate-cf.pt" else net.cfg.input_dim
    theta = torch.from_numpy(np.random.default_rng(1).normal(size=(64, dim)).astype(np.float32))
    with torch.inference_mode():
        full = net.probs(theta)
        for w in WIDTHS:
            assert torch.equal(net.probs(theta[:w]), full[:w]), f"batch of {w}"
