"""The operator's controls: which keys and gamepad inputs give which action.

Written once, here. The viser side panel's help table and the page's keys overlay are
rendered from it, and the page's script (static/console.js) receives it in its
``window.ASKHELP`` config, so the keys the operator reads about are the keys the page
listens to.
"""

from __future__ import annotations

from dataclasses import dataclass

from app.sim.config import Action

REPEAT_MS = 250
"""A held key or stick repeats its action this often: still one discrete action per
input, as in the paper, without a press for every step of a long corridor."""
STICK_THRESHOLD = 0.5
"""How far the left stick must lean before it counts, so a resting stick's drift gives nothing."""


@dataclass(frozen=True)
class Binding:
    """One action and every input that gives it."""

    action: Action
    label: str
    keys: tuple[str, ...]
    """``KeyboardEvent.code`` values: the key's place on the keyboard, whatever its layout prints there."""
    buttons: tuple[int, ...]
    """Gamepad buttons, numbered as in the Gamepad API's standard mapping."""
    stick: tuple[int, int] | None = None
    """(axis, direction) of the left stick: axis 0 is left-right, 1 is up-down (negative up)."""


BINDINGS = (
    Binding(Action.STOP, "stop (declare arrival)", ("Space", "Enter"), (0,)),
    Binding(Action.MOVE_FORWARD, "move forward", ("ArrowUp", "KeyW"), (12,), (1, -1)),
    Binding(Action.TURN_LEFT, "turn left", ("ArrowLeft", "KeyA"), (14,), (0, -1)),
    Binding(Action.TURN_RIGHT, "turn right", ("ArrowRight", "KeyD"), (15,), (0, 1)),
)
"""In precedence order: a gamepad giving several inputs at once gives the first, so a
press of A stops even while the stick leans."""

HAND_BACK_KEYS = ("KeyR",)
HAND_BACK_BUTTONS = (1,)
"""The operator ends a sustained takeover: R, or gamepad button 1 (B). It moves nothing
itself; the robot drives the next step."""
HAND_BACK_LABEL = "hand control back (a takeover)"

TAKE_NEXT_KEYS = ("Tab",)
TAKE_NEXT_BUTTONS = (4, 5)
"""With several robots, the operator moves to the next robot in the help queue: Tab, or a
gamepad shoulder button (4: left, 5: right). A click on a robot's tile takes that robot."""
TAKE_NEXT_LABEL = "take the next robot asking (several robots)"

KEYS_OVERLAY_KEY = "?"
"""Shows and hides the keys overlay. A ``KeyboardEvent.key`` value, not a code: ``?`` sits
on a different key in every layout, and the operator looks for the character."""
MUTE_KEYS = ("KeyM",)
"""Mutes and unmutes the help-request chime (the sound aid)."""

_KEY_NAMES = {"ArrowUp": "↑", "ArrowDown": "↓", "ArrowLeft": "←", "ArrowRight": "→"}
_BUTTON_NAMES = {0: "A (button 0)", 1: "B (button 1)", 4: "left shoulder (button 4)",
                 5: "right shoulder (button 5)", 12: "d-pad up", 13: "d-pad down", 14: "d-pad left",
                 15: "d-pad right"}
_STICK_NAMES = {(1, -1): "up", (1, 1): "down", (0, -1): "left", (0, 1): "right"}


def key_name(code: str) -> str:
    """How a key code reads on the keyboard: ``KeyW`` is W, ``ArrowUp`` is ↑."""
    return _KEY_NAMES.get(code) or code.removeprefix("Key")


def gamepad_names(binding: Binding) -> list[str]:
    names = [_BUTTON_NAMES.get(b, f"button {b}") for b in binding.buttons]
    if binding.stick is not None:
        names.append(f"left stick {_STICK_NAMES[binding.stick]}")
    return names


def hand_back_gamepad_names() -> list[str]:
    return [_BUTTON_NAMES.get(b, f"button {b}") for b in HAND_BACK_BUTTONS]


def take_next_gamepad_names() -> list[str]:
    return [_BUTTON_NAMES.get(b, f"button {b}") for b in TAKE_NEXT_BUTTONS]


def help_markdown(fleet: bool = False) -> str:
    """The key table for the viser side panel; ``fleet``: with the row for taking the next robot."""
    rows = [f"| {b.label} | {' or '.join(key_name(k) for k in b.keys)} | {' / '.join(gamepad_names(b))} |"
            for b in BINDINGS]
    take = [(f"| {TAKE_NEXT_LABEL} | {' or '.join(key_name(k) for k in TAKE_NEXT_KEYS)} (or a click on its tile) | "
             f"{' / '.join(take_next_gamepad_names())} |")] if fleet else []
    return "\n".join([
        f"**Keys while help is requested** (one action per press; held keys repeat every {REPEAT_MS} ms)", "",
        "| action | keyboard | gamepad |", "|---|---|---|", *rows,
        (f"| {HAND_BACK_LABEL} | {' or '.join(key_name(k) for k in HAND_BACK_KEYS)} | "
         f"{' / '.join(hand_back_gamepad_names())} |"), *take, "",
        (f"Input while the robot drives is ignored. {KEYS_OVERLAY_KEY} shows these keys over the frame; "
         f"{' or '.join(key_name(k) for k in MUTE_KEYS)} mutes the help chime.")])


def for_page() -> dict:
    """The map as the page's script reads it: action names as the API spells them, and
    the names the keys overlay shows."""
    return {"repeatMs": REPEAT_MS, "stickThreshold": STICK_THRESHOLD,
            "bindings": [{"action": b.action.name.lower(), "label": b.label, "keys": list(b.keys),
                          "keyNames": [key_name(k) for k in b.keys], "buttons": list(b.buttons),
                          "gamepadNames": gamepad_names(b),
                          "stick": None if b.stick is None else {"axis": b.stick[0], "direction": b.stick[1]}}
                         for b in BINDINGS],
            "handBack": {"label": HAND_BACK_LABEL, "keys": list(HAND_BACK_KEYS),
                         "keyNames": [key_name(k) for k in HAND_BACK_KEYS], "buttons": list(HAND_BACK_BUTTONS),
                         "gamepadNames": hand_back_gamepad_names()},
            "takeNext": {"label": TAKE_NEXT_LABEL, "keys": list(TAKE_NEXT_KEYS),
                         "keyNames": [key_name(k) for k in TAKE_NEXT_KEYS], "buttons": list(TAKE_NEXT_BUTTONS),
                         "gamepadNames": take_next_gamepad_names()},
            "overlayKey": KEYS_OVERLAY_KEY,
            "mute": {"keys": list(MUTE_KEYS), "keyNames": [key_name(k) for k in MUTE_KEYS]}}
