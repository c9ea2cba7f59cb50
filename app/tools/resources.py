"""Where the files that ship with the app live: the console's page and the bundled
scenarios (the checkpoints are the policies package's: ``policies.resources``).

They are found through the packages, never the working directory, so an installed
askhelp works from any folder. A wheel carries ``static/`` and ``scenarios/`` inside
the ``app`` package, as ``app/data/static`` and ``app/data/scenarios`` (pyproject's
``package-dir``); a checkout, and so an editable install, keeps them at the
repository's top level beside ``app/``.
"""

from __future__ import annotations

from pathlib import Path

_APP = Path(__file__).resolve().parents[1]


def _bundled(name: str) -> Path:
    installed = _APP / "data" / name
    return installed if installed.is_dir() else _APP.parent / name


def static_dir() -> Path:
    """The console's page assets (``console.js``, ``console.css``, ``coordinator.html``)."""
    return _bundled("static")


def scenarios_dir() -> Path:
    """The bundled scenario splits (train, val, transfer, deploy, test), examples and study protocols."""
    return _bundled("scenarios")

