"""One place that configures stdlib logging for the ``askhelp`` command and its servers.

Modules log to ``logging.getLogger(__name__)`` and never configure anything; the CLI
calls :func:`setup_logging` once per process. Messages go through ``tqdm.write`` so
they never tear a progress bar apart, and INFO lines carry no prefix, so a command's
own progress reads as before while warnings and errors say what they are.
"""

from __future__ import annotations

import logging
import sys
from pathlib import Path
from typing import TextIO

LEVELS = ("debug", "info", "warning", "error", "critical")
OWN_PACKAGES = ("app", "policies")
"""Loggers that follow ``--log-level`` all the way down; every other library's logger
stays at WARNING, so ``--log-level debug`` shows askhelp's detail, not matplotlib's."""
FILE_FORMAT = "%(asctime)s %(levelname)s %(name)s [%(threadName)s]: %(message)s"

_HANDLER_MARK = "_askhelp_handler"


class _TerminalFormatter(logging.Formatter):
    def format(self, record: logging.LogRecord) -> str:
        text = super().format(record)
        if record.levelno == logging.INFO:
            return text
        return f"{record.levelname.lower()}: {record.name}: {text}"


class _TqdmStreamHandler(logging.StreamHandler):
    """A stream handler that clears any progress bar before writing and redraws it after."""

    def emit(self, record: logging.LogRecord) -> None:
        try:
            from tqdm import tqdm

            tqdm.write(self.format(record), file=self.stream)
            self.flush()
        except Exception:  # noqa: BLE001 - logging.Handler's contract: report, never raise
            self.handleError(record)


class _UTCFileFormatter(logging.Formatter):
    """File lines stamped in ISO 8601 UTC, the same clock the recording's CSVs use."""

    def formatTime(self, record: logging.LogRecord, datefmt: str | None = None) -> str:
        from datetime import UTC, datetime

        return datetime.fromtimestamp(record.created, UTC).isoformat(timespec="milliseconds")


def parse_level(level: str | int) -> int:
    if isinstance(level, int):
        return level
    name = level.strip().lower()
    if name not in LEVELS:
        raise ValueError(f"log level {level!r}: choose from {', '.join(LEVELS)}")
    return getattr(logging, name.upper())


def setup_logging(level: str | int | None = None, *, stream: TextIO | None = None,
                  log_file: str | Path | None = None) -> None:
    """Configure the root logger: a terminal handler at ``level`` on ``stream`` (stderr
    unless told), and optionally a file handler. Calling it again replaces what an
    earlier call installed (``level=None`` keeps the level), so a command can move the
    terminal output or add a file after the global option was applied.

    The file always records INFO and above even when the terminal shows less: it is
    the record kept beside a recording, read after the fact."""
    root = logging.getLogger()
    previous = getattr(root, "_askhelp_level", logging.INFO)
    terminal_level = previous if level is None else parse_level(level)
    for h in [h for h in root.handlers if getattr(h, _HANDLER_MARK, False)]:
        root.removeHandler(h)
        if isinstance(h, logging.FileHandler):
            h.close()
    term = _TqdmStreamHandler(stream or sys.stderr)
    term.setLevel(terminal_level)
    term.setFormatter(_TerminalFormatter("%(message)s"))
    setattr(term, _HANDLER_MARK, True)
    root.addHandler(term)
    own_level = terminal_level
    if log_file is not None:
        path = Path(log_file)
        path.parent.mkdir(parents=True, exist_ok=True)
        fh = logging.FileHandler(path, encoding="utf-8")
        file_level = min(terminal_level, logging.INFO)
        fh.setLevel(file_level)
        fh.setFormatter(_UTCFileFormatter(FILE_FORMAT))
        setattr(fh, _HANDLER_MARK, True)
        root.addHandler(fh)
        own_level = min(own_level, file_level)
    root.setLevel(max(own_level, logging.WARNING))
    for name in OWN_PACKAGES:
        logging.getLogger(name).setLevel(own_level)
    root._askhelp_level = terminal_level  # type: ignore[attr-defined]
    logging.captureWarnings(True)
    logging.getLogger(__name__).debug("logging at %s%s", logging.getLevelName(terminal_level),
                                      f", and to {log_file}" if log_file else "")


def log_file_beside(db: str | Path) -> Path:
    """The console's log file: ``runs/console.db`` logs to ``runs/console.log``."""
    db = Path(db)
    log = db.with_suffix(".log")
    return log if log != db else db.with_name(db.name + ".log")
