"""The sealed ``test`` split: who may not read it, and the ledger of who looked.

``test`` is val's style and size with a seed no other split used, and it is for final
reports only. Nothing that trains, calibrates, selects or ships may read it: each of
those calls :func:`refuse_sealed` (a split's name), :func:`refuse_sealed_path` (a
scenario file or folder) or :func:`refuse_sealed_episodes` (episodes already loaded,
by their split label, so a copy of the files elsewhere is refused too) before any work,
and gets a :class:`ValueError` saying why. Every evaluation that plays test episodes
enters one line in the ledger (:func:`record_test_look`; the headless runner does it
for every run), so a reader of the results sees how often the split was looked at.

Standard library only: the lowest layer, importable from anywhere (a later
calibration of a gate calls :func:`refuse_sealed` too).
"""

from __future__ import annotations

import csv
import io
import os
import re
import subprocess
import sys
from collections.abc import Iterable, Sequence
from datetime import datetime, timezone
from pathlib import Path

SEALED_SPLIT = "test"
"""The split nothing but a final report may read."""

SEALED_NOTE = f"{SEALED_SPLIT}: sealed, for final reports only; entered in results/test-ledger.csv"
"""What the help of an option that takes a split says of the sealed one."""

LEDGER_ENV = "ASKHELP_TEST_LEDGER"
"""Where the ledger goes instead of ``results/test-ledger.csv`` (the test suite sets it)."""

LEDGER_DEFAULT = Path("results") / "test-ledger.csv"
"""The committed ledger, relative to the directory a command runs in."""

LEDGER_COLUMNS = ("time", "commit", "command", "what")


def _refusal(purpose: str) -> ValueError:
    return ValueError(f"the {SEALED_SPLIT} split is sealed: it is for final reports only, not for {purpose}")


def refuse_sealed(split: str | None, purpose: str) -> None:
    """Raise a ValueError if ``split`` names the sealed split; ``purpose`` says what was
    about to read it ("training", "calibration", "selection", "shipping", ...)."""
    if split is not None and split.strip().lower() == SEALED_SPLIT:
        raise _refusal(purpose)


def refuse_sealed_path(path: str | Path | None, purpose: str) -> None:
    """Raise a ValueError if a scenario file or folder lies in a folder named after the
    sealed split (``scenarios/test``, ``.../test/test-003.yaml``)."""
    if path is None:
        return
    parts = Path(os.path.abspath(path)).parts
    if SEALED_SPLIT in (p.lower() for p in parts[-2:]):
        raise _refusal(purpose)


def refuse_sealed_episodes(episodes: Iterable, purpose: str) -> None:
    """Raise a ValueError if any episode carries the sealed split's label."""
    if any(getattr(ep, "split", None) == SEALED_SPLIT for ep in episodes):
        raise _refusal(purpose)


def ledger_path() -> Path:
    """``$ASKHELP_TEST_LEDGER`` if set, else ``results/test-ledger.csv`` here."""
    env = os.environ.get(LEDGER_ENV)
    return Path(env) if env else LEDGER_DEFAULT


def _commit() -> str:
    """The project's git HEAD when askhelp runs from its checkout, else its version."""
    root = Path(__file__).resolve().parents[2]
    if (root / ".git").exists():
        try:
            res = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True,
                                 timeout=10)
            if res.returncode == 0 and res.stdout.strip():
                return res.stdout.strip()
        except (OSError, subprocess.SubprocessError):
            pass
    try:
        from importlib.metadata import version

        return f"askhelp {version('askhelp')}"
    except Exception:  # not installed: no version to give
        return "unknown"


_ABSOLUTE = re.compile(r"(?:^|(?<=[=:,\s]))/[^\s:,=]*")
"""An absolute path, alone or inside an argument (``--out=/x``, ``nav:/x/nav.pt``)."""


def shown_text(text: str, cwd: Path | None = None) -> str:
    """``text`` with every absolute path in it made relative to ``cwd`` when below it,
    else cut to its last part: the ledger names no machine's folders."""
    cwd = Path.cwd() if cwd is None else cwd

    def shown(m: re.Match) -> str:
        p = Path(m.group(0))
        try:
            return p.relative_to(cwd).as_posix() or "."
        except ValueError:
            return f".../{p.name}"

    return _ABSOLUTE.sub(shown, text)


def shown_command(argv: Sequence[str] | None = None, cwd: Path | None = None) -> str:
    """``sys.argv`` as the ledger writes it: ``askhelp ...`` for the command line (however
    it was started), the program's bare name otherwise, paths relative to ``cwd``."""
    argv = list(sys.argv if argv is None else argv)
    cwd = Path.cwd() if cwd is None else cwd
    if not argv:
        return ""
    prog = Path(argv[0]).name
    if prog in ("cli.py", "__main__.py") or prog.startswith("askhelp"):
        prog = "askhelp"
    return " ".join([prog] + [shown_text(a, cwd) for a in argv[1:]])


def record_test_look(what: str, *, path: Path | None = None) -> Path:
    """Append one line to the ledger (created with its header when new): the time (UTC),
    the commit, the command and ``what`` was evaluated. One write of the whole line to a
    file opened for appending, flushed to disk, so concurrent runs do not interleave."""
    path = ledger_path() if path is None else path
    path.parent.mkdir(parents=True, exist_ok=True)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    new = not path.exists() or path.stat().st_size == 0
    if new:
        w.writerow(LEDGER_COLUMNS)
    w.writerow([datetime.now(timezone.utc).isoformat(timespec="seconds"), _commit(), shown_command(), shown_text(what)])
    with open(path, "a", newline="") as f:
        f.write(buf.getvalue())
        f.flush()
        os.fsync(f.fileno())
    return path
