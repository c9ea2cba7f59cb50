"""Command-line options come from the settings dataclasses: each field with help text is
an option with that field's default, help and limits, and a command sees only what was
given on the command line."""

from __future__ import annotations

import dataclasses
import os

import typer
from typer.testing import CliRunner

from app.cli import app
from app.cli.options import Given, options_from
from app.console.settings import STEP_RATE, ConsoleOptions
from app.tools.setting_field import HELP, setting
from policies.gate.ppo_config import GatePPOConfig
from policies.nav.imitation_config import ImitationConfig
from tests.conftest import EXAMPLE


def help_text(*command: str) -> str:
    """The command's ``--help``, its table borders and line wraps taken out."""
    res = CliRunner().invoke(app, [*command, "--help"], env={"COLUMNS": "250"})
    assert res.exit_code == 0, res.output
    return " ".join(res.output.replace("│", " ").split())


def assert_lists_fields(text: str, cls: type, flags: dict[str, str], skip: tuple[str, ...] = ()) -> None:
    for f in dataclasses.fields(cls):
        if not f.metadata.get(HELP) or f.name in skip:
            continue
        flag = flags.get(f.name, "--" + f.name.replace("_", "-"))
        assert f" {flag} " in text, flag
        default = f.default
        if default is None or default == ():
            assert f.metadata[HELP] in text, f.name
        else:
            if isinstance(default, bool):  # typer shows a switch's default as the flag that gives it
                shown = flag.removeprefix("--") if default else "no-" + flag.removeprefix("--")
            else:
                shown = ", ".join(map(str, default)) if isinstance(default, tuple) else default
            assert f"{f.metadata[HELP]} [default: {shown}]" in text, f.name


def test_console_help_lists_every_console_option_with_its_default():
    text = help_text("console")
    assert_lists_fields(text, ConsoleOptions, {"step_rate_hz": "--step-rate"})
    assert f"{STEP_RATE.min_hz}<=x<={STEP_RATE.max_hz}" in text  # the bounds the API enforces too
    for flag in ("--viser-port", "--allow-origin", "--allow-host", "--step-rate"):  # as the README spells them
        assert f" {flag} " in text


def test_train_help_lists_the_config_fields_with_their_defaults():
    gate = help_text("train", "gate")
    assert_lists_fields(gate, GatePPOConfig, {"nav_checkpoint": "--nav"})
    for flag in ("--lambda-h", "--total-steps", "--distance-mode", "--out", "--work-dir", "--no-resume", "--tiny"):
        assert f" {flag} " in gate
    nav = help_text("train", "nav")
    assert_lists_fields(nav, ImitationConfig, {})
    for flag in ("--stage", "--work-dir", "--no-resume", "--tiny"):
        assert f" {flag} " in nav
    assert " --split " not in nav and " --split " not in gate  # the train split only


@dataclasses.dataclass(frozen=True)
class _Toy:
    rate: float = setting(1.5, "a rate", min=0.0)
    names: tuple[str, ...] = setting((), "repeatable")
    label: str | None = setting(None, "optional")
    hidden: int = 7


def test_a_command_receives_only_the_fields_given():
    toy = typer.Typer()
    seen: list[tuple[_Toy, bool]] = []

    @toy.command()
    @options_from(_Toy, flags={"rate": "--hz"})
    def main(given: Given[_Toy], loud: bool = typer.Option(False)) -> None:
        seen.append((given.over(_Toy(rate=9.0)), loud))

    runner = CliRunner()
    assert runner.invoke(toy, ["--names", "a", "--names", "b", "--loud"]).exit_code == 0
    assert runner.invoke(toy, ["--hz", "2.5", "--label", "x"]).exit_code == 0
    assert seen == [(_Toy(rate=9.0, names=("a", "b")), True), (_Toy(rate=2.5, label="x"), False)]
    refused = runner.invoke(toy, ["--hz", "-1"])
    assert refused.exit_code == 2  # the field's limit
    assert runner.invoke(toy, ["--hidden", "3"]).exit_code == 2  # no help text: no option


def test_batch_commands_lower_their_cpu_priority_and_the_console_s_helpers_do_not(tmp_path):
    """A batch command gives way to a console on the same machine (app.tools.batch_priority):
    ``--nice N`` lowers its priority by N, as the OS reports it back; a check does not."""
    import subprocess
    import sys

    def debug_log(*args: str) -> str:
        res = subprocess.run([sys.executable, "-m", "app.cli", "--log-level", "debug", *args], capture_output=True,
                             text=True, timeout=300, check=True, cwd=tmp_path)
        return res.stderr

    base = os.nice(0)
    ran = debug_log("--nice", "7", "run", "--split", "train", "--episodes", "1", "--out", str(tmp_path / "r"))
    from app.tools.batch_priority import autogroups_on

    # where the kernel shares the CPU between sessions first, the run moved into its own and lowered it
    group = " in a session of its own at autogroup nice 7" if autogroups_on() else ""
    assert f"run runs at nice {min(19, base + 7)}{group} (--nice / ASKHELP_NICE)" in ran
    checked = debug_log("--nice", "7", "scenarios", "validate", str(EXAMPLE))
    assert "runs at nice" not in checked
    assert "runs at nice" not in debug_log("--nice", "0", "run", "--split", "train", "--episodes", "1",
                                           "--out", str(tmp_path / "r0"))
