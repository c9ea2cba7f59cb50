"""Command-line options derived from a settings dataclass.

A settings dataclass is the one place its options' defaults, types, help and limits
are written (fields declared with :func:`app.tools.setting_field.setting`); :func:`options_from`
turns those fields into typer options, so a command cannot drift from the settings it
fills. Fields without help text (nested configs, settings not meant for the command
line) are not offered.
"""

from __future__ import annotations

import dataclasses
import inspect
import types
import typing
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any, Generic, Optional, TypeVar

import typer

from app.tools.setting_field import HELP, LIMITS

T = TypeVar("T")
F = TypeVar("F", bound=Callable[..., Any])
_SCALARS = (str, int, float, bool, Path)
_GIVEN = ("COMMANDLINE", "ENVIRONMENT", "PROMPT")
"""Where a given value came from (click's ParameterSource names); the rest are defaults."""
_CONTEXT = "typer_context"


@dataclasses.dataclass(frozen=True)
class Given(Generic[T]):
    """The fields of a settings dataclass that were named on the command line. Laid over
    a base config (the defaults, or a smoke-test budget) they change only what the user
    asked for."""

    values: Mapping[str, Any]

    def over(self, base: T) -> T:
        return dataclasses.replace(base, **self.values)  # type: ignore[type-var]


def _option_type(annotation: Any) -> tuple[Any, bool]:
    """The type typer is given for a field's type, and whether the field is a tuple
    (typer reads a repeatable option as a list)."""
    args = typing.get_args(annotation)
    if typing.get_origin(annotation) in (typing.Union, types.UnionType) and type(None) in args:
        (inner,) = [a for a in args if a is not type(None)]
        inner_type, is_tuple = _option_type(inner)
        return Optional[inner_type], is_tuple
    if typing.get_origin(annotation) is tuple and len(args) == 2 and args[1] is Ellipsis and args[0] in _SCALARS:
        return list[args[0]], True  # type: ignore[valid-type]
    if annotation in _SCALARS:
        return annotation, False
    raise TypeError(f"a command-line option cannot have the type {annotation!r}")


def _options(cls: type, flags: Mapping[str, str]) -> tuple[list[inspect.Parameter], set[str]]:
    """One keyword parameter per field of ``cls`` with help text, its default a typer
    option with that field's default, help and limits; and the names of the tuple fields
    (typer hands those over as lists)."""
    chosen = [f for f in dataclasses.fields(cls) if f.metadata.get(HELP)]
    # Only the chosen fields' annotations are resolved: the others may name types that
    # are imported only on use (a network's config, whose module needs torch).
    holder = type(cls.__name__, (), {"__annotations__": {f.name: f.type for f in chosen},
                                     "__module__": cls.__module__})
    hints = typing.get_type_hints(holder)
    params, tuples = [], set()
    for f in chosen:
        annotation, is_tuple = _option_type(hints[f.name])
        default = f.default if f.default is not dataclasses.MISSING else f.default_factory()  # type: ignore[misc]
        if is_tuple:
            tuples.add(f.name)
            default = None if default is None else list(default)
        decls = (flags[f.name],) if f.name in flags else ()
        option = typer.Option(default, *decls, help=f.metadata[HELP], **f.metadata.get(LIMITS, {}))
        params.append(inspect.Parameter(f.name, inspect.Parameter.KEYWORD_ONLY, default=option,
                                        annotation=annotation))
    return params, tuples


def options_from(cls: type, *, param: str = "given", flags: Mapping[str, str] | None = None,
                 after: Mapping[str, str] | None = None) -> Callable[[F], F]:
    """Give a typer command one option per field of ``cls`` that has help text, with the
    field's default, help and limits, ahead of the command's own parameters; ``after``
    lists one of those right after a field's option instead (``{"ray": "workers"}``), so a
    shared option sits beside the ones it belongs with. ``flags`` renames an option
    (``{"step_rate_hz": "--step-rate"}``), the others are spelt after their field. The
    command receives them as ``param``: a :class:`Given` of the fields named on the
    command line."""

    def decorate(func: F) -> F:
        own = inspect.signature(func, eval_str=True)
        if param not in own.parameters:
            raise TypeError(f"{func.__name__} takes no parameter {param!r}")
        rest = [p.replace(kind=inspect.Parameter.KEYWORD_ONLY) for p in own.parameters.values() if p.name != param]
        derived, tuples = _options(cls, flags or {})
        clash = {p.name for p in rest} & ({p.name for p in derived} | {_CONTEXT})
        if clash:
            raise TypeError(f"{func.__name__}: {', '.join(sorted(clash))} is both its own parameter and one "
                            f"{options_from.__name__} adds")

        def command(**kwargs: Any) -> Any:
            ctx: typer.Context = kwargs.pop(_CONTEXT)
            given = {}
            for p in derived:
                value = kwargs.pop(p.name)
                source = ctx.get_parameter_source(p.name)
                if source is not None and source.name in _GIVEN:
                    given[p.name] = tuple(value) if p.name in tuples and value is not None else value
            return func(**kwargs, **{param: Given(given)})

        # typer hands a command its context through a parameter of that type.
        context = inspect.Parameter(_CONTEXT, inspect.Parameter.KEYWORD_ONLY, annotation=typer.Context)
        placed = dict(after or {})
        stray = (set(placed) - {p.name for p in rest}) | (set(placed.values()) - {p.name for p in derived})
        if stray:
            raise TypeError(f"{func.__name__}: after= names {', '.join(sorted(stray))}, neither its own parameter "
                            f"nor an option of {cls.__name__}")
        params = []
        for field_param in derived:
            params += [field_param, *(p for p in rest if placed.get(p.name) == field_param.name)]
        params += [p for p in rest if p.name not in placed] + [context]
        command.__signature__ = own.replace(parameters=params)  # type: ignore[attr-defined]
        command.__annotations__ = {p.name: p.annotation for p in params}
        for attr in ("__module__", "__name__", "__qualname__", "__doc__"):
            setattr(command, attr, getattr(func, attr))
        return command  # type: ignore[return-value]

    return decorate
