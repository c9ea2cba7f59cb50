"""Replaying a recorded episode: re-simulate its recorded actions, re-render its frames.

The recording keeps poses and actions, not images. A replay plays the recorded actions
again from the episode's start in a fresh simulator and checks that every position comes
out equal to the recorded one (the simulator is deterministic), so what a coordinator
watches is provably the episode that happened; frames are re-rendered from the recorded
poses with the border of who acted and the operator aids the episode was played with.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from app.console.drawing.frame import FrameSettings, decorate, render_view
from app.console.drawing.topdown import draw_map
from app.console.recording.store import SessionStore
from app.scenarios.bundled import pooled_episodes
from app.scenarios.loader import Episode
from app.sim.config import Action, SimConfig
from app.sim.env import PointNavEnv
from app.studies.aids import OperatorAids


class ReplayError(LookupError):
    """The episode asked for is not in the recording (or its scenario is gone)."""


@dataclass
class Replay:
    session_id: str
    episode_index: int
    attempt: int
    episode: Episode
    seed: int
    steps: list[dict]  # the recorded steps, in order
    replayed: list[tuple[float, float, float]]  # (x, y, heading) after each step, re-simulated
    aids: OperatorAids = field(default_factory=OperatorAids.none)
    """What the operator was shown (none for recordings from before the aids existed)."""

    @property
    def recorded(self) -> list[tuple[float, float, float]]:
        return [(s["x"], s["y"], s["heading"]) for s in self.steps]

    @property
    def matches(self) -> bool:
        """Every re-simulated position equals the recorded one, exactly."""
        return len(self.replayed) == len(self.steps) and all(
            (a[0], a[1]) == (b[0], b[1]) for a, b in zip(self.replayed, self.recorded))

    def positions(self) -> list[tuple[float, float]]:
        return [tuple(self.episode.start)] + [(s["x"], s["y"]) for s in self.steps]

    def pose(self, k: int) -> tuple[float, float, float]:
        """The pose before step k + 1 (k = 0: the start; k = len(steps): the end)."""
        if k == 0:
            return (*self.episode.start, math.radians(self.episode.start_heading_deg))
        s = self.steps[k - 1]
        return s["x"], s["y"], s["heading"]

    def summary(self) -> dict:
        return {"session_id": self.session_id, "episode_index": self.episode_index, "attempt": self.attempt,
                "episode_id": self.episode.episode_id, "steps": len(self.steps), "matches": self.matches,
                "human_steps": sum(s["actor"] == "human" for s in self.steps),
                "help_steps": [s["step"] for s in self.steps if s["help_requested"]],
                "trajectory": [{"step": s["step"], "x": s["x"], "y": s["y"], "heading": s["heading"],
                                "action": s["action"], "actor": s["actor"], "help_requested": bool(s["help_requested"])}
                               for s in self.steps]}


def load_replay(store: SessionStore, session_id: str, index: int, attempt: int | None = None,
                config: SimConfig | None = None) -> Replay:
    row = store.session(session_id)
    if row is None:
        raise ReplayError(f"no session {session_id!r} in {store.path}")
    plan = json.loads(row["plan_json"])
    if not 0 <= index < len(plan):
        raise ReplayError(f"session {session_id} has episodes 0..{len(plan) - 1}, not {index}")
    spec = plan[index]
    steps = store.steps(session_id, index, attempt)
    if attempt is None:
        attempt = steps[0]["attempt"] if steps else 1
    try:
        by_id = {e.episode_id: e for e in pooled_episodes(row["scenario"])}
    except ValueError as exc:
        raise ReplayError(f"session {session_id}: its scenario cannot be loaded: {exc}") from None
    episode = by_id.get(spec["episode_id"])
    if episode is None:
        raise ReplayError(f"episode {spec['episode_id']} is no longer in {row['scenario']}")
    cfg = config or SimConfig()
    env = PointNavEnv([episode], cfg)
    try:
        env.reset(seed=int(spec["seed"]), options={"episode": episode})
        replayed = []
        for s in steps:
            env.step(int(Action.parse(s["action"])))
            replayed.append((*env.sim.position, env.sim.heading))
    finally:
        env.close()
    aids = store.episode_aids(session_id, index, attempt) or OperatorAids.none()
    return Replay(session_id, index, attempt, episode, int(spec["seed"]), steps, replayed, aids)


class FrameRenderer:
    """Re-renders a replay's egocentric frames (one simulator, reused)."""

    def __init__(self, replay: Replay, settings: FrameSettings | None = None) -> None:
        self.replay = replay
        self.settings = settings or FrameSettings()
        self.env = PointNavEnv([replay.episode], SimConfig())
        self.env.reset(seed=replay.seed, options={"episode": replay.episode})

    def frame(self, k: int) -> np.ndarray:
        """The view before step k + 1, blue-bordered if the operator was asked for that step,
        with the goal's bearing as the sensor read it there if the operator was shown it."""
        if not 0 <= k <= len(self.replay.steps):
            raise ReplayError(f"frame {k} is outside 0..{len(self.replay.steps)}")
        pose = self.replay.pose(k)
        raw = render_view(self.env.sim, pose, self.settings)
        asked = k < len(self.replay.steps) and bool(self.replay.steps[k]["help_requested"])
        bearing = None
        if self.replay.aids.bearing:
            self.env.sim.set_pose(*pose)
            distance, angle = self.env.pointgoal()
            bearing = (float(distance), float(angle))
        return decorate(raw, "help" if asked else "autonomous", self.settings, bearing)

    def close(self) -> None:
        self.env.close()


def replay_map(replay: Replay, size_px: int = 480) -> np.ndarray:
    return draw_map(replay.episode, replay.positions(), [s["actor"] for s in replay.steps], size_px)


def write_replay(replay: Replay, out: Path, every: int = 1) -> list[Path]:
    """``askhelp replay --out DIR``: the map, the frames and the trajectory as files."""
    import cv2

    out.mkdir(parents=True, exist_ok=True)
    written = [out / "map.png"]
    cv2.imwrite(str(written[0]), replay_map(replay)[:, :, ::-1])
    renderer = FrameRenderer(replay)
    try:
        for k in range(0, len(replay.steps) + 1, max(1, every)):
            path = out / f"frame-{k:04d}.jpg"
            cv2.imwrite(str(path), renderer.frame(k)[:, :, ::-1], [cv2.IMWRITE_JPEG_QUALITY, 85])
            written.append(path)
    finally:
        renderer.close()
    (out / "replay.json").write_text(json.dumps(replay.summary(), indent=1) + "\n")
    written.append(out / "replay.json")
    return written
