"""The pinned versions: the packages that shape a trajectory are the ones every figure was
measured with (constraints.txt; docs/design.md, "Pinned versions")."""

from __future__ import annotations

import re
import tomllib
from importlib.metadata import version
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TRAJECTORY_PACKAGES = (
    "mujoco",
    "mujoco-core",
    "dm-control",
    "numpy",
    "scipy",
    "mink",
    "daqp",
    "ruckig",
    "opencv-python-headless",
)
"""Physics, scene compilation, noise draws, IK, trajectories and perception (names as
:func:`constraints` spells them: lower case, ``-`` for ``_``)."""


def constraints() -> dict[str, str]:
    pins = re.findall(r"^([A-Za-z0-9_.-]+)==(\S+)$", (ROOT / "constraints.txt").read_text(), re.M)
    return {name.lower().replace("_", "-"): pinned for name, pinned in pins}


def test_every_package_that_shapes_a_trajectory_is_pinned_and_installed_at_its_pin() -> None:
    pins = constraints()
    assert [name for name in TRAJECTORY_PACKAGES if name not in pins] == []
    installed = {name: version(name) for name in TRAJECTORY_PACKAGES}
    assert installed == {name: pins[name] for name in TRAJECTORY_PACKAGES}


def test_pyproject_requires_exactly_the_mujoco_of_the_constraints() -> None:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert f"mujoco=={constraints()['mujoco']}" in project["dependencies"]
