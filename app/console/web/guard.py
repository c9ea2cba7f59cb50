"""Which browsers may drive the console: the `Host` and `Origin` rules.

On loopback the console needs no token, so the browser itself is the only thing that
tells a page the operator opened from any other page they have open. Two rules close
the two ways in:

- **Host**: a DNS-rebinding page (``evil.example`` resolving to 127.0.0.1) reaches the
  server with its own name in ``Host``; only the console's names are served, so such a
  page can read nothing (participants' data included).
- **Origin**: a cross-site page can still *send* to 127.0.0.1 (a form POST, a
  ``fetch`` with ``no-cors``, a WebSocket). Browsers always name the sending page's
  origin on those, so every state-changing request and every WebSocket must come from
  the console's own origin (or one allowed on purpose, such as a reverse proxy).
  A request with no ``Origin`` at all does not come from a web page (curl, a script,
  the tests' scripted operator) and is let through; the token still applies off loopback.
"""

from __future__ import annotations

import socket
from dataclasses import dataclass, field
from urllib.parse import urlsplit

LOOPBACK_NAMES = ("127.0.0.1", "localhost", "::1")
SAFE_METHODS = frozenset({"GET", "HEAD", "OPTIONS"})


def default_hosts(bind_host: str, extra: tuple[str, ...] = ()) -> list[str]:
    """The names the console answers to: loopback, the address it is bound to, the
    machine's name when bound to every interface (the URL it prints), and ``extra``."""
    hosts = list(LOOPBACK_NAMES)
    if bind_host in ("0.0.0.0", "::"):
        hosts.append(socket.gethostname())
    elif bind_host not in hosts:
        hosts.append(bind_host)
    hosts += [h for h in extra if h not in hosts]
    return hosts


def _normalise_origin(origin: str) -> str | None:
    """``scheme://host[:port]`` in lower case, or None if it is not an http(s) origin."""
    try:
        parts = urlsplit(origin.strip())
        port = parts.port
    except ValueError:
        return None
    if parts.scheme not in ("http", "https") or not parts.hostname or parts.path not in ("", "/"):
        return None
    host = parts.hostname.lower()
    if ":" in host:
        host = f"[{host}]"
    default = 80 if parts.scheme == "http" else 443
    return f"{parts.scheme}://{host}" + (f":{port}" if port and port != default else "")


@dataclass
class OriginPolicy:
    """Same origin as the page the console served, plus ``allowed`` (``--allow-origin``)."""

    allowed: tuple[str, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        bad = [o for o in self.allowed if _normalise_origin(o) is None]
        if bad:
            raise ValueError(f"--allow-origin wants scheme://host[:port], got {', '.join(map(repr, bad))}")
        self._allowed = {_normalise_origin(o) for o in self.allowed}

    def allows(self, origin: str | None, host_header: str | None) -> bool:
        """True for no ``Origin`` (not a browser page), the console's own origin (the
        ``Host`` the request was sent to, already checked against the served names)
        and the deliberately allowed ones. ``Origin: null`` (sandboxed frames, files)
        is refused."""
        if origin is None:
            return True
        norm = _normalise_origin(origin)
        if norm is None:
            return False
        if norm in self._allowed:
            return True
        if not host_header:
            return False
        return norm in {_normalise_origin(f"{scheme}://{host_header}") for scheme in ("http", "https")}
