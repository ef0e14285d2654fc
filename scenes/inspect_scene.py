"""The inspection cell: three roller conveyors, lidded boxes, a button panel, the robot.

The cell's geometry is :mod:`scenes.inspect_layout`; its belts, light barriers and
their controller :mod:`scenes.inspect_conveyor`; a lidded box :mod:`scenes.inspect_box`.
Here they are put together around the robot, which looks at the belts' near ends.
"""

from __future__ import annotations

from functools import partial

import mujoco
import numpy as np
from dm_control import mjcf

from robot_model.home import ROBOT_PREFIX
from scenes.fixtures import add_button
from scenes.inspect_box import add_box
from scenes.inspect_conveyor import Conveyor, add_beams, add_belt
from scenes.inspect_layout import (
    BELT_Y,
    BUTTON_TOP,
    BUTTONS,
    CONTROL_STEPS,
    HEAD_TILT,
    MAX_BOXES,
    READY_HAND,
    RGB,
    look_posture,
    slot,
)
from scenes.workbench import ROBOT_POSITION, Workbench, build_workbench_mjcf, ready_posture


def _materials(root: mjcf.RootElement) -> None:
    for name, rgb in RGB.items():
        root.asset.add("material", name=name, rgba=(*rgb, 1), specular=0.0)
    root.asset.add("material", name="roller", rgba=(0.55, 0.55, 0.57, 1))
    root.asset.add("material", name="frame", rgba=(0.35, 0.35, 0.38, 1))


def build_inspect_mjcf(boxes: int) -> mjcf.RootElement:
    """Return the MJCF of the inspection cell with ``boxes`` boxes parked off the belts."""
    arena = build_workbench_mjcf(table=False)
    arena.size.nconmax = 600
    arena.visual.quality.offsamples = 0
    _materials(arena)
    body = arena.worldbody
    for belt in BELT_Y:
        add_belt(body, arena, belt)
    add_beams(body, arena)
    for name, (x, y) in BUTTONS.items():
        add_button(body, np.array([x, y, BUTTON_TOP]), ROBOT_POSITION, name=name)
    for index in range(boxes):
        add_box(body, index)
    return arena


class InspectScene(Workbench):
    """The compiled cell with ``boxes`` boxes, the robot looking at the belts.

    Args:
        boxes: How many boxes the scene holds (1 to :data:`MAX_BOXES`).
    """

    def __init__(self, boxes: int) -> None:
        if not 1 <= boxes <= MAX_BOXES:
            raise ValueError(f"a cell holds 1 to {MAX_BOXES} boxes, got {boxes}")
        self.boxes = boxes
        super().__init__(
            build_inspect_mjcf(boxes),
            (lambda model, _: Conveyor(model),),
            partial(ready_posture, hand=READY_HAND),
        )
        self.conveyor: Conveyor = self.mechanisms[0]

    def reset(self) -> None:
        """Reset the robot to its looking posture, every box parked off the belts."""
        super().reset()
        model, data = self.model, self.data
        tilt = model.joint(f"{ROBOT_PREFIX}head_tilt")
        data.qpos[tilt.qposadr[0]] = HEAD_TILT
        data.ctrl[model.actuator(f"{ROBOT_PREFIX}head_tilt").id] = HEAD_TILT
        self._set_arm_joints(look_posture())

    def arrange(self, contents: tuple[str, ...]) -> None:
        """Reset with a box of each ``contents`` on the incoming belt, first at the
        inspection position, lids closed; the only time box poses are written.

        Raises:
            ValueError: If there are more contents than boxes, or one is unknown.
        """
        if len(contents) != self.boxes or any(c not in ("ok", "nok") for c in contents):
            raise ValueError(f"contents {contents!r} do not fill the {self.boxes} boxes")
        self.reset()
        model, data = self.model, self.data
        for index, content in enumerate(contents):
            joint = model.joint(f"box_{index}")
            address = joint.qposadr[0]
            data.qpos[address : address + 3] = ROBOT_POSITION + slot("in", index)
            data.qpos[address + 3 : address + 7] = (1.0, 0.0, 0.0, 0.0)
            model.geom_rgba[model.geom(f"box_{index}_item").id] = (*RGB[content], 1.0)
        data.qvel[:] = 0.0
        mujoco.mj_forward(model, data)

    def run_conveyor(self, button: str, budget_seconds: float = 3.0) -> float:
        """What a press of ``button`` does, without the robot's hand: start its runs,
        then step the physics (the conveyor updated every control period) until every
        belt stands still. For the scene's tests and benchmark.

        Returns:
            The simulated seconds the belts ran.

        Raises:
            ValueError: If ``button`` is not one of :data:`BUTTONS`.
            RuntimeError: If the belts still run after ``budget_seconds``.
        """
        if button not in BUTTONS:
            raise ValueError(f"no button {button!r}; buttons: {', '.join(BUTTONS)}")
        model, data = self.model, self.data
        start = data.time
        self.conveyor.start(data, button)
        while not self.conveyor.idle:
            if data.time - start > budget_seconds:
                raise RuntimeError(f"the belts still run after {budget_seconds} s")
            self.conveyor.update(data)
            mujoco.mj_step(model, data, nstep=CONTROL_STEPS)
        return float(data.time - start)
