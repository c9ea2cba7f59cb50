"""Questionnaires a study asks its participants: NASA-TLX, SUS and custom items.

What participants *say* sits beside what they *did*: perceived workload after each
condition (NASA-TLX), usability at the end (the System Usability Scale) and any trust or
preference items a study needs. A protocol (:mod:`app.studies.protocol`) lists them,
each asked ``after`` every condition, every block or the session; the console shows the
due ones before the next condition can start and records each submitted page in one
transaction (:mod:`app.console.questionnaires.records`); export and the study report
score them with the functions here, so the page, the CSV and the report cannot disagree.

Scoring, as the instruments define it:

- **NASA-TLX** (Hart & Staveland, 1988): six subscales rated 0-100 in steps of 5
  (21 gradations; Performance runs from *perfect* to *failure*, so higher is always
  more workload). **Raw TLX** is the mean of the six ratings (Hart, 2006). The
  **weighted** variant adds the 15 pairwise comparisons of the subscales: a subscale's
  weight is how often it was chosen (0-5, the weights sum to 15) and the score is
  sum(rating x weight) / 15.
- **SUS** (Brooke, 1996): ten items rated 1-5 (*strongly disagree* to *strongly agree*).
  Odd items contribute (rating - 1), even items (5 - rating); the sum times 2.5 gives
  0-100. A score of 68 is the published average (Sauro, 2011).
- **Custom items**: a Likert item with labelled ends (1..scale), a single choice, or
  free text; they are recorded, not scored.
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

ID_PATTERN = r"^[A-Za-z0-9_.-]+$"
BUILTINS = ("nasa-tlx", "sus")
AFTER = ("condition", "block", "session")
SUS_AVERAGE = 68.0
"""The published average SUS score (Sauro, 2011: 500 studies)."""
TEXT_MAX = 2000
MAX_ITEMS = 60
"""The most items one questionnaire page holds (the weighted NASA-TLX has 21)."""


class AnswerError(ValueError):
    """A submitted page cannot be recorded: ``problems`` maps each item id to why."""

    def __init__(self, problems: Mapping[str, str]) -> None:
        self.problems = dict(problems)
        super().__init__("; ".join(f"{k}: {v}" for k, v in self.problems.items()))


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Item(_Strict):
    """One question. ``likert``: 1..scale with labelled ends; ``rating``: 0-100 in steps
    of 5 (NASA-TLX's scale); ``choice``: one of ``options``; ``text``: free text."""

    id: str = Field(min_length=1, max_length=64, pattern=ID_PATTERN)
    type: Literal["likert", "rating", "choice", "text"]
    text: str = Field(min_length=1, max_length=500)
    scale: int | None = Field(None, ge=2, le=11, description="likert: how many points (2-11)")
    low: str | None = Field(None, max_length=60, description="likert and rating: the label of the low end")
    high: str | None = Field(None, max_length=60, description="likert and rating: the label of the high end")
    options: list[str] | None = Field(None, description="choice: the options, at least two")
    optional: bool = False

    @model_validator(mode="after")
    def _shape(self) -> Item:
        if self.type == "likert":
            if self.scale is None:
                raise ValueError(f"item {self.id!r}: a likert item needs a scale (how many points, 2-11)")
            if not self.low or not self.high:
                raise ValueError(f"item {self.id!r}: a likert item needs the labels of both ends (low, high)")
        elif self.scale is not None:
            raise ValueError(f"item {self.id!r}: only a likert item has a scale")
        if self.type == "choice":
            opts = self.options or []
            if len(opts) < 2:
                raise ValueError(f"item {self.id!r}: a choice item needs at least two options")
            if len(set(opts)) != len(opts) or any(not o.strip() or len(o) > 120 for o in opts):
                raise ValueError(f"item {self.id!r}: options must be distinct, non-empty and at most 120 characters")
        elif self.options is not None:
            raise ValueError(f"item {self.id!r}: only a choice item has options")
        return self

    def check(self, value: object) -> int | str | None:
        """The value as recorded (an int for likert and rating, a str otherwise), None for
        an optional item left blank; ValueError with the reason otherwise."""
        if value is None or (isinstance(value, str) and not value.strip()):
            if self.optional:
                return None
            raise ValueError("required")
        if self.type in ("likert", "rating"):
            if isinstance(value, bool) or not isinstance(value, (int, str)):
                raise ValueError("expected a whole number")
            try:
                n = int(value)
            except ValueError:
                raise ValueError("expected a whole number") from None
            if self.type == "likert" and not 1 <= n <= (self.scale or 0):
                raise ValueError(f"expected 1 to {self.scale}")
            if self.type == "rating" and not (0 <= n <= 100 and n % 5 == 0):
                raise ValueError("expected 0 to 100 in steps of 5")
            return n
        if not isinstance(value, str):
            raise ValueError("expected text")
        if self.type == "choice":
            if value not in (self.options or []):
                raise ValueError("not one of the options")
            return value
        if len(value) > TEXT_MAX:
            raise ValueError(f"at most {TEXT_MAX} characters")
        return value


class QuestionnaireSpec(_Strict):
    """A questionnaire as a protocol lists it: a built-in one, or custom ``items``."""

    id: str = Field(min_length=1, max_length=64, pattern=ID_PATTERN)
    builtin: str | None = Field(None, description="nasa-tlx or sus")
    title: str | None = Field(None, max_length=120)
    after: Literal["condition", "block", "session"]
    weighted: bool = Field(False, description="nasa-tlx: add the 15 pairwise comparisons (weighted TLX)")
    items: list[Item] = Field(default_factory=list, max_length=MAX_ITEMS)

    @field_validator("builtin")
    @classmethod
    def _known(cls, v: str | None) -> str | None:
        if v is not None and v not in BUILTINS:
            raise ValueError(f"unknown built-in questionnaire {v!r} (known: {', '.join(BUILTINS)})")
        return v

    @model_validator(mode="after")
    def _one_kind(self) -> QuestionnaireSpec:
        if self.builtin and self.items:
            raise ValueError(f"questionnaire {self.id!r}: a built-in questionnaire has its own items; list none")
        if not self.builtin and not self.items:
            raise ValueError(f"questionnaire {self.id!r}: name a builtin (nasa-tlx, sus) or list its items")
        if self.weighted and self.builtin != "nasa-tlx":
            raise ValueError(f"questionnaire {self.id!r}: only nasa-tlx has a weighted form")
        ids = [i.id for i in self.items]
        dupes = sorted({i for i in ids if ids.count(i) > 1})
        if dupes:
            raise ValueError(f"questionnaire {self.id!r}: item ids repeat: {', '.join(dupes)}")
        return self


# -- the built-in instruments ------------------------------------------------------------

TLX_SUBSCALES: tuple[tuple[str, str, str, str, str], ...] = (
    ("mental", "Mental demand", "How mentally demanding was the task?", "Very low", "Very high"),
    ("physical", "Physical demand", "How physically demanding was the task?", "Very low", "Very high"),
    ("temporal", "Temporal demand", "How hurried or rushed was the pace of the task?", "Very low", "Very high"),
    ("performance", "Performance", "How successful were you in accomplishing what you were asked to do?",
     "Perfect", "Failure"),
    ("effort", "Effort", "How hard did you have to work to accomplish your level of performance?",
     "Very low", "Very high"),
    ("frustration", "Frustration", "How insecure, discouraged, irritated, stressed, and annoyed were you?",
     "Very low", "Very high"),
)
"""(id, name, question, low end, high end), as the NASA-TLX paper form words them."""
TLX_IDS = tuple(s[0] for s in TLX_SUBSCALES)
_TLX_NAME = {s[0]: s[1] for s in TLX_SUBSCALES}
TLX_PAIRS = tuple(itertools.combinations(TLX_IDS, 2))
"""The 15 pairwise comparisons of the weighted TLX."""

SUS_ITEMS = (
    "I think that I would like to use this system frequently.",
    "I found the system unnecessarily complex.",
    "I thought the system was easy to use.",
    "I think that I would need the support of a technical person to be able to use this system.",
    "I found the various functions in this system were well integrated.",
    "I thought there was too much inconsistency in this system.",
    "I would imagine that most people would learn to use this system very quickly.",
    "I found the system very cumbersome to use.",
    "I felt very confident using the system.",
    "I needed to learn a lot of things before I could get going with this system.",
)
"""Brooke's ten items, in order (odd items positive, even items negative)."""


def _tlx_items(weighted: bool) -> list[Item]:
    items = [Item(id=sid, type="rating", text=f"{name}: {question}", low=low, high=high)
             for sid, name, question, low, high in TLX_SUBSCALES]
    if weighted:
        items += [Item(id=f"pair-{a}-{b}", type="choice", options=[_TLX_NAME[a], _TLX_NAME[b]],
                       text="Which of the two contributed more to the workload of the task?")
                  for a, b in TLX_PAIRS]
    return items


def _sus_items() -> list[Item]:
    return [Item(id=f"sus{k}", type="likert", text=text, scale=5, low="Strongly disagree", high="Strongly agree")
            for k, text in enumerate(SUS_ITEMS, start=1)]


@dataclass(frozen=True)
class Questionnaire:
    """A questionnaire ready to ask: its items spelled out, whatever the spec named."""

    id: str
    title: str
    kind: str
    """``nasa-tlx``, ``sus`` or ``custom``."""
    after: str
    weighted: bool
    items: tuple[Item, ...]

    @classmethod
    def from_spec(cls, spec: QuestionnaireSpec) -> Questionnaire:
        if spec.builtin == "nasa-tlx":
            items, title = _tlx_items(spec.weighted), "NASA Task Load Index (NASA-TLX)"
        elif spec.builtin == "sus":
            items, title = _sus_items(), "System Usability Scale (SUS)"
        else:
            items, title = list(spec.items), spec.id
        return cls(spec.id, spec.title or title, spec.builtin or "custom", spec.after, spec.weighted, tuple(items))

    def to_dict(self) -> dict:
        """What the recording keeps (and the page is sent) to ask it again on resume."""
        return {"id": self.id, "title": self.title, "kind": self.kind, "after": self.after,
                "weighted": self.weighted, "items": [i.model_dump(exclude_none=True) for i in self.items]}

    @classmethod
    def from_dict(cls, d: Mapping) -> Questionnaire:
        return cls(str(d["id"]), str(d["title"]), str(d["kind"]), str(d["after"]), bool(d.get("weighted")),
                   tuple(Item.model_validate(i) for i in d["items"]))

    def check(self, answers: Mapping[str, object]) -> dict[str, int | str | None]:
        """Every item's recorded value; AnswerError naming each item that is missing,
        invalid or not this questionnaire's."""
        problems: dict[str, str] = {}
        known = {i.id for i in self.items}
        for k in answers:
            if k not in known:
                problems[str(k)[:64]] = "not an item of this questionnaire"
        out: dict[str, int | str | None] = {}
        for item in self.items:
            try:
                out[item.id] = item.check(answers.get(item.id))
            except ValueError as exc:
                problems[item.id] = str(exc)
        if problems:
            raise AnswerError(problems)
        return out

    def scores(self, answers: Mapping[str, object]) -> dict[str, float]:
        """The instrument's scores from recorded answers (none for a custom questionnaire)."""
        if self.kind == "nasa-tlx":
            ratings = {s: float(answers[s]) for s in TLX_IDS}  # type: ignore[arg-type]
            out = {"raw_tlx": raw_tlx(ratings)}
            if self.weighted:
                out["weighted_tlx"] = weighted_tlx(ratings, tlx_weights(answers))
            return out
        if self.kind == "sus":
            return {"sus": sus_score([int(answers[f"sus{k}"]) for k in range(1, 11)])}  # type: ignore[arg-type]
        return {}


def raw_tlx(ratings: Mapping[str, float]) -> float:
    """Raw TLX: the mean of the six subscale ratings (0-100)."""
    missing = [s for s in TLX_IDS if s not in ratings]
    if missing:
        raise ValueError(f"raw TLX needs all six subscales; missing {', '.join(missing)}")
    return sum(float(ratings[s]) for s in TLX_IDS) / len(TLX_IDS)


def tlx_weights(answers: Mapping[str, object]) -> dict[str, int]:
    """How often each subscale was chosen in the 15 pairwise comparisons (sums to 15)."""
    by_name = {v: k for k, v in _TLX_NAME.items()}
    weights = dict.fromkeys(TLX_IDS, 0)
    for a, b in TLX_PAIRS:
        chosen = answers.get(f"pair-{a}-{b}")
        sid = by_name.get(str(chosen), str(chosen))
        if sid not in (a, b):
            raise ValueError(f"pair-{a}-{b}: expected {_TLX_NAME[a]!r} or {_TLX_NAME[b]!r}, got {chosen!r}")
        weights[sid] += 1
    return weights


def weighted_tlx(ratings: Mapping[str, float], weights: Mapping[str, int]) -> float:
    """Weighted TLX: sum(rating x weight) / 15."""
    total = sum(int(weights[s]) for s in TLX_IDS)
    if total != len(TLX_PAIRS):
        raise ValueError(f"the weights of the 15 comparisons sum to 15, not {total}")
    return sum(float(ratings[s]) * int(weights[s]) for s in TLX_IDS) / len(TLX_PAIRS)


def sus_score(ratings: Sequence[int]) -> float:
    """Brooke's SUS score (0-100) from the ten ratings (1-5) in item order."""
    if len(ratings) != 10 or any(not 1 <= int(r) <= 5 for r in ratings):
        raise ValueError("SUS needs ten ratings, each 1 to 5")
    odd = sum(int(r) - 1 for r in ratings[0::2])
    even = sum(5 - int(r) for r in ratings[1::2])
    return 2.5 * (odd + even)


SCORE_LABELS = {"raw_tlx": ("raw TLX", "0-100, higher is more workload"),
                "weighted_tlx": ("weighted TLX", "0-100, higher is more workload"),
                "sus": ("SUS", f"0-100, higher is more usable; {SUS_AVERAGE:.0f} is the published average")}


# -- when each is asked --------------------------------------------------------------------

@dataclass(frozen=True)
class Due:
    """One questionnaire to be asked once: after a condition of a block, after a block,
    or after the session. ``boundary``: it is asked once the participant's plan has
    played its segments up to and including this one (a segment is one condition in one
    block, in the participant's order)."""

    questionnaire: Questionnaire
    boundary: int
    block: int | None
    condition: str

    @property
    def key(self) -> str:
        """What identifies it in the recording: asked once, recorded once."""
        q = self.questionnaire
        if q.after == "condition":
            return f"{q.id}@b{self.block}:{self.condition}"
        if q.after == "block":
            return f"{q.id}@b{self.block}"
        return f"{q.id}@session"

    def for_page(self) -> dict:
        return {"key": self.key, "block": self.block, "condition": self.condition, **self.questionnaire.to_dict()}


@dataclass(frozen=True)
class Schedule:
    """A participant's questionnaires, in the order they are asked, and the segments of
    their plan they follow."""

    segments: tuple[tuple[int, str], ...]
    """(block, condition) in the order the participant plays them."""
    due: tuple[Due, ...]

    @classmethod
    def build(cls, segments: Sequence[tuple[int, str]], questionnaires: Sequence[Questionnaire]) -> Schedule:
        segs = tuple(dict.fromkeys((int(b), str(c)) for b, c in segments))
        due = []
        for k, (block, cond) in enumerate(segs):
            last_of_block = k + 1 == len(segs) or segs[k + 1][0] != block
            for kind in AFTER:  # a condition's questionnaires first, the session's last
                for q in questionnaires:
                    if q.after != kind:
                        continue
                    if kind == "condition":
                        due.append(Due(q, k, block, cond))
                    elif kind == "block" and last_of_block:
                        due.append(Due(q, k, block, ""))
                    elif kind == "session" and k + 1 == len(segs):
                        due.append(Due(q, k, None, ""))
        return cls(segs, tuple(due))

    def segment_of(self, block: int, condition: str) -> int:
        try:
            return self.segments.index((int(block), str(condition)))
        except ValueError:
            return len(self.segments)

    def before(self, segment: int) -> list[Due]:
        """Everything due before ``segment`` can start (``len(segments)``: the end)."""
        return [d for d in self.due if d.boundary < segment]

    def to_json(self) -> str:
        qs = list({d.questionnaire.id: d.questionnaire for d in self.due}.values())
        return json.dumps({"segments": [list(s) for s in self.segments], "questionnaires": [q.to_dict() for q in qs]})

    @classmethod
    def from_json(cls, text: str) -> Schedule:
        d = json.loads(text)
        return cls.build([tuple(s) for s in d["segments"]], [Questionnaire.from_dict(q) for q in d["questionnaires"]])

    def __bool__(self) -> bool:
        return bool(self.due)
