"""Interventions as data: the help a robot got, on disk, for it to learn from.

An *intervention* is one helped step: the frame the nav policy saw, its goal reading,
the helper's action (the label), the action the agent proposed, the gate's decision
and where the step came from (a headless run or a console session, the episode, the
step). A recurrent policy decides from its memory as well as the frame, so each
intervention is stored with the steps of its episode before it (``helped`` false
there): learning replays the episode to rebuild the memory and takes its loss on the
helped steps only (HG-DAgger). Steps after an episode's last helped step teach
nothing and are not stored.

On disk, a folder (the format is ``askhelp-interventions/1``)::

    manifest.json        format, shards, totals, and each shard's episodes
    shard-00000.npz      a compressed shard: whole episodes, their steps concatenated
    ...

A shard's arrays, one row per stored step: ``rgb`` (N, H, W, 3) uint8, ``pointgoal``
(N, 2) float32, ``prev_action`` (N,) int8 (4 at an episode's first step), ``proposed``
(N,) int8 (the agent's action), ``helper_action`` (N,) int8 (-1 where the agent
acted), ``asked`` (N,) bool (the gate's decision) and ``helped`` (N,) bool; and
``episode_start`` (E + 1,) int64, where episode e's rows begin and end. The manifest
lists each episode's provenance (``source``: ``run`` or ``session``, ``origin``: the
run folder or session id, ``episode_id``, ``seed``, ``episode_index``, ``success``,
``steps``, ``helped``). Shards are written whole, one at a time and atomically, and the
manifest last, so a folder always reads as its last complete shard left it; numpy
loads a shard's arrays only when they are read, one shard at a time.
"""

from __future__ import annotations

import io
import json
import zipfile
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from app.tools.atomic import save_atomic, write_text_atomic

FORMAT = "askhelp-interventions/1"
MANIFEST = "manifest.json"
START_ACTION = 4
"""The previous action fed at an episode's first step (the nav policy's start token)."""
NO_HELP = -1
SHARD_EPISODES = 32
"""Episodes per shard: about 10 MB compressed at 64 x 64, small enough to load at once."""


class InterventionError(ValueError):
    """A folder that is not an interventions folder, or one that is damaged."""


@dataclass
class HelpedEpisode:
    """One episode's stored steps, up to and including its last helped step."""

    source: str
    origin: str
    episode_id: str
    seed: int
    rgb: np.ndarray
    pointgoal: np.ndarray
    prev_action: np.ndarray
    proposed: np.ndarray
    helper_action: np.ndarray
    asked: np.ndarray
    episode_index: int = 0
    success: bool = False
    total_steps: int = 0
    """Steps the episode ran in all (the stored ones end at its last helped step)."""

    @property
    def helped(self) -> np.ndarray:
        return self.helper_action != NO_HELP

    def __len__(self) -> int:
        return len(self.proposed)

    def provenance(self) -> dict:
        return {"source": self.source, "origin": self.origin, "episode_id": self.episode_id, "seed": self.seed,
                "episode_index": self.episode_index, "success": self.success, "steps": self.total_steps,
                "stored_steps": len(self), "helped": int(self.helped.sum())}


@dataclass
class StepLog:
    """Collects one episode's steps as the loop runs them (the runner and the replay of
    a console recording fill it the same way)."""

    rgb: list[np.ndarray] = field(default_factory=list)
    pointgoal: list[np.ndarray] = field(default_factory=list)
    prev_action: list[int] = field(default_factory=list)
    proposed: list[int] = field(default_factory=list)
    helper_action: list[int] = field(default_factory=list)
    asked: list[bool] = field(default_factory=list)

    def add(self, observation: dict, prev_action: int, proposed: int, asked: bool, helper_action: int | None) -> None:
        self.rgb.append(np.asarray(observation["rgb"], dtype=np.uint8))
        self.pointgoal.append(np.asarray(observation["pointgoal_with_gps_compass"], dtype=np.float32))
        self.prev_action.append(int(prev_action))
        self.proposed.append(int(proposed))
        self.asked.append(bool(asked))
        self.helper_action.append(NO_HELP if helper_action is None else int(helper_action))

    def episode(self, *, source: str, origin: str, episode_id: str, seed: int, episode_index: int = 0,
                success: bool = False) -> HelpedEpisode | None:
        """The episode up to its last helped step; None when no step was helped."""
        helped = [i for i, a in enumerate(self.helper_action) if a != NO_HELP]
        if not helped:
            return None
        n = helped[-1] + 1
        return HelpedEpisode(source, origin, episode_id, int(seed), np.stack(self.rgb[:n]),
                             np.stack(self.pointgoal[:n]), np.array(self.prev_action[:n], np.int8),
                             np.array(self.proposed[:n], np.int8), np.array(self.helper_action[:n], np.int8),
                             np.array(self.asked[:n], bool), episode_index, bool(success), len(self.proposed))


# -- writing ---------------------------------------------------------------------------------

class InterventionWriter:
    """Appends helped episodes to a folder, a shard at a time. Reopening a folder keeps
    its shards and adds new ones after them (a resumed collection)."""

    def __init__(self, folder: Path, shard_episodes: int = SHARD_EPISODES, **meta) -> None:
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self.shard_episodes = shard_episodes
        path = self.folder / MANIFEST
        self.manifest = _read_manifest(self.folder) if path.exists() else {"format": FORMAT, "shards": [], **meta}
        self._pending: list[HelpedEpisode] = []

    def add(self, episode: HelpedEpisode | None) -> None:
        if episode is None:
            return
        self._pending.append(episode)
        if len(self._pending) >= self.shard_episodes:
            self.flush()

    def flush(self) -> None:
        if not self._pending:
            return
        eps, self._pending = self._pending, []
        name = f"shard-{len(self.manifest['shards']):05d}.npz"
        starts = np.cumsum([0] + [len(e) for e in eps]).astype(np.int64)
        arrays = {"episode_start": starts}
        for key in ("rgb", "pointgoal", "prev_action", "proposed", "helper_action", "asked"):
            arrays[key] = np.concatenate([getattr(e, key) for e in eps])

        def write(f) -> None:
            buf = io.BytesIO()
            np.savez_compressed(buf, **arrays)
            f.write(buf.getvalue())

        save_atomic(self.folder / name, write)
        self.manifest["shards"].append({"file": name, "steps": int(starts[-1]),
                                        "episodes": [e.provenance() for e in eps]})
        eps_all = [e for s in self.manifest["shards"] for e in s["episodes"]]
        self.manifest["totals"] = {"episodes": len(eps_all), "stored_steps": sum(e["stored_steps"] for e in eps_all),
                                   "interventions": sum(e["helped"] for e in eps_all)}
        write_text_atomic(self.folder / MANIFEST, json.dumps(self.manifest, indent=1) + "\n")

    def close(self) -> dict:
        """Writes what is pending; returns the manifest. A folder with no help written
        still gets its manifest (zero interventions is a result too)."""
        self.flush()
        if not (self.folder / MANIFEST).exists():
            self.manifest["totals"] = {"episodes": 0, "stored_steps": 0, "interventions": 0}
            write_text_atomic(self.folder / MANIFEST, json.dumps(self.manifest, indent=1) + "\n")
        return self.manifest

    def __enter__(self) -> InterventionWriter:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


# -- reading ---------------------------------------------------------------------------------

def _read_manifest(folder: Path) -> dict:
    path = Path(folder) / MANIFEST
    try:
        manifest = json.loads(path.read_text())
    except FileNotFoundError:
        raise InterventionError(f"{folder}: no {MANIFEST}: not an interventions folder") from None
    except (OSError, ValueError) as exc:
        raise InterventionError(f"{path}: unreadable ({exc})") from None
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT:
        raise InterventionError(f"{path}: format {manifest.get('format') if isinstance(manifest, dict) else '?'!r}, "
                                f"expected {FORMAT!r}")
    return manifest


@dataclass(frozen=True)
class InterventionSet:
    """One or more interventions folders, read lazily: :meth:`episodes` loads one shard
    at a time."""

    folders: tuple[Path, ...]

    @classmethod
    def open(cls, folders: Sequence[str | Path]) -> InterventionSet:
        paths = tuple(Path(f) for f in folders)
        for p in paths:
            _read_manifest(p)  # fail now, not halfway through training
        return cls(paths)

    def manifests(self) -> list[dict]:
        return [_read_manifest(f) for f in self.folders]

    def totals(self) -> dict:
        out = {"episodes": 0, "stored_steps": 0, "interventions": 0}
        for m in self.manifests():
            for k in out:
                out[k] += m.get("totals", {}).get(k, 0)
        return out

    def episodes(self) -> Iterator[HelpedEpisode]:
        for folder, manifest in zip(self.folders, self.manifests()):
            for shard in manifest["shards"]:
                path = folder / shard["file"]
                try:
                    with np.load(path) as z:
                        arrays = {k: z[k] for k in z.files}
                except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile) as exc:
                    raise InterventionError(f"{path}: damaged shard ({exc})") from None
                starts = arrays["episode_start"]
                if len(starts) != len(shard["episodes"]) + 1 or int(starts[-1]) != len(arrays["proposed"]):
                    raise InterventionError(f"{path}: its rows do not match the manifest")
                for k, prov in enumerate(shard["episodes"]):
                    a, b = int(starts[k]), int(starts[k + 1])
                    yield HelpedEpisode(prov["source"], prov["origin"], prov["episode_id"], prov["seed"],
                                        arrays["rgb"][a:b], arrays["pointgoal"][a:b], arrays["prev_action"][a:b],
                                        arrays["proposed"][a:b], arrays["helper_action"][a:b], arrays["asked"][a:b],
                                        prov.get("episode_index", 0), prov.get("success", False),
                                        prov.get("steps", b - a))


def describe(folder: Path) -> dict:
    """What ``askhelp interventions show`` prints: the totals and where they came from."""
    m = _read_manifest(folder)
    eps = [e for s in m["shards"] for e in s["episodes"]]
    sources = sorted({(e["source"], e["origin"]) for e in eps})
    return {"format": m["format"], **m.get("totals", {}), "shards": len(m["shards"]),
            "sources": [{"source": s, "origin": o} for s, o in sources],
            **{k: v for k, v in m.items() if k not in ("format", "shards", "totals")}}


__all__ = ["FORMAT", "HelpedEpisode", "InterventionError", "InterventionSet", "InterventionWriter", "StepLog",
           "describe"]
