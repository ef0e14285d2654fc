"""The registry of task worlds.

Each world module registers its :class:`~worlds.base.World` subclass once, with
:func:`register`. Tests, docs, the CLI and the Gymnasium wrappers iterate over
:func:`all_worlds` so that a new world joins everything by being registered.
"""

from __future__ import annotations

import importlib
from typing import Any, TypeVar

from worlds.base import World
from worlds.errors import UnknownWorldError

#: The world modules, in the seed's order (chapter 1, then chapter 5).
WORLD_MODULES: tuple[str, ...] = (
    "worlds.two_rooms",
    "worlds.name_tags",
    "worlds.blocks",
    "worlds.green_box",
    "worlds.binary_add",
    "worlds.keyed_rooms",
    "worlds.hanoi",
    "worlds.box_inspection",
)

_REGISTRY: dict[str, type[World[Any]]] = {}

WorldClass = TypeVar("WorldClass", bound=type[World[Any]])


def register(cls: WorldClass) -> WorldClass:
    """Class decorator adding a world to the registry under ``cls.name``.

    Raises:
        ValueError: If another class already took the name.
    """
    existing = _REGISTRY.get(cls.name)
    if existing is not None and existing is not cls:
        raise ValueError(f"world name {cls.name!r} is registered twice")
    _REGISTRY[cls.name] = cls
    return cls


def _load_all() -> None:
    for module in WORLD_MODULES:
        importlib.import_module(module)


def all_worlds() -> list[type[World[Any]]]:
    """Return every registered world class, in :data:`WORLD_MODULES` order."""
    _load_all()
    order = {module: i for i, module in enumerate(WORLD_MODULES)}
    return sorted(_REGISTRY.values(), key=lambda cls: order.get(cls.__module__, len(order)))


def world_names() -> list[str]:
    """Return the registered world names, in the seed's order."""
    return [cls.name for cls in all_worlds()]


def get_world(name: str) -> type[World[Any]]:
    """Return the world class registered as ``name``.

    Raises:
        UnknownWorldError: Naming the valid worlds.
    """
    _load_all()
    try:
        return _REGISTRY[name]
    except KeyError:
        raise UnknownWorldError(name, world_names()) from None
