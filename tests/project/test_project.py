"""The project's own promises: README commands, CI script, benchmark smoke run."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest


def readme_test_command(repo_root) -> str:
    text = (repo_root / "README.md").read_text()
    m = re.search(r"<!-- test-command -->\s*```(?:bash|sh)?\n(.+?)\n```\s*<!-- /test-command -->", text, re.S)
    assert m, "README.md must hold the test command between <!-- test-command --> markers"
    return m.group(1).strip()


def test_ci_runs_the_readme_test_command(repo_root):
    cmd = readme_test_command(repo_root)
    assert "pytest" in cmd and "torch==2.13.0" in cmd
    ci = (repo_root / ".ci" / "run").read_text()
    assert "test-command" in ci, ".ci/run must read the command from README.md"
    out = subprocess.run(["bash", "-c", "source .ci/run --print-test-command"], cwd=repo_root, capture_output=True,
                         text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == cmd


def test_quickstart_has_two_commands(repo_root):
    text = (repo_root / "README.md").read_text()
    section = text.split("## Quickstart", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```(?:bash|sh)?\n(.+?)\n```", section, re.S)
    assert len(blocks) == 2 and all(len(b.strip().splitlines()) == 1 for b in blocks)


@pytest.mark.slow
def test_sim_benchmark_smoke(tmp_path, repo_root):
    out = tmp_path / "bench.json"
    res = subprocess.run([sys.executable, "benchmarks/sim_throughput.py", "--quick", "--out", str(out)],
                         cwd=repo_root, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    data = json.loads(out.read_text())
    assert data["step_plus_render_steps_per_s"]["val@64/expert"]["median"] > 0
