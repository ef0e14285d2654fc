"""Imports point down the layers of DESIGN.md, and worlds/ never imports MuJoCo."""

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
    "learner": {"worlds", "scenes", "perception", "skills", "robot_model"},
}
PHYSICS = {"mujoco", "dm_control", "mink", "ruckig"}


def imported_roots(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    roots = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            roots |= {alias.name.split(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            roots.add(node.module.split(".")[0])
    return roots


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_every_package_imports_only_the_layers_below_it(package: str) -> None:
    others = set(ALLOWED) - {package}
    for path in sorted((ROOT / package).rglob("*.py")):
        wrong = (imported_roots(path) & others) - ALLOWED[package]
        assert not wrong, f"{path.relative_to(ROOT)} imports {sorted(wrong)}"


def test_the_symbolic_worlds_never_import_the_physics_stack() -> None:
    for path in sorted((ROOT / "worlds").rglob("*.py")):
        assert not imported_roots(path) & PHYSICS, path.relative_to(ROOT)
