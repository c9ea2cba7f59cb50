"""What counts as this machine on the network.

The console refuses foreign ``Host`` headers unless bound beyond loopback, and a Ray
cluster on loopback must advertise 127.0.0.1 rather than the network interface's
address: both ask the same question, answered once here.
"""

from __future__ import annotations

import ipaddress


def is_loopback(host: str) -> bool:
    """Whether ``host`` (a name or an IP address, without a port) is this machine's loopback."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False
