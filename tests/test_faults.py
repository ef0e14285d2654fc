"""scenes.faults: every kind of fault strikes or says why not, and none passes silently."""

from __future__ import annotations

import copy

import mujoco
import numpy as np
import pytest

from deictic.commands.faults import summary
from scenes import faults
from scenes.errors import PerceptionMismatchError
from scenes.faults import (
    HEADING_TOLERANCE,
    KINDS,
    KNOCK_REACH,
    PLACE_TOLERANCE,
    POSE_TOLERANCE,
    STRIKE_PERIODS,
    FaultOutcome,
    Injector,
    Placement,
    fault_trials_job,
    faulted_action,
    fitting_instance,
    guarded_trial,
    left_its_place,
    movable_bodies,
    run_trial,
    support,
    within_reach,
)
from scenes.hanoi_stage import MAX_BOXES
from scenes.registry import make_env
from worlds.blocks import Blocks
from worlds.hanoi import Hanoi
from worlds.keyed_rooms import KeyedRooms
from worlds.two_rooms import TwoRooms


def test_one_trial_of_each_kind_on_two_rooms_is_never_silent() -> None:
    outcomes = fault_trials_job("two_rooms", list(range(len(KINDS))), seed=3)
    by_kind = {outcome.kind: outcome for outcome in outcomes}
    assert list(by_kind) == list(KINDS)
    assert not any(outcome.silent for outcome in outcomes)
    assert not by_kind["knock"].injected  # two_rooms has no movable object
    assert by_kind["misread_rfid"].injected and by_kind["misread_rfid"].detected
    assert "tile perceived" in by_kind["misread_rfid"].error


def test_a_change_nobody_noticed_is_silent_and_a_caught_one_is_not() -> None:
    assert FaultOutcome("push", True, False, True).silent
    assert not FaultOutcome("push", True, True, True, "after F: tile perceived ...").silent
    assert not FaultOutcome("push", False, False, True).silent


def test_a_trial_run_again_from_copies_of_its_generators_puts_every_body_where_it_was() -> None:
    """The twin a knock is judged against (scenes.faults.run_trial) is where the objects
    would be without the knock: the same trial without a fault puts every body within a
    millimetre of where it was (the stage's reset leaves the solver's warm start of the
    previous run, so not bit for bit)."""
    env = make_env("blocks", np.random.default_rng(1))
    rng = np.random.default_rng(5)
    instance = Blocks.random(rng, 4)
    copies = copy.deepcopy(rng), copy.deepcopy(env.noise)
    first, _ = faulted_action(env, instance, "knock", rng, strike=False)
    positions = first.data.xpos.copy()
    env.noise = copies[1]
    second, _ = faulted_action(env, instance, "knock", copies[0], strike=False)
    assert second.target == first.target
    assert np.abs(second.data.xpos - positions).max() < 0.001
    env.close()


def test_a_base_away_from_its_twin_beyond_the_tolerance_has_changed_as_a_plain_bool() -> None:
    env = make_env("two_rooms", np.random.default_rng(0))
    env.reset(TwoRooms("east-west", ((2, 2), (2, 2)), 0, (3, 1), (0, 0), "E"))
    injector = Injector(env, "push", np.random.default_rng(1))
    here = injector.where()
    assert injector.changed(here, here) is False
    pushed_base = here.base + np.array([POSE_TOLERANCE + 0.01, 0.0, 0.0])
    turned_base = here.base + np.array([0.0, 0.0, HEADING_TOLERANCE + 1.0])
    pushed = Placement(pushed_base, here.target, here.support)
    turned = Placement(turned_base, here.target, here.support)
    assert injector.changed(pushed, here) is True
    assert injector.changed(turned, here) is True
    env.close()


class StoppedAtReset:
    """An env whose robot stops at reset (a stage fault), before any fault is armed."""

    noise = None

    def reset(self, instance: TwoRooms) -> None:
        raise PerceptionMismatchError("after reset: RobotTile perceived (1, 0), predicted (0, 0)")


def test_a_run_stopped_before_the_fault_is_a_false_alarm_not_a_caught_fault() -> None:
    outcome = run_trial(
        StoppedAtReset(), TwoRooms.training_examples()[0], "push", np.random.default_rng(0)
    )
    assert (outcome.injected, outcome.detected, outcome.silent) == (False, True, False)
    assert outcome.error.startswith("before the fault: after reset: RobotTile perceived")
    assert summary([outcome], KINDS)["by_kind"]["push"]["false_alarms"] == 1


class BrokenAtReset:
    """An env whose stage has a bug: its reset raises a plain ValueError."""

    noise = None

    def reset(self, instance: TwoRooms) -> None:
        raise ValueError("at most 10 blocks fit the table")


def test_an_error_escaping_a_trial_is_a_stage_error_naming_world_instance_and_error() -> None:
    instance = TwoRooms.training_examples()[0]
    outcome = guarded_trial(
        BrokenAtReset(), "two_rooms", instance, "push", np.random.default_rng(0)
    )
    assert (outcome.injected, outcome.detected, outcome.silent) == (False, False, False)
    assert outcome.stage_error == (
        f"two_rooms {instance.to_json()}: ValueError: at most 10 blocks fit the table"
    )
    report = summary([outcome], KINDS)
    assert (report["stage_errors"], report["detected"], report["injected"]) == (1, 0, 0)
    assert report["by_kind"]["push"]["stage_errors"] == 1
    assert report["by_kind"]["push"]["not_struck"] == 0
    assert report["by_kind"]["push"]["false_alarms"] == 0
    assert report["stage_error_details"] == [
        {"trial": 0, "kind": "push", "error": outcome.stage_error}
    ]


def test_a_chunk_goes_on_after_a_stage_error_with_a_fresh_env(monkeypatch) -> None:
    import scenes.faults

    calls = []

    def first_breaks(env, instance, kind, rng):
        calls.append(env)
        if len(calls) == 1:
            raise RuntimeError("stage bug")
        return run_trial(env, instance, kind, rng)

    monkeypatch.setattr(scenes.faults, "run_trial", first_breaks)
    outcomes = fault_trials_job("two_rooms", [3, 4], seed=3)
    assert outcomes[0].stage_error.endswith("RuntimeError: stage bug")
    assert outcomes[1].stage_error is None and outcomes[1].injected
    assert calls[1] is not calls[0]


def test_a_trial_instance_is_the_largest_size_the_scene_holds(monkeypatch) -> None:
    monkeypatch.setattr(faults, "SIZE", MAX_BOXES + 1)  # one box beyond the pallets
    env = make_env("hanoi", np.random.default_rng(0))
    instance = fitting_instance(env, Hanoi, np.random.default_rng(0))
    env.check(instance)  # held: no BeyondSceneError
    assert instance.boxes == MAX_BOXES
    env.close()


def test_a_knock_strikes_only_objects_in_reach_with_a_speed_of_half_to_two_metres_a_second():
    env = make_env("keyed_rooms", np.random.default_rng(0))
    env.reset(fitting_instance(env, KeyedRooms, np.random.default_rng(0)))
    model, data = env.stage.scene.model, env.stage.scene.data
    injector = Injector(env, "knock", np.random.default_rng(2))
    near = within_reach(model, data, injector.base)
    far = set(movable_bodies(model)) - set(near)
    assert far  # the keys of the other rooms
    base = data.xpos[injector.base][:2]
    assert all(np.linalg.norm(data.xpos[b][:2] - base) > KNOCK_REACH for b in far)
    assert injector.target is None or injector.target in near
    env.close()
    env = make_env("blocks", np.random.default_rng(0))
    env.reset(Blocks.training_examples()[0])
    injector = Injector(env, "knock", np.random.default_rng(2))
    mass = env.stage.scene.model.body_subtreemass[injector.target]
    impulse = np.linalg.norm(injector._knock_force()) * STRIKE_PERIODS * 0.01  # N s
    assert mass * 0.5 <= impulse <= mass * 2.0
    env.close()


PLATE_AND_BLOCKS = """
<mujoco>
  <option timestep="0.002"/>
  <default><geom friction="0.2"/></default>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="plate" pos="0 0 0.2"><geom type="box" size="0.3 0.3 0.02"/></body>
    <body name="box" pos="0 0 0.27"><freejoint/><geom type="box" size="0.05 0.05 0.05"/></body>
    <geom name="table" type="box" pos="2 0 0.2" size="0.5 0.5 0.02"/>
    <body name="lower" pos="2 0 0.27"><freejoint/><geom type="box" size="0.05 0.05 0.05"/></body>
    <body name="upper" pos="2 0 0.37"><freejoint/><geom type="box" size="0.05 0.05 0.05"/></body>
    <body name="belt_roller_0" pos="-2 0 0.2"><joint type="hinge" axis="0 1 0"/>
      <geom type="cylinder" fromto="0 -0.1 0 0 0.1 0" size="0.02"/></body>
    <body name="belt_roller_1" pos="-1.96 0 0.2"><joint type="hinge" axis="0 1 0"/>
      <geom type="cylinder" fromto="0 -0.1 0 0 0.1 0" size="0.02"/></body>
    <body name="belt_roller_2" pos="-1.92 0 0.2"><joint type="hinge" axis="0 1 0"/>
      <geom type="cylinder" fromto="0 -0.1 0 0 0.1 0" size="0.02"/></body>
    <body name="belt_roller_3" pos="-1.88 0 0.2"><joint type="hinge" axis="0 1 0"/>
      <geom type="cylinder" fromto="0 -0.1 0 0 0.1 0" size="0.02"/></body>
    <body name="parcel" pos="-1.98 0 0.245"><freejoint/>
      <geom type="box" size="0.025 0.025 0.025"/></body>
    <body name="deictic_robot/left_finger_a" pos="0 2 0.2">
      <geom type="box" size="0.03 0.1 0.02"/></body>
    <body name="deictic_robot/left_palm" pos="0.1 2 0.2">
      <geom type="box" size="0.03 0.1 0.02"/></body>
    <body name="held" pos="0.05 2 0.25"><freejoint/>
      <geom type="box" size="0.05 0.05 0.03"/></body>
  </worldbody>
</mujoco>
"""


def knocked(name: str, speed: float) -> tuple[Placement, Placement, float]:
    """Where body ``name`` of :data:`PLATE_AND_BLOCKS` is at rest (the twin) and 2 s
    after a horizontal ``speed`` (m/s) along x, and how far it went (metres)."""
    model = mujoco.MjModel.from_xml_string(PLATE_AND_BLOCKS)
    data = mujoco.MjData(model)
    body = model.body(name).id
    mujoco.mj_step(model, data, nstep=250)

    def placement() -> Placement:
        return Placement(np.zeros(3), data.xpos[body].copy(), support(model, data, body))

    twin = placement()
    data.qvel[model.body_dofadr[body]] = speed
    mujoco.mj_step(model, data, nstep=1000)
    faulted = placement()
    return faulted, twin, float(np.linalg.norm(faulted.target - twin.target))


def test_a_box_slid_on_its_plate_changed_nothing() -> None:
    faulted, twin, moved = knocked("box", 0.5)
    assert twin.support == faulted.support == {"plate"}
    assert 0.05 < moved < PLACE_TOLERANCE  # beyond the former 5 cm judge
    assert left_its_place(faulted, twin) is False


def test_a_box_pushed_off_its_plate_onto_the_floor_changed_the_configuration() -> None:
    faulted, twin, _ = knocked("box", 3.0)
    assert (twin.support, faulted.support) == ({"plate"}, {"floor"})
    assert left_its_place(faulted, twin) is True


def test_a_block_knocked_off_another_block_changed_the_configuration() -> None:
    faulted, twin, _ = knocked("upper", 1.5)
    assert twin.support == {"lower"}
    assert "lower" not in faulted.support
    assert left_its_place(faulted, twin) is True


def test_a_parcel_rolled_along_its_belt_stays_on_the_belt() -> None:
    faulted, twin, moved = knocked("parcel", 0.5)
    assert twin.support == faulted.support == {"belt_roller"}
    assert moved > 0.04  # onto other rollers of the same belt
    assert left_its_place(faulted, twin) is False


def test_a_box_slid_aside_onto_the_next_belts_rollers_as_well_stays_in_its_place() -> None:
    twin = Placement(np.zeros(3), np.zeros(3), frozenset({"in_roller"}))
    aside = Placement(
        np.zeros(3), np.array([0.0, 0.05, 0.0]), frozenset({"in_roller", "ok_roller"})
    )
    assert left_its_place(aside, twin, frozenset({"box_1"})) is False


@pytest.mark.parametrize(
    "ended_on",
    [{"ok_roller"}, {"in_roller", "box_1"}, {"in_roller", "deictic_robot/left arm"}],
    ids=["off its belt", "onto another box", "onto the robot"],
)
def test_a_box_off_its_support_or_onto_a_movable_one_left_its_place(ended_on: set[str]) -> None:
    twin = Placement(np.zeros(3), np.zeros(3), frozenset({"in_roller"}))
    faulted = Placement(np.zeros(3), np.zeros(3), frozenset(ended_on))
    assert left_its_place(faulted, twin, frozenset({"box_1"})) is True


def test_the_fingers_and_palm_of_one_arm_are_one_support() -> None:
    model = mujoco.MjModel.from_xml_string(PLATE_AND_BLOCKS)
    data = mujoco.MjData(model)
    mujoco.mj_step(model, data, nstep=250)
    assert support(model, data, model.body("held").id) == {"deictic_robot/left arm"}


def test_a_block_thrown_across_its_support_changed_the_configuration() -> None:
    twin = Placement(np.zeros(3), np.zeros(3), frozenset({"table"}))
    thrown = Placement(np.zeros(3), np.array([PLACE_TOLERANCE + 0.01, 0, 0]), twin.support)
    assert left_its_place(thrown, twin) is True


def test_a_stage_with_closer_places_judges_a_slide_to_the_next_place_by_its_own_tolerance() -> None:
    twin = Placement(np.zeros(3), np.zeros(3), frozenset({"table"}))
    slid = Placement(np.zeros(3), np.array([0.07, 0, 0]), twin.support)  # one place along
    assert left_its_place(slid, twin) is False
    assert left_its_place(slid, twin, tolerance=0.035) is True


def test_the_support_is_read_from_contacts_of_sleeping_bodies_too() -> None:
    model = mujoco.MjModel.from_xml_string(PLATE_AND_BLOCKS)
    model.opt.enableflags |= int(mujoco.mjtEnableBit.mjENBL_SLEEP)
    data = mujoco.MjData(model)
    mujoco.mj_step(model, data, nstep=2000)
    body = model.body("upper").id
    assert support(model, data, body) == {"lower"}
    assert int(model.opt.enableflags) & int(mujoco.mjtEnableBit.mjENBL_SLEEP)
