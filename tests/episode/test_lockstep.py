"""Headless episodes in lockstep (app.episode.lockstep): many per worker, one forward pass per
step, and the records the same whatever the batch, the worker count or the company."""

from __future__ import annotations

import subprocess
import sys
from dataclasses import replace

import pytest

from app.roles.takeover import TakeoverConfig
from app.runner import RunSpec, run_many
from app.scenarios.bundled import pooled_episodes, split_path
from app.sim.config import SimConfig
from policies.defaults import with_default_gate

SHORT = replace(SimConfig(), max_episode_steps=45)


def _default_spec() -> RunSpec:
    agent, gate, takeover = with_default_gate(None, None)
    return RunSpec(agent, gate, SHORT, TakeoverConfig.parse(takeover))


SPECS = {
    "default": _default_spec,
    "handover-aware": lambda: RunSpec("nav", "learned:gate-ho-lh1.pt:greedy:ask=0.3", SHORT,
                                      TakeoverConfig.parse("sustained:min=4")),
    "sampled per step": lambda: RunSpec("nav", "learned", SHORT),
    "counterfactual": lambda: RunSpec("nav:nav-deploy.pt", "counterfactual:ask=0.0125", SHORT,
                                      TakeoverConfig.parse("sustained:min=4")),
    "never, sampled nav": lambda: RunSpec("nav:sample", "never", SHORT),
}


@pytest.mark.parametrize("name", [n if n == "default" else pytest.param(n, marks=pytest.mark.slow) for n in SPECS])
def test_the_batch_size_does_not_change_a_record(name, tmp_path):
    """Batch 1 (each episode alone), 3 (the forward padded, slots refilled as episodes end)
    and 16 (all at once): the same episodes.csv, byte for byte."""
    spec = SPECS[name]()
    pool = pooled_episodes(split_path("val"))
    texts = []
    for batch in (1, 3, 16):
        run_many(pool, 5, 4, spec, tmp_path / str(batch), batch=batch)
        texts.append((tmp_path / str(batch) / "episodes.csv").read_bytes())
    assert texts[0] == texts[1] == texts[2]
    assert texts[0].count(b"\n") == 6


@pytest.mark.slow
def test_workers_and_batch_on_the_command_line_give_the_same_csv(tmp_path):
    """``askhelp run`` with --workers 1 and 2, and another --batch-size: byte-identical files."""
    base = [sys.executable, "-m", "app.cli", "run", "--split", "val", "--gate", "default", "--episodes", "5",
            "--seed", "2", "--max-steps", "40"]
    outs = []
    for k, extra in enumerate((["--workers", "1"], ["--workers", "2"], ["--workers", "2", "--batch-size", "2"])):
        out = tmp_path / f"run{k}"
        done = subprocess.run([*base, *extra, "--out", str(out)], capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr[-2000:]
        outs.append(((out / "episodes.csv").read_bytes(), (out / "summary.json").read_bytes()))
    assert outs[0] == outs[1] == outs[2]


def test_a_batch_size_below_one_is_refused_with_a_clear_message(tmp_path):
    done = subprocess.run([sys.executable, "-m", "app.cli", "run", "--split", "val", "--episodes", "1",
                           "--batch-size", "0"], capture_output=True, text=True, timeout=120)
    assert done.returncode != 0 and "--batch-size" in done.stderr and "Traceback" not in done.stderr
