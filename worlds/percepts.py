"""What the robot perceives, below the descriptor: typed percepts per world (seed 7.3.2).

Learning descriptors from demonstrations (:mod:`learner.imitate`) must not see the
hand-written descriptor tables. It sees these *percepts* instead: the raw quantities a
robot's sensors give in a configuration, each typed so that a stated grammar
(:mod:`learner.feature_grammar`) can build candidate features from them:

* ``FLAG``: a yes/no reading (a carry mark is seen, the sticker is in use);
* ``ENTITY``: the identity of a perceived thing (a block's label, a box's colour, a
  digit), ``None`` when there is none; compared with other entities and with the
  task's named constants (:data:`CONSTANTS`), never used raw;
* ``NUMBER``: a count or a size (the focus height, the top box's size), compared
  with other numbers, with 0 and 1, and by parity;
* ``VECTOR``: where a target lies relative to the robot, as ``(heading, offset)``
  (the robot's 0..7 heading and the target's tile offset), ``None`` when unseen;
* ``PORTAL``: a door to leave through, as ``(heading, offset, through)``: the vector
  to the tile in front of it and the heading that drives through it;
* ``SET``: the identities of several things at once (the colours of the keys in the
  robot's hands), compared with an entity by membership.

A world offers percepts by an entry of :data:`PERCEPTS`.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Literal

from worlds.base import World
from worlds.binary_add import BinaryAddConfig
from worlds.blocks import BlocksConfig
from worlds.blocks_layouts import locate
from worlds.green_box import GreenBoxConfig
from worlds.grid import HEADINGS, offset
from worlds.hanoi import HanoiConfig
from worlds.keyed_rooms import KeyedRoomsConfig
from worlds.two_rooms import TwoRoomsConfig

Kind = Literal["flag", "entity", "number", "vector", "portal", "set"]
FLAG: Kind = "flag"
ENTITY: Kind = "entity"
NUMBER: Kind = "number"
VECTOR: Kind = "vector"
PORTAL: Kind = "portal"
SET: Kind = "set"

#: The size a grammar sees for an empty pallet's top box: larger than any box.
EMPTY_TOP = 10**9

Percepts = dict[str, tuple[Kind, Any]]


def _two_rooms(world: Any, config: TwoRoomsConfig) -> Percepts:
    """The charger (when in the robot's room) and the doorway tile to head for."""
    tile, heading = config.tile, config.heading
    room = world.room_of(tile)
    visible = world.room_of(world.charger) == room
    near, far = world.doorway_tiles if room == 0 else world.doorway_tiles[::-1]
    door = far if tile == near else near
    return {
        "charger_visible": (FLAG, visible),
        "charger": (VECTOR, (heading, offset(world.charger, tile)) if visible else None),
        "doorway": (VECTOR, (heading, offset(door, tile))),
    }


def _blocks(world: Any, config: BlocksConfig) -> Percepts:
    """The focus block, the blocks on and under it, the stickered block, the height."""
    index, height = locate(config.stacks, config.focus)
    stack = config.stacks[index]
    return {
        "focus": (ENTITY, config.focus),
        "on_focus": (ENTITY, stack[height + 1] if height + 1 < len(stack) else None),
        "under_focus": (ENTITY, stack[height - 1] if height else None),
        "sticker": (ENTITY, config.sticker),
        "focus_height": (NUMBER, height),
        "stacks": (NUMBER, len(config.stacks)),
    }


def _green_box(world: Any, config: GreenBoxConfig) -> Percepts:
    """The focused box's colour, the held box's, the focus place, the stacks seen."""
    stack = config.pallets[config.robot]
    focus = config.focus
    if focus == -1:
        focused = config.holding
    elif 1 <= focus <= len(stack):
        focused = stack[focus - 1]
    else:
        focused = None
    return {
        "focused": (ENTITY, focused),
        "held": (ENTITY, config.holding),
        "focus_place": (NUMBER, focus),
        "stack_height": (NUMBER, len(stack)),
        "stacks_seen": (NUMBER, sum(1 for p in config.pallets if p)),
    }


def _hanoi(world: Any, config: HanoiConfig) -> Percepts:
    """The top box sizes of the faced, right and left stacks, and the boxes counted."""
    facing = config.facing
    front, right, left = (config.stacks[(facing + k) % 3] for k in range(3))
    return {
        "front_top": (NUMBER, front[-1] if front else EMPTY_TOP),
        "right_top": (NUMBER, right[-1] if right else EMPTY_TOP),
        "left_top": (NUMBER, left[-1] if left else EMPTY_TOP),
        "boxes": (NUMBER, sum(len(s) for s in config.stacks)),
    }


def _binary_add(world: Any, config: BinaryAddConfig) -> Percepts:
    """The digits, the result cell and the carry mark of the hand's column."""
    hand = config.hand
    inside = hand < config.width
    digits = config.digits(hand)
    return {
        "left_of_sum": (FLAG, not inside),
        "upper": (ENTITY, digits[0] if inside else None),
        "lower": (ENTITY, digits[1] if inside else None),
        "result": (ENTITY, config.result[hand] if inside else None),
        "carry": (FLAG, config.carries[hand]),
    }


def _keyed_rooms(world: Any, config: KeyedRoomsConfig) -> Percepts:
    """Outside or not; the focused key on the floor; the exit door; the keys in hand."""
    outside = config.room == len(world.rooms)
    door = None if outside else world.rooms[config.room].exit
    key = None if outside or config.focus is None else world.keys[config.focus][1]
    heading, tile = config.heading, config.tile
    through = None if door is None else HEADINGS.index(door.heading)
    return {
        "outside": (FLAG, outside),
        "key": (VECTOR, None if key is None else (heading, offset(key.tile, tile))),
        "key_colour": (ENTITY, None if key is None else key.colour),
        "door_colour": (ENTITY, None if door is None else door.colour),
        "exit": (PORTAL, None if door is None else (heading, offset(door.tile, tile), through)),
        "held": (SET, world.held_colours(config)),
    }


#: World name -> the function giving a configuration's percepts.
PERCEPTS: dict[str, Callable[[World[Any], Any], Percepts]] = {
    "two_rooms": _two_rooms,
    "blocks": _blocks,
    "green_box": _green_box,
    "hanoi": _hanoi,
    "binary_add": _binary_add,
    "keyed_rooms": _keyed_rooms,
}

#: World name -> the task's named constants an entity may be compared with: the
#: blocks the goal names, the colour to pick up, the digits that can be written.
CONSTANTS: dict[str, tuple[str, ...]] = {
    "blocks": ("A", "B"),
    "green_box": ("G",),
    "binary_add": ("0", "1"),
}
