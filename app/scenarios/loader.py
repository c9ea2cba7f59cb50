"""Reading scenario files into :class:`Scenario` objects, with errors a person can act on.

Every failure is a :class:`ScenarioError` whose message names the file, the field
(or episode) and the reason, so the CLI can print it and exit non-zero instead of
showing a traceback.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path

from pydantic import ValidationError

from app.scenarios.schema import EpisodeSpec, ScenarioFile, SceneSpec
from app.tools.yaml_files import parse_yaml, read_text


class ScenarioError(ValueError):
    """A scenario file (or a folder of them) cannot be used; the message says why."""


@dataclass(frozen=True)
class Episode:
    """One point-goal episode, self-contained: it carries its scene.

    Self-containment is what makes ``app.episode.lockstep.run_episode(episode, seed, ...)`` a pure
    function that can be shipped to another process or machine.
    """

    episode_id: str
    scenario: str
    split: str
    scene: SceneSpec = field(repr=False)
    scene_key: str
    start: tuple[float, float]
    start_heading_deg: float
    goal: tuple[float, float]


@dataclass(frozen=True)
class Scenario:
    name: str
    split: str
    scene: SceneSpec
    episodes: tuple[Episode, ...]
    path: Path | None = None


def format_location(loc: tuple) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out or "(top level)"


def _pydantic_message(path: Path | str, err: ValidationError) -> str:
    lines = [f"{path}: invalid scenario ({err.error_count()} problem(s))"]
    for e in err.errors():
        # Drop the discriminator tag pydantic inserts for tagged unions ("box", "cylinder").
        loc = tuple(p for p in e["loc"] if p not in ("box", "cylinder", "function-after[_inside_floor(), ScenarioFile]"))
        msg = e["msg"].removeprefix("Value error, ")
        lines.append(f"  - {format_location(loc)}: {msg}")
    return "\n".join(lines)


def scene_key(scene: SceneSpec) -> str:
    """A content hash of the scene, used to reuse a built scene across episodes."""
    return hashlib.sha1(json.dumps(scene.model_dump(mode="json"), sort_keys=True).encode()).hexdigest()[:16]


def scenario_from_model(model: ScenarioFile, path: Path | None = None) -> Scenario:
    key = scene_key(model.scene)
    episodes = tuple(
        Episode(
            episode_id=ep.id or f"{model.name}/{i:03d}",
            scenario=model.name,
            split=model.split,
            scene=model.scene,
            scene_key=key,
            start=tuple(ep.start),
            start_heading_deg=ep.start_heading_deg,
            goal=tuple(ep.goal),
        )
        for i, ep in enumerate(model.episodes)
    )
    ids = [e.episode_id for e in episodes]
    dupes = sorted({i for i in ids if ids.count(i) > 1})
    if dupes:
        raise ScenarioError(f"{path or model.name}: episode ids are not unique: {', '.join(dupes)}")
    return Scenario(model.name, model.split, model.scene, episodes, path)


def parse_scenario(text: str, source: str | Path = "<string>") -> Scenario:
    """Parse YAML text; ``source`` is only used in error messages."""
    data = parse_yaml(text, source, ScenarioError)
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}: expected a mapping with keys format, name, split, scene, episodes")
    if "format" in data and data["format"] != "askhelp-scenario/1":
        raise ScenarioError(f"{source}: format: expected 'askhelp-scenario/1', got {data['format']!r}")
    try:
        model = ScenarioFile.model_validate(data)
    except ValidationError as err:
        raise ScenarioError(_pydantic_message(source, err)) from None
    return scenario_from_model(model, Path(source) if not isinstance(source, Path) else source)


def load_scenario(path: str | Path) -> Scenario:
    path = Path(path)
    return parse_scenario(read_text(path, ScenarioError), path)


def scenario_files(path: str | Path) -> list[Path]:
    """The scenario files at ``path``: the file itself, or every *.yaml below a folder."""
    path = Path(path)
    if path.is_file():
        return [path]
    if path.is_dir():
        files = sorted(p for p in path.rglob("*.y*ml") if p.suffix in (".yaml", ".yml"))
        if not files:
            raise ScenarioError(f"{path}: folder holds no .yaml scenario files")
        return files
    raise ScenarioError(f"{path}: no such file or folder")


def load_scenarios(path: str | Path) -> list[Scenario]:
    scenarios = [load_scenario(p) for p in scenario_files(path)]
    names = [s.name for s in scenarios]
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        raise ScenarioError(f"{path}: scenario names are not unique: {', '.join(dupes)}")
    return scenarios


__all__ = [
    "Episode",
    "EpisodeSpec",
    "Scenario",
    "ScenarioError",
    "load_scenario",
    "load_scenarios",
    "parse_scenario",
    "scenario_files",
]
