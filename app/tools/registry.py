"""Named factories, built from a ``NAME`` or ``NAME:ARG`` spec: the agents and the gates.

A registry imports none of its plugins. Built-ins register in the module that defines
them; a package that adds more (the learned policies in :mod:`policies`) declares them
as entry points in its ``pyproject.toml``, and they are imported only when a spec names
one. So the layers below never import the layers above them, and building ``random``
or ``never`` does not pay for importing torch.
"""

from __future__ import annotations

from collections.abc import Callable
from importlib.metadata import EntryPoint, entry_points
from typing import Generic, TypeVar

ConfigT = TypeVar("ConfigT")
T = TypeVar("T")


class Registry(Generic[ConfigT, T]):
    """Factories by name; each is called as ``factory(arg, config)``, where ``arg`` is
    the text after the first ``:`` of the spec (``None`` when there is none)."""

    def __init__(self, kind: str, group: str) -> None:
        self.kind = kind
        self.group = group
        self._factories: dict[str, Callable[[str | None, ConfigT], T]] = {}

    def register(self, name: str, factory: Callable[[str | None, ConfigT], T]) -> None:
        self._factories[name] = factory

    def names(self) -> list[str]:
        """Every name a spec may use: the registered ones and the declared plugins
        (read from the package metadata, without importing them)."""
        return sorted(set(self._factories) | set(self._plugins()))

    def build(self, spec: str, config: ConfigT) -> T:
        """The product of ``NAME`` or ``NAME:ARG``. An unknown name is a ``ValueError``
        that lists the known ones, so a mistyped ``--agent`` or ``--gate`` says what to
        type; a plugin that fails to import raises its own error, not "unknown"."""
        name, _, arg = spec.partition(":")
        factory = self._factories.get(name) or self._load(name)
        if factory is None:
            raise ValueError(f"unknown {self.kind} {spec!r}; choose from {', '.join(self.names())}")
        return factory(arg or None, config)

    def _plugins(self) -> dict[str, EntryPoint]:
        found: dict[str, EntryPoint] = {}
        for ep in entry_points(group=self.group):
            found.setdefault(ep.name, ep)  # the first on the path wins, as it does for imports
        return found

    def _load(self, name: str) -> Callable[[str | None, ConfigT], T] | None:
        ep = self._plugins().get(name)
        if ep is None:
            return None
        factory = ep.load()
        self._factories[name] = factory
        return factory
