"""What every command shares: the ``askhelp`` app and its groups, the global options
(log level, CPU priority), one clear error instead of a traceback, the command line as
typed (for the cards and results that record it), and the options several commands take
alike (``--ray``, ``--seed``, ``--workers``, ``--split``, ``--out``, ``--t-switch``,
``--t-action``).

The shared options are ``typing.Annotated`` aliases (``seed: Seed = 0``): the flag, its
limits and its help are written once, and each command gives its own default. Where the
help says what this command's value is for (``--out``: which files go there), a factory
takes that part and keeps the rest shared.
"""

from __future__ import annotations

import contextlib
import logging
import sys
from collections.abc import Iterator
from enum import Enum
from pathlib import Path
from typing import Annotated, Optional

import typer
from typer.models import OptionInfo

from app.tools.batch_priority import BATCH_NICE, NICE_ENV, give_way
from app.tools.logs import LEVELS, setup_logging
from app.tools.sealed import SEALED_NOTE

log = logging.getLogger("app.cli")  # the same under `python -m app.cli`, where __name__ is __main__

app = typer.Typer(add_completion=False, no_args_is_help=True, pretty_exceptions_enable=False,
                  help="askhelp: point-goal navigation that learns when to ask a human for help.")
scenarios_app = typer.Typer(no_args_is_help=True, help="Generate and validate scenario files.")
app.add_typer(scenarios_app, name="scenarios")
study_app = typer.Typer(no_args_is_help=True, help="Study protocols: participants, conditions, counterbalancing.")
app.add_typer(study_app, name="study")
train_app = typer.Typer(no_args_is_help=True, help="Train the navigation policy (and, later, the help gate).")
app.add_typer(train_app, name="train")
interventions_app = typer.Typer(no_args_is_help=True, help="The help the robot got, as data to learn from.")
app.add_typer(interventions_app, name="interventions")


LogLevel = Enum("LogLevel", {name: name for name in LEVELS}, type=str)


def fail(message: str, code: int = 2) -> None:
    typer.secho(f"error: {message}", fg=typer.colors.RED, err=True)
    raise typer.Exit(code)


RAY_ENV = "ASKHELP_RAY_ADDRESS"

Ray = Annotated[Optional[str], typer.Option(
    "--ray", envvar=RAY_ENV, metavar="auto|local|ADDRESS",
    help="run on a Ray cluster instead of local processes: auto (the cluster this machine is part of), local "
         "(start one here) or the head's host:port; needs Ray (the ray extra)")]
"""``--ray``: where a command's episodes or rollouts fan out (:func:`on_cluster`); default None."""


def split_option(what: str) -> OptionInfo:
    """``--split``, a bundled split, its help ``what`` it is for and the sealed split's rule."""
    return typer.Option(help=f"{what} ({SEALED_NOTE})")


ReportedSplit = Annotated[str, split_option("the bundled split reported on")]
"""``--split`` of a table: the split its figures are read on."""


Seed = Annotated[int, typer.Option()]
"""``--seed``: the run's seed (same seed, same episodes); a command gives its default."""


def workers_option(help: str | None = None) -> OptionInfo:
    """``--workers``: how many local processes (at least one), ``help`` saying what they play."""
    return typer.Option(min=1, help=help)


Workers = Annotated[int, workers_option()]
"""``--workers``: the processes a command's runs are spread over."""


def out_option(help: str) -> OptionInfo:
    """``--out``: the folder (or file) a command writes to, its help naming what goes there."""
    return typer.Option(help=help)


RESULTS = Path("results")
"""Where the tables and the fleet simulation write by default."""


def command_line(name: str) -> str | None:
    """The command as typed (``askhelp NAME ...``), for the cards and results that record how
    they were made; None when ``app`` is called from Python with other arguments than the
    process's."""
    return "askhelp " + " ".join(sys.argv[1:]) if sys.argv[1:2] == [name] else None


@contextlib.contextmanager
def on_cluster(ray: str | None) -> Iterator[None]:
    """The command's fan-out on the Ray cluster ``ray`` names (none: local processes)."""
    if ray is None:
        yield
        return
    from app import executors
    try:
        executor = executors.connect_ray(ray)
    except executors.ExecutorError as exc:
        fail(str(exc))
    try:
        with executors.using(executor):
            yield
    finally:
        executor.close()


@app.callback()
def _options(
    ctx: typer.Context,
    log_level: LogLevel = typer.Option("info", "--log-level", case_sensitive=False,
                                       help="how much to log (stderr; the console: stdout and <db>.log)"),
    nice: int = typer.Option(BATCH_NICE, "--nice", envvar=NICE_ENV, min=0, max=19,
                             help="how much batch commands (run, train, improve, the tables, fleet-sim, calibrate, "
                                  "evaluate) lower their CPU priority, so a console on the same machine stays "
                                  "quick; 0 keeps it"),
) -> None:
    """askhelp: point-goal navigation that learns when to ask a human for help."""
    setup_logging(log_level.value)
    now = give_way(ctx.invoked_subcommand, nice, program=AS_PROGRAM[0])
    if now is not None:
        process, group = now
        log.debug("%s runs at nice %d%s (--nice / %s)", ctx.invoked_subcommand, process,
                  "" if group is None else f" in a session of its own at autogroup nice {group}", NICE_ENV)


TSwitch = Annotated[Optional[float], typer.Option(
    "--t-switch", help="seconds a handover costs the operator (default: the KLM estimate, 3.1): operator time is "
                       "recomputed from each episode's recorded handovers and actions, nothing replayed; the table "
                       "is written as ...-tswitchS")]
"""``--t-switch`` of the tables read at another operator-time model; default None."""
TAction = Annotated[Optional[float], typer.Option(
    "--t-action", help="seconds each helper action costs (default 0.53); as --t-switch")]

Helper = Annotated[str, typer.Option(
    "--helper", help="who helps: expert (knows the building), expert:wrong=P, or explorer[:settle=S,resettle=S,"
                     "wrong=P] (plans only on the robot's own map; see docs/running.md)")]
"""``--helper`` of the tables and fleet-sim; default "expert"."""

AS_PROGRAM = [False]
"""Whether this process is the ``askhelp`` command (main), not a caller of ``app``."""
