"""Shared set-up of the inspection-cell tests: ground-truth positions and reset-time placing."""

import mujoco
import numpy as np

from scenes.inspect_scene import InspectScene
from scenes.workbench import ROBOT_POSITION


def position(scene: InspectScene, body: str) -> np.ndarray:
    """Ground truth (tests only): ``body``'s centre in the base frame at reset, metres."""
    return np.array(scene.data.body(body).xpos) - ROBOT_POSITION


def place(scene: InspectScene, body: str, where: np.ndarray) -> None:
    """Test set-up at reset time: a box put at ``where`` (base frame), as a carry would."""
    address = scene.model.joint(body).qposadr[0]
    scene.data.qpos[address : address + 3] = ROBOT_POSITION + where
    mujoco.mj_forward(scene.model, scene.data)


def clear_inspection(scene: InspectScene) -> None:
    """Test set-up: box 0 taken off the belts, leaving the inspection position empty."""
    place(scene, "box_0", np.array([0.0, 1.0, 0.1]))
