"""The console's settings, each written once: the options of ``askhelp console`` (their
defaults, help and limits) and the bounds of the autonomous step rate.

The command line derives its options from :class:`ConsoleOptions`; the API's body
model, the session's check and the page's slider all read :data:`STEP_RATE`, so none
of them can accept a rate another refuses. The module imports nothing heavy, so the
command line can read it before it decides to start any server.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from app.fleets.dealing import MAX_ROBOTS
from app.tools.setting_field import setting


@dataclass(frozen=True)
class StepRateRange:
    """Autonomous steps per second the operator may choose."""

    min_hz: float = 0.2
    max_hz: float = 30.0
    default_hz: float = 4.0
    slider_step_hz: float = 0.2
    """The page's slider moves in these steps (min, default and max lie on them)."""

    def check(self, hz: float) -> float:
        if not (self.min_hz <= hz <= self.max_hz):
            raise ValueError(f"step rate must be between {self.min_hz:g} and {self.max_hz:g} steps per second")
        return float(hz)

    def for_page(self) -> dict[str, float]:
        """What the page's slider needs, in its script's spelling."""
        return {"min": self.min_hz, "max": self.max_hz, "step": self.slider_step_hz, "default": self.default_hz}


STEP_RATE = StepRateRange()




ROBOT_PROCESSES = ("auto", "on", "off")


def robot_place(mode: str, robots: int, ray: bool = False) -> str:
    """Where each robot of a fleet of ``robots`` runs under ``--robot-processes mode``
    (app.console.robot.world.PLACES): a process of its own, or with ``--ray`` (``ray``)
    a Ray actor; ``here``, the console's process, for ``off`` and a lone robot on ``auto``."""
    if mode not in ROBOT_PROCESSES:
        raise ValueError(f"--robot-processes must be one of {', '.join(ROBOT_PROCESSES)}, got {mode!r}")
    if ray:
        return "ray"
    return "process" if mode == "on" or (mode == "auto" and robots > 1) else "here"


@dataclass
class ConsoleOptions:
    """Every option of ``askhelp console``."""

    scenario: Path | None = setting(None, "scenario file or folder (default: the 14 fixed transfer episodes)")
    split: str | None = setting(None, "a bundled split instead of --scenario")
    agent: str | None = setting(None, "default: the nav policy the gate was fitted to (expert if none is shipped)")
    gate: str | None = setting(None, "default: the shipped default pair's gate (see the docs, \"The operator console\")")
    target: float | None = setting(None, "a success target: the gate (the default, or an adaptive one) calibrates "
                                         "its ask threshold online to keep it, each robot from its own episodes "
                                         "(adaptive:TARGET; with --protocol or --resume, from the next episode on)",
                                   min=0.01, max=0.99)
    takeover: str | None = setting(None, "per-step, or sustained[:min=N]: how long help lasts once asked "
                                         "(default: the default gate's)")
    host: str = setting("127.0.0.1", "bind address of the console (off loopback, reading needs the viewer or the "
                                      "driving token, driving the driving token)")
    port: int = setting(8000, "the console's port (open this one; the page reaches viser through it)")
    viser_port: int = setting(0, "viser's own port, on 127.0.0.1 whatever --host says, behind the console "
                                 "(0: any free port)", min=0, max=65535)
    db: Path = setting(Path("runs/console.db"), "SQLite recording")
    episodes: int | None = setting(None, "how many episodes (default: all in the scenario)", min=1)
    seed: int = setting(0, "same seed, same episodes and same randomness")
    step_rate_hz: float = setting(STEP_RATE.default_hz, "autonomous steps per second",
                                  min=STEP_RATE.min_hz, max=STEP_RATE.max_hz)
    robots: int | None = setting(None, "robots under one operator, each playing its share of the episodes "
                                       "(dealt out round-robin; default 1, or the protocol's robots:)",
                                 min=1, max=MAX_ROBOTS)
    queue: str | None = setting(None, "help queue order with several robots: oldest (the robot waiting longest "
                                      "first), uncertain (the lowest gate certainty c_t first) or cur "
                                      "(Fleet-DAgger's C.U.R.: collided or stuck first, then the most uncertain, "
                                      "then the riskiest); default oldest, or the protocol's queue:")
    robot_processes: str = setting("auto", "where the robots' simulators and policies run: on (a process per "
                                           "robot), off (in the console's process) or auto (a process per robot "
                                           "once there are several)")
    ray: str | None = setting(None, "every robot's simulator and policies in a Ray actor on this cluster instead of "
                                    "a local process: auto (the cluster this machine is part of), local (start one "
                                    "here) or the head's host:port; needs Ray (the ray extra)")
    token: str | None = setting(None, "driving token (generated when bound off loopback)")
    viewer_token: str | None = setting(None, "viewer token: watch and read, never drive (generated beside the "
                                             "driving token)")
    resume: str | None = setting(None, "continue a recorded session, with every unfinished robot of its fleet: its "
                                       "id, or 'latest' (the newest unfinished)")
    protocol: Path | None = setting(None, "a study protocol (scenarios/studies/*.yaml)")
    participant: str | None = setting(None, "participant id (needed with --protocol)")
    studies: Path | None = setting(None, "protocols the coordinator offers (default scenarios/studies)")
    allow_origin: tuple[str, ...] = setting((), "another origin whose pages may drive (a reverse proxy's "
                                                "https://host); repeatable")
    allow_host: tuple[str, ...] = setting((), "another Host name the console answers to; repeatable")
