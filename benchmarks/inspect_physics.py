"""The inspection cell on physics: belt arrivals, lid skills, learning, held-out runs.

Usage: ``MUJOCO_GL=egl python -m benchmarks.inspect_physics [--arrivals N] [--lids N]
[--learn] [--held-out N] [--random N] [--seed S]``.

* **Arrivals** (default 200): a cell of two boxes; the first is off the belts (as a
  carry leaves it), the queued one starts a random distance (uniform, up to
  :data:`START_JITTER` either way) from its nominal queue place and a little aside;
  pressing ``next`` (the conveyor's button event) runs the incoming belt until the box
  breaks the inspection light barrier. Measured: the distance of the arrived box's
  centre from its pick pose (ground truth, for the benchmark only), against
  :data:`scenes.inspect_layout.ARRIVAL_TOLERANCE`; and, from the same start, a second
  run is bit-identical.
* **Lids** (default 10, alternating contents): the right hand opens the inspection
  box's lid (hinge and lip from the head camera's box), the camera reads the cell,
  the hand closes it and the camera reads it again. Counted: perceived features equal
  to the truth (open with the contents seen, closed with them unseen); wall time of each
  lid action, perception included.
* **Learn** (``--learn``): ``memory`` and ``reversing`` learning on both backends
  (:func:`benchmarks.physics_runs.learn_on_both`): same policy, physical actions and
  episodes, and the wall time per physical action.
* **Held-out** (``--held-out N``): the memory-learned policy on ``N`` random instances of
  1 to 6 boxes (sizes cycling 6, 5, ... 1) on physics, every action cross-checked.
* **Random actions** (``--random N``): uniformly random task actions on random instances
  of 1 to 6 boxes, every one cross-checked; mismatches counted. Each mismatch also prints
  a ``replay:`` line (JSON: the instance, the noise generator's state at its reset and
  the episode's actions), from which :func:`replay` repeats the episode bit for bit.

* **Timing** (``--timing N``): the memory-learned policy on ``N`` random belts of 3 boxes;
  the wall and CPU (``time.process_time``) seconds of each action, perception included,
  and the load average: on a machine shared with other jobs the CPU seconds are what an
  idle machine's wall time would be.

Learn, held-out, random and timing runs have noisy sensors (:mod:`robot_model.noise`).
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import statistics
import time
from typing import Any

import mujoco
import numpy as np

from benchmarks.physics_runs import TimedEnv, held_out, learn_on_both, random_actions, wall_line
from learner.executor import execute
from learner.learn import learn
from learner.options import LearnOptions
from perception.box_inspection import CellView, read_cell
from perception.levelled_camera import LevelledCamera
from perception.objects import ObjectDetector
from robot_model.home import ROBOT_PREFIX
from scenes.inspect_layout import (
    ARRIVAL_TOLERANCE,
    CELL_LOOK,
    IMAGE_SIZE,
    LEGEND,
    REGION,
    slot,
)
from scenes.inspect_scene import InspectScene
from scenes.inspect_skills import work_lid
from scenes.workbench import ROBOT_POSITION
from worlds.box_inspection import Inspect
from worlds.env import StepResult

START_JITTER = 0.04
"""Largest offset of the queued box from its nominal place along the belt, metres."""
SIDE_JITTER = 0.002
"""Largest offset of the queued box across the belt, metres."""
MAX_BOXES = 6
"""Largest held-out and random instance, boxes."""


def _place(scene: InspectScene, body: str, position: np.ndarray) -> None:
    address = scene.model.joint(body).qposadr[0]
    scene.data.qpos[address : address + 3] = ROBOT_POSITION + position


def arrival(scene: InspectScene, offset: np.ndarray) -> tuple[float, np.ndarray]:
    """One arrival from a queued box ``offset`` (3,) from its place; returns the error
    (metres) and the final ``qpos``."""
    scene.arrange(("ok", "nok"))
    _place(scene, "box_0", np.array([0.0, 1.0, 0.1]))
    _place(scene, "box_1", slot("in", 1) + offset)
    mujoco.mj_forward(scene.model, scene.data)
    scene.run_conveyor("next")
    position = np.array(scene.data.body("box_1").xpos) - ROBOT_POSITION
    return float(np.linalg.norm(position - slot("in", 0))), np.array(scene.data.qpos)


def arrivals(runs: int, rng: np.random.Generator) -> None:
    """Print the arrival errors of ``runs`` random starts and the determinism check."""
    scene = InspectScene(2)
    errors, identical = [], 0
    for _ in range(runs):
        offset = np.array(
            [rng.uniform(-START_JITTER, START_JITTER), rng.uniform(-SIDE_JITTER, SIDE_JITTER), 0]
        )
        error, qpos = arrival(scene, offset)
        errors.append(error)
        identical += int(np.array_equal(qpos, arrival(scene, offset)[1]))
    within = sum(error <= ARRIVAL_TOLERANCE for error in errors)
    print(
        f"arrivals: {within}/{runs} within {ARRIVAL_TOLERANCE * 1000:.1f} mm of the pick pose; "
        f"error median {statistics.median(errors) * 1000:.2f} mm, "
        f"max {max(errors) * 1000:.2f} mm; bit-identical reruns {identical}/{runs}"
    )


def lids(runs: int) -> None:
    """Print how often the camera reads the lid skills' outcome right, and their wall time."""
    scene = InspectScene(2)
    camera = LevelledCamera(scene.model, ROBOT_PREFIX, "head_rgbd", *IMAGE_SIZE)
    detector = ObjectDetector(camera, LEGEND, REGION)

    def look() -> CellView:
        return read_cell(detector.detect(scene.data), CELL_LOOK)

    right, seconds = 0, []
    for run in range(runs):
        contents = ("ok", "nok")[run % 2]
        scene.arrange((contents, "ok"))
        for opening in (True, False):
            began = time.perf_counter()
            work_lid(scene.arms, look(), opening)
            seen = look()
            seconds.append(time.perf_counter() - began)
            truth = (False, False, True, contents) if opening else (False, False, False, "unknown")
            right += int(seen.features == truth)
    camera.close()
    print(
        f"lids: {right}/{2 * runs} open/close outcomes perceived right; wall per lid action "
        f"(skills + perception) median {statistics.median(seconds):.2f} s, "
        f"max {max(seconds):.2f} s"
    )


class RecordedEnv(TimedEnv):
    """A TimedEnv that prints a ``replay:`` line when an action raises (see module doc)."""

    def __init__(self, noise: np.random.Generator) -> None:
        super().__init__("inspect", noise)
        self.episode: dict[str, Any] = {}

    def reset(self, instance: Inspect) -> None:
        """Note the instance and the noise generator's state, then reset."""
        state = copy.deepcopy(self.noise.rng.bit_generator.state)
        bias = self.noise.gyro_bias
        self.episode = {"instance": instance.to_json(), "noise": state, "bias": bias, "actions": []}
        super().reset(instance)

    def act(self, action: str) -> StepResult:
        """Perform ``action``; print the episode so far if it raises."""
        self.episode["actions"].append(action)
        try:
            return super().act(action)
        except Exception:
            print(f"  replay: {json.dumps(self.episode)}", flush=True)
            raise


class CpuTimedEnv(TimedEnv):
    """A TimedEnv that also records the CPU seconds of each action (``time.process_time``)."""

    def __init__(self, noise: np.random.Generator) -> None:
        super().__init__("inspect", noise)
        self.cpu: list[float] = []

    def act(self, action: str) -> StepResult:
        """Time one action's CPU, skills and perception together."""
        began = time.process_time()
        outcome = super().act(action)
        self.cpu.append(time.process_time() - began)
        return outcome


def timing(belts: int, rng: np.random.Generator) -> None:
    """Print the wall and CPU seconds per action of the memory policy on ``belts`` random
    belts of 3 boxes (noisy sensors), with the load average."""
    policy = learn(Inspect, None, LearnOptions(algo="memory")).policy
    env = CpuTimedEnv(np.random.default_rng(0))
    for _ in range(belts):
        execute(policy, env, Inspect.random(rng, 3, None))
    env.close()
    print(
        f"timing: {wall_line(env)}; CPU per action median {statistics.median(env.cpu):.2f} s, "
        f"max {max(env.cpu):.2f} s; load average {os.getloadavg()[0]:.1f}"
    )


def replay(line: str) -> None:
    """Repeat the episode of a ``replay:`` line (its JSON), printing each action; the last
    one raises again if the mismatch is still there."""
    episode = json.loads(line.removeprefix("replay:").strip())
    env = TimedEnv("inspect", np.random.default_rng(0))
    env.noise.rng.bit_generator.state = episode["noise"]
    env.noise.gyro_bias = episode["bias"]
    env.reset(Inspect.from_json(episode["instance"]))
    for action in episode["actions"]:
        print(f"  {action}: {env.act(action)}", flush=True)
    env.close()


def main() -> None:
    """Run the measurements the options ask for."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--arrivals", type=int, default=200)
    parser.add_argument("--lids", type=int, default=10)
    parser.add_argument("--learn", action="store_true")
    parser.add_argument("--held-out", type=int, default=0)
    parser.add_argument("--random", type=int, default=0)
    parser.add_argument("--timing", type=int, default=0)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--replay", help="a replay: line of a random run, to repeat")
    options = parser.parse_args()
    if options.replay:
        replay(options.replay)
        return
    rng = np.random.default_rng(options.seed)
    if options.arrivals:
        arrivals(options.arrivals, rng)
    if options.lids:
        lids(options.lids)

    def make() -> TimedEnv:
        return TimedEnv("inspect", np.random.default_rng(options.seed))

    def report(env: TimedEnv) -> None:
        print(f"  {wall_line(env)}", flush=True)

    if options.learn:
        learn_on_both(Inspect, None, make, report)
    if options.held_out:
        sizes = [MAX_BOXES - k % MAX_BOXES for k in range(options.held_out)]
        held_out(Inspect, None, sizes, rng, make, report)

    if options.timing:
        timing(options.timing, rng)

    def recorded() -> RecordedEnv:
        return RecordedEnv(np.random.default_rng(options.seed))

    if options.random:
        random_actions(Inspect, None, options.random, (1, MAX_BOXES), rng, recorded, report)


if __name__ == "__main__":
    main()
