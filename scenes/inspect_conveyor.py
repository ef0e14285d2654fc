"""The inspection cell's conveyors: roller belts, light barriers and their controller.

Every roller is a hinge with its own velocity actuator; the boxes move only by contact
with turning rollers. The conveyor controller (:class:`Conveyor`, a scene mechanism
updated every control period) reads its own sensors only: light barriers (MuJoCo
rangefinders across the belts), the rollers' encoders and the buttons' switches.
Pressing ``next`` runs each outgoing belt whose position-0 barrier is broken on by one
pitch (encoder), and the incoming belt, when its inspection barrier is clear, until a
box breaks it. The ``rewind_ok`` / ``rewind_nok`` buttons run that belt, and the
incoming belt when its barrier is broken, one pitch backwards.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from dm_control import mjcf

from scenes.inspect_layout import (
    BEAM_LEAD,
    BEAM_REACH,
    BELT_END,
    BELT_SPEED,
    BELT_TOP,
    BELT_Y,
    BOX_HALF,
    BUTTONS,
    LINE_POSITIONS,
    OUT_X,
    PICK_X,
    PITCH,
    ROLLER_ARMATURE,
    ROLLER_GAIN,
    ROLLER_HALF_LENGTH,
    ROLLER_RADIUS,
    ROLLER_SPACING,
    slot,
)
from scenes.workbench import ROBOT_POSITION


def add_belt(worldbody: mjcf.Element, root: mjcf.RootElement, belt: str) -> None:
    y = BELT_Y[belt]
    start = (PICK_X if belt == "in" else OUT_X) - BOX_HALF[0] - 0.02
    count = int((BELT_END - start) / ROLLER_SPACING) + 1
    for index in range(count):
        x = start + index * ROLLER_SPACING
        position = ROBOT_POSITION + np.array([x, y, BELT_TOP - ROLLER_RADIUS])
        body = worldbody.add("body", name=f"{belt}_roller_{index}", pos=position)
        body.add(
            "joint",
            name=f"{belt}_roller_{index}",
            type="hinge",
            axis=(0, 1, 0),
            damping=0.01,
            armature=ROLLER_ARMATURE,
        )
        body.add(
            "geom",
            type="cylinder",
            fromto=(0, -ROLLER_HALF_LENGTH, 0, 0, ROLLER_HALF_LENGTH, 0),
            size=(ROLLER_RADIUS,),
            mass=0.05,
            material="roller",
            friction=(1.0, 0.01, 0.001),
        )
        root.actuator.add(
            "velocity",
            name=f"{belt}_roller_{index}",
            joint=f"{belt}_roller_{index}",
            kv=ROLLER_GAIN,
        )
    for sign in (-1, 1):
        worldbody.add(
            "geom",
            name=f"{belt}_rail_{sign}",
            type="box",
            material="frame",
            pos=ROBOT_POSITION
            + np.array([0.5 * (start + BELT_END), y + sign * (ROLLER_HALF_LENGTH + 0.005), 0.2]),
            size=(0.5 * (BELT_END - start) + 0.02, 0.004, BELT_TOP / 2 - 0.01),
            contype=0,
            conaffinity=0,
        )


def _add_beam(
    worldbody: mjcf.Element,
    root: mjcf.RootElement | None,
    name: str,
    x: float,
    y: float,
    toward: float,
) -> None:
    """A light barrier at base ``(x, y)``, box mid-height, shining along ``toward`` * +y:
    a site, and a rangefinder sensor on it unless ``root`` is ``None`` (a barrier the
    robot's perception reads by casting its ray,
    :class:`~perception.light_barriers.LightBarriers`)."""
    position = ROBOT_POSITION + np.array([x, y, BELT_TOP + BOX_HALF[2]])
    zaxis = (0, toward, 0)
    sensor = beam_sensor(name)
    worldbody.add("site", name=sensor, pos=position, zaxis=zaxis, size=(0.004,), group=4)
    if root is not None:
        root.sensor.add("rangefinder", name=sensor, site=sensor)


def beam_sensor(name: str) -> str:
    """The name of light barrier ``name``'s site (and of its rangefinder sensor)."""
    return f"beam_{name}"


def add_beams(worldbody: mjcf.Element, root: mjcf.RootElement) -> None:
    """The conveyor's light barriers: ``in`` just behind the pick pose's front edge,
    ``ok_0`` and ``nok_0`` across the outgoing positions 0, and ``line_<belt>_<k>``
    across every position ``k`` down each belt (:data:`LINE_POSITIONS`), which the
    robot's perception reads when it perceives (:func:`line_beam`; no sensor, so no ray
    is cast at every physics step)."""
    _add_beam(worldbody, root, "in", PICK_X - BOX_HALF[0] + BEAM_LEAD, -0.08, 1.0)
    _add_beam(worldbody, root, "ok_0", OUT_X, 0.08, 1.0)
    _add_beam(worldbody, root, "nok_0", OUT_X, -0.08, -1.0)
    for belt, positions in LINE_POSITIONS.items():
        toward = -1.0 if belt == "nok" else 1.0
        for position in range(1, positions + 1):
            x, y = slot(belt, position)[0], BELT_Y[belt] - 0.08 * toward
            _add_beam(worldbody, None, line_beam(belt, position), x, y, toward)


def line_beam(belt: str, position: int) -> str:
    """The name of the light barrier across ``position`` (1 or more) of ``belt``
    (:func:`beam_sensor` names its sensor)."""
    return f"line_{belt}_{position}"


@dataclass
class _Run:
    """One belt's current run: the direction and when it ends.

    Attributes:
        direction: +1 carries boxes away from the robot, -1 towards it.
        until_travel: Belt travel that ends the run, metres (by the encoder), or ``None``.
        until_beam: Light barrier whose breaking ends the run, or ``None``.
        start_angle: The encoder's angle when the run began, radians.
        limit: Belt travel that ends the run in any case, metres.
    """

    direction: float
    until_travel: float | None = None
    until_beam: str | None = None
    start_angle: float = 0.0
    limit: float = 0.0


class Conveyor:
    """The belts' controller: buttons in, roller speeds out (see module doc).

    It senses the buttons' switches, the light barriers and the first roller's encoder
    of each belt, and commands every roller of a running belt at the belt speed.

    Args:
        model: The compiled cell.
    """

    every_step: bool = False
    """Updated once per control period."""

    def __init__(self, model: mujoco.MjModel) -> None:
        self._rollers = {
            belt: [
                model.actuator(f"{belt}_roller_{i}").id
                for i in range(model.nu)
                if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, f"{belt}_roller_{i}") >= 0
            ]
            for belt in BELT_Y
        }
        self._encoder = {belt: int(model.joint(f"{belt}_roller_0").qposadr[0]) for belt in BELT_Y}
        self._buttons = {name: int(model.joint(name).qposadr[0]) for name in BUTTONS}
        self._beams = {
            name: int(model.sensor_adr[model.sensor(beam_sensor(name)).id])
            for name in ("in", "ok_0", "nok_0")
        }
        self.runs: dict[str, _Run] = {}
        self._pressed: dict[str, bool] = {}
        self.reset()

    def reset(self) -> None:
        """Stop every belt and forget the buttons."""
        self.runs = {}
        self._pressed = dict.fromkeys(BUTTONS, False)

    @property
    def idle(self) -> bool:
        """Whether every belt stands still."""
        return not self.runs

    def broken(self, data: mujoco.MjData, beam: str) -> bool:
        """Whether the light barrier ``beam`` (``in``, ``ok_0``, ``nok_0``) is broken."""
        distance = float(data.sensordata[self._beams[beam]])
        return 0.0 <= distance < BEAM_REACH

    def update(self, data: mujoco.MjData) -> None:
        """Start runs on button presses, end them on their events, drive the rollers."""
        for name, address in self._buttons.items():
            down = float(data.qpos[address]) <= -0.005
            if down and not self._pressed[name] and self.idle:
                self.start(data, name)
            self._pressed[name] = down
        for belt in list(self.runs):
            run = self.runs[belt]
            travel = abs(float(data.qpos[self._encoder[belt]]) - run.start_angle) * ROLLER_RADIUS
            if (
                (run.until_beam is not None and self.broken(data, run.until_beam))
                or (run.until_travel is not None and travel >= run.until_travel)
                or travel >= run.limit
            ):
                del self.runs[belt]
        for belt, actuators in self._rollers.items():
            run = self.runs.get(belt)
            speed = 0.0 if run is None else run.direction * BELT_SPEED / ROLLER_RADIUS
            data.ctrl[actuators] = speed

    def start(self, data: mujoco.MjData, button: str) -> None:
        """Start the runs of pressing ``button`` (what a press edge of its switch does)."""

        def run(belt: str, direction: float, beam: str | None = None) -> None:
            angle = float(data.qpos[self._encoder[belt]])
            travel = None if beam is not None else PITCH
            self.runs[belt] = _Run(direction, travel, beam, angle, 1.5 * PITCH)

        if button == "next":
            for belt in ("ok", "nok"):
                if self.broken(data, f"{belt}_0"):
                    run(belt, 1.0)
            if not self.broken(data, "in"):
                run("in", -1.0, beam="in")
            return
        belt = button.removeprefix("rewind_")
        run(belt, -1.0)
        if self.broken(data, "in"):
            run("in", 1.0)
