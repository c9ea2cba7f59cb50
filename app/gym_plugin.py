"""Gymnasium's plugin loading, for the ids that askhelp registers.

Gymnasium 0.26–0.29 ran every ``gymnasium.envs`` entry point when it was imported, so an
installed package's environments were one ``gymnasium.make("ns/Id-v0")`` away. Gymnasium
1.x dropped that loop, and a bare id then fails with ``NamespaceNotFound`` unless the
user first imports the package that registers it. The install ships a one-line
``askhelp-gymnasium.pth`` (see ``setup.py``) that calls :func:`install` when the
interpreter starts: it waits for gymnasium to be imported and, right after its module
has run, calls askhelp's own ``gymnasium.envs`` entry point. Nothing is imported at start
but this module, and interpreters that never import gymnasium pay nothing more.
"""

from __future__ import annotations

import importlib.abc
import sys
from types import ModuleType

DISTRIBUTION = "askhelp"
"""Whose ``gymnasium.envs`` entry points are run (other packages' plugins are theirs)."""


def register_plugins() -> None:
    """Runs askhelp's ``gymnasium.envs`` entry points, as Gymnasium 0.29 did for all of
    them. A plugin that fails is logged, never raised: an import of gymnasium must not
    break because askhelp's environment could not be registered. (Imports here, not at the
    top: this module is imported by every interpreter of the environment it is installed in.)"""
    import logging
    from importlib.metadata import entry_points

    for ep in entry_points(group="gymnasium.envs"):
        if ep.dist is not None and ep.dist.name != DISTRIBUTION:
            continue
        if _importing(ep.module):  # the plugin's own import pulled gymnasium in: it registers
            continue  # when it finishes (app.sim calls register_envs at its end)
        try:
            ep.load()()
        except Exception:
            logging.getLogger(__name__).exception("gymnasium plugin %s (%s) failed", ep.name, ep.value)


def _importing(module: str) -> bool:
    """Whether ``module`` is being imported right now (in ``sys.modules``, not done)."""
    mod = sys.modules.get(module)
    return mod is not None and bool(getattr(getattr(mod, "__spec__", None), "_initializing", False))


class _AfterGymnasium(importlib.abc.MetaPathFinder):
    """Finds ``gymnasium`` through the other finders and wraps its loader so that the
    plugins register once the package has been executed; then steps aside."""

    def __init__(self) -> None:
        self.done = False

    def find_spec(self, fullname: str, path=None, target: ModuleType | None = None):
        if fullname != "gymnasium" or self.done:
            return None
        self.done = True
        for finder in sys.meta_path:
            if finder is self or not hasattr(finder, "find_spec"):
                continue
            spec = finder.find_spec(fullname, path, target)
            if spec is not None:
                break
        else:
            return None
        loader = spec.loader
        if loader is None or not hasattr(loader, "exec_module"):
            return spec
        run = loader.exec_module

        def exec_module(module: ModuleType) -> None:
            run(module)
            register_plugins()

        loader.exec_module = exec_module  # type: ignore[method-assign]
        return spec


def install() -> None:
    """Registers askhelp's environments as soon as gymnasium is imported (at once if it
    already is). Called from the installed ``.pth`` file; safe to call again."""
    if "gymnasium" in sys.modules:
        register_plugins()
        return
    if not any(isinstance(f, _AfterGymnasium) for f in sys.meta_path):
        sys.meta_path.insert(0, _AfterGymnasium())


__all__ = ["install", "register_plugins"]
