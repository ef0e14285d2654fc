"""Imports point down the layers of docs/design.md.

The app (``deictic/``) sits on top; ``learner/`` sees only ``worlds/``; the physics
packages never import the learner; ``worlds/`` imports neither MuJoCo nor Gymnasium
outside its one Gymnasium module.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

#: What each package may import from the project (itself always allowed).
ALLOWED = {
    "robot_model": set(),
    "skills": {"robot_model"},
    "perception": {"robot_model", "worlds"},
    "worlds": set(),
    "scenes": {"robot_model", "skills", "perception", "worlds"},
    "learner": {"worlds"},
    "deictic": {"learner", "worlds", "scenes", "perception", "skills", "robot_model"},
}
PHYSICS = {"mujoco", "dm_control", "mink", "ruckig", "cv2"}
#: The one module of ``worlds/`` that may import Gymnasium.
WORLDS_GYMNASIUM_MODULE = "gym_env.py"


def imported_roots(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    roots = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            roots |= {alias.name.split(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            roots.add(node.module.split(".")[0])
    return roots


def violations(package: str, root: Path = ROOT) -> list[str]:
    """Files of ``package`` under ``root`` that import a project layer they may not."""
    others = set(ALLOWED) - {package}
    found = []
    for path in sorted((root / package).rglob("*.py")):
        wrong = (imported_roots(path) & others) - ALLOWED[package]
        if wrong:
            found.append(f"{path.relative_to(root)} imports {sorted(wrong)}")
    return found


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_every_package_imports_only_the_layers_below_it(package: str) -> None:
    assert violations(package) == []


@pytest.mark.parametrize("package", ["worlds", "learner"])
def test_the_symbolic_packages_never_import_the_physics_stack(package: str) -> None:
    for path in sorted((ROOT / package).rglob("*.py")):
        assert not imported_roots(path) & PHYSICS, path.relative_to(ROOT)


def test_only_one_worlds_module_imports_gymnasium() -> None:
    for path in sorted((ROOT / "worlds").rglob("*.py")):
        if path.name != WORLDS_GYMNASIUM_MODULE:
            assert "gymnasium" not in imported_roots(path), path.relative_to(ROOT)


def test_a_learner_module_importing_the_scenes_is_reported(tmp_path: Path) -> None:
    (tmp_path / "learner").mkdir()
    (tmp_path / "learner" / "bad.py").write_text("from scenes.registry import make_env\n")
    (tmp_path / "learner" / "good.py").write_text("import numpy\nfrom worlds import base\n")
    assert violations("learner", tmp_path) == ["learner/bad.py imports ['scenes']"]
