"""The ``askhelp`` command line, one module per group of commands (``app.cli.running``,
``recordings``, ``scenarios``, ``training``, ``tables``) over what they share
(``app.cli.common``).

Each command is a thin shell over a library function; errors in user input
(scenario files, gate specs, paths) are printed as one clear message with a
non-zero exit, never as a traceback.
"""

from __future__ import annotations

from app.cli import recordings, running, scenarios, tables, training  # noqa: F401 (each registers its commands)
from app.cli.common import AS_PROGRAM, app

__all__ = ["app", "main"]


def main() -> None:
    AS_PROGRAM[0] = True
    app()
