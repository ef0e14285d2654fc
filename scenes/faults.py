"""Fault injection on the physics backend: does the cross-check catch what goes wrong?

A trial resets a random instance, performs a few random actions, then one random action
during which (or right after which) one fault strikes (a push or knock whose moment comes
after the action has ended strikes the robot at rest right after it, for the same 0.1 s,
followed by :data:`SETTLE_PERIODS` control periods with the servos holding their last
commands; the next action's cross-check then has to see what it did):

* ``push``: a horizontal force of 50 to 400 N on the base for 0.1 s;
* ``knock``: a horizontal impulse on a movable object of the scene (one the robot does
  not carry as part of itself) within :data:`KNOCK_REACH` of the base (one it holds or
  has placed, in its workspace), giving it 0.5 to 2 m/s, which may drop or move it;
* ``stuck_wheel``: one drive wheel's motor stuck at standstill for the whole action
  (its velocity command held at 0, whatever the skill commands);
* ``blind_camera``: one camera frame of the next perception comes out black;
* ``misread_rfid``: the next RFID read reports another tag.

The trial then goes on for :data:`FOLLOW_UP` more random actions. A fault is
*detected* when the env raises a typed error (a perception mismatch naming what differs,
a failed skill, or a skill error such as MuJoCo's instability warning). Whether it
*changed* the configuration is judged from the simulation state, which the robot never
reads, against a twin of the trial without the fault (the same instance, actions and
sensor noise, run afterwards from copies of the generators; the skills are
deterministic, so the twin is where the scene would be, to well under a millimetre):
the base more than :data:`POSE_TOLERANCE` or :data:`HEADING_TOLERANCE` from the twin's
base after the same actions (a push the drive recovered from changes nothing), or a
knocked object off a support of the twin's (:func:`support`: fallen off a stack,
a deck or the belt, out of a hand, onto the floor), onto another movable object or the
robot, or more than :data:`PLACE_TOLERANCE` from the twin's (thrown across its support)
(:func:`left_its_place`); a knocked object that slid on the same support, touching at
most a fixed support besides (a neighbouring belt's rollers), changes nothing
(a held object carried on, or a block the robot moved on, counts
only for what the knock did to it); a sensor fault changes nothing physical. A *silent*
fault changed the configuration and was not detected.

An error of any other type that escapes a trial (a bug of the stage, not a typed error of
the cross-check) ends that trial only, as a *stage error* naming the world, the instance
and the error (:func:`guarded_trial`); it is never counted as a detected fault, and the
chunk goes on with a fresh env.
"""

from __future__ import annotations

import copy
import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from robot_model.home import ROBOT_PREFIX
from robot_model.specs import TILE_SIZE
from scenes.errors import BeyondSceneError, SceneError
from scenes.physical_env import PhysicalEnv
from skills.errors import SkillError
from skills.runner import DEFAULT_CONTROL_STEPS
from worlds.base import World

KINDS = ("push", "knock", "stuck_wheel", "blind_camera", "misread_rfid")
"""The fault kinds, in the order trials cycle through them."""
WARM_UP = 3
"""Most random actions before the faulted one."""
FOLLOW_UP = 2
"""Random actions after the faulted one."""
POSE_TOLERANCE = 0.2
"""Base distance from the twin's beyond which its place is no longer certain, metres (the
RFID reader's range)."""
HEADING_TOLERANCE = 15.0
"""Heading distance from the twin's beyond which it is lost, degrees."""
STRIKE_PERIODS = 10
"""Control periods a push or a knock lasts (0.1 s)."""
SETTLE_PERIODS = 50
"""Control periods the scene runs after a push or knock at rest (0.5 s)."""
PLACE_TOLERANCE = 0.3
"""Displacement of a knocked object beyond which it has left its place even on the same
support, metres (one spacing of the incoming belt's positions, the closest places a knock
reaches: green_box's pallets are 0.45 m apart, the blocks table's configuration is its
stacks, not where on the table they stand)."""
TOUCH_GAP = 0.001
"""Gap between two geoms up to which they touch, metres."""
BELOW = math.cos(math.radians(45.0))
"""Least upward component of a contact's unit normal, towards the object, for the other
body to carry it from below (a face inclined at most 45 degrees)."""
KNOCK_REACH = 1.5
"""Horizontal distance from the base within which an object can be knocked, metres (the
arms' workspace and the head cameras' near view, the tile-world robot's own and eight
neighbouring 1 m tiles: a change beyond it, say in another room, is out of the robot's
sight until it comes back, far beyond the trial's :data:`FOLLOW_UP` actions)."""
PUSH_FORCES = (50.0, 400.0)
"""Range of a push's force, newtons."""
KNOCK_SPEEDS = (0.5, 2.0)
"""Speed a knock gives its object, metres per second (:data:`PUSH_FORCES` mapped onto
it: the weakest push's force gives the lowest, the strongest's the highest)."""
SIZE = 5
"""Size of the trials' random instances (``World.random``'s size), if the scene holds it."""


@dataclass(frozen=True)
class FaultOutcome:
    """One trial.

    Attributes:
        kind: The fault kind.
        injected: Whether the fault struck (a knock needs a movable object in reach; a push
            that would come after the action's end, a refused F's three periods,
            does not strike).
        detected: Whether the env raised a typed error.
        changed: Whether the configuration changed physically.
        error: The error's message, if detected.
        stage_error: What escaped the trial, if anything did (world, instance, error
            type and message); such a trial counts as neither injected nor detected.
    """

    kind: str
    injected: bool
    detected: bool
    changed: bool
    error: str | None = None
    stage_error: str | None = None

    @property
    def silent(self) -> bool:
        """A change nobody noticed."""
        return self.injected and self.changed and not self.detected


@dataclass(frozen=True, eq=False)
class Placement:
    """Where a trial left the scene, from the simulation state (the judge's view).

    Attributes:
        base: The base's ``(x, y, heading)``, metres and degrees, shape (3,).
        target: The knock target's position, metres, shape (3,) (zeros without one).
        support: The target's :func:`support` (empty without one).
    """

    base: np.ndarray
    target: np.ndarray
    support: frozenset[str]


def movable_bodies(model: mujoco.MjModel) -> list[int]:
    """Bodies on a free joint that are not the robot's (the scene's task objects)."""
    return [
        int(model.jnt_bodyid[j])
        for j in range(model.njnt)
        if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE
        and not model.body(int(model.jnt_bodyid[j])).name.startswith(ROBOT_PREFIX)
    ]


def within_reach(model: mujoco.MjModel, data: mujoco.MjData, base: int) -> list[int]:
    """The :func:`movable_bodies` within :data:`KNOCK_REACH` of body ``base``, horizontally."""
    return [
        body
        for body in movable_bodies(model)
        if np.linalg.norm(data.xpos[body][:2] - data.xpos[base][:2]) <= KNOCK_REACH
    ]


def support(model: mujoco.MjModel, data: mujoco.MjData, body: int) -> frozenset[str]:
    """What free body ``body`` rests on or is held by, from the simulation's contacts.

    The names of the bodies it touches (within :data:`TOUCH_GAP`) from below (a contact
    normal at most 45 degrees from vertical, :data:`BELOW`) or that are the robot's (a
    hand, a finger, the base carrying it), a geom of the world body (a table, the floor)
    by its own name, a belt's rollers by the belt's (:func:`_support_name`). Read on a
    copy of ``data`` with MuJoCo's sleeping islands off (a sleeping body has no contacts
    listed); ``data`` is left as it was.
    """
    flags = int(model.opt.enableflags)
    awake = copy.copy(data)
    model.opt.enableflags = flags & ~int(mujoco.mjtEnableBit.mjENBL_SLEEP)
    try:
        mujoco.mj_forward(model, awake)
    finally:
        model.opt.enableflags = flags
    names = set()
    for contact in awake.contact[: awake.ncon]:
        geoms = (int(contact.geom1), int(contact.geom2))
        roots = [int(model.body_rootid[model.geom_bodyid[g]]) for g in geoms]
        if contact.dist > TOUCH_GAP or roots.count(body) != 1:
            continue
        ours = roots.index(body)  # the normal points from geom1 towards geom2
        other = geoms[1 - ours]
        upward = float(contact.frame[2]) * (1.0 if ours == 1 else -1.0)
        other_body = int(model.geom_bodyid[other])
        if upward >= BELOW or model.body(other_body).name.startswith(ROBOT_PREFIX):
            names.add(_support_name(model, other))
    return frozenset(names)


def _support_name(model: mujoco.MjModel, geom: int) -> str:
    """The name of the support geom ``geom`` belongs to: its own for a geom of the world
    body, one arm's for the robot's bodies of a side (its fingers and palm hold one box),
    its body's otherwise, and a fixed body's family for one named ``<family>_<index>``
    (a belt's rollers are one support)."""
    body = int(model.geom_bodyid[geom])
    if body == 0:
        return model.geom(geom).name or f"geom {geom}"
    name = model.body(body).name
    arm = re.match(rf"{re.escape(ROBOT_PREFIX)}(left|right)_", name)
    if arm:
        return f"{ROBOT_PREFIX}{arm.group(1)} arm"
    family = re.fullmatch(r"(.+)_\d+", name)
    return family.group(1) if family and body not in movable_bodies(model) else name


def left_its_place(
    faulted: Placement,
    twin: Placement,
    movable: frozenset[str] = frozenset(),
    tolerance: float = PLACE_TOLERANCE,
) -> bool:
    """Whether a knocked object left the twin's place: more than ``tolerance`` metres
    from the twin's position (a stage whose places are closer than
    :data:`PLACE_TOLERANCE` names its own, ``place_tolerance``), off one of the twin's
    :func:`support` s, or onto another movable object (one of ``movable``, the names of
    the scene's free bodies) or the robot. Still on all of the twin's supports, it may
    also touch a support fixed in the scene (a box slid aside on its belt onto the
    rollers of the next belt as well)."""
    thrown = np.linalg.norm(faulted.target - twin.target) > tolerance
    gained = faulted.support - twin.support
    onto_movable = any(name in movable or name.startswith(ROBOT_PREFIX) for name in gained)
    return bool(thrown or not twin.support <= faulted.support or onto_movable)


def base_pose_error(model: mujoco.MjModel, data: mujoco.MjData) -> tuple[float, float]:
    """The base's distance from the nearest tile centre (m) and from the nearest
    45-degree heading (degrees), from the simulation state."""
    body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, ROBOT_PREFIX + "base")
    x, y = data.xpos[body][:2]
    off = [(v / TILE_SIZE - 0.5) - round(v / TILE_SIZE - 0.5) for v in (x, y)]
    rotation = data.xmat[body].reshape(3, 3)
    heading = math.degrees(math.atan2(rotation[1, 0], rotation[0, 0]))
    return TILE_SIZE * math.hypot(*off), abs(heading - 45.0 * round(heading / 45.0))


class Injector:
    """Arms one fault on an env's stage; :meth:`observe` runs every control period.

    Args:
        env: The physics env (its noise model must be on: sensor faults act there).
        kind: The fault kind.
        rng: The trial's generator.
    """

    def __init__(
        self, env: PhysicalEnv, kind: str, rng: np.random.Generator, strike: bool = True
    ) -> None:
        self.env, self.kind, self.rng, self.strike = env, kind, rng, strike
        scene = env.stage.scene
        self.model, self.data = scene.model, scene.data
        self.period = 0
        self.start = int(rng.integers(1, 60))
        self.struck = False
        self.force = self._horizontal(float(rng.uniform(*PUSH_FORCES)))
        self.base = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, ROBOT_PREFIX + "base")
        side = ("left", "right")[int(rng.integers(2))]
        self.wheel = mujoco.mj_name2id(
            self.model, mujoco.mjtObj.mjOBJ_ACTUATOR, f"{ROBOT_PREFIX}{side}_wheel"
        )
        objects = within_reach(self.model, self.data, self.base)
        self.target = objects[int(rng.integers(len(objects)))] if objects else None

    @property
    def possible(self) -> bool:
        """Whether the fault can strike in this scene."""
        return self.kind != "knock" or self.target is not None

    @property
    def injected(self) -> bool:
        """Whether the fault has struck."""
        if self.kind in ("blind_camera", "misread_rfid"):
            return self.struck and not self.env.noise.fault_pending()
        return self.struck

    def _horizontal(self, magnitude: float) -> np.ndarray:
        angle = float(self.rng.uniform(0.0, 2.0 * math.pi))
        return np.array([magnitude * math.cos(angle), magnitude * math.sin(angle), 0.0])

    def arm(self) -> None:
        """Arm the sensor faults (they strike at the next perception)."""
        noise = self.env.noise
        if self.kind == "blind_camera":
            noise.blind(int(self.rng.integers(4)))
        elif self.kind == "misread_rfid":
            noise.misread_next_tag()
        self.struck = self.kind in ("blind_camera", "misread_rfid")

    def observe(self, data: mujoco.MjData) -> None:
        """Apply the physical faults during the faulted action."""
        self.period += 1
        active = self.strike and self.start <= self.period < self.start + STRIKE_PERIODS
        self.struck = self.struck or active or self.kind == "stuck_wheel"
        self._apply(active)
        if self.kind == "stuck_wheel":
            data.ctrl[self.wheel] = 0.0

    def _apply(self, active: bool) -> None:
        """Apply (or lift) a push's or a knock's force."""
        if self.kind == "push":
            self.data.xfrc_applied[self.base, :3] = self.force if active else 0.0
        elif self.kind == "knock" and self.target is not None:
            self.data.xfrc_applied[self.target, :3] = self._knock_force() if active else 0.0

    def _knock_force(self) -> np.ndarray:
        """The force that gives the target its knock speed over the strike (newtons)."""
        magnitude = float(np.linalg.norm(self.force))
        (weakest, strongest), (low, high) = PUSH_FORCES, KNOCK_SPEEDS
        speed = low + (high - low) * (magnitude - weakest) / (strongest - weakest)
        mass = float(self.model.body_subtreemass[self.target])
        seconds = STRIKE_PERIODS * DEFAULT_CONTROL_STEPS * float(self.model.opt.timestep)
        return self.force / magnitude * mass * speed / seconds

    def strike_at_rest(self) -> None:
        """Strike a push or knock whose moment came after the action ended, at rest
        (the twin runs the same periods without the force)."""
        if self.kind not in ("push", "knock") or self.period >= self.start:
            return
        for period in range(STRIKE_PERIODS + SETTLE_PERIODS):
            self._apply(self.strike and period < STRIKE_PERIODS)
            mujoco.mj_step(self.model, self.data, nstep=DEFAULT_CONTROL_STEPS)
        self.struck = self.strike

    def clear(self) -> None:
        """Remove every applied force and disarm a sensor fault that did not strike."""
        self.data.xfrc_applied[:] = 0.0
        self.env.noise.clear_faults()

    def where(self) -> Placement:
        """Where the base and the knock target are, from the simulation state."""
        rotation = self.data.xmat[self.base].reshape(3, 3)
        heading = math.degrees(math.atan2(rotation[1, 0], rotation[0, 0]))
        base = np.array([*self.data.xpos[self.base][:2], heading])
        if self.target is None:
            return Placement(base, np.zeros(3), frozenset())
        target = self.data.xpos[self.target].copy()
        return Placement(base, target, support(self.model, self.data, self.target))

    def changed(self, faulted: Placement, twin: Placement) -> bool:
        """Whether this kind of fault left the scene away from its twin's (see the
        module docstring)."""
        if self.kind == "knock":
            movable = frozenset(self.model.body(b).name for b in movable_bodies(self.model))
            tolerance = getattr(self.env.stage, "place_tolerance", PLACE_TOLERANCE)
            return left_its_place(faulted, twin, movable, tolerance)
        turn = abs((faulted.base[2] - twin.base[2] + 180.0) % 360.0 - 180.0)
        moved = float(np.linalg.norm(faulted.base[:2] - twin.base[:2]))
        return bool(moved > POSE_TOLERANCE or turn > HEADING_TOLERANCE)


PHYSICAL = ("push", "knock", "stuck_wheel")
"""The fault kinds that move something (judged against a twin)."""


def run_trial(
    env: PhysicalEnv, instance: World[Any], kind: str, rng: np.random.Generator
) -> FaultOutcome:
    """Run one fault trial on ``instance`` (see the module docstring); a physical fault
    that struck is run again afterwards as a twin without the fault, from copies of the
    generator and the sensor noise, as far as the faulted trial went."""
    twin = (copy.deepcopy(rng), copy.deepcopy(env.noise)) if kind in PHYSICAL else None
    injector, error = faulted_action(env, instance, kind, rng, strike=True)
    if injector is None:  # nothing to strike, or the robot stopped before the fault
        return FaultOutcome(kind, False, error is not None, False, error)
    struck = injector.injected
    follow_ups = 0
    if error is None and struck:
        try:
            for _ in range(FOLLOW_UP):
                follow_ups += 1
                env.act(_random_action(instance, rng))
        except (SceneError, SkillError) as caught:
            error = str(caught)
    if twin is None or not struck:
        return FaultOutcome(kind, struck, error is not None, False, error)
    faulted = injector.where()
    noise, env.noise = env.noise, twin[1]
    shadow = None
    try:
        shadow, twin_error = faulted_action(env, instance, kind, twin[0], strike=False)
        if twin_error is None:
            for _ in range(follow_ups):
                env.act(_random_action(instance, twin[0]))
    except (SceneError, SkillError):
        pass  # the fault-free run stops here too: compare where it stopped
    finally:
        env.noise = noise
    # a twin that could not even start counts as changed: a miss then shows as silent
    changed = shadow is None or injector.changed(faulted, shadow.where())
    return FaultOutcome(kind, True, error is not None, changed, error)


def guarded_trial(
    env: PhysicalEnv, world: str, instance: World[Any], kind: str, rng: np.random.Generator
) -> FaultOutcome:
    """:func:`run_trial`, with any error other than the typed ones it handles turned into
    a stage-error outcome naming ``world``, the instance and the error."""
    try:
        return run_trial(env, instance, kind, rng)
    except Exception as escaped:  # a stage bug: counted under its own key, never detected
        described = f"{world} {instance.to_json()}: {type(escaped).__name__}: {escaped}"
        return FaultOutcome(kind, False, False, False, stage_error=described)


def _random_action(instance: World[Any], rng: np.random.Generator) -> str:
    names = [a.name for a in instance.actions if a.kind == "physical"]
    return names[int(rng.integers(len(names)))]


def faulted_action(
    env: PhysicalEnv, instance: World[Any], kind: str, rng: np.random.Generator, strike: bool
) -> tuple[Injector | None, str | None]:
    """Reset, perform the warm-up actions, then one action with the fault armed (struck
    only if ``strike``); return the injector (``None`` if the fault cannot strike in
    this scene) and the typed error the faulted action raised, if any. A run the robot
    stops before the fault is armed (at reset or in the warm-up) has no injector and
    that error: a stage fault, never counted as a caught injected one."""
    try:
        env.reset(instance)
        for _ in range(int(rng.integers(WARM_UP + 1))):
            env.act(_random_action(instance, rng))
    except (SceneError, SkillError) as caught:
        return None, f"before the fault: {caught}"
    injector = Injector(env, kind, rng, strike)
    if not injector.possible:
        return None, None
    stage = env.stage
    previous: Callable[[mujoco.MjData], None] | None = stage.observer
    stage.observer = injector.observe
    if strike:
        injector.arm()
    error = None
    try:
        env.act(_random_action(instance, rng))
    except (SceneError, SkillError) as caught:
        error = str(caught)
    finally:
        stage.observer = previous
    if error is None:
        injector.strike_at_rest()
    injector.clear()
    return injector, error


def fitting_instance(
    env: PhysicalEnv, cls: type[World[Any]], rng: np.random.Generator
) -> World[Any]:
    """A random instance of ``cls`` of size :data:`SIZE`, or of the largest smaller size
    whose first draw the scene holds (:meth:`PhysicalEnv.check`; hanoi's pallets take
    at most 5 boxes); of size 1 if none does (its reset then says why)."""
    for size in range(SIZE, 0, -1):
        instance = cls.random(rng, size)
        try:
            env.check(instance)
        except BeyondSceneError:
            continue
        return instance
    return instance


def fault_trials_job(world: str, trials: list[int], seed: int) -> list[FaultOutcome]:
    """Run the trials numbered ``trials`` on a random instance of ``world`` with noise on.

    The instance is of size :data:`SIZE`, or smaller when the scene cannot hold that
    (:func:`fitting_instance`). Trial ``i`` injects ``KINDS[i % len(KINDS)]``; its
    generator, and the env's sensor noise, are seeded by ``seed`` and the trial numbers,
    so the outcomes do not depend on how trials are spread over jobs of the same size.
    After a stage error the next trial gets a fresh env (the stage's state is unknown),
    its noise seeded by the trial's number.
    """
    from scenes.registry import make_env
    from worlds.registry import get_world

    entropy = [seed, *trials[:1]]
    rng = np.random.default_rng(entropy)
    env = make_env(world, np.random.default_rng([*entropy, 1]))
    instance = fitting_instance(env, get_world(world), rng)
    outcomes = []
    try:
        for number in trials:
            outcomes.append(guarded_trial(env, world, instance, KINDS[number % len(KINDS)], rng))
            if outcomes[-1].stage_error is not None:
                env.close()
                env = make_env(world, np.random.default_rng([*entropy, 1, number]))
        return outcomes
    finally:
        env.close()
