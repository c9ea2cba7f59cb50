"""Study protocols, ``askhelp-study/1``: which episodes, under which conditions, in which order.

A protocol names one scenario file (or folder), the episodes every participant does,
the conditions (the gate, and optionally the agent, that decide when the robot asks),
how many blocks, how condition order is counterbalanced across participants, and
(optionally) the questionnaires participants answer after each condition, block or the
session (:mod:`app.studies.questionnaires`; a file without them is as valid as before). It is
validated like a scenario file: every problem is reported with the file, the field and
the reason, before any participant sits down.

The session plan of one participant is the list of :class:`PlanItem`: for each block,
for each condition in that participant's order, every episode of the protocol, each
with the operator aids (:mod:`app.studies.aids`) its condition gives.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from app.fleets.dealing import MAX_ROBOTS
from app.fleets.operator_names import BadOperatorName, check_operators
from app.roles.success_targets import with_target
from app.scenarios.loader import Episode, ScenarioError, format_location
from app.studies.aids import OperatorAids
from app.studies.questionnaires import Questionnaire, QuestionnaireSpec, Schedule
from app.tools.yaml_files import parse_yaml, read_text

FORMAT_ID = "askhelp-study/1"


class StudyError(ValueError):
    """A protocol cannot be used; the message names the file, the field and the reason."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Condition(_Strict):
    name: str = Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.-]+$")
    gate: str = Field(min_length=1, description="a gate spec as for `askhelp run --gate`")
    agent: str = Field("nav", min_length=1, description="an agent spec as for `askhelp run --agent`")
    takeover: str = Field("per-step", min_length=1,
                          description="per-step, or sustained[:min=N]: how long help lasts once asked")
    operator_aids: OperatorAids | None = Field(None, description="aids for this condition; the aids it does not "
                                                                 "name are the protocol's")
    target: float | None = Field(None, gt=0, lt=1, description="a success target: the condition's gate (default or "
                                                               "adaptive:...) calibrates its ask threshold online to "
                                                               "keep it (adaptive:TARGET)")

    @model_validator(mode="after")
    def _target_needs_a_threshold(self) -> Condition:
        self.played_gate()  # a gate that keeps no threshold refuses a target here, at load time
        return self

    def played_gate(self) -> str:
        """The gate its episodes are played with: with a target, the adaptive one keeping it."""
        return with_target(self.gate, self.target) if self.target is not None else self.gate


class ProtocolFile(_Strict):
    format: Literal["askhelp-study/1"]
    name: str = Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.-]+$")
    scenario: str = Field(description="scenario file or folder, relative to the protocol file")
    episodes: int | list[str] = Field(description="how many episodes (drawn with `seed`), or their ids")
    seed: int = 0
    conditions: list[Condition] = Field(min_length=1)
    blocks: int = Field(1, ge=1, le=20)
    order: Literal["latin-square", "fixed"] = "latin-square"
    participants: list[str] = Field(default_factory=list,
                                    description="participant ids; their position sets the condition order")
    operator_aids: OperatorAids = Field(default_factory=OperatorAids,
                                        description="the aids every condition gives unless it says otherwise")
    robots: int = Field(1, ge=1, le=MAX_ROBOTS, description="robots the participant looks after at once, each playing "
                                                    "its share of the participant's plan (dealt out round-robin)")
    queue: Literal["oldest", "uncertain", "cur"] = Field(
        "oldest", description="with several robots, which asking robot the operator's Tab takes first: the one "
                              "waiting longest, the one whose gate was least certain (c_t), or Fleet-DAgger's "
                              "C.U.R. (collided or stuck first, then the most uncertain, then the riskiest)")
    operators: list[str] = Field(
        default_factory=list, description="the only operators who may drive a session (each joins with "
                                          "?operator=NAME); empty: anyone with the driving link")
    questionnaires: list[QuestionnaireSpec] = Field(
        default_factory=list, description="what participants are asked, after each condition, block or the "
                                          "session (app.studies.questionnaires)")

    @field_validator("operators")
    @classmethod
    def _named(cls, v: list[str]) -> list[str]:
        try:
            return list(check_operators(v))
        except BadOperatorName as exc:
            raise ValueError(str(exc)) from None

    @field_validator("episodes")
    @classmethod
    def _some(cls, v: int | list[str]) -> int | list[str]:
        if isinstance(v, int) and not 1 <= v <= 1000:
            raise ValueError("must be between 1 and 1000")
        if isinstance(v, list) and not v:
            raise ValueError("list at least one episode id")
        return v

    @field_validator("participants")
    @classmethod
    def _unique_ids(cls, v: list[str]) -> list[str]:
        dupes = sorted({p for p in v if v.count(p) > 1})
        if dupes:
            raise ValueError(f"participant ids repeat: {', '.join(dupes)}")
        bad = [p for p in v if not p or len(p) > 64 or not p.replace("-", "").replace("_", "").isalnum()]
        if bad:
            raise ValueError(f"participant ids must be letters, digits, '-' or '_': {bad[0]!r}")
        return v

    @model_validator(mode="after")
    def _conditions_unique(self) -> ProtocolFile:
        names = [c.name for c in self.conditions]
        dupes = sorted({n for n in names if names.count(n) > 1})
        if dupes:
            raise ValueError(f"conditions: names repeat: {', '.join(dupes)}")
        qids = [q.id for q in self.questionnaires]
        qdupes = sorted({q for q in qids if qids.count(q) > 1})
        if qdupes:
            raise ValueError(f"questionnaires: ids repeat: {', '.join(qdupes)}")
        if self.order == "latin-square" and not self.participants:
            raise ValueError("participants: a latin-square order needs the list of participant ids")
        return self


@dataclass(frozen=True)
class PlanItem:
    """One episode of a session, with the condition it is played under."""

    episode: Episode
    seed: int
    agent: str
    gate: str
    condition: str = ""
    block: int = 0
    takeover: str = "per-step"
    """How help is given: per-step decisions, or sustained takeovers (app.roles.takeover)."""
    aids: OperatorAids = field(default_factory=OperatorAids)
    """What the console does to help the operator in this episode."""
    target: float | None = None
    """A success target set while the session runs (a coordinator's), for an adaptive gate
    to keep from this episode on; None: the gate's own. Not part of the plan's spec: the
    episode's recorded row keeps it, and a resume reads it there."""
    resume_from: tuple[float, bool] | None = None
    """The last recorded episode's threshold and outcome, for an adaptive gate to go on
    from (the first episode after a resume); None otherwise."""

    def spec(self) -> dict:
        """What the recording keeps to rebuild the item on resume."""
        return {"episode_id": self.episode.episode_id, "seed": self.seed, "agent": self.agent, "gate": self.gate,
                "condition": self.condition, "block": self.block, "takeover": self.takeover,
                "operator_aids": self.aids.model_dump()}


@dataclass(frozen=True)
class Protocol:
    model: ProtocolFile
    path: Path
    scenario_path: Path
    episodes: tuple[tuple[Episode, int], ...]  # (episode, seed), the same for every participant

    @property
    def name(self) -> str:
        return self.model.name

    @property
    def conditions(self) -> list[Condition]:
        return list(self.model.conditions)

    def condition_order(self, participant: str) -> list[Condition]:
        conds = self.conditions
        if self.model.order == "fixed":
            return conds
        if participant not in self.model.participants:
            raise StudyError(f"{self.path}: participant {participant!r} is not in the protocol's participants "
                             f"({', '.join(self.model.participants)})")
        rows = balanced_latin_square(len(conds))
        row = rows[self.model.participants.index(participant) % len(rows)]
        return [conds[i] for i in row]

    def aids(self, condition: Condition) -> OperatorAids:
        """The aids under ``condition``: the protocol's, overridden where the condition names one."""
        base = self.model.operator_aids
        return condition.operator_aids.over(base) if condition.operator_aids is not None else base

    @property
    def questionnaires(self) -> list[Questionnaire]:
        return [Questionnaire.from_spec(q) for q in self.model.questionnaires]

    def schedule(self, participant: str) -> Schedule:
        """When ``participant`` is asked what: after each segment of their plan (one
        condition in one block, in their order)."""
        return Schedule.build([(it.block, it.condition) for it in self.plan(participant)], self.questionnaires)

    def plan(self, participant: str) -> list[PlanItem]:
        out = []
        for block in range(self.model.blocks):
            for cond in self.condition_order(participant):
                aids = self.aids(cond)
                out += [PlanItem(ep, seed, cond.agent, cond.played_gate(), cond.name, block, cond.takeover, aids)
                        for ep, seed in self.episodes]
        return out


def balanced_latin_square(n: int) -> list[list[int]]:
    """Williams' design: every condition appears once in each position and, for even n,
    follows every other condition equally often (first-order carry-over balanced). For
    odd n the rows are followed by their mirror images."""
    first = [0]
    lo, hi = 1, n - 1
    for k in range(1, n):
        if k % 2:
            first.append(lo)
            lo += 1
        else:
            first.append(hi)
            hi -= 1
    rows = [[(c + r) % n for c in first] for r in range(n)]
    if n % 2:
        rows += [list(reversed(r)) for r in rows]
    return rows


def _message(path: Path, err: ValidationError) -> str:
    lines = [f"{path}: invalid study protocol ({err.error_count()} problem(s))"]
    for e in err.errors():
        loc = tuple(p for p in e["loc"] if p not in ("int", "list[str]"))
        lines.append(f"  - {format_location(loc)}: {e['msg'].removeprefix('Value error, ')}")
    return "\n".join(lines)


def _check_specs(path: Path, model: ProtocolFile) -> None:
    from app.roles.agents import agent_names
    from app.roles.gates import gate_names

    gates, agents = set(gate_names()), set(agent_names())
    for i, c in enumerate(model.conditions):
        if c.gate.split(":", 1)[0] not in gates:
            raise StudyError(f"{path}: conditions[{i}].gate: unknown gate {c.gate!r} "
                             f"(known: {', '.join(sorted(gates))})")
        if c.agent.split(":", 1)[0] not in agents:
            raise StudyError(f"{path}: conditions[{i}].agent: unknown agent {c.agent!r} "
                             f"(known: {', '.join(sorted(agents))})")


def parse_protocol(text: str, path: Path) -> Protocol:
    from app.scenarios.bundled import pooled_episodes
    from app.scenarios.sampling import select_episodes

    data = parse_yaml(text, path, StudyError)
    if not isinstance(data, dict):
        raise StudyError(f"{path}: expected a mapping with keys format, name, scenario, episodes, conditions")
    if data.get("format") != FORMAT_ID:
        raise StudyError(f"{path}: format: expected {FORMAT_ID!r}, got {data.get('format')!r}")
    try:
        model = ProtocolFile.model_validate(data)
    except ValidationError as err:
        raise StudyError(_message(path, err)) from None
    _check_specs(path, model)
    scenario_path = (path.parent / model.scenario).resolve()
    try:
        pool = pooled_episodes(scenario_path)
    except ScenarioError as exc:
        raise StudyError(f"{path}: scenario: {exc}") from None
    if isinstance(model.episodes, int):
        if model.episodes > len(pool):
            raise StudyError(f"{path}: episodes: asks for {model.episodes} but {model.scenario} holds {len(pool)}")
        chosen = select_episodes(pool, model.episodes, model.seed)
    else:
        by_id = {e.episode_id: e for e in pool}
        missing = [i for i in model.episodes if i not in by_id]
        if missing:
            raise StudyError(f"{path}: episodes: not in {model.scenario}: {', '.join(missing)}")
        from app.scenarios.sampling import episode_seed

        chosen = [(by_id[i], episode_seed(model.seed, k)) for k, i in enumerate(model.episodes)]
    planned = len(chosen) * len(model.conditions) * model.blocks
    if model.robots > planned:
        raise StudyError(f"{path}: robots: {model.robots} robots need at least {model.robots} episodes per "
                         f"participant; the protocol plans {planned}")
    return Protocol(model, path, scenario_path, tuple(chosen))


def load_protocol(path: str | Path) -> Protocol:
    path = Path(path)
    return parse_protocol(read_text(path, StudyError), path)
