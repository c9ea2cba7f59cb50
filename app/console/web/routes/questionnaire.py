"""The participant's questionnaire page, as the API takes it: ``POST /api/questionnaire``.

The page shows the open questionnaire (the state's ``questionnaire``) and submits every
answer of it at once. The answer is given only after the page is committed to the
recording (app.console.questionnaires.records), so a participant who sees "recorded" can
close the tab. A page with an item missing or out of range is refused with each such
item named, and nothing of it is written.
"""

from __future__ import annotations

import asyncio
from typing import Annotated, Any

from fastapi import APIRouter, Depends, HTTPException
from fastapi.responses import JSONResponse
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, StringConstraints

from app.console.questionnaires.desk import QuestionnaireNotOpen
from app.console.web.access import Access
from app.console.web.context import ConsoleContext
from app.console.web.models import ERRORS, whole_number
from app.studies.questionnaires import MAX_ITEMS, TEXT_MAX, AnswerError

Answer = Annotated[int, Field(ge=-1000, le=1000), BeforeValidator(whole_number)] | \
    Annotated[str, StringConstraints(max_length=TEXT_MAX)] | None
"""An item's answer as sent; whether it fits its item is the questionnaire's to say (an id
that is not one of its items, too, is named in the 422's problems)."""


class QuestionnaireBody(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)  # no true-as-1
    key: str = Field(min_length=1, max_length=200, description="the open questionnaire's key (the state's "
                                                               "questionnaire.key)")
    answers: dict[str, Answer] = Field(max_length=MAX_ITEMS, description="item id -> the answer (a number for "
                                                                      "likert and rating items, text otherwise; "
                                                                      "null or left out for an optional item)")


class QuestionnaireReceipt(BaseModel):
    key: str
    recorded: bool = Field(description="the page is committed to the recording (true also when it was already)")
    written: bool = Field(description="this request wrote it (false: it had been recorded before)")


class AnswerProblems(BaseModel):
    """422: the answers do not fit the questionnaire (``problems`` names each item), or the
    body does not fit the schema (``detail`` lists where, as every route's 422 does)."""

    detail: str | list[dict[str, Any]]
    problems: dict[str, str] | None = Field(None, description="item id -> why its answer was refused")


def questionnaire_router(ctx: ConsoleContext, access: Access) -> APIRouter:
    r = APIRouter()

    @r.post("/api/questionnaire", response_model=QuestionnaireReceipt, dependencies=[Depends(access.drive)],
            responses={**access.drive_responses, **ERRORS(400, 409, 413,
                                                         e409="no questionnaire is open, or another one is"),
                       422: {"model": AnswerProblems, "description": "an item is missing or its answer is "
                                                                    "invalid, or the body does not fit the schema"}})
    async def submit(body: QuestionnaireBody) -> QuestionnaireReceipt | JSONResponse:
        """Record the participant's answers to the open questionnaire, in one transaction."""
        try:
            written = await asyncio.to_thread(ctx.desk.submit_questionnaire, body.key, body.answers)
        except QuestionnaireNotOpen as exc:
            raise HTTPException(status_code=409, detail=str(exc)) from None
        except AnswerError as exc:
            n = len(exc.problems)
            return JSONResponse(status_code=422, content={
                "detail": f"{n} item{'s' if n > 1 else ''} still need{'' if n > 1 else 's'} an answer or a valid one",
                "problems": exc.problems})
        return QuestionnaireReceipt(key=body.key, recorded=True, written=written)

    return r
