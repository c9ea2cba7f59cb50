"""Operators' names: what a control room's operators are called in pages, logs and CSVs.

An operator names themself on their page (``?operator=NAME``) and a protocol may list a
session's operators; both go through :func:`check_operator`, so a name is always short
and plain (it is written into HTML, CSV cells and log lines)."""

from __future__ import annotations

import re
from collections.abc import Iterable

DEFAULT_OPERATOR = "operator"
"""The operator a page or API client that names none is."""
NAME_RULE = "1 to 32 letters, digits, '.', '_' or '-', beginning with a letter or digit"
NAME_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,31}$"
_NAME = re.compile(NAME_PATTERN[1:-1])


class BadOperatorName(ValueError):
    """An operator name outside :data:`NAME_RULE` (it goes into pages, logs and CSVs)."""


def check_operator(name: str | None) -> str:
    """The operator's name as given (None or empty: :data:`DEFAULT_OPERATOR`); raises
    BadOperatorName for anything else than :data:`NAME_RULE`."""
    if not name:
        return DEFAULT_OPERATOR
    if not isinstance(name, str) or not _NAME.fullmatch(name):
        raise BadOperatorName(f"an operator's name is {NAME_RULE}")
    return name


def check_operators(names: Iterable[str]) -> tuple[str, ...]:
    """A protocol's list of operators: each a valid name, none twice."""
    out = tuple(check_operator(n) if n else "" for n in names)
    if "" in out:
        raise BadOperatorName(f"an operator's name is {NAME_RULE}")
    if len(set(out)) != len(out):
        raise BadOperatorName("an operator is named twice")
    return out


