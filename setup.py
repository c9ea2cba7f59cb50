"""Build hooks that pyproject.toml cannot declare: the one-line ``.pth`` file that gives
``gymnasium.make("askhelp/PointNav-v0")`` without an import (``app/gym_plugin.py`` says
why), placed at the top of site-packages by a wheel and by an editable install alike.
Everything else about the package is in pyproject.toml."""

from __future__ import annotations

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.command.editable_wheel import editable_wheel

PTH_NAME = "askhelp-gymnasium.pth"
PTH_LINE = "import app.gym_plugin; app.gym_plugin.install()\n"


class BuildPyWithPth(build_py):
    """A wheel's files come from ``build_lib``; the ``.pth`` goes at its top."""

    def run(self) -> None:
        super().run()
        target = Path(self.build_lib) / PTH_NAME
        target.write_text(PTH_LINE)

    def get_outputs(self, include_bytecode: bool = True) -> list[str]:
        return [*super().get_outputs(include_bytecode), str(Path(self.build_lib) / PTH_NAME)]


class EditableWheelWithPth(editable_wheel):
    """An editable wheel holds only the finder setuptools writes; the ``.pth`` is added
    beside it. ``_select_strategy`` is setuptools' own seam for what the wheel holds;
    should a later setuptools drop it, editable installs lose only this convenience."""

    def _select_strategy(self, *args, **kwargs):
        inner = super()._select_strategy(*args, **kwargs)

        class WithPth:
            def __enter__(self):
                inner.__enter__()
                return self

            def __exit__(self, *exc) -> None:
                inner.__exit__(*exc)

            def __call__(self, wheel, files, mapping) -> None:
                inner(wheel, files, mapping)
                wheel.writestr(PTH_NAME, PTH_LINE)

        return WithPth()


cmdclass: dict[str, type] = {"build_py": BuildPyWithPth}
if hasattr(editable_wheel, "_select_strategy"):
    cmdclass["editable_wheel"] = EditableWheelWithPth

setup(cmdclass=cmdclass)
