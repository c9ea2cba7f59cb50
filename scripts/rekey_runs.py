"""Give the committed runs of Tables I and II, and the fleet's played episodes, the key
every cached run is read by (:func:`app.experiments.cached_runs.run_key`), where the
files that decided them are byte-identical at HEAD; a one-off, idempotent.

Which runs it reads, and the spec each holds:

- ``results/runs/<name>/`` (Tables I and II on val), ``results/<split>/runs/<name>/``
  (Table II on another split) and ``results/takeovers/random-length-<split>/runs/<name>/``
  (the random takeovers' length, chosen on train): a ``spec.json`` of the form
  ``{agent, gate, episodes, seed, nav_sha1[, checkpoint_sha1][, takeover]}``, with the
  SHA-1 of the nav checkpoint and of a learned gate's checkpoint only;
- ``results/fleet-runs/<spec>.json``: ``{"spec": {split, agent, gate, takeover, episodes,
  seed, weights[, outline]}, "outlines": [...]}``, with the SHA-1 of the nav and gate
  checkpoints by name.

Neither names the pool, nor every file the policies read (the novelty gate's statistics),
so the key of :mod:`app.experiments.cached_runs` would play them all again. A run is
given that key only if:

1. its spec still holds at HEAD (each SHA-1 it names is the file's now);
2. every file the key digests (``app.runner.policy_files``) is, in git, the same blob at
   HEAD, in the working tree and at the last commit that touched the run: the run was
   committed with the files it is keyed by now;
3. the run itself is committed and unmodified in the working tree.

A run that fails any is left as it is (and is played again when its table asks for it).
The pool is the split its folder belongs to. A fleet file of an older outline format
(``app.experiments.fleet_sim.OUTLINE_FORMAT``) is left as it is: it is played again
whatever its key. Only the spec changes: a fleet file is rewritten only if its JSON reads
back to the same bytes.

    python scripts/rekey_runs.py            # what it would do
    python scripts/rekey_runs.py --write    # do it
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from app.experiments.cached_runs import run_key  # noqa: E402
from app.experiments.fleet_sim import OUTLINE_FORMAT  # noqa: E402
from app.roles.takeover import TakeoverConfig  # noqa: E402
from app.runner import RunSpec, policy_files  # noqa: E402
from app.sim.config import SimConfig  # noqa: E402
from app.tools.atomic import write_text_atomic  # noqa: E402


def git(*args: str) -> str:
    return subprocess.run(["git", *args], cwd=REPO, capture_output=True, text=True, check=True).stdout.strip()


def blob(rev: str, path: Path) -> str | None:
    res = subprocess.run(["git", "rev-parse", "--verify", "--quiet", f"{rev}:{path.relative_to(REPO)}"], cwd=REPO,
                         capture_output=True, text=True)
    return res.stdout.strip() or None


def committed_unchanged(path: Path) -> str | None:
    """The last commit that touched ``path`` (a run's folder or file), or None when it is
    not committed or differs from HEAD in the working tree."""
    rel = str(path.relative_to(REPO))
    if git("status", "--porcelain", "--", rel):
        return None
    return git("log", "-1", "--format=%H", "--", rel) or None


def files_of(agent: str, gate: str, takeover: str) -> dict[Path, bytes]:
    read = policy_files(RunSpec(agent, gate, SimConfig(), TakeoverConfig.parse(takeover)))
    return {Path(name).resolve(): data for name, data in read.items()}  # as opened, from the repository's root


def why_not(files: dict[Path, bytes], commit: str | None) -> str | None:
    """Why the files the key digests do not witness the run (None: they do)."""
    if commit is None:
        return "the run is not committed, or changed in the working tree"
    for path in files:
        now = git("hash-object", str(path))
        if not (blob("HEAD", path) == now == blob(commit, path)):
            return f"{path.name} is not the blob it was at {commit[:7]}"
    return None


def sha1s(files: dict[Path, bytes]) -> dict[str, str]:
    return {p.name: hashlib.sha1(data).hexdigest() for p, data in files.items()}


def table_runs(results: Path) -> list[tuple[Path, str]]:
    """Every table run's folder with its pool: the split its place in ``results`` names."""
    for table in ("table1", "table2"):  # the val runs of both live in results/runs/
        split = json.loads((results / f"{table}.json").read_text())["split"]
        assert split == "val", f"{table}.json is on {split}, its runs in results/runs/ are not val's"
    found = [(f, "val") for f in sorted((results / "runs").iterdir())]
    for runs in sorted(results.glob("*/runs")):
        if runs.parent.name not in ("takeovers", "table3-runs", "table4-runs"):
            found += [(f, runs.parent.name) for f in sorted(runs.iterdir())]
    for runs in sorted(results.glob("takeovers/random-length-*/runs")):
        found += [(f, runs.parent.name.removeprefix("random-length-")) for f in sorted(runs.iterdir())]
    return found


def rekey_table_run(folder: Path, pool: str, write: bool) -> str:
    spec = json.loads((folder / "spec.json").read_text())
    if "nav_sha1" not in spec:
        return "keyed already"
    takeover = spec.get("takeover", "per-step")
    files = files_of(spec["agent"], spec["gate"], takeover)
    digests = sha1s(files)
    if spec["agent"] != "nav" or digests.get("nav.pt") != spec["nav_sha1"]:
        return "left: its nav checkpoint is not the one at HEAD"
    if "checkpoint_sha1" in spec and spec["checkpoint_sha1"] not in digests.values():
        return "left: its gate checkpoint is not the one at HEAD"
    reason = why_not(files, committed_unchanged(folder))
    if reason:
        return f"left: {reason}"
    key = run_key(spec["agent"], spec["gate"], takeover, pool, spec["episodes"], spec["seed"])
    assert key["files_sha1"] == digests
    if write:
        write_text_atomic(folder / "spec.json", json.dumps(key, indent=1))
    return f"re-keyed ({pool}; {', '.join(sorted(digests))})"


def rekey_fleet_file(path: Path, write: bool) -> str:
    text = path.read_text()
    data = json.loads(text)
    spec = data["spec"]
    if "weights" not in spec:
        return "keyed already"
    if spec.get("outline") != OUTLINE_FORMAT:
        return "left: an older outline format, played again whatever its key"
    files = files_of(spec["agent"], spec["gate"], spec["takeover"])
    if sha1s(files) != spec["weights"]:
        return "left: its checkpoints are not the ones at HEAD"
    reason = why_not(files, committed_unchanged(path))
    if reason:
        return f"left: {reason}"
    if json.dumps(data) + "\n" != text:
        return "left: its JSON does not read back to the same bytes"
    key = {**run_key(spec["agent"], spec["gate"], spec["takeover"], spec["split"], spec["episodes"], spec["seed"]),
           "outline": OUTLINE_FORMAT}
    if write:
        write_text_atomic(path, json.dumps({"spec": key, "outlines": data["outlines"]}) + "\n")
    return "re-keyed"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", type=Path, default=REPO / "results")
    parser.add_argument("--write", action="store_true", help="rewrite the specs (without it: only say what it would do)")
    args = parser.parse_args()
    results = args.results.resolve()
    os.chdir(REPO)  # the gates' specs name their checkpoints from here
    said: dict[str, int] = {}
    for folder, pool in table_runs(results):
        what = rekey_table_run(folder, pool, args.write)
        said[what.split(" (")[0]] = said.get(what.split(" (")[0], 0) + 1
        print(f"{folder.relative_to(results)}: {what}")
    for path in sorted((results / "fleet-runs").glob("*.json")):
        what = rekey_fleet_file(path, args.write)
        said[what.split(" (")[0]] = said.get(what.split(" (")[0], 0) + 1
        print(f"{path.relative_to(results)}: {what}")
    print(("written: " if args.write else "would be, with --write: ") + json.dumps(said))


if __name__ == "__main__":
    main()
