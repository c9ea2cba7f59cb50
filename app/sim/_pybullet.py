"""pybullet, imported without its "pybullet build time" banner.

The banner is printed by the C extension straight to file descriptor 1, where it
would corrupt the CLI's JSON output, so fd 1 is pointed at /dev/null for the import.
"""

from __future__ import annotations

import os
import sys


def _import_quietly():
    try:
        sys.stdout.flush()
        saved = os.dup(1)
    except (OSError, ValueError):
        import pybullet

        return pybullet
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        import pybullet
    finally:
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)
    return pybullet


pb = _import_quietly()
