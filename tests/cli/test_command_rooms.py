"""A command reads its options, calls the one function of the room that owns the work, and
prints what it returns; the room's errors become one clear message with the command's exit
status. These pin the parts of that contract a quick run does not reach: a refusal raised
while the lines are read (improve's ``--ship``) keeps the lines already printed and its own
exit status, and an option of the command's own keeps its place among a settings class's."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from pathlib import Path

import typer
from typer.testing import CliRunner

from app.cli import app
from app.cli.common import Ray
from app.cli.options import Given, options_from
from app.tools.setting_field import setting


def _improve_returning(lines: Iterator[str]):
    def improve(options, command=None):
        return lines
    return improve


def test_a_pair_that_does_not_ship_exits_1_after_the_rows_and_bad_input_exits_2(monkeypatch):
    import app.experiments.improve_command as room

    def rows_then_refusal() -> Iterator[str]:
        yield '{"round": 0}'
        raise ValueError("not shipped: no round after round 0")

    monkeypatch.setattr(room, "improve", _improve_returning(rows_then_refusal()))
    res = CliRunner().invoke(app, ["improve", "--ship"])
    assert res.exit_code == 1, res.output
    assert res.stdout == '{"round": 0}\n'
    assert "error: not shipped: no round after round 0" in res.stderr

    def refused(options, command=None):
        raise ValueError("--split val: improve learns from where it is deployed; val and transfer are only measured")

    monkeypatch.setattr(room, "improve", refused)
    res = CliRunner().invoke(app, ["improve", "--split", "val"])
    assert res.exit_code == 2 and "error: --split val: improve learns" in res.stderr


def test_improve_refuses_before_any_work_what_it_may_not_learn_from():
    from app.experiments.improve_command import ImproveOptions, improve_config

    for options, said in ((ImproveOptions(split="test"), "the test split is sealed"),
                          (ImproveOptions(split="transfer"), "val and transfer are only measured"),
                          (ImproveOptions(stop_check_thresholds="0.9,x"), "expected numbers such as 0.95,0.97"),
                          (ImproveOptions(stop_check_thresholds="0.9,1"), "each threshold must lie between 0 and 1")):
        try:
            improve_config(options)
        except ValueError as exc:
            assert said in str(exc)
        else:
            raise AssertionError(f"{options} was not refused")
    cfg = improve_config(ImproveOptions(nav=None, stop_check_thresholds="0.96", work_dir=Path("w")))
    assert (cfg.nav, cfg.stop_check_thresholds, cfg.work_dir) == ("", (0.96,), "w")


def test_calibration_says_each_thresholds_figures_and_what_each_target_certifies(tmp_path):
    from app.experiments.calibration import calibrated

    cal = {"thresholds": [0.0, 0.01], "success": [[1, 1]] * 40 + [[1, 0]] * 2,
           "per_threshold": [{"ask": 0.0, "success": 1.0, "operator_seconds_per_episode": 61.25},
                             {"ask": 0.01, "success": 0.952, "operator_seconds_per_episode": 20.0}]}
    lines = list(calibrated(cal, tmp_path / "gate-cf.pt", tmp_path / "runs", workers=1, default=False))
    assert lines[:2] == ["ask > 0      success 1.000  operator 61.2 s/ep",
                         "ask > 0.01   success 0.952  operator 20.0 s/ep"]
    assert [line.split(" -> ")[0] for line in lines[2:5]] == ["calibrated:0.85", "calibrated:0.9", "calibrated:0.95"]
    assert lines[5] == f"wrote {tmp_path / 'gate-cf-calibration.json'}"


@dataclasses.dataclass(frozen=True)
class _Runs:
    episodes: int = setting(1, "episodes", min=1)
    workers: int = setting(1, "processes", min=1)
    label: str = setting("", "what to call it")


def test_an_own_option_is_listed_after_the_field_it_is_placed_after():
    toy = typer.Typer(add_completion=False)

    @toy.command()
    @options_from(_Runs, after={"ray": "workers"})
    def main(given: Given[_Runs], ray: Ray = None, loud: bool = False) -> None:
        typer.echo(f"{given.over(_Runs())} {ray} {loud}")

    order = [p.name for p in typer.main.get_command(toy).params]
    assert order == ["episodes", "workers", "ray", "label", "loud"]
    res = CliRunner().invoke(toy, ["--ray", "local", "--label", "x"])
    assert res.exit_code == 0 and res.stdout.strip() == f"{_Runs(label='x')} local False"
