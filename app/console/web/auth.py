"""Who may read the console and who may drive it: two rights, two secrets.

Bound to loopback with no token, the console asks for none: whoever can reach
127.0.0.1 from this machine drives (the ``Host`` and ``Origin`` rules of
:mod:`app.console.web.guard` still keep other web pages out). Otherwise, and whenever
a token is given, there are two secrets:

- the **driving token**: read and drive;
- the **viewer token**: read only (the state, the frames, the CSVs and exports, the
  coordinator's views, study reports), for someone who watches a session.

A request shows one in the ``x-askhelp-token`` header, in the ``token`` query
parameter (a link), or in the **session cookie** a page gets on its first visit with
``?token=``: the page is then sent on to its own address without the token (as
Jupyter does), so the token stays out of the browser's history, screenshots and links
shared from the address bar. The cookie is HttpOnly (no script reads it) and
SameSite=Strict (no other site's page sends it), and holds an HMAC of the token, not
the token itself.

Participants' data is the reason for the first right: off loopback, a per-episode CSV
is no one's to download without a token.
"""

from __future__ import annotations

import hashlib
import hmac
import logging
import secrets
from dataclasses import dataclass
from enum import IntEnum

HEADER = "x-askhelp-token"
QUERY = "token"
COOKIE = "askhelp-session"
_COOKIE_MESSAGE = b"askhelp console session"


class Right(IntEnum):
    """What a request may do; each right includes the ones below it."""

    NONE = 0
    VIEW = 1
    DRIVE = 2


def token_matches(given: str | None, token: str | None) -> bool:
    """Constant-time, and on bytes: ``compare_digest`` refuses non-ASCII str, which a
    client may well send."""
    return bool(given) and token is not None and \
        secrets.compare_digest(given.encode("utf-8", "replace"), token.encode("utf-8"))


@dataclass(frozen=True)
class Secrets:
    """The console's two tokens. Both None: loopback, everyone drives."""

    drive: str | None = None
    view: str | None = None

    def __post_init__(self) -> None:
        if self.view is not None and self.drive is None:
            raise ValueError("a viewer token needs a driving token beside it")
        if self.view is not None and self.view == self.drive:
            raise ValueError("the viewer token must differ from the driving token")

    @classmethod
    def for_console(cls, drive: str | None, view: str | None, loopback: bool) -> Secrets:
        """The tokens a console bound as told needs: none on loopback unless one is given;
        otherwise both, each generated unless given."""
        if drive is None and view is None and loopback:
            return cls()
        return cls(drive or secrets.token_urlsafe(16), view or secrets.token_urlsafe(16))

    @property
    def needed(self) -> bool:
        """Whether reading needs a token at all."""
        return self.drive is not None

    def right_of_token(self, given: str | None) -> Right:
        if not self.needed:
            return Right.DRIVE
        if token_matches(given, self.drive):
            return Right.DRIVE
        if token_matches(given, self.view):
            return Right.VIEW
        return Right.NONE

    def cookie_for(self, right: Right) -> str:
        """The session cookie's value for ``right``: keyed by that right's token, so the
        viewer's cookie tells nothing of the driving one."""
        key = self.drive if right is Right.DRIVE else self.view
        if key is None or right is Right.NONE:
            raise ValueError(f"no cookie for {right.name}")
        return f"{right.name.lower()}.{hmac.new(key.encode(), _COOKIE_MESSAGE, hashlib.sha256).hexdigest()}"

    def right_of_cookie(self, value: str | None) -> Right:
        if not self.needed:
            return Right.DRIVE
        if not value:
            return Right.NONE
        for right in (Right.DRIVE, Right.VIEW):
            try:
                expected = self.cookie_for(right)
            except ValueError:
                continue
            if secrets.compare_digest(value.encode("utf-8", "replace"), expected.encode()):
                return right
        return Right.NONE

    def right_of(self, header: str | None, query: str | None, cookie: str | None) -> Right:
        """The highest right any of the three credentials gives."""
        if not self.needed:
            return Right.DRIVE
        return max(self.right_of_token(header), self.right_of_token(query), self.right_of_cookie(cookie))

    def words(self) -> tuple[str, ...]:
        """Every secret string a log line must never show: the tokens and the cookies made of them."""
        out = [t for t in (self.drive, self.view) if t]
        for right in (Right.DRIVE, Right.VIEW):
            try:
                out.append(self.cookie_for(right))
            except ValueError:
                pass
        return tuple(out)


MASK = "…"


class KeepOutOfLogs(logging.Filter):
    """A handler filter that writes ``…`` wherever a record would show one of ``words``
    (its message, its arguments, its traceback): whatever logs a URL or a header, the
    console's own lines and uvicorn's alike, no secret reaches the terminal's log lines
    or the log file kept beside the recording."""

    def __init__(self, words: tuple[str, ...]) -> None:
        super().__init__()
        self.words = tuple(w for w in words if w)

    def _mask(self, text: str) -> str:
        for word in self.words:
            text = text.replace(word, MASK)
        return text

    def filter(self, record: logging.LogRecord) -> bool:
        if not self.words:
            return True
        try:
            message = record.getMessage()
        except Exception:  # noqa: BLE001 - a record whose arguments do not fit: logging reports it
            return True
        if any(w in message for w in self.words):
            record.msg, record.args = self._mask(message), None
        if record.exc_info and not record.exc_text:
            record.exc_text = logging.Formatter().formatException(record.exc_info)
        if record.exc_text and any(w in record.exc_text for w in self.words):
            record.exc_text = self._mask(record.exc_text)
        return True
