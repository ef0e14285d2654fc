"""Tests of the least-recently-used store of built scenes."""

from __future__ import annotations

import pytest

from scenes.built_scenes import BuiltScenes
from scenes.errors import SceneError


def test_a_scene_is_built_once_per_key_and_reused_afterwards() -> None:
    builds: list[str] = []
    store: BuiltScenes[str, str] = BuiltScenes(2, lambda built: None)
    for key in ("a", "a", "b", "a"):
        store.get(key, lambda key=key: builds.append(key) or f"scene {key}")
    assert builds == ["a", "b"]
    assert store.get("a", lambda: "rebuilt") == "scene a"


def test_the_least_recently_used_scene_is_closed_when_one_more_is_built() -> None:
    closed: list[str] = []
    store: BuiltScenes[str, str] = BuiltScenes(2, closed.append)
    store.get("a", lambda: "A")
    store.get("b", lambda: "B")
    store.get("a", lambda: "A")  # a is now the most recently used
    store.get("c", lambda: "C")
    assert closed == ["B"]
    assert "b" not in store and "a" in store and len(store) == 2


def test_closing_the_store_closes_every_scene_kept() -> None:
    closed: list[str] = []
    store: BuiltScenes[str, str] = BuiltScenes(3, closed.append)
    for key in "xy":
        store.get(key, key.upper)
    store.close()
    assert sorted(closed) == ["X", "Y"] and len(store) == 0


def test_a_store_keeping_no_scene_is_refused() -> None:
    with pytest.raises(SceneError, match="kept=0"):
        BuiltScenes(0, lambda built: None)
