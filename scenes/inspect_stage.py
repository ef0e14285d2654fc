"""The inspect world (seed 5.8) acted out by the robot at the inspection cell.

An :class:`InspectStage` owns the cell of one instance size (:mod:`scenes.inspect_scene`),
the head camera's reading of the cell (:mod:`perception.box_inspection` on the one object
detector) and the robot's record of which box is where (:mod:`scenes.inspect_record`).
The physical actions, each from what the camera sees:

* ``O`` / ``C``: the right hand opens / closes the lid of the box seen at the
  inspection position (:func:`scenes.inspect_skills.work_lid`);
* ``MOV_OK`` / ``MOV_NOK``: both hands carry the closed box seen there to the outgoing
  belt's position 0 (:func:`scenes.inspect_skills.carry_box`);
* ``NEXT``: a hand presses the ``next`` button and the robot waits for the belts;
* ``RETURN_x`` / ``REWIND_x`` (reversing learning's undo moves): carry the box at belt
  ``x``'s position 0 back to the inspection position / press ``rewind_x``.

An action the world calls illegal is refused from what the sensors say (and the record,
for the boxes down a line, which the camera does not see), before anything moves.

What the descriptor sees: the four features come from the camera alone
(:func:`worlds.box_inspection.inspect_features` over :class:`~perception.box_inspection.CellView`):
a box's contents only through its open lid. The configuration also names each box's
contents (the world's ``ok_boxes``); the stage takes them from the instance's manifest,
the one thing the robot is told, and the camera's reading of an open box is
cross-checked against it after every action (the ``contents seen`` quantity).
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import ClassVar

import mujoco
import numpy as np

from perception.box_inspection import CellView, read_cell
from perception.levelled_camera import LevelledCamera
from perception.light_barriers import LightBarriers
from perception.objects import ObjectDetector
from robot_model.home import ROBOT_PREFIX
from scenes.built_scenes import BuiltScenes
from scenes.errors import BeyondSceneError, NoFocusActionsError
from scenes.inspect_conveyor import beam_sensor, line_beam
from scenes.inspect_layout import (
    BEAM_REACH,
    CELL_LOOK,
    IMAGE_SIZE,
    LEGEND,
    LINE_POSITIONS,
    MAX_BOXES,
    REGION,
    RETURN_SETBACK,
    box_centre,
    slot,
)
from scenes.inspect_record import BELTS, Places, Record, track
from scenes.inspect_scene import InspectScene
from scenes.inspect_skills import carry_box, press_button, work_lid
from scenes.kept_reading import KeptReading
from scenes.stage import Percept
from skills.result import SkillResult, SkillStatus, refused_for
from worlds.box_inspection import Inspect, InspectConfig

BELT_OF = {"OK": "ok", "NOK": "nok"}
"""The outgoing belt an action's suffix names."""


class Refusal(enum.Enum):
    """Why an action was refused (nothing moved)."""

    NO_BOX = "no box is seen at the inspection position"
    LID_OPEN = "the inspection box's lid is seen open"
    LID_CLOSED = "the inspection box's lid is seen closed"
    INSPECTION_BUSY = "a box is seen at the inspection position"
    NO_OUTGOING_BOX = "no box is seen at that belt's position 0"
    OUTGOING_BUSY = "a box is seen at an outgoing position 0"
    NOTHING_DOWN_THE_LINE = "the record holds no box down that belt"


def places(view: CellView) -> Places:
    """The places the camera sees filled."""
    ok_box, nok_box = view.outgoing_boxes
    return Places(view.box_at_inspection, ok_box is not None, nok_box is not None)


LINE_BEAMS = tuple(
    (belt, position) for belt, count in LINE_POSITIONS.items() for position in range(1, count + 1)
)
"""The positions down the belts that a light barrier watches, ``(belt, position)``."""


def _build(boxes: int) -> tuple[InspectScene, ObjectDetector, LightBarriers]:
    """Build the cell of ``boxes`` boxes, the head camera's detector and the barriers."""
    scene = InspectScene(boxes)
    camera = LevelledCamera(scene.model, ROBOT_PREFIX, "head_rgbd", *IMAGE_SIZE)
    names = [beam_sensor(line_beam(belt, position)) for belt, position in LINE_BEAMS]
    return (
        scene,
        ObjectDetector(camera, LEGEND, REGION),
        LightBarriers(scene.model, names, BEAM_REACH),
    )


def down_the_line(broken: tuple[bool, ...]) -> dict[str, tuple[bool, ...]]:
    """The barriers' readings (in :data:`LINE_BEAMS` order) per belt, position 1 first."""
    return {
        belt: tuple(b for (of, _), b in zip(LINE_BEAMS, broken, strict=True) if of == belt)
        for belt in LINE_POSITIONS
    }


def expected_down_the_line(config: InspectConfig) -> dict[str, tuple[bool, ...]]:
    """Which positions down each belt hold a box in ``config``, position 1 first: the
    queue waits from position 1 of the incoming belt on, an outgoing belt's boxes where
    its tuple has them."""
    holds = {"in": (None, *config.queue), "ok": config.ok_belt, "nok": config.nok_belt}
    return {
        belt: tuple(
            position < len(holds[belt]) and holds[belt][position] is not None
            for position in range(1, count + 1)
        )
        for belt, count in LINE_POSITIONS.items()
    }


class InspectStage:
    """The robot at the inspection cell of an inspect instance."""

    see_through: tuple[str, ...] = ()
    """No material needs drawing translucent."""
    video_cameras: tuple[str, ...] = ()
    """No fixed scene camera: videos frame the cell from the robot's base."""
    video_view: ClassVar[Mapping[str, float]] = MappingProxyType(
        {"distance": 2.2, "elevation": -48.0, "azimuth": 145.0}
    )
    """The video camera's distance (m), elevation and azimuth (degrees): from beyond the
    belts' far side, looking down across them at the robot, which faces the camera."""

    def __init__(self) -> None:
        self.scene: InspectScene | None = None
        self.detector: ObjectDetector | None = None
        self.world: Inspect | None = None
        self.record: Record | None = None
        self._reading: KeptReading[CellView] = KeptReading()
        self.barriers: LightBarriers | None = None
        self._built: BuiltScenes[int, tuple[InspectScene, ObjectDetector, LightBarriers]] = (
            BuiltScenes(MAX_BOXES, lambda built: built[1].camera.close())
        )
        self.observer: Callable[[mujoco.MjData], None] | None = None
        """Called after every control period of a skill (videos record through it)."""

    def close(self) -> None:
        """Free the rendering contexts of every scene built."""
        self._built.close()
        self.scene = self.detector = self.barriers = None

    def check(self, world: Inspect) -> None:
        """Check that the cell holds ``world``'s boxes.

        Raises:
            BeyondSceneError: If it has more than :data:`~scenes.inspect_layout.MAX_BOXES`.
        """
        if world.size() > MAX_BOXES:
            raise BeyondSceneError(
                f"inspect belts of {world.size()} boxes are beyond the MuJoCo cell (its "
                f"incoming belt holds {MAX_BOXES}); valid: 1 to {MAX_BOXES} boxes"
            )

    def reset(self, world: Inspect) -> None:
        """Queue ``world``'s boxes on the incoming belt, closed, the first at the
        inspection position; the robot looks at the belts. A cell is built once per
        number of boxes and reset afterwards.

        Raises:
            BeyondSceneError: If the cell cannot hold the boxes.
        """
        self.check(world)
        count = world.size()
        self.scene, self.detector, self.barriers = self._built.get(count, lambda: _build(count))
        self.scene.arrange(world.contents)
        self.scene.arms.runner.observer = self._observe
        self.world = world
        self.record = Record.manifest(world.names)
        self._reading.drop()

    def _observe(self, data: mujoco.MjData) -> None:
        if self.observer is not None:
            self.observer(data)

    # ------------------------------------------------------------ perception
    def look_afresh(self) -> None:
        """Drop the last reading if the scene has moved since (:mod:`scenes.kept_reading`)."""
        self._reading.drop_if_stale(self.scene.data)

    def sight(self) -> CellView:
        """The camera's reading of the cell now (the last one while nothing has moved)."""
        if self._reading.value is None:
            self._reading.keep(
                read_cell(self.detector.detect(self.scene.data), CELL_LOOK), self.scene.data
            )
        return self._reading.value

    def _config(self, view: CellView) -> InspectConfig:
        record = self.record
        return InspectConfig(
            inspection=record.inspection if view.box_at_inspection else None,
            lid_open=view.lid_open,
            queue=record.queue,
            ok_belt=record.belt("ok"),
            nok_belt=record.belt("nok"),
            ok_boxes=self.world.start().ok_boxes,
        )

    def perceive(self) -> Percept[InspectConfig]:
        """Return the perceived configuration, the camera's quantities and the features."""
        view = self.sight()
        seen = places(view)
        line = down_the_line(self.barriers.broken(self.scene.data))
        quantities = self._quantities(seen, view.lid_open, view.contents, line)
        return Percept(self._config(view), quantities, view.features)

    def expected(self, config: InspectConfig) -> Percept[InspectConfig]:
        """Return what the robot should perceive in ``config``."""
        seen = Places(
            config.inspection is not None,
            config.ok_belt[0] is not None,
            config.nok_belt[0] is not None,
        )
        features = self.world.features(config)
        contents = features[3] if features[2] else None
        line = expected_down_the_line(config)
        return Percept(config, self._quantities(seen, features[2], contents, line), features)

    @staticmethod
    def _quantities(
        seen: Places, lid_open: bool, contents: str | None, line: dict[str, tuple[bool, ...]]
    ) -> dict[str, object]:
        return {
            "box at inspection": seen.inspection,
            "box at Ok position 0": seen.ok,
            "box at NotOk position 0": seen.nok,
            "lid open": lid_open,
            "contents seen": contents,
            "barriers broken down the incoming belt": line["in"],
            "barriers broken down the Ok belt": line["ok"],
            "barriers broken down the NotOk belt": line["nok"],
        }

    # ----------------------------------------------------------- the actions
    def focus(self, action: str) -> SkillResult:
        """inspect has no focus actions.

        Raises:
            NoFocusActionsError: Always.
        """
        raise NoFocusActionsError(f"inspect has no focus action {action!r}")

    def act(self, action: str) -> SkillResult:
        """Run the skills of ``action`` or refuse it; then read the cell again."""
        self.world.action(action)  # raises for an unknown action
        view = self.sight()
        kind, _, suffix = action.partition("_")
        handlers = {
            "O": lambda: self._lid(view, opening=True),
            "C": lambda: self._lid(view, opening=False),
            "MOV": lambda: self._move(view, BELT_OF.get(suffix, "")),
            "RETURN": lambda: self._return(view, BELT_OF.get(suffix, "")),
            "NEXT": lambda: self._press("next"),
            "REWIND": lambda: self._rewind(view, BELT_OF.get(suffix, "")),
        }
        result = handlers[kind]()
        if result.status is not SkillStatus.REFUSED:
            self._reading.drop()
            self.record = track(self.record, action, places(view), places(self.sight()))
        return result

    def _lid(self, view: CellView, opening: bool) -> SkillResult:
        if not view.box_at_inspection:
            return refused_for(Refusal.NO_BOX)
        if view.lid_open == opening:
            return refused_for(Refusal.LID_OPEN if opening else Refusal.LID_CLOSED)
        return work_lid(self.scene.arms, view, opening).result

    def _move(self, view: CellView, belt: str) -> SkillResult:
        if not view.box_at_inspection:
            return refused_for(Refusal.NO_BOX)
        if view.lid_open:
            return refused_for(Refusal.LID_OPEN)
        if places(view).zero(belt):
            return refused_for(Refusal.OUTGOING_BUSY)
        start = box_centre(view)
        start[2] = slot("in", 0)[2]  # the box stands on the rollers
        return carry_box(self.scene.arms, start, slot(belt, 0)).result

    def _return(self, view: CellView, belt: str) -> SkillResult:
        """Carry the box at ``belt``'s position 0 back to the inspection position: where the
        box stands along the belt from its seen faces (its front face, square to the
        camera, fixes it to a millimetre), across the belt from its closed lid (whose top
        face the camera sees whole: the box's side faces, seen edge-on, put it up to 1 cm
        off with noisy images, beyond the right hand's reach at the OK belt)."""
        box = view.outgoing_boxes[BELTS.index(belt)]
        if box is None:
            return refused_for(Refusal.NO_OUTGOING_BOX)
        if view.box_at_inspection:
            return refused_for(Refusal.INSPECTION_BUSY)
        lid = view.outgoing_lids[BELTS.index(belt)]
        across = box.position[1] if lid is None else lid.position[1]
        start = np.array([box.position[0], across, slot(belt, 0)[2]])
        target = slot("in", 0) - np.array([RETURN_SETBACK, 0.0, 0.0])
        return carry_box(self.scene.arms, start, target).result

    def _rewind(self, view: CellView, belt: str) -> SkillResult:
        seen = places(view)
        if seen.ok or seen.nok:
            return refused_for(Refusal.OUTGOING_BUSY)
        if view.lid_open:
            return refused_for(Refusal.LID_OPEN)
        if not self.record.down_line(belt):
            return refused_for(Refusal.NOTHING_DOWN_THE_LINE)
        return self._press(f"rewind_{belt}")

    def _press(self, button: str) -> SkillResult:
        conveyor = self.scene.conveyor
        return press_button(self.scene.arms, button, lambda: conveyor.idle).result
