"""The registry of task worlds.

Each world module registers its :class:`~worlds.base.World` subclass once, with
:func:`register`. Tests, docs, the CLI and the Gymnasium wrappers iterate over
:func:`all_worlds` so that a new world joins everything by being registered.
"""

from __future__ import annotations

import importlib
from typing import Any, TypeVar

from worlds.base import World
from worlds.errors import UnknownVariantError, UnknownWorldError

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

#: Modules adding variants that are classes of their own (:func:`register_variant`).
VARIANT_MODULES: tuple[str, ...] = (
    "worlds.blocks_args",
    "worlds.green_box_args",
    "worlds.blocks_tower",
)

_REGISTRY: dict[str, type[World[Any]]] = {}
_VARIANTS: dict[tuple[str, str], type[World[Any]]] = {}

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


def register_variant(cls: WorldClass) -> WorldClass:
    """Class decorator adding a variant that is a world class of its own.

    A task-argument variant (``blocks --variant args``) changes the instance format,
    the goal and the descriptor, not only the action set, so it subclasses the world
    and registers under ``(cls.name, cls.variants[0])``; :func:`world_variant` finds it.

    Raises:
        ValueError: If another class already took the name and variant.
    """
    key = (cls.name, cls.variants[0])
    existing = _VARIANTS.get(key)
    if existing is not None and existing is not cls:
        raise ValueError(f"variant {key[1]!r} of world {key[0]!r} is registered twice")
    _VARIANTS[key] = cls
    return cls


def _load_all() -> None:
    for module in (*WORLD_MODULES, *VARIANT_MODULES):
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


def variant_names(name: str) -> list[str]:
    """Return every variant of the world ``name``: its own, then the registered classes.

    Raises:
        UnknownWorldError: Naming the valid worlds.
    """
    cls = get_world(name)
    extra = [variant for world, variant in _VARIANTS if world == name]
    return [*cls.variants, *extra]


def world_variant(name: str, variant: str | None = None) -> type[World[Any]]:
    """Return the class that implements ``variant`` of the world ``name``.

    That is the registered world class for its own variants (and for ``None``, its
    default), or the class registered with :func:`register_variant`.

    Raises:
        UnknownWorldError: Naming the valid worlds.
        UnknownVariantError: Naming the valid variants, registered classes included.
    """
    cls = get_world(name)
    if variant is None or variant in cls.variants:
        return cls
    special = _VARIANTS.get((name, variant))
    if special is None:
        raise UnknownVariantError(name, variant, variant_names(name))
    return special
