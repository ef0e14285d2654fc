"""Keyed rooms on the MuJoCo backend: doors and keys, random actions, held-out, learning.

Usage: ``MUJOCO_GL=egl python -m benchmarks.keyed_rooms_physics MEASURE [--seed S] ...``
with MEASURE one of

* ``doors``: every door colour against every key colour of the scene's paints (14 x 14
  pairs): a one-room scene whose door has the one colour, the robot reset on the tile in
  front of the door facing it with a key of the other colour in its bin, ``F`` must pass
  exactly when the colours are the same (and never with an empty bin); and the robot
  reset beyond the door facing on, ``B`` must back in exactly then;
* ``static``: the robot set down on every tile of Figure 5.9 in every heading; what it
  perceives against the prediction;
* ``random [--actions N]``: N random actions (F, L, R, P, NK, B, D uniformly) on physics with
  the cross-check on, over random instances of 1 and 2 rooms and Figure 5.9, a new
  instance at each goal; prints the mismatches, the wall time per physical action
  (median, p90, max) per action; noisy sensors;
* ``held-out [--policy P] [--instances N]``: the policy (default ``reference``, Table
  5.26) on N random instances of 1 and 2 rooms on both backends: solved, same actions;
  noisy sensors;
* ``learn [--algo A]``: learn keyed_rooms (Figure 5.9) on physics (ideal sensors, as
  ``deictic learn --backend mujoco``) and symbolically and compare policy, physical
  actions and episodes (:func:`benchmarks.physics_runs.learn_on_both`).
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections import defaultdict

import mujoco
import numpy as np

from benchmarks.physics_runs import learn_on_both
from deictic.inputs import load_policy
from learner.executor import execute
from perception.rfid import RfidReader
from robot_model.home import ROBOT_PREFIX
from scenes.errors import PerceptionMismatchError, SkillFailedError
from scenes.keyed_rooms import CompiledScene, compile_scene
from scenes.keyed_rooms_doors import DoorLocks
from scenes.keyed_rooms_layout import OUTSIDE_TAG, TAG_PREFIX
from scenes.keyed_rooms_paint import PAINT_HUES
from scenes.keyed_rooms_robot import BIN_CENTRE
from scenes.keyed_rooms_stage import DOOR_WAIT, TURN_STEP, KeyedRoomsStage
from scenes.physical_env import PhysicalEnv, differences
from scenes.two_rooms import heading_degrees
from skills.base.mobile_base import make_mobile_base
from skills.base.pause import Pause
from worlds.env import StepResult, SymbolicEnv
from worlds.grid import HEADINGS
from worlds.keyed_rooms import KeyedRooms, KeyedRoomsConfig

ACTIONS = ("F", "L", "R", "P", "NK", "B", "D")


class TimedEnv(PhysicalEnv):
    """A PhysicalEnv that records the wall time of each action by name.

    Args:
        noise: The generator of the sensor noise; ``None`` for ideal sensors.
    """

    def __init__(self, noise: np.random.Generator | None = None) -> None:
        super().__init__(KeyedRoomsStage(), noise)
        self.seconds: dict[str, list[float]] = defaultdict(list)

    def act(self, action: str) -> StepResult:
        """Time one action, skills and perception together (a progress line every 250)."""
        began = time.perf_counter()
        outcome = super().act(action)
        self.seconds[action].append(time.perf_counter() - began)
        done = sum(len(times) for times in self.seconds.values())
        if done % 250 == 0:
            print(f"  ... {done} actions, {self.counters.episodes} episodes", flush=True)
        return outcome


def _door_room(door: str, keys: list[str]) -> KeyedRooms:
    """A 3 x 3 room with its exit east of (3, 2) in ``door``'s colour; a door key at (1, 1)
    and the other keys at (1, 2), (1, 3)."""
    spots = [[1, 1, door], *([1, 2 + i, colour] for i, colour in enumerate(keys))]
    document = {
        "rooms": [{"size": [3, 3], "exit": [3, 2, "E", door], "entry": None, "keys": spots}],
        "start": [3, 2, "E"],
    }
    return KeyedRooms.from_json(document)


def _through(scene: CompiledScene, key: int | None, action: str = "F") -> bool:
    """Reset the robot facing east with key ``key`` (or none) in its bin, in front of the
    door (``F``) or beyond it on the outside tile (``B``); wait, drive ``action``; return
    whether the base reader then reads the tag of the tile on the door's other side."""
    world, model, data = scene.world, scene.model, scene.data
    scene.reset((3, 2), HEADINGS.index("E"))
    x, y = scene.placement.centre(scene.placement.global_tile(0, (3, 2)))
    column, row = scene.placement.arena_tile(scene.placement.global_tile(0, (3, 2)))
    if action == "B":  # a reset on the outside tile, one tile east
        x, column = x + 1.0, column + 1
        data.qpos[model.jnt_qposadr[model.joint(ROBOT_PREFIX).id]] = x
    if key is not None:  # a reset: the key starts in the bin
        address = model.jnt_qposadr[model.joint(f"key_{key}").id]
        data.qpos[address : address + 3] = (x + BIN_CENTRE[0], y, BIN_CENTRE[2] + 0.03)
    mujoco.mj_forward(model, data)
    locks = DoorLocks(model, (world.rooms[0].exit.colour,))
    base = make_mobile_base(
        model,
        data,
        (column, row),
        heading_degrees(HEADINGS.index("E")),
        TURN_STEP,
        observer=locks.update,
    )
    base.runner.run(Pause(base, DOOR_WAIT))
    result = base.actions.act(action)
    reader = RfidReader(model, f"{ROBOT_PREFIX}base_rfid_reader", prefix=TAG_PREFIX)
    return result.done and reader.read(data) == (OUTSIDE_TAG if action == "F" else "k0_3_2")


def doors() -> None:
    """Every door colour against every key colour, and against an empty bin: driving
    forward through the door (its lock reader) and backing in through it from beyond (its
    overhead reader)."""
    colours = list(PAINT_HUES)
    wrong = []
    trials = 0
    for door in colours:
        others = [c for c in colours if c != door] + [door]
        for start in range(0, len(others), 2):
            pair = others[start : start + 2]
            scene = compile_scene(_door_room(door, pair))
            for offset, colour in enumerate(pair):
                for action in ("F", "B"):
                    passed = _through(scene, 1 + offset, action)
                    trials += 1
                    if passed != (colour == door):
                        wrong.append((door, colour, action, passed))
        for action in ("F", "B"):
            trials += 1
            if _through(scene, None, action):
                wrong.append((door, None, action, True))
    print(f"doors: {trials} trials (F and B), {len(wrong)} wrong {wrong}")


def static() -> None:
    """Every tile and heading of Figure 5.9: perceived against predicted."""
    world = KeyedRooms.training_examples()[0]
    stage = KeyedRoomsStage()
    stage.reset(world)
    poses = wrong = 0
    for room, layout in enumerate(world.rooms):
        first = min(k for k, (r, _) in enumerate(world.keys) if r == room)
        for x in range(1, layout.width + 1):
            for y in range(1, layout.height + 1):
                for heading in (0, 2, 4, 6):
                    stage.place(room, (x, y), heading)
                    config = KeyedRoomsConfig(room, (x, y), heading, (), first)
                    differing = differences(stage.perceive(), stage.expected(config))
                    poses += 1
                    if differing:
                        wrong += 1
                        print(f"  {config}: {'; '.join(differing)}")
    stage.close()
    print(f"static: {poses} poses of Figure 5.9, {wrong} differ from the prediction")


def _instances(rng: np.random.Generator, count: int) -> list[KeyedRooms]:
    return [KeyedRooms.random(rng, 1 + i % 2) for i in range(count)]


def random_actions(rng: np.random.Generator, actions: int) -> None:
    """Random actions with the cross-check on and noisy sensors; count mismatches, time the
    actions."""
    env = TimedEnv(np.random.default_rng(rng.integers(2**32)))
    worlds = [*_instances(rng, 20), *KeyedRooms.training_examples()]
    index = 0
    env.reset(worlds[index])
    mismatches, failures = [], []
    for _ in range(actions):
        action = ACTIONS[int(rng.integers(len(ACTIONS)))]
        try:
            outcome = env.act(action)
        except PerceptionMismatchError as error:
            mismatches.append(str(error))
            outcome = StepResult(cost=0.0, changed=False, complete=True)
        except SkillFailedError as error:  # counted apart; the next instance starts
            failures.append(str(error))
            outcome = StepResult(cost=0.0, changed=False, complete=True)
        if outcome.complete:
            index = (index + 1) % len(worlds)
            env.reset(worlds[index])
    env.close()
    physical = sorted(t for name, times in env.seconds.items() if name != "NK" for t in times)
    print(
        f"random: {actions} actions, {len(mismatches)} mismatches, {len(failures)} skills "
        f"failed, {env.counters.episodes} "
        f"episodes; physical wall per action median {statistics.median(physical):.3f} s, "
        f"p90 {physical[int(0.9 * len(physical))]:.3f} s, max {physical[-1]:.3f} s"
    )
    for name, times in sorted(env.seconds.items()):
        print(f"  {name}: {len(times)}, median {statistics.median(times):.3f} s")
    for mismatch in mismatches[:10]:
        print("  mismatch:", mismatch)
    for failure in failures[:10]:
        print("  failed:", failure)


def held_out(rng: np.random.Generator, spec: str, count: int) -> None:
    """The policy on random held-out instances of 1 and 2 rooms, on both backends."""
    instances = _instances(rng, count)
    policy = load_policy(spec, instances[0])
    env = TimedEnv(np.random.default_rng(rng.integers(2**32)))
    began = time.perf_counter()
    physics = [execute(policy, env, instance) for instance in instances]
    wall = time.perf_counter() - began
    env.close()
    symbolic = [execute(policy, SymbolicEnv(), instance) for instance in instances]
    same = all(
        (a.solved, a.physical_actions) == (b.solved, b.physical_actions)
        for a, b in zip(physics, symbolic, strict=True)
    )
    physical = sorted(t for name, times in env.seconds.items() if name != "NK" for t in times)
    print(
        f"held-out ({spec}): {sum(r.solved for r in physics)}/{count} solved on physics, "
        f"{sum(r.solved for r in symbolic)} symbolic, same runs: {same}; {len(physical)} "
        f"physical actions in {wall:.0f} s, median {statistics.median(physical):.3f} s"
    )


def learn_both(algo: str) -> None:
    """Learn keyed_rooms (Figure 5.9) on physics (ideal sensors, as ``deictic learn
    --backend mujoco``) and symbolically; print the comparison of policy, physical actions
    and episodes, and the wall time per action."""
    learn_on_both(KeyedRooms, None, lambda: TimedEnv(), _report, (algo,))


def _report(env: TimedEnv) -> None:
    """Print the wall time per physical action (focus actions are mental) and the CPU time."""
    physical = sorted(t for name, times in env.seconds.items() if name != "NK" for t in times)
    print(
        f"  {len(physical)} physical actions, wall per action median "
        f"{statistics.median(physical):.3f} s, p90 {physical[int(0.9 * len(physical))]:.3f} s; "
        f"CPU {time.process_time():.0f} s so far"
    )


def main() -> None:
    """Run the chosen measurement and print its figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("measure", choices=("doors", "static", "random", "held-out", "learn"))
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--actions", type=int, default=2000)
    parser.add_argument("--policy", default="reference")
    parser.add_argument("--instances", type=int, default=20)
    parser.add_argument("--algo", default="memory")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    began = time.perf_counter()
    if args.measure == "doors":
        doors()
    elif args.measure == "static":
        static()
    elif args.measure == "random":
        random_actions(rng, args.actions)
    elif args.measure == "held-out":
        held_out(rng, args.policy, args.instances)
    else:
        learn_both(args.algo)
    print(f"wall {time.perf_counter() - began:.0f} s, CPU {time.process_time():.0f} s")


if __name__ == "__main__":
    main()
