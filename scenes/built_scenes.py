"""The scenes a stage has built, kept for reuse: building a MuJoCo scene and its
rendering contexts takes far longer than resetting one.

A stage keys its scenes by what fixes the model (the number of boxes, the start
arrangement), builds one the first time a key is asked for and resets it afterwards.
The ``kept`` most recently used are kept; the least recently used beyond that is
dropped and closed (its rendering contexts freed), so a long run over many instances
holds a bounded amount of memory.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import Generic, TypeVar

from scenes.errors import SceneError

Key = TypeVar("Key", bound=Hashable)
Built = TypeVar("Built")


class BuiltScenes(Generic[Key, Built]):
    """A least-recently-used store of built scenes, each closed when dropped.

    Args:
        kept: How many built scenes are kept, at least 1.
        close: Frees what one built scene holds (its rendering contexts).

    Raises:
        SceneError: If ``kept`` is less than 1.
    """

    def __init__(self, kept: int, close: Callable[[Built], None]) -> None:
        if kept < 1:
            raise SceneError(f"a stage keeps at least 1 built scene, got kept={kept}")
        self.kept = kept
        self._close = close
        self._built: OrderedDict[Key, Built] = OrderedDict()

    def __len__(self) -> int:
        return len(self._built)

    def __contains__(self, key: object) -> bool:
        return key in self._built

    def get(self, key: Key, build: Callable[[], Built]) -> Built:
        """Return the scene built for ``key``, building it with ``build()`` the first time.

        Building one more than ``kept`` drops and closes the least recently used first.
        """
        if key not in self._built:
            if len(self._built) >= self.kept:
                self._close(self._built.popitem(last=False)[1])
            self._built[key] = build()
        self._built.move_to_end(key)
        return self._built[key]

    def close(self) -> None:
        """Close and forget every built scene."""
        for built in self._built.values():
            self._close(built)
        self._built.clear()
